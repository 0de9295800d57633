// The traction-parameter sensitivity of the quasi-static solution (implicit-function theorem,
// QuasiStaticTractionSensitivity) against central differences of re-solved equilibria, and the
// linearised output covariance (PropagateTractionUncertainty) against sampling: parameters drawn
// from the covariance, the equilibrium re-solved for each draw. On the engine case with a coarse
// traction quadrature (8 × 2 points per contact) so that a solve costs milliseconds.
#include "src/quasistatic/traction_uncertainty.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <iostream>
#include <random>

#include "src/calibration/traction_parameter_law.h"
#include "tests/quasistatic/engine_cases.h"

namespace rebdyn {
namespace {

const std::vector<std::string> kCode3Keys = {"viscosity", "pressure_coefficient",
                                             "temperature_coefficient", "speed_exponent"};

BearingCase CoarseEngineCase() {
  BearingCase c = ReadCaseFile(kCase);
  c.solver.traction_strips = 8;
  c.solver.traction_points = 2;
  return c;
}

BearingCase WithParameter(const BearingCase& c, const std::string& key, double value) {
  BearingCase out = c;
  SetTractionParameter(&out.lubricant, key, value);
  return out;
}

// The quantities compared: cage speed [rad/s], power loss [W], mean contact angles [rad],
// inner spin and outer roll of ball 1 [rad/s].
Eigen::VectorXd Outputs(const QuasiStaticSolution& s) {
  double inner = 0.0, outer = 0.0;
  for (const QuasiStaticBall& b : s.balls) {
    inner += b.inner.contact_angle / s.balls.size();
    outer += b.outer.contact_angle / s.balls.size();
  }
  Eigen::VectorXd y(6);
  y << s.cage_speed, s.power_loss, inner, outer, s.balls[0].inner.spin, s.balls[0].outer.roll;
  return y;
}

Eigen::MatrixXd Gradients(const TractionSensitivity& s) {
  Eigen::MatrixXd g(6, s.parameters.size());
  g.row(0) = s.cage_speed;
  g.row(1) = s.power_loss;
  g.row(2) = s.inner_contact_angle;
  g.row(3) = s.outer_contact_angle;
  g.row(4) = s.inner_spin.row(0);
  g.row(5) = s.outer_roll.row(0);
  return g;
}

TEST(TractionSensitivity, MatchesCentralDifferencesOfReSolvedEquilibria) {
  const BearingCase c = CoarseEngineCase();
  const QuasiStaticOptions options;
  const BearingModel model(c, QuasiStaticModelOptions(c));
  const QuasiStaticSolution solution = SolveQuasiStatic(model, options);
  const auto law = MakeTractionParameterLaw(c.lubricant, kCode3Keys);
  const TractionSensitivity s = QuasiStaticTractionSensitivity(model, options, solution, *law);
  const Eigen::MatrixXd exact = Gradients(s);
  double worst = 0.0;  // largest |exact − difference| per output's largest gradient entry
  for (size_t i = 0; i < kCode3Keys.size(); ++i) {
    const double theta = TractionParameterValue(c.lubricant, kCode3Keys[i]);
    const double h = 1e-4 * std::fabs(theta);
    const BearingCase plus = WithParameter(c, kCode3Keys[i], theta + h);
    const BearingCase minus = WithParameter(c, kCode3Keys[i], theta - h);
    const BearingModel model_plus(plus, QuasiStaticModelOptions(plus));
    const BearingModel model_minus(minus, QuasiStaticModelOptions(minus));
    const Eigen::VectorXd difference =
        (Outputs(ResolveQuasiStatic(model_plus, options, solution)) -
         Outputs(ResolveQuasiStatic(model_minus, options, solution))) /
        (2.0 * h);
    for (Eigen::Index o = 0; o < difference.size(); ++o) {
      // Central differences err by O(h²) ≈ 1e-8 relative, and by the Newton tolerance over h.
      EXPECT_NEAR(exact(o, i), difference(o), 2e-4 * std::fabs(difference(o)) +
                                                  1e-6 * exact.row(o).cwiseAbs().maxCoeff())
          << kCode3Keys[i] << " output " << o;
      worst = std::max(worst, std::fabs(exact(o, i) - difference(o)) /
                                  exact.row(o).cwiseAbs().maxCoeff());
    }
    EXPECT_GT(std::fabs(exact(0, i)), 0.0) << kCode3Keys[i];
  }
  std::cout << "largest difference exact vs central differences: " << worst
            << " of the output's largest gradient entry\n";
}

TEST(TractionUncertainty, LinearisedCovarianceMatchesSampling) {
  const BearingCase c = CoarseEngineCase();
  const QuasiStaticOptions options;
  const BearingModel model(c, QuasiStaticModelOptions(c));
  const QuasiStaticSolution solution = SolveQuasiStatic(model, options);
  // A covariance of a few % on η* and β*, correlated. α* enters as exp(α* p), α* p ≈ 10 at the
  // inner contacts: its σ is kept at 0.5 % (δ(α* p) ≈ 0.05), where the outputs are close to
  // linear; at 2 % the curvature adds ≈ 8 % to the sampled variances.
  TractionCovariance cov;
  cov.parameters = kCode3Keys;
  Eigen::VectorXd theta(4), sd(4);
  for (int i = 0; i < 4; ++i) theta(i) = TractionParameterValue(c.lubricant, kCode3Keys[i]);
  sd << 0.04 * theta(0), 0.005 * theta(1), 0.04 * theta(2), 0.03;
  Eigen::MatrixXd correlation = Eigen::MatrixXd::Identity(4, 4);
  correlation(0, 2) = correlation(2, 0) = 0.6;
  correlation(0, 3) = correlation(3, 0) = -0.3;
  cov.matrix = sd.asDiagonal() * correlation * sd.asDiagonal();
  const auto law = MakeTractionParameterLaw(c.lubricant, kCode3Keys);
  const TractionUncertainty u = PropagateTractionUncertainty(model, options, solution, *law, cov);
  const Eigen::MatrixXd g = Gradients(QuasiStaticTractionSensitivity(model, options, solution, *law));
  const Eigen::MatrixXd linear = g * cov.matrix * g.transpose();
  ASSERT_EQ(u.bearing[0].key, "cage_speed_rpm");
  EXPECT_NEAR(u.bearing[0].standard_deviation, std::sqrt(linear(0, 0)) / kRpm,
              1e-9 * u.bearing[0].standard_deviation);
  double share = 0.0;
  for (const double s : u.bearing[0].variance_share) share += s;
  EXPECT_NEAR(share, 1.0, 1e-12);

  // Draws θ = θ̂ + L z, z ~ N(0, I), C = L Lᵀ; each equilibrium re-solved from the nominal one.
  constexpr int kDraws = 40;
  const Eigen::MatrixXd l = cov.matrix.llt().matrixL();
  std::mt19937_64 engine(20261221);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd y(kDraws, 6), drawn(kDraws, 4);
  for (int n = 0; n < kDraws; ++n) {
    Eigen::VectorXd z(4);
    for (int i = 0; i < 4; ++i) z(i) = normal(engine);
    drawn.row(n) = (theta + l * z).transpose();
    BearingCase draw = c;
    for (int i = 0; i < 4; ++i) SetTractionParameter(&draw.lubricant, kCode3Keys[i], drawn(n, i));
    const BearingModel m(draw, QuasiStaticModelOptions(draw));
    y.row(n) = Outputs(ResolveQuasiStatic(m, options, solution)).transpose();
  }
  auto sample_covariance = [](const Eigen::MatrixXd& x) {
    const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
    return Eigen::MatrixXd(centred.transpose() * centred / (x.rows() - 1.0));
  };
  const Eigen::MatrixXd sampled = sample_covariance(y);
  // 1. Sampling error: for Gaussian outputs (N − 1) s²/σ² ~ χ²(39), whose 0.05 % and 99.95 %
  //    quantiles are 16.6 and 72.1: s²/σ² in [0.43, 1.85] with probability 0.999.
  // 2. Linearisation error, free of the sampling error of the draws: the sample covariance
  //    against G Ĉ_θ Gᵀ, Ĉ_θ the draws' own sample covariance (exact for a linear map). What is
  //    left is the outputs' curvature over ±σ: 5 % of the variance.
  const Eigen::MatrixXd through_draws = g * sample_covariance(drawn) * g.transpose();
  for (int o = 0; o < 6; ++o) {
    const double ratio = sampled(o, o) / linear(o, o);
    EXPECT_GT(ratio, 0.43) << "output " << o;
    EXPECT_LT(ratio, 1.85) << "output " << o;
    EXPECT_NEAR(sampled(o, o) / through_draws(o, o), 1.0, 0.05) << "output " << o;
    std::cout << "output " << o << ": sampled/linearised variance " << ratio
              << ", sampled/through the draws " << sampled(o, o) / through_draws(o, o) << "\n";
  }
  // Correlation of cage speed with power loss: linearised vs sampled (through the draws).
  const double r_sampled = sampled(0, 1) / std::sqrt(sampled(0, 0) * sampled(1, 1));
  const double r_linear =
      through_draws(0, 1) / std::sqrt(through_draws(0, 0) * through_draws(1, 1));
  EXPECT_NEAR(r_sampled, r_linear, 0.05);
}

}  // namespace
}  // namespace rebdyn
