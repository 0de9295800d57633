#include "src/lubrication/lubricant.h"

#include <cmath>
#include <string>

#include "src/base/errors.h"
#include "src/lubrication/viscosity.h"

namespace rebdyn {

void ViscosityLaw::Validate(std::string_view prefix) const {
  RequirePositive(prefix, "inlet_viscosity", inlet_viscosity, "Pa s");
  RequirePositive(prefix, "reference_temperature", reference_temperature, "K");
  RequireNonNegative(prefix, "pressure_viscosity", pressure_viscosity, "m^2/N");
  RequireNonNegative(prefix, "temperature_viscosity", temperature_viscosity, "K");
}

ViscosityLaw MilL7808AtTemperature(double temperature) {
  if (!(std::isfinite(temperature) && temperature > 215.56)) {
    ThrowInvalidField("MilL7808AtTemperature", "temperature", temperature, "K",
                      "(215.56, inf) (pole of the alpha(T) correlation at 215.56 K)");
  }
  return ViscosityLaw{
      .inlet_viscosity = MilL7808InletViscosity(temperature),
      .reference_temperature = temperature,
      .pressure_viscosity = MilL7808PressureViscosity(temperature),
      .temperature_viscosity = MilL7808TemperatureViscosity(temperature),
  };
}

void DryTractionCurve::Validate(std::string_view prefix) const {
  RequireNonNegative(prefix, "zero_slip_coefficient", zero_slip_coefficient, "-");
  RequireNonNegative(prefix, "infinite_slip_coefficient", infinite_slip_coefficient, "-");
  RequireFinite(prefix, "max_coefficient", max_coefficient, "-");
  if (!(max_coefficient > zero_slip_coefficient && max_coefficient > infinite_slip_coefficient)) {
    ThrowInvalidField(
        prefix, "max_coefficient", max_coefficient, "-",
        "> zero_slip_coefficient = " + FormatValue(zero_slip_coefficient) +
            " and > infinite_slip_coefficient = " + FormatValue(infinite_slip_coefficient));
  }
  RequirePositive(prefix, "slip_at_max", slip_at_max, "m/s");
}

void GuptaCurveCoefficients::Validate(std::string_view prefix) const {
  RequireFinite(prefix, "a", a, "-");
  RequireFinite(prefix, "b", b, "s/m");
  // C > 0 keeps the exponential decaying, so that κ(∞) = D.
  RequirePositive(prefix, "c", c, "s/m");
  RequireFinite(prefix, "d", d, "-");
}

void Code3TractionParams::Validate(std::string_view prefix) const {
  RequirePositive(prefix, "traction_viscosity", traction_viscosity, "Pa s");
  RequireNonNegative(prefix, "pressure_coefficient", pressure_coefficient, "m^2/N");
  RequirePositive(prefix, "temperature_coefficient", temperature_coefficient, "1/K");
  RequirePositive(prefix, "reference_speed", reference_speed, "m/s");
  RequireFinite(prefix, "speed_exponent", speed_exponent, "-");
  RequirePositive(prefix, "reference_temperature", reference_temperature, "K");
  RequireNonNegative(prefix, "minimum_rolling_speed", minimum_rolling_speed, "m/s");
}

void EyringParams::Validate(std::string_view prefix, bool eyring, bool limiting_shear) const {
  if (eyring) RequirePositive(prefix, "eyring_stress", eyring_stress, "Pa");
  if (limiting_shear) {
    RequirePositive(prefix, "limiting_shear_stress", limiting_shear_stress, "Pa");
    RequireNonNegative(prefix, "limiting_shear_pressure_slope", limiting_shear_pressure_slope, "-");
  }
  RequireNonNegative(prefix, "max_coefficient", max_coefficient, "-");
}

void ThermalEyringParams::Validate(std::string_view prefix) const {
  RequirePositive(prefix, "eyring_stress", eyring_stress, "Pa");
  RequirePositive(prefix, "limiting_shear_stress", limiting_shear_stress, "Pa");
  RequireNonNegative(prefix, "limiting_shear_pressure_slope", limiting_shear_pressure_slope, "-");
  RequireNonNegative(prefix, "temperature_coefficient", temperature_coefficient, "1/K");
  RequirePositive(prefix, "pressure_index", pressure_index, "-");
  RequireNonNegative(prefix, "temperature_index", temperature_index, "-");
}

double RoelandsTemperatureIndex(const ViscosityLaw& law) {
  if (!(law.inlet_viscosity > kRoelandsViscosity)) {
    ThrowInvalidField("ViscosityLaw", "inlet_viscosity", law.inlet_viscosity, "Pa s",
                      "(6.31e-5, inf) (the Roelands law needs eta0 above eta_R = 6.31e-5 Pa s)");
  }
  if (!(law.reference_temperature > kRoelandsTemperature)) {
    ThrowInvalidField("ViscosityLaw", "reference_temperature", law.reference_temperature, "K",
                      "(138, inf) (the Roelands law's T_inf = 138 K)");
  }
  const double t0 = law.reference_temperature;
  return law.temperature_viscosity * (t0 - kRoelandsTemperature) /
         (t0 * t0 * std::log(law.inlet_viscosity / kRoelandsViscosity));
}

void Lubricant::Validate() const {
  const std::string prefix = "Lubricant(" + name + ")";
  viscosity.Validate(prefix + ".viscosity");
  RequirePositive(prefix, "thermal_conductivity", thermal_conductivity, "W/(m K)");
  if (density) RequirePositive(prefix, "density", *density, "kg/m^3");
  switch (traction_model) {
    case TractionModel::kGuptaCurve:
      gupta_curve.Validate(prefix + ".gupta_curve");
      break;
    case TractionModel::kCode3Candidate:
      code3.Validate(prefix + ".code3");
      break;
    case TractionModel::kEyring:
      eyring.Validate(prefix + ".eyring", /*eyring=*/true, /*limiting_shear=*/false);
      break;
    case TractionModel::kLimitingShear:
      eyring.Validate(prefix + ".eyring", /*eyring=*/false, /*limiting_shear=*/true);
      break;
    case TractionModel::kThermalEyring:
      thermal_eyring.Validate(prefix + ".thermal_eyring");
      RoelandsTemperatureIndex(viscosity);  // η0 > η_R and T0 > T_∞
      break;
  }
  RequireNonNegative(prefix, "critical_film_thickness", critical_film_thickness, "m");
  fallback_dry_curve.Validate(prefix + ".fallback_dry_curve");
  if (traction_covariance) {
    traction_covariance->Validate(traction_model, prefix + ".traction.covariance");
  }
}

}  // namespace rebdyn
