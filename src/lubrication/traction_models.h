// Local traction-coefficient laws κ = τ/p at one point of a contact, and the EHL/dry regime
// blend. Templated on the scalar T (double or ceres::Jet). Every law has the arguments
//   (u_s slip speed |Δv| [m/s] ≥ 0, p pressure [Pa] > 0, T film temperature [K],
//    u_r mean rolling (entrainment) speed (u1 + u2)/2 [m/s], h film thickness [m] > 0)
// and returns κ ≥ 0; the caller applies the direction (τ = −κ p Δv/|Δv|, docs/physics.md §5.1). The
// lubricated laws are smooth at u_s = 0 with κ(0) = 0.
//
// 1. Code-3 candidate — A CANDIDATE, NOT THE SEED'S CONFIRMED MODEL. [UNCERTAIN], docs/physics.md §5.2:
//    no source states DREB's traction-code-3 form; this is the reading that best fits the seed's
//    parameter set. Do not report its results as the seed's model.
//      η_t = η* exp(α* p − β* (T − T0)) (u_r/V_R)^{V_N}                        (traction viscosity)
//      low slip: τ = η_t u_s/h, so dκ/du_s(0) = η_t/(p h)
//      closure [derived in docs/physics.md §5.2]: Newtonian Couette film heating itself by shear, walls at
//      T0, conduction through K_f only, viscosity ∝ exp(−β* ΔT). Exact solution:
//        X = u_s sqrt(β* η_t/(8 K_f)),  τ = (2√2/h) sqrt(K_f η_t/β*) asinh(X)/sqrt(1 + X²)
//      maximum at X = sinh s*, s* tanh s* = 1 (s* = 1.19968): τ_max = 1.87452 sqrt(K_f η_t/β*)/h at
//      u_s = 4.26776 sqrt(K_f/(β* η_t)); at large slip τ ∝ ln(2X)/X → 0.
//    Worked numbers (docs/physics.md §5.2; p = 1.5 GPa, T = T0 = 330 K, u_r = 20 m/s, h = 0.4 µm, seed
//    parameters): η_t = 218.15 Pa s, slope 0.3636 s/m, κ_max = 0.0613 at u_s = 0.384 m/s.
// 2. Eyring (Johnson & Tevaarwerk 1977, Proc. R. Soc. A 356:215–236; docs/physics.md §5.3):
//      τ = τ0 asinh(η γ̇/τ0),  γ̇ = u_s/h,  η = η(p, T) of the viscosity law (viscosity.h)
//      small slip: κ → η u_s/(h p); large slip: κ ≈ (τ0/p) ln(2 η γ̇/τ0) (log growth).
// 3. Limiting shear stress (Bair & Winer 1979, J. Lubr. Technol. 101:258–265; docs/physics.md §5.3):
//      τ = τ_L (1 − exp(−η γ̇/τ_L)),  τ_L = τ_L0 + Λ p;  large slip: κ → τ_L/p.
//    Optional cap for 2 and 3 (docs/physics.md §5.3 "optionally cap it at a boundary value"), made smooth
//    as a p-norm soft minimum with n = 8 [rebdyn choice]:
//      κ_c = κ (1 + (κ/κ_max)^8)^{−1/8};  κ_c ≈ κ for κ ≪ κ_max (−1.9e-6 relative at κ = κ_max/4),
//      κ_c(κ_max) = 0.917 κ_max, κ_c → κ_max as κ → ∞.
// 5. Thermal Eyring with a pressure- and temperature-dependent limiting shear stress and the
//    Roelands viscosity (docs/physics.md §5.6; equations and sources in thermal_eyring.h):
//      τ = τ_E τ_L/(τ_E³ + τ_L³)^{1/3},  τ_E = τ0 asinh(η(p, T_f) u_s/(h τ0)),
//      τ_L = (τ_L0 + Λ p) e^{−γ_L (T_f − T0)},  T_f = T + τ u_s h/(12 K_f).
// 4. Regime blend (docs/physics.md §5.5, regularisation recommended there, not in the seed): with
//      s = clamp((h/h_crit − 0.8)/0.4, 0, 1) and the C¹ smoothstep w = s² (3 − 2 s),
//      κ = w κ_EHL + (1 − w) κ_dry.
//    So h ≤ 0.8 h_crit is dry, h ≥ 1.2 h_crit is EHL, w(h_crit) = 1/2, and dw/dh is continuous
//    (zero at both ends of the band) — no kink for Newton/IDA. κ_dry is the Gupta curve of the
//    fallback dry set (fit it once with FitGuptaCurve, traction_curve.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>
#include <type_traits>

