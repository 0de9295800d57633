// The fitted parameters θ of a lubricant's traction law, named by their keys in the lubricant
// file's traction section (src/io/lubricant_writer.h), in the file's units, and the interface
// through which the ball/race kernel differentiates in them (interactions/ball_race.h,
// TractionParameterJacobian; the quasi-static sensitivity dx/dθ, quasistatic/quasistatic.h).
//
// Per model, in the order `rebdyn calibrate` fits them (calibration/traction_fit.h):
//   gupta_curve      a [-], b [s/m], c [s/m], d [-]
//   code3_candidate  viscosity η* [Pa s], pressure_coefficient α* [m^2/N],
//                    temperature_coefficient β* [1/K], speed_exponent V_N [-]
//   eyring           eyring_stress τ0 [Pa]
//   limiting_shear   limiting_shear_stress τ_L0 [Pa], pressure_slope Λ [-]
//   thermal_eyring   eyring_stress τ0 [Pa], limiting_shear_stress τ_L0 [Pa], pressure_slope Λ [-],
//                    temperature_coefficient γ_L [1/K], roelands_pressure_index Z [-],
//                    roelands_temperature_index S0 [-] (not fitted by `calibrate`)
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "src/lubrication/lubricant.h"

namespace rebdyn {

struct TractionParameterInfo {
  std::string_view key;     // key in the model's section of the lubricant file
  std::string_view unit;    // e.g. "Pa s"
  std::string_view symbol;  // e.g. "eta*"
};

// The model's parameters in the order above.
const std::vector<TractionParameterInfo>& TractionParameterTable(TractionModel model);

// The file key of the model's section ("gupta_curve", "code3", "eyring", "limiting_shear",
// "thermal_eyring") and of the model ("gupta_curve", "code3_candidate", ...).
std::string_view TractionSectionName(TractionModel model);
std::string_view TractionModelKey(TractionModel model);

// Index of `key` in TractionParameterTable(model), −1 when it is not one of its parameters.
int TractionParameterIndex(TractionModel model, std::string_view key);

// The parameter's entry; throws std::invalid_argument naming the key and the model's keys.
const TractionParameterInfo& TractionParameter(TractionModel model, std::string_view key);

// Value of the lubricant's parameter `key` [its unit]; throws as TractionParameter.
double TractionParameterValue(const Lubricant& lubricant, std::string_view key);
// Sets it (no validation: Lubricant::Validate checks the ranges); throws as TractionParameter.
void SetTractionParameter(Lubricant* lubricant, std::string_view key, double value);

// κ of a lubricant's lubricated (EHL) law as a function of some of its parameters θ, with the
// exact gradient ∂κ/∂θ: what the kernels need to differentiate in θ. The dry curve and the
// regime blend do not depend on θ (they are applied by the caller). Arguments as every law of
// traction_models.h: u_s [m/s], p [Pa], T [K], u_r [m/s], h [m].
class TractionParameterLaw {
 public:
  virtual ~TractionParameterLaw() = default;
  // The keys of θ (TractionParameterTable order not required), at most kMaxTractionParameters.
  virtual const std::vector<std::string>& parameters() const = 0;
  // κ_EHL [-]; gradient[i] = ∂κ/∂θ_i [1/unit_i], i < parameters().size().
  virtual double Lubricated(double slip_speed, double pressure, double temperature,
                            double rolling_speed, double film, double* gradient) const = 0;
};

inline constexpr int kMaxTractionParameters = 6;

}  // namespace rebdyn
