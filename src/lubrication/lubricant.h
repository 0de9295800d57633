// Lubricant properties and traction-model parameters (plain structs, SI units).
//
// Sources (docs/physics.md §4.4, §5):
//   viscosity law      η(p, T) = η0 exp(α p + B (1/T − 1/T0))            [seed], docs/physics.md §4.4
//   Gupta curve        κ(u) = (A + B u) e^{−C u} + D                       Gupta 1984; [port], §5.1
//   code-3 candidate   η_t = η* exp(α* p − β* (T − T0)) (u_r/V_R)^{V_N}    [UNCERTAIN], §5.2
//   Eyring             τ = τ0 asinh(η γ̇/τ0)                  Johnson & Tevaarwerk 1977, §5.3
//   limiting shear     τ = τ_L (1 − exp(−η γ̇/τ_L)), τ_L = τ_L0 + Λ p      Bair & Winer 1979, §5.3
//   thermal Eyring     τ = τ_E τ_L/(τ_E³ + τ_L³)^{1/3}, Roelands η, Couette heating          §5.6
// The kernels that use these structs are in viscosity.h, film_thickness.h, traction_curve.h and
// traction_models.h. Every struct has Validate(), which throws std::invalid_argument naming the
// bad field, its value, its unit and the allowed range.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rebdyn {

// Barus (pressure) × Arrhenius/Andrade "type-2" (temperature) viscosity law of the seed:
//   η(p, T) = η0 exp(α p + B (1/T − 1/T0)),   so  ∂η/∂T = −η B/T².
// The unit of B (K) identifies the 1/T law (docs/physics.md §4.4). Seed at T0 = 330 K:
// η0 = 7.12466e-3 Pa s, α = 1.01447e-8 m²/N, B = 2852.05 K.
struct ViscosityLaw {
  double inlet_viscosity{};        // η0 [Pa s], at p = 0 and T = T0
  double reference_temperature{};  // T0 [K]
  double pressure_viscosity{};     // α [m^2/N]
  double temperature_viscosity{};  // B [K]

  void Validate(std::string_view prefix = "ViscosityLaw") const;
};

// The ADORE MIL-L-7808 correlations evaluated at `temperature` [K], returned as a ViscosityLaw
// with T0 = temperature [port] (Baomaokuan/Bearing `Oil_properties.py: mil_l_7808`; docs/physics.md §4.4):
//   η0(T) = 9.997e-4 (exp(exp(22.216 − 3.7048 ln T)) − 0.87)     [Pa s]
//   α(T)  = 7.5808e-10 + 1.0742e-6/(T − 215.56)                   [m²/N]
//   B(T)  = −T² d(ln η0)/dT = 3.7048 T a_x b_x/(b_x − 0.87)       [K],
//           a_x = exp(22.216 − 3.7048 ln T), b_x = exp(a_x).
// At 330 K: η0 = 7.118e-3 Pa s (seed 7.12466e-3), α = 1.01447e-8 m²/N, B = 2851.3 K (seed 2852.05).
// Throws std::invalid_argument unless 215.56 K < temperature (the α pole) and T is finite.
ViscosityLaw MilL7808AtTemperature(double temperature);

// Input data of Gupta's empirical traction curve (docs/physics.md §5.1): the physically meaningful
// points from which A, B, C, D are fitted (traction_curve.h: FitGuptaCurve).
// Valid: 0 ≤ κ0, 0 ≤ κ∞, κmax > max(κ0, κ∞), u_max > 0.
struct DryTractionCurve {
  double zero_slip_coefficient{};      // κ0 [-], κ at zero slip
  double infinite_slip_coefficient{};  // κ∞ [-], κ as slip → ∞
  double max_coefficient{};            // κmax [-], the maximum of κ
  double slip_at_max{};                // u_max [m/s], slip speed at the maximum

  void Validate(std::string_view prefix = "DryTractionCurve") const;
};