#include "src/lubrication/asinh.h"
#include "src/lubrication/lubricant.h"
#include "src/lubrication/thermal_eyring.h"
#include "src/lubrication/traction_curve.h"
#include "src/lubrication/viscosity.h"

namespace rebdyn {

namespace lubrication_internal {

// asinh(x)/(sqrt(1 + x²) d) elementwise for arrays x ≥ 0 and d > 0 (Eigen's packet log and
// sqrt, which the compiler vectorises), with two divisions per entry: asinh x = log1p(y),
// y = x + x²/(1 + q), q = sqrt(1 + x²), with log1p by Kahan's identity log1p(y) = log(u) y/(u − 1),
// u = fl(1 + y) (exact to a few ulp; y where u = 1), the quotient by q d taken in the same
// division; entries above 1e8 use ln(2x) + 1/(4x²) (avoids x² overflow).
// Per-thread buffers: a call allocates nothing once they have the size of x.
template <typename ArrayX, typename ArrayD>
void AsinhOverRootTimes(const ArrayX& x, const ArrayD& d, Eigen::ArrayXd* out) {
  thread_local Eigen::ArrayXd root, y, u;
  root = (1.0 + x.square()).sqrt();
  y = x + x.square() / (1.0 + root);
  u = 1.0 + y;
  const auto exact = u == 1.0;
  *out = exact.select(y, u.log() * y) / (exact.select(1.0, u - 1.0) * root * d);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (x(i) > 1e8) (*out)(i) = (std::log(2.0 * x(i)) + 0.25 / (x(i) * x(i))) / (root(i) * d(i));
  }
}

// Smooth cap κ (1 + (κ/κ_max)^8)^{−1/8} for κ ≥ 0; κ_max ≤ 0 means no cap.
template <typename T>
T SmoothCap(const T& coefficient, double max_coefficient) {
  using std::pow;
  if (!(max_coefficient > 0.0)) return coefficient;
  const T r = coefficient / max_coefficient;
  const T r2 = r * r;
  const T r4 = r2 * r2;
  return coefficient * pow(1.0 + r4 * r4, -0.125);
}

// κ_c = κ (1 + (κ/κ_max)^8)^{−1/8} and its slope dκ_c/dκ = (1 + (κ/κ_max)^8)^{−9/8}.
inline std::array<double, 2> SmoothCapWithSlope(double coefficient, double max_coefficient) {
  if (!(max_coefficient > 0.0)) return {coefficient, 1.0};
  const double r = coefficient / max_coefficient;
  const double r4 = (r * r) * (r * r);
  const double base = 1.0 + r4 * r4;
  const double factor = std::pow(base, -0.125);
  return {coefficient * factor, factor / base};
}

}  // namespace lubrication_internal

// κ at one point and its partial derivatives in the law's arguments (double only), for kernels
// that chain the Jacobian per point without carrying Jets through the law
// (interactions/ball_race.h). The temperature is a constant of the contact.
struct TractionPartials {
  double value{};          // κ [-]
  double slip_speed{};     // ∂κ/∂u_s [s/m]
  double pressure{};       // ∂κ/∂p [1/Pa]
  double rolling_speed{};  // ∂κ/∂u_r [s/m]
  double film{};           // ∂κ/∂h [1/m]
};

// ---------------------------------------------------------------------------------------------
// 1. Code-3 candidate (docs/physics.md §5.2) — candidate, not the seed's confirmed model.

// The pressure to evaluate the candidate with: the local pressure (kLocal) or the mean Hertz
// pressure 2 p_max/3 (kMean). [Pa]
template <typename T>
T Code3EvaluationPressure(const Code3TractionParams& params, const T& local_pressure,
                          const T& max_pressure) {
  if (params.pressure_mode == Code3PressureMode::kMean) return (2.0 / 3.0) * max_pressure;
  return local_pressure;
}

