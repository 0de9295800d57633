#include "src/calibration/traction_parameter_law.h"

#include <ceres/jet.h>

#include <stdexcept>

#include "src/calibration/fitted_traction_laws.h"
#include "src/lubrication/thermal_eyring.h"
#include "src/lubrication/traction_models.h"

namespace rebdyn {
namespace {

using Jet = ceres::Jet<double, kMaxTractionParameters>;

class LubricantParameterLaw : public TractionParameterLaw {
 public:
  LubricantParameterLaw(const Lubricant& lubricant, const std::vector<std::string>& keys)
      : lubricant_(lubricant), keys_(keys) {
    if (keys.empty() || keys.size() > static_cast<size_t>(kMaxTractionParameters)) {
      throw std::invalid_argument("traction parameters: " + std::to_string(keys.size()) +
                                  " given (allowed 1.." +
                                  std::to_string(kMaxTractionParameters) + ")");
    }
    for (size_t i = 0; i < keys.size(); ++i) {
      TractionParameter(lubricant.traction_model, keys[i]);  // throws naming the key
      for (size_t j = 0; j < i; ++j) {
        if (keys[i] == keys[j]) {
          throw std::invalid_argument("traction parameter '" + keys[i] + "' given twice");
        }
      }
      slot_of_.push_back(TractionParameterIndex(lubricant.traction_model, keys[i]));
    }
    for (const TractionParameterInfo& info : TractionParameterTable(lubricant.traction_model)) {
      values_.push_back(TractionParameterValue(lubricant, info.key));
    }
  }

  const std::vector<std::string>& parameters() const override { return keys_; }

  double Lubricated(double slip_speed, double pressure, double temperature, double rolling_speed,
                    double film, double* gradient) const override {
    const Lubricant& lub = lubricant_;
    // Every parameter of the model as a Jet; the chosen ones seeded in their slots.
    Jet theta[kMaxTractionParameters];
    for (size_t i = 0; i < values_.size(); ++i) theta[i] = Jet(values_[i]);
    for (size_t i = 0; i < slot_of_.size(); ++i) theta[slot_of_[i]].v[i] = 1.0;
    const Jet u(slip_speed), p(pressure), t(temperature), ur(rolling_speed), h(film);
    Jet kappa;
    switch (lub.traction_model) {
      case TractionModel::kGuptaCurve:
        kappa = GuptaCoefficientOf(theta, u);
        break;
      case TractionModel::kCode3Candidate: {
        using std::log;
        const Code3Parameters<Jet> c{log(theta[0]), theta[1], theta[2], theta[3]};
        kappa = Code3CoefficientOf(lub.code3, lub.thermal_conductivity, c,
                                   Jet(Code3LogSpeedRatio(lub.code3, rolling_speed)), u, p, t, ur,
                                   h);
        break;
      }
      case TractionModel::kEyring: {
        using std::log;
        kappa = lubrication_internal::SmoothCap(
            EyringCoefficientOf(lub.viscosity, log(theta[0]), u, p, t, ur, h),
            lub.eyring.max_coefficient);
        break;
      }
      case TractionModel::kLimitingShear:
        kappa = lubrication_internal::SmoothCap(
            LimitingShearCoefficientOf(lub.viscosity, theta[0], theta[1], u, p, t, ur, h),
            lub.eyring.max_coefficient);
        break;
      case TractionModel::kThermalEyring: {
        const ThermalEyringValues<Jet> v{theta[0], theta[1], theta[2],
                                         theta[3], theta[4], theta[5]};
        kappa = ThermalEyringCoefficient(v, ThermalEyringFluidOf(lub), u, p, t, h);
        break;
      }
    }
    for (size_t i = 0; i < slot_of_.size(); ++i) gradient[i] = kappa.v[i];
    return kappa.a;
  }

 private:
  Lubricant lubricant_;
  std::vector<std::string> keys_;
  std::vector<int> slot_of_;    // index of each key in TractionParameterTable
  std::vector<double> values_;  // every parameter of the model, in table order
};

}  // namespace

std::unique_ptr<TractionParameterLaw> MakeTractionParameterLaw(
    const Lubricant& lubricant, const std::vector<std::string>& keys) {
  return std::make_unique<LubricantParameterLaw>(lubricant, keys);
}

}  // namespace rebdyn