// Coefficients of κ(u) = (A + B u) e^{−C u} + D, u = slip speed [m/s] (docs/physics.md §5.1).
// Seed dry set (κ0 = 0, κ∞ = 0.016, κmax = 0.02 at 1 m/s): A = −0.016, B = 0.0382896 s/m,
// C = 1.717825 s/m, D = 0.016.
struct GuptaCurveCoefficients {
  double a{};  // A [-]
  double b{};  // B [s/m]
  double c{};  // C [s/m]
  double d{};  // D [-]

  void Validate(std::string_view prefix = "GuptaCurveCoefficients") const;
};

// Which pressure the code-3 candidate is evaluated with (docs/physics.md §5.2: DREB's choice is unknown).
enum class Code3PressureMode {
  kLocal,  // the local Hertz pressure at the strip or grid point
  kMean,   // one-point evaluation at the mean pressure p̄ = 2 p_max/3
};

// Which speed is the "rolling speed" u_r in (u_r/V_R)^{V_N} (docs/physics.md §5.2: unknown). The kernels
// always receive the mean entrainment speed (u1 + u2)/2; kSum doubles it inside the law.
enum class RollingSpeedMode {
  kMean,  // u_r = (u1 + u2)/2
  kSum,   // u_r = u1 + u2
};

// The seed's "traction code 3" MIL-L-7808 parameters, read as the CANDIDATE law of docs/physics.md §5.2.
// [UNCERTAIN]: the functional form was not found in any source; see traction_models.h.
// Seed (Appendix A): η* = 7.87989e-2 Pa s, α* = 5.22136e-9 m²/N, β* = 5.46451e-2 1/K,
// V_R = 22.86 m/s, V_N = −0.7032, T0 = 330 K (assumed reference of η* and β*).
struct Code3TractionParams {
  double traction_viscosity{};       // η* [Pa s], at p = 0, T = T0, u_r = V_R
  double pressure_coefficient{};     // α* [m^2/N]
  double temperature_coefficient{};  // β* [1/K]; > 0 (the thermal closure divides by it)
  double reference_speed{};          // V_R [m/s]
  double speed_exponent{};           // V_N [-]
  double reference_temperature{};    // T0 [K] of η* and β*
  // Regularisation of the speed factor near u_r = 0: u_r,eff = sqrt(u_r² + u_min²). 0 keeps the
  // law exact (it diverges as u_r → 0 when V_N < 0); not in the seed.
  double minimum_rolling_speed{};  // u_min [m/s], ≥ 0
  Code3PressureMode pressure_mode = Code3PressureMode::kLocal;
  RollingSpeedMode rolling_speed_mode = RollingSpeedMode::kMean;

  void Validate(std::string_view prefix = "Code3TractionParams") const;
};

// Non-Newtonian (Eyring) and limiting-shear-stress parameters (docs/physics.md §5.3).
struct EyringParams {
  double eyring_stress{};                  // τ0 [Pa], typically 5–20 MPa; > 0 for kEyring
  double limiting_shear_stress{};          // τ_L0 [Pa], τ_L at p = 0; > 0 for kLimitingShear
  double limiting_shear_pressure_slope{};  // Λ [-], dτ_L/dp, typically 0.05–0.1
  // Optional smooth cap of κ (e.g. the 0.1 boundary value of the ADORE port); 0 = no cap.
  double max_coefficient{};  // κ_max [-], ≥ 0

  void Validate(std::string_view prefix = "EyringParams", bool eyring = true,
                bool limiting_shear = false) const;
};

// Thermal Eyring traction with a pressure- and temperature-dependent limiting shear stress and the
// Roelands viscosity (thermal_eyring.h, docs/physics.md §5.6). η0 and T0 are the viscosity law's
// (its Barus α and B keep their use for the film), K_f the lubricant's.
struct ThermalEyringParams {
  double eyring_stress{};                  // τ0 [Pa], > 0
  double limiting_shear_stress{};          // τ_L0 [Pa], τ_L at p = 0 and T_f = T0; > 0
  double limiting_shear_pressure_slope{};  // Λ [-], dτ_L/dp; ≥ 0
  double temperature_coefficient{};        // γ_L [1/K], −dln τ_L/dT_f; ≥ 0
  double pressure_index{};                 // Z [-], Roelands pressure–viscosity index; > 0
  double temperature_index{};              // S0 [-], Roelands temperature–viscosity index; ≥ 0