// Speed factor (u_r,eff/V_R)^{V_N} [-], u_r,eff = c sqrt(u_r² + u_min²), c = 1 (kMean) or 2 (kSum).
template <typename T>
T Code3RollingSpeedFactor(const Code3TractionParams& params, const T& rolling_speed) {
  using std::pow;
  using std::sqrt;
  const double speed_multiplier = params.rolling_speed_mode == RollingSpeedMode::kSum ? 2.0 : 1.0;
  const T effective_speed =
      speed_multiplier * sqrt(rolling_speed * rolling_speed +
                              params.minimum_rolling_speed * params.minimum_rolling_speed);
  return pow(effective_speed / params.reference_speed, params.speed_exponent);
}

// Traction viscosity η_t = η* exp(α* p − β* (T − T0)) (u_r/V_R)^{V_N} [Pa s].
template <typename T>
T Code3TractionViscosity(const Code3TractionParams& params, const T& pressure, const T& temperature,
                         const T& rolling_speed) {
  using std::exp;
  return params.traction_viscosity *
         exp(params.pressure_coefficient * pressure -
             params.temperature_coefficient * (temperature - params.reference_temperature)) *
         Code3RollingSpeedFactor(params, rolling_speed);
}

// The code-3 candidate at one contact: the factors that depend only on the contact-wide
// arguments (T, u_r, h) computed once, so that each quadrature point costs one exp, one sqrt
// and one log1p. With r = sqrt(η_t) = sqrt(η* exp(−β*(T − T0)) (u_r/V_R)^{V_N}) exp(α* p/2):
//   X = u_s r sqrt(β*/(8 K_f)),  κ = (2√2/h) sqrt(K_f/β*) r asinh(X)/(sqrt(1 + X²) p).
template <typename T>
class Code3ContactLaw {
 public:
  // thermal_conductivity K_f [W/(m K)] (seed 9.65788e-2).
  Code3ContactLaw(const Code3TractionParams& params, double thermal_conductivity,
                  const T& temperature, const T& rolling_speed, const T& film)
      : half_pressure_coefficient_(0.5 * params.pressure_coefficient) {
    using std::sqrt;
    const double beta = params.temperature_coefficient;
    root_viscosity_ = sqrt(Code3TractionViscosity(params, T(0.0), temperature, rolling_speed));
    slip_factor_ = std::sqrt(beta / (8.0 * thermal_conductivity));
    stress_factor_ = (2.0 * std::sqrt(2.0) * std::sqrt(thermal_conductivity / beta)) / film;
    film_ = film;
    if constexpr (std::is_same_v<T, double>) {
      const double u_min = params.minimum_rolling_speed;
      rolling_log_slope_ =
          0.5 * params.speed_exponent * rolling_speed / (rolling_speed * rolling_speed + u_min * u_min);
    }
  }

  // κ at slip speed u_s [m/s] ≥ 0 and pressure p [Pa] > 0 [-].
  T operator()(const T& slip_speed, const T& pressure) const {
    using std::exp;
    using std::sqrt;
    const T root_eta = root_viscosity_ * exp(half_pressure_coefficient_ * pressure);
    const T x = slip_factor_ * slip_speed * root_eta;
    const T q = sqrt(1.0 + x * x);
    return stress_factor_ * root_eta * lubrication_internal::AsinhWithRoot(x, q) / (q * pressure);
  }

  // κ/u_s at n points at once (double): what operator() gives over u_s, with packet exp, log and
  // sqrt and two divisions per point. [s/m]
  void CoefficientsPerSlip(const Eigen::ArrayXd& slip_speed, const Eigen::ArrayXd& pressure,
                           Eigen::ArrayXd* coefficient_per_slip) const
    requires std::is_same_v<T, double>
  {
    thread_local Eigen::ArrayXd root_eta, x, ratio;  // per-thread: no allocation per call
    root_eta = root_viscosity_ * (half_pressure_coefficient_ * pressure).exp();
    x = slip_factor_ * slip_speed * root_eta;
    lubrication_internal::AsinhOverRootTimes(x, pressure * slip_speed, &ratio);
    *coefficient_per_slip = stress_factor_ * root_eta * ratio;
  }

