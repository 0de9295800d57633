// calibrate-bearing's fit (BearingCalibration::Fit) recovers known traction parameters from
// synthetic measurements that rebdyn itself generates: the quasi-static traction balance of the
// engine case (coarse 6 × 2 traction quadrature, so that a solve costs milliseconds) at 4
// operating points, plus Gaussian noise; over repeated draws the fitted values scatter as the
// standard errors say and χ² follows its distribution.
#include "src/calibration/bearing_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "src/io/case_reader.h"
#include "src/lubrication/traction_parameters.h"

namespace rebdyn {
namespace {

constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;
const std::string kEngineCase = std::string(REBDYN_SOURCE_DIR) + "/data/cases/engine_100mm.yaml";

BearingCase CoarseEngineCase() {
  BearingCase c = ReadCaseFile(kEngineCase);
  c.solver.traction_strips = 6;
  c.solver.traction_points = 2;
  return c;
}

std::vector<BearingMeasurement> OperatingPoints() {
  std::vector<BearingMeasurement> points;
  for (const double speed : {12000.0, 20000.0}) {
    for (const double axial : {9000.0, 18000.0}) {
      BearingMeasurement p;
      p.inner_speed = speed * kRpm;
      p.axial_load = axial;
      p.radial_load = 4500.0;
      points.push_back(p);
    }
  }
  return points;
}

TEST(BearingFit, RecoversKnownParametersWithStandardErrorsThatMatchTheScatter) {
  const BearingCase c = CoarseEngineCase();
  const std::vector<std::string> keys = {"viscosity", "temperature_coefficient"};
  std::vector<double> truth;
  for (const std::string& k : keys) truth.push_back(TractionParameterValue(c.lubricant, k));
  BearingCalibration calibration(c, OperatingPoints());
  const std::vector<QuasiStaticSolution> exact = calibration.Solve(keys, truth);
  constexpr double kSigmaCage = 5.0 * kRpm;  // [rad/s]
  constexpr double kSigmaPower = 20.0;       // [W]
  BearingFitOptions options;
  options.parameters = keys;
  options.start = {1.1 * truth[0], 0.9 * truth[1]};

  constexpr int kDraws = 20;
  std::mt19937_64 engine(14);
  std::normal_distribution<double> normal;
  std::vector<std::vector<double>> fitted(2), errors(2);
  double chi_square_sum = 0.0;
  int iterations = 0;
  int dof = 0;
  for (int d = 0; d < kDraws; ++d) {
    std::vector<BearingMeasurement> measured = calibration.points();
    for (size_t i = 0; i < measured.size(); ++i) {
      measured[i].cage_speed_sigma = kSigmaCage;
      measured[i].cage_speed = exact[i].cage_speed + kSigmaCage * normal(engine);
      measured[i].power_loss_sigma = kSigmaPower;
      measured[i].power_loss = exact[i].power_loss + kSigmaPower * normal(engine);
    }
    const BearingFitResult r = calibration.Fit(measured, options);
    ASSERT_TRUE(r.covariance_available);
    ASSERT_EQ(r.residuals, 8);
    dof = r.degrees_of_freedom;
    iterations += r.iterations;
    chi_square_sum += r.chi_square;
    for (int i = 0; i < 2; ++i) {
      fitted[i].push_back(r.parameters[i].value);
      errors[i].push_back(r.parameters[i].standard_error);
      EXPECT_LT(std::fabs(r.parameters[i].value - truth[i]), 4.0 * r.parameters[i].standard_error)
          << keys[i] << " draw " << d;
    }
    if (d == 0) {
      ASSERT_TRUE(r.lubricant.traction_covariance.has_value());
      EXPECT_EQ(r.lubricant.traction_covariance->parameters, keys);
      EXPECT_DOUBLE_EQ(TractionParameterValue(r.lubricant, keys[0]), r.parameters[0].value);
    }
  }
  for (int i = 0; i < 2; ++i) {
    double mean = 0.0, mean_error = 0.0;
    for (int d = 0; d < kDraws; ++d) {
      mean += fitted[i][d] / kDraws;
      mean_error += errors[i][d] / kDraws;
    }
    double scatter = 0.0;
    for (int d = 0; d < kDraws; ++d) scatter += std::pow(fitted[i][d] - mean, 2) / (kDraws - 1);
    scatter = std::sqrt(scatter);
    // Unbiased: the mean of 20 draws within 3.5 σ/√20 of the truth.
    EXPECT_NEAR(mean, truth[i], 3.5 * mean_error / std::sqrt(kDraws)) << keys[i];
    // (N − 1) s²/σ² ~ χ²(19): its 0.1 % and 99.9 % quantiles are 6.84 and 43.8, so
    // s/σ in [0.60, 1.52] with probability 0.998.
    EXPECT_GT(scatter / mean_error, 0.60) << keys[i];
    EXPECT_LT(scatter / mean_error, 1.52) << keys[i];
    std::cout << keys[i] << ": truth " << truth[i] << ", mean fitted " << mean << ", mean SE "
              << mean_error << ", scatter over " << kDraws << " draws " << scatter
              << " (scatter/SE " << scatter / mean_error << ")\n";
  }
  // Σ χ² over the draws ~ χ²(20 × 6): mean 6 per draw, sd √(2 · 6/20) = 0.77 for the mean.
  EXPECT_NEAR(chi_square_sum / kDraws, dof, 3.5 * std::sqrt(2.0 * dof / kDraws));
  std::cout << "mean chi2 " << chi_square_sum / kDraws << " for " << dof
            << " degrees of freedom; " << iterations / static_cast<double>(kDraws)
            << " Ceres iterations per fit\n";
}

TEST(BearingFit, OptionsAndOperatingPointsAreChecked) {
  const BearingCase c = CoarseEngineCase();
  std::vector<BearingMeasurement> points = OperatingPoints();
  points.resize(1);
  BearingCalibration calibration(c, points);
  BearingFitOptions options;
  EXPECT_NE(options.IsValid().find("--params"), std::string::npos);
  options.parameters = {"viscosity"};
  options.start = {1.0, 2.0};
  EXPECT_NE(options.IsValid().find("--start: 2 values for 1 parameters"), std::string::npos);
  options.start.clear();
  std::vector<BearingMeasurement> other = points;
  other[0].axial_load = 1.0;
  EXPECT_THROW(calibration.Fit(other, options), std::invalid_argument);
  options.parameters = {"eyring_stress"};
  EXPECT_THROW(calibration.Fit(points, options), std::invalid_argument);
}

}  // namespace
}  // namespace rebdyn