  void Validate(std::string_view prefix = "ThermalEyringParams") const;
};

// Roelands' (1966) universal constants (thermal_eyring.h).
inline constexpr double kRoelandsViscosity = 6.31e-5;  // η_R [Pa s]
inline constexpr double kRoelandsPressure = 1.96e8;    // p_R [Pa]
inline constexpr double kRoelandsTemperature = 138.0;  // T_∞ [K]

// S0 = B (T0 − 138 K)/(T0² ln(η0/6.31e-5 Pa s)): the Roelands temperature index with the
// viscosity law's own slope dln η0/dT = −B/T0² at T0 (MIL-L-7808 seed law: 1.0639). Throws
// std::invalid_argument naming the field unless η0 > 6.31e-5 Pa s and T0 > 138 K.
double RoelandsTemperatureIndex(const ViscosityLaw& law);

// Which lubricated traction law a Lubricant uses.
enum class TractionModel {
  kGuptaCurve,      // user A, B, C, D (GuptaCurveCoefficients); independent of p, T, u_r, h
  kCode3Candidate,  // docs/physics.md §5.2 candidate (not the seed's confirmed model)
  kEyring,          // Eyring stress with η(p, T) of the viscosity law
  kLimitingShear,   // limiting shear stress with η(p, T) of the viscosity law
  kThermalEyring,   // thermal Eyring, τ_L(p, T), Roelands viscosity (ThermalEyringParams)
};

// The covariance of a lubricant's fitted traction parameters (written by `rebdyn calibrate` and
// `rebdyn calibrate-bearing`; the lubricant file's traction.covariance): the parameters by their
// keys in the traction model's section (traction_parameters.h), in the file's units.
struct TractionCovariance {
  std::vector<std::string> parameters;  // keys, e.g. {"viscosity", "temperature_coefficient"}
  Eigen::MatrixXd matrix;               // [k × k], entry (i, j) in unit_i × unit_j
  std::string source;                   // how it was estimated (one line)

  // Checks the keys against the model's parameters, the size, symmetry, finite entries and a
  // non-negative diagonal; throws std::invalid_argument naming the problem.
  void Validate(TractionModel model, std::string_view prefix = "TractionCovariance") const;
};

// Everything the lubrication kernels need about one lubricant at one interface.
struct Lubricant {
  std::string name;
  ViscosityLaw viscosity;
  double thermal_conductivity{};  // K_f [W/(m K)]; seed 9.65788e-2
  std::optional<double> density;  // ρ [kg/m^3]; not used by the EHL/traction kernels
  TractionModel traction_model = TractionModel::kGuptaCurve;
  GuptaCurveCoefficients gupta_curve;  // used by kGuptaCurve
  Code3TractionParams code3;           // used by kCode3Candidate
  EyringParams eyring;                 // used by kEyring and kLimitingShear
  ThermalEyringParams thermal_eyring;  // used by kThermalEyring
  // Below this film the dry set is used (docs/physics.md §5.5); seed 1e-7 m ball/race. 0 = always EHL.
  double critical_film_thickness{};  // h_crit [m]
  // "Traction parameters out of lubricant model bounds" (seed Appendix A, block 3), also the
  // metal-contact set below h_crit. Seed: κ0 = 0, κ∞ = 0.016, κmax = 0.02 at 1 m/s.
  DryTractionCurve fallback_dry_curve{0.0, 0.016, 0.02, 1.0};
  // Of the fitted traction parameters; absent when the file has none.
  std::optional<TractionCovariance> traction_covariance;
  std::string source_file;  // the lubricant file read ("" for an inline map)

  // Checks the viscosity law, K_f, the parameters of the chosen traction model, h_crit and the
  // fallback curve.
  void Validate() const;
};

}  // namespace rebdyn