  // κ and its partials. With g(X) = asinh(X)/sqrt(1 + X²), g' = (1 − X g)/(1 + X²) and
  // c = (2√2/h) sqrt(K_f/β*) r/p: κ = c g; ∂κ/∂u_s = c g' X/u_s; ∂κ/∂ln r = c (g + X g'),
  // with ∂ln r/∂p = α*/2 and ∂ln r/∂u_r = ½ V_N u_r/(u_r² + u_min²); ∂κ/∂p also has −κ/p, and
  // ∂κ/∂h = −κ/h.
  TractionPartials Partials(double slip_speed, double pressure) const
    requires std::is_same_v<T, double>
  {
    const double root_eta = root_viscosity_ * std::exp(half_pressure_coefficient_ * pressure);
    const double slip_scale = slip_factor_ * root_eta;  // X/u_s
    const double x = slip_scale * slip_speed;
    const double q2 = 1.0 + x * x;
    const double q = std::sqrt(q2);
    const double g = lubrication_internal::AsinhWithRoot(x, q) / q;
    const double g_slope = (1.0 - x * g) / q2;
    const double c = stress_factor_ * root_eta / pressure;
    TractionPartials out;
    out.value = c * g;
    out.slip_speed = c * g_slope * slip_scale;
    const double log_root_slope = c * (g + x * g_slope);
    out.pressure = half_pressure_coefficient_ * log_root_slope - out.value / pressure;
    out.rolling_speed = rolling_log_slope_ * log_root_slope;
    out.film = -out.value / film_;
    return out;
  }

 private:
  double half_pressure_coefficient_;  // α*/2 [m^2/N]
  T root_viscosity_;                  // sqrt(η_t at p = 0) [sqrt(Pa s)]
  double slip_factor_;                // sqrt(β*/(8 K_f)) [s/(m sqrt(Pa s))]
  T stress_factor_;                   // (2√2/h) sqrt(K_f/β*) [sqrt(Pa/s)]
  T film_;                            // h [m]
  double rolling_log_slope_{};        // ∂ln r/∂u_r [s/m] (double only)
};

// κ of the code-3 candidate with the thermal Couette closure [-] at one point.
template <typename T>
T Code3TractionCoefficient(const Code3TractionParams& params, double thermal_conductivity,
                           const T& slip_speed, const T& pressure, const T& temperature,
                           const T& rolling_speed, const T& film) {
  return Code3ContactLaw<T>(params, thermal_conductivity, temperature, rolling_speed, film)(
      slip_speed, pressure);
}

// ---------------------------------------------------------------------------------------------
// 2.–3. Rheological laws with η(p, T) of the viscosity law (docs/physics.md §5.3).

// Eyring: κ = τ0 asinh(η u_s/(h τ0))/p, optionally capped. u_r does not enter.
template <typename T>
T EyringTractionCoefficient(const EyringParams& params, const ViscosityLaw& viscosity_law,
                            const T& slip_speed, const T& pressure, const T& temperature,
                            const T& /*rolling_speed*/, const T& film) {
  const T newtonian_stress = Viscosity(viscosity_law, pressure, temperature) * slip_speed / film;
  const T shear_stress =
      params.eyring_stress * lubrication_internal::Asinh(newtonian_stress / params.eyring_stress);
  return lubrication_internal::SmoothCap(T(shear_stress / pressure), params.max_coefficient);
}

// Limiting shear stress: κ = τ_L (1 − exp(−η u_s/(h τ_L)))/p, τ_L = τ_L0 + Λ p, optionally
// capped. u_r does not enter.
template <typename T>
T LimitingShearTractionCoefficient(const EyringParams& params, const ViscosityLaw& viscosity_law,
                                   const T& slip_speed, const T& pressure, const T& temperature,
                                   const T& /*rolling_speed*/, const T& film) {
  using std::expm1;
  const T newtonian_stress = Viscosity(viscosity_law, pressure, temperature) * slip_speed / film;
  const T limiting_stress =
      params.limiting_shear_stress + params.limiting_shear_pressure_slope * pressure;
  const T shear_stress = -limiting_stress * expm1(-newtonian_stress / limiting_stress);
  return lubrication_internal::SmoothCap(T(shear_stress / pressure), params.max_coefficient);
}

