// MakeTractionParameterLaw: for every traction model, κ equals the kernel's
// LubricatedTractionCoefficient and ∂κ/∂θ equals central differences of the kernel with the
// lubricant's parameter perturbed (SetTractionParameter), so that the quasi-static sensitivity
// differentiates the law the simulator uses.
#include "src/calibration/traction_parameter_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/lubrication/traction_models.h"

namespace rebdyn {
namespace {

Lubricant BaseLubricant(TractionModel model) {
  Lubricant lub;
  lub.name = "test";
  lub.viscosity = {7.12466e-3, 330.0, 1.01447e-8, 2852.05};
  lub.thermal_conductivity = 9.65788e-2;
  lub.traction_model = model;
  lub.gupta_curve = {-0.016, 0.0382896, 1.717825, 0.016};
  lub.code3 = {7.87989e-2, 5.22136e-9, 5.46451e-2, 22.86, -0.7032, 330.0};
  lub.eyring = {.eyring_stress = 8e6,
                .limiting_shear_stress = 3e6,
                .limiting_shear_pressure_slope = 0.06,
                .max_coefficient = 0.1};
  lub.thermal_eyring = {2e7, 3e6, 0.06, 0.004, 0.6, 1.0639};
  return lub;
}

struct Point {
  double slip, pressure, temperature, speed, film;
};

void ExpectGradientMatchesKernel(const Lubricant& lub, const std::vector<std::string>& keys) {
  const auto law = MakeTractionParameterLaw(lub, keys);
  ASSERT_EQ(law->parameters(), keys);
  for (const Point& p : {Point{0.05, 1.5e9, 330.0, 20.0, 3e-7}, Point{1.2, 2.2e9, 345.0, 45.0, 2e-7},
                         Point{6.0, 0.9e9, 320.0, 8.0, 5e-7}}) {
    double gradient[kMaxTractionParameters] = {};
    const double value =
        law->Lubricated(p.slip, p.pressure, p.temperature, p.speed, p.film, gradient);
    const double kernel = LubricatedTractionCoefficient(lub, p.slip, p.pressure, p.temperature,
                                                        p.speed, p.film);
    EXPECT_NEAR(value, kernel, 1e-13 * std::fabs(kernel) + 1e-16);
    for (size_t i = 0; i < keys.size(); ++i) {
      const double theta = TractionParameterValue(lub, keys[i]);
      const double scale = theta != 0.0 ? std::fabs(theta) : 1.0;
      const double h = 1e-5 * scale;
      Lubricant plus = lub, minus = lub;
      SetTractionParameter(&plus, keys[i], theta + h);
      SetTractionParameter(&minus, keys[i], theta - h);
      const double difference =
          (LubricatedTractionCoefficient(plus, p.slip, p.pressure, p.temperature, p.speed,
                                         p.film) -
           LubricatedTractionCoefficient(minus, p.slip, p.pressure, p.temperature, p.speed,
                                         p.film)) /
          (2.0 * h);
      EXPECT_NEAR(gradient[i], difference, 1e-6 * std::fabs(difference) + 1e-8 * kernel / scale)
          << TractionModelKey(lub.traction_model) << " " << keys[i] << " at slip " << p.slip;
    }
  }
}

TEST(TractionParameterLaw, GradientOfEveryModelMatchesTheKernel) {
  ExpectGradientMatchesKernel(BaseLubricant(TractionModel::kGuptaCurve), {"a", "b", "c", "d"});
  ExpectGradientMatchesKernel(
      BaseLubricant(TractionModel::kCode3Candidate),
      {"viscosity", "pressure_coefficient", "temperature_coefficient", "speed_exponent"});
  ExpectGradientMatchesKernel(BaseLubricant(TractionModel::kEyring), {"eyring_stress"});
  ExpectGradientMatchesKernel(BaseLubricant(TractionModel::kLimitingShear),
                              {"pressure_slope", "limiting_shear_stress"});
  ExpectGradientMatchesKernel(
      BaseLubricant(TractionModel::kThermalEyring),
      {"eyring_stress", "limiting_shear_stress", "pressure_slope", "temperature_coefficient",
       "roelands_pressure_index", "roelands_temperature_index"});
}

TEST(TractionParameterLaw, UnknownOrRepeatedKeysAreRefusedByName) {
  const Lubricant lub = BaseLubricant(TractionModel::kCode3Candidate);
  try {
    MakeTractionParameterLaw(lub, {"viscosity", "eyring_stress"});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'eyring_stress' is not a parameter of the "
                                         "code3_candidate model"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("temperature_coefficient [1/K]"), std::string::npos);
  }
  EXPECT_THROW(MakeTractionParameterLaw(lub, {"viscosity", "viscosity"}), std::invalid_argument);
  EXPECT_THROW(MakeTractionParameterLaw(lub, {}), std::invalid_argument);
}

}  // namespace
}  // namespace rebdyn