// Partials of the Eyring or limiting-shear κ (double). With the Newtonian stress
// N = η(p, T) u_s/h (∂N/∂u_s = η/h, ∂N/∂p = α N, ∂N/∂h = −N/h) and τ(N, p) of the law
// (Eyring: ∂τ/∂N = 1/sqrt(1 + (N/τ0)²); limiting shear, e = exp(−N/τ_L): ∂τ/∂N = e,
// ∂τ/∂τ_L = −expm1(−N/τ_L) − (N/τ_L) e, ∂τ_L/∂p = Λ), κ = cap(τ/p).
inline TractionPartials RheologicalTractionPartials(const Lubricant& lubricant, double slip_speed,
                                                    double pressure, double temperature,
                                                    double film) {
  const EyringParams& params = lubricant.eyring;
  const double viscosity = Viscosity(lubricant.viscosity, pressure, temperature);
  const double newtonian_stress = viscosity * slip_speed / film;
  double stress = 0.0, stress_slope = 0.0, stress_pressure = 0.0;  // τ, ∂τ/∂N, ∂τ/∂p|_N
  if (lubricant.traction_model == TractionModel::kEyring) {
    const double r = newtonian_stress / params.eyring_stress;
    stress = params.eyring_stress * lubrication_internal::Asinh(r);
    stress_slope = 1.0 / std::sqrt(1.0 + r * r);
  } else {
    const double limiting =
        params.limiting_shear_stress + params.limiting_shear_pressure_slope * pressure;
    const double r = newtonian_stress / limiting;
    const double e = std::exp(-r);
    stress = -limiting * std::expm1(-r);
    stress_slope = e;
    stress_pressure = (-std::expm1(-r) - r * e) * params.limiting_shear_pressure_slope;
  }
  const auto [value, cap_slope] =
      lubrication_internal::SmoothCapWithSlope(stress / pressure, params.max_coefficient);
  const double scale = cap_slope / pressure;  // ∂κ/∂τ
  TractionPartials out;
  out.value = value;
  out.slip_speed = scale * stress_slope * viscosity / film;
  out.pressure = scale * (stress_slope * lubricant.viscosity.pressure_viscosity * newtonian_stress +
                          stress_pressure - stress / pressure);
  out.film = -scale * stress_slope * newtonian_stress / film;
  return out;
}

// κ(u) of the Gupta curve and ∂κ/∂u = (B − C (A + B u)) e^{−C u} (double).
inline TractionPartials GuptaTractionPartials(const GuptaCurveCoefficients& curve,
                                              double slip_speed) {
  const double e = std::exp(-curve.c * slip_speed);
  const double linear = curve.a + curve.b * slip_speed;
  TractionPartials out;
  out.value = linear * e + curve.d;
  out.slip_speed = (curve.b - curve.c * linear) * e;
  return out;
}

// κ of the thermal Eyring law (thermal_eyring.h) and its partials (double); c = u_s h/(12 K_f):
//   ∂τ/∂u_s = (F_u + F_T τ h/(12 K_f))/(1 − c F_T),  ∂τ/∂h = (F_h + F_T τ u_s/(12 K_f))/d,
//   ∂τ/∂p = F_p/d,  d = 1 − c F_T;  κ = τ/p, ∂κ/∂p = (∂τ/∂p − κ)/p; u_r does not enter.
inline TractionPartials ThermalEyringTractionPartials(const Lubricant& lubricant,
                                                      double slip_speed, double pressure,
                                                      double temperature, double film) {
  const ThermalEyringFluid fluid = ThermalEyringFluidOf(lubricant);
  const ThermalEyringSolution s =
      SolveThermalEyringStress(ThermalEyringValuesOf<double>(lubricant.thermal_eyring), fluid,
                               slip_speed, pressure, temperature, film);
  const ThermalEyringStressPartials& f = s.partials;
  const double scale = 1.0 / ((1.0 - s.heating * f.temperature) * pressure);
  const double per_conductivity = s.stress / (12.0 * fluid.thermal_conductivity);  // [K/m]
  TractionPartials out;
  out.value = s.stress / pressure;
  out.slip_speed = (f.slip_speed + f.temperature * per_conductivity * film) * scale;
  out.film = (f.film + f.temperature * per_conductivity * slip_speed) * scale;
  out.pressure = f.pressure * scale - out.value / pressure;
  return out;
}

// The lubricant's chosen lubricated (EHL) law [-].
template <typename T>
T LubricatedTractionCoefficient(const Lubricant& lubricant, const T& slip_speed, const T& pressure,
                                const T& temperature, const T& rolling_speed, const T& film) {
  switch (lubricant.traction_model) {
    case TractionModel::kCode3Candidate:
      return Code3TractionCoefficient(lubricant.code3, lubricant.thermal_conductivity, slip_speed,
                                      pressure, temperature, rolling_speed, film);
    case TractionModel::kEyring:
      return EyringTractionCoefficient(lubricant.eyring, lubricant.viscosity, slip_speed, pressure,
                                       temperature, rolling_speed, film);
    case TractionModel::kLimitingShear:
      return LimitingShearTractionCoefficient(lubricant.eyring, lubricant.viscosity, slip_speed,
                                              pressure, temperature, rolling_speed, film);
    case TractionModel::kThermalEyring:
      return ThermalEyringCoefficient(ThermalEyringValuesOf<T>(lubricant.thermal_eyring),
                                      ThermalEyringFluidOf(lubricant), slip_speed, pressure,
                                      temperature, film);
    case TractionModel::kGuptaCurve:
      break;
  }
  return GuptaTractionCoefficient(lubricant.gupta_curve, slip_speed);
}

// ---------------------------------------------------------------------------------------------
// 4. Regime blend (docs/physics.md §5.5).

inline constexpr double kRegimeBandStart = 0.8;  // h/h_crit below which the contact is dry [-]
inline constexpr double kRegimeBandWidth = 0.4;  // width of the blend band in h/h_crit [-]

// EHL weight w ∈ [0, 1] of film h [m] against h_crit [m]: C¹ smoothstep over
// h/h_crit ∈ [0.8, 1.2]. h_crit ≤ 0 means always EHL (w = 1).
template <typename T>
T RegimeWeight(const T& film, double critical_film) {
  if (!(critical_film > 0.0)) return T(1.0);
  const T s = (film / critical_film - kRegimeBandStart) / kRegimeBandWidth;
  if (s <= 0.0) return T(0.0);
  if (s >= 1.0) return T(1.0);
  return s * s * (3.0 - 2.0 * s);
}

// dw/dh [1/m] of RegimeWeight: 6 s (1 − s)/(0.4 h_crit) inside the band, 0 outside.
inline double RegimeWeightSlope(double film, double critical_film) {
  if (!(critical_film > 0.0)) return 0.0;
  const double s = (film / critical_film - kRegimeBandStart) / kRegimeBandWidth;
  if (s <= 0.0 || s >= 1.0) return 0.0;
  return 6.0 * s * (1.0 - s) / (kRegimeBandWidth * critical_film);
}

// κ = w κ_EHL + (1 − w) κ_dry [-].
template <typename T>
T BlendTractionCoefficients(const T& lubricated_coefficient, const T& dry_coefficient,
                            const T& film, double critical_film) {
  const T w = RegimeWeight(film, critical_film);
  return w * lubricated_coefficient + (1.0 - w) * dry_coefficient;
}

// Full local law at one contact: the lubricant's EHL law blended with the dry curve
// `dry_curve` (the fitted lubricant.fallback_dry_curve) by h against
// lubricant.critical_film_thickness, with the contact-wide arguments (T, u_r, h) and what
// depends only on them (regime weight, code-3 factors) fixed once; called per point with
// (u_s, p). Outside the blend band only one law is evaluated, so h → 0 gives the dry value,
// not 0·∞. The lubricant and curve must outlive the object.
template <typename T>
class ContactTractionLaw {
 public:
  ContactTractionLaw(const Lubricant& lubricant, const GuptaCurveCoefficients& dry_curve,
                     const T& temperature, const T& rolling_speed, const T& film)
      : lubricant_(lubricant),
        dry_curve_(dry_curve),
        temperature_(temperature),
        rolling_speed_(rolling_speed),
        film_(film),
        weight_(RegimeWeight(film, lubricant.critical_film_thickness)) {
    if (lubricant.traction_model == TractionModel::kCode3Candidate && weight_ > 0.0) {
      code3_.emplace(lubricant.code3, lubricant.thermal_conductivity, temperature, rolling_speed,
                     film);
    }
  }

  // κ [-] at slip speed u_s [m/s] ≥ 0 and pressure p [Pa] > 0.
  T operator()(const T& slip_speed, const T& pressure) const {
    if (weight_ <= 0.0) return GuptaTractionCoefficient(dry_curve_, slip_speed);
    const T lubricated = Lubricated(slip_speed, pressure);
    if (weight_ >= 1.0) return lubricated;
    return weight_ * lubricated +
           (1.0 - weight_) * GuptaTractionCoefficient(dry_curve_, slip_speed);
  }

  // κ/u_s at n points (double) [s/m]: the values of operator() over u_s, the code-3 and Gupta
  // laws evaluated on whole arrays (packet math), the Eyring and limiting-shear laws point by
  // point.
  void CoefficientsPerSlip(const Eigen::ArrayXd& slip_speed, const Eigen::ArrayXd& pressure,
                           Eigen::ArrayXd* coefficient_per_slip) const
    requires std::is_same_v<T, double>
  {
    auto gupta = [&](const GuptaCurveCoefficients& c) -> Eigen::ArrayXd {
      return ((c.a + c.b * slip_speed) * (-c.c * slip_speed).exp() + c.d) / slip_speed;
    };
    if (weight_ <= 0.0) {
      *coefficient_per_slip = gupta(dry_curve_);
      return;
    }
    if (code3_) {
      code3_->CoefficientsPerSlip(slip_speed, pressure, coefficient_per_slip);
    } else if (lubricant_.traction_model == TractionModel::kGuptaCurve) {
      *coefficient_per_slip = gupta(lubricant_.gupta_curve);
    } else {
      coefficient_per_slip->resize(slip_speed.size());
      for (Eigen::Index i = 0; i < slip_speed.size(); ++i) {
        (*coefficient_per_slip)(i) = Lubricated(slip_speed(i), pressure(i)) / slip_speed(i);
      }
    }
    if (weight_ < 1.0) {
      *coefficient_per_slip = weight_ * *coefficient_per_slip + (1.0 - weight_) * gupta(dry_curve_);
    }
  }

  // κ and its partials at (u_s, p) (double): the EHL law's own, blended like the values, with
  // ∂κ/∂h += dw/dh (κ_EHL − κ_dry) inside the band.
  TractionPartials Partials(double slip_speed, double pressure) const
    requires std::is_same_v<T, double>
  {
    if (weight_ <= 0.0) return GuptaTractionPartials(dry_curve_, slip_speed);
    const TractionPartials lubricated = LubricatedPartials(slip_speed, pressure);
    if (weight_ >= 1.0) return lubricated;
    const TractionPartials dry = GuptaTractionPartials(dry_curve_, slip_speed);
    const double w = weight_;
    TractionPartials out;
    out.value = w * lubricated.value + (1.0 - w) * dry.value;
    out.slip_speed = w * lubricated.slip_speed + (1.0 - w) * dry.slip_speed;
    out.pressure = w * lubricated.pressure;
    out.rolling_speed = w * lubricated.rolling_speed;
    out.film = w * lubricated.film + RegimeWeightSlope(film_, lubricant_.critical_film_thickness) *
                                         (lubricated.value - dry.value);
    return out;
  }

 private:
  T Lubricated(const T& slip_speed, const T& pressure) const {
    if (code3_) return (*code3_)(slip_speed, pressure);
    return LubricatedTractionCoefficient(lubricant_, slip_speed, pressure, temperature_,
                                         rolling_speed_, film_);
  }

  TractionPartials LubricatedPartials(double slip_speed, double pressure) const
    requires std::is_same_v<T, double>
  {
    if (code3_) return code3_->Partials(slip_speed, pressure);
    if (lubricant_.traction_model == TractionModel::kGuptaCurve) {
      return GuptaTractionPartials(lubricant_.gupta_curve, slip_speed);
    }
    if (lubricant_.traction_model == TractionModel::kThermalEyring) {
      return ThermalEyringTractionPartials(lubricant_, slip_speed, pressure, temperature_, film_);
    }
    return RheologicalTractionPartials(lubricant_, slip_speed, pressure, temperature_, film_);
  }

  const Lubricant& lubricant_;
  const GuptaCurveCoefficients& dry_curve_;
  T temperature_, rolling_speed_, film_;
  T weight_;
  std::optional<Code3ContactLaw<T>> code3_;  // code-3 lubricants in the EHL regime
};

// The same law at a single point [-].
template <typename T>
T TractionCoefficient(const Lubricant& lubricant, const GuptaCurveCoefficients& dry_curve,
                      const T& slip_speed, const T& pressure, const T& temperature,
                      const T& rolling_speed, const T& film) {
  return ContactTractionLaw<T>(lubricant, dry_curve, temperature, rolling_speed, film)(slip_speed,
                                                                                       pressure);
}

}  // namespace rebdyn
