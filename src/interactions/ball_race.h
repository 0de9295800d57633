// Ball/race interaction: Hertz normal force from the instantaneous ball-centre and groove-centre
// positions, fictitious damping, EHL film, and traction integrated over the contact ellipse with
// spin. A function of the two bodies' states only, templated on the scalar T (double or
// ceres::Jet) so that AD gives the exact Jacobian block. Shared by the quasi-static solution and
// every dynamic formulation. SI units, vectors in the inertial frame I.
//
// Geometry (docs/physics.md §2.4–2.5): c = groove curvature centre nearest the ball (exact torus
// form), d = c − b, ℓ = |d|, u = d/ℓ, approach δ = ℓ − (f − ½)D. The normal force on the ball is
//   F_N = Q(δ) u,   Q(δ) = K s(δ)^1.5 + k_ε δ,   s(δ) = ε ln(1 + e^{δ/ε}),
// where k_ε is a tiny regularisation stiffness (k_ε = ε K √δ_ref, ε = 1e-6, δ_ref = 1e-5 m:
// ≈ 1e2 N/m for steel, 1e-6 of the loaded Hertz stiffness). It makes Q C¹ through δ = 0 with
// slope k_ε on both sides, so that a ball that leaves the load zone keeps a nonsingular
// equilibrium Jacobian (index 1, docs/physics.md §11.2) instead of floating freely. Its force is
// below 1e-3 N for the clearances of real bearings. The softplus s (ε = 10 nm, 5e-4 of the
// seed's approach) makes Q C^∞ through first touch, so Newton and IDA converge quadratically
// for balls at the edge of the load zone, where Hertz' d²Q/dδ² ∝ δ^−0.5 is unbounded; the
// force it adds at δ = 0 is K (ε ln 2)^1.5 ≈ 0.02 N (1e-5 of a loaded ball). The Hertz part is
// reported as the load. K follows from the Hertz constants at the current contact angle
// (contact/hertz.h), with the rolling-direction race radius R_race = ρ/cos α (+ inner, convex; −
// outer, concave). Damping (seed; docs/physics.md §6 item 3, §10.6): F_D = c (dδ/dt) u, c = 2ζ√(k
// m_eff),
//   dδ/dt = u·(ċ − ḃ), ċ = ṗ_R + ω_R × (c − p_R), clipped so that Q + c dδ/dt ≥ 0.
// Kinematics (docs/physics.md §6 item 2): contact centre P0 = b − (D/2 − δ/2) u, normal n = −u,
// t_r = unit(a_R × (P0 − p_R)) (circumferential), t_s = n × t_r;
// v_B(P) = ḃ + ω_b × (P − b), v_R(P) = ṗ_R + ω_R × (P − p_R), slip Δv = (I − n nᵀ)(v_B − v_R);
// entrainment u_r = ½[(v_B − v_P) + (v_R − v_P)]·t_r with v_P = ḃ + θ̇ e_1 × (P0 − b);
// spin ω_s = (ω_b − ω_R)·n; roll ω_roll = (ω_b − ω_R)·t_s.
// Film (docs/physics.md §4): Hamrock–Dowson central film with the inlet viscosity at the race
// temperature, times the Gupta et al. 1992 thermal factor and the ADORE-port starvation factor.
// Traction (docs/physics.md §5.4): the ellipse is cut into N strips across the major axis at
// Gauss–Legendre abscissae η_k = a ξ_k, each strip sampled at M Gauss–Chebyshev (2nd kind)
// points ζ_m = b √(1 − ξ_k²) t_m along the rolling direction; point loads
//   dQ_km = p_max a b (1 − ξ_k²) w_k W_m,  Σ dQ_km = Q exactly,  p_km = p_max √(1−ξ_k²) √(1−t_m²).
// Strip points lie on the transverse arc of the deformed surface, radius R_d = 2fD/(2f + 1)
// centred at O_d = P0 − R_d n (Harris 2001, spinning friction), so that conformity (Heathcote)
// slip is represented. Traction on the ball dF = −κ(|Δv|, p, T, u_r, h) dQ Δv/|Δv|ε with
// |Δv|ε = √(|Δv|² + ε_v²), ε_v = 1e-6 m/s (smooth at zero slip); κ from
// lubrication/traction_models.h (EHL law blended with the dry curve below h_crit).
// The race receives the opposite forces at the same points.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "src/contact/hertz.h"
#include "src/contact/local_jet.h"
#include "src/contact/scalar.h"
#include "src/geometry/groove_centres.h"
#include "src/interactions/smooth_functions.h"
#include "src/lubrication/film_thickness.h"
#include "src/lubrication/lubricant.h"
#include "src/lubrication/traction_models.h"
#include "src/lubrication/traction_parameters.h"
#include "src/lubrication/viscosity.h"

namespace rebdyn {

// Gauss rule over the contact ellipse (strips × points); built once per model.
struct EllipseQuadrature {
  std::vector<double> strip_abscissa;  // ξ_k ∈ (−1, 1), across the major axis [-]
  std::vector<double> strip_weight;    // w_k, Gauss–Legendre [-]
  std::vector<double> point_abscissa;  // t_m ∈ (−1, 1), along the rolling direction [-]
  std::vector<double> point_weight;    // W_m, Gauss–Chebyshev 2nd kind, Σ W_m = π/2 [-]
  // Per point km (strip-major, N·M entries), what the integrand needs of k and m alone:
  std::vector<double> load_weight;     // (1 − ξ_k²) w_k W_m: dQ_km = p_max a b × this [-]
  std::vector<double> pressure_shape;  // √(1 − ξ_k²) √(1 − t_m²): p_km = p_max × this [-]
  std::vector<double> rolling_shape;   // √(1 − ξ_k²) t_m: rolling offset = b × this [-]

  static EllipseQuadrature Make(int strips, int points_per_strip);
  int size() const { return static_cast<int>(strip_abscissa.size() * point_abscissa.size()); }
};

enum class ThermalFilmModel { kNone, kGupta1992, kWilsonSheu };

// Options of the ball/race kernel (the case's solver/lubrication settings).
struct BallRaceOptions {
  HertzMethod hertz_method{HertzMethod::kExact};
  bool traction{true};  // integrate EHL traction over the ellipse
  ThermalFilmModel thermal_model{ThermalFilmModel::kGupta1992};
  bool starvation{true};                 // ADORE-port starvation factor
  double regularization_ratio{1e-6};     // ε of k_ε = ε K √δ_ref [-]
  double regularization_approach{1e-5};  // δ_ref [m]
  // Smoothing length ε of the contact onset (softplus of δ) [m]; 0: the exact max(δ, 0).
  double contact_smoothing_length{1e-8};
  double slip_regularization{1e-6};  // ε_v [m/s]
  // Strip points on the transverse arc of the deformed surface (true) or in the tangent plane
  // at P0 (false: no conformity slip; simpler, O(a²/R)).
  bool conformal_surface{true};
  double damping_ratio{0.0};   // ζ [-]
  double effective_mass{0.0};  // m_eff of the damper [kg]
};

// Constants of one race's contacts, shared by all balls.
struct RaceContactConstants {
  GrooveCentreLocus locus;          // groove curvature-centre circle, race coordinates
  double curvature_factor{};        // f = r/D [-]
  bool inner{true};                 // inner race (convex in the rolling direction)
  double temperature{};             // race surface = film inlet temperature [K]
  double starvation_parameter{10};  // S_in [-]
  // Hertz constants frozen at the nominal contact (rolling radius at the free contact angle)
  // instead of the current one: then the normal force derives from the potential
  // 0.4 K δ^2.5 + ½ k_ε δ², as the energy-conservation test needs. Off by default.
  std::optional<HertzConstants<double>> frozen_hertz;
};

// Constants common to both races.
struct BallRaceConstants {
  double ball_diameter{};            // D [m]
  double effective_modulus{};        // E' [Pa]
  const Lubricant* lubricant{};      // lubricant of the ball/race contacts
  GuptaCurveCoefficients dry_curve;  // fitted lubricant->fallback_dry_curve
  EllipseQuadrature quadrature;
  BallRaceOptions options;
  // Set only to differentiate in the lubricant's traction parameters θ (quasi-static
  // sensitivity): then slot i of every Jet the kernel returns also carries ∂/∂θ_i of the
  // traction (TractionOutputs). Null in every solve.
  const TractionParameterLaw* parameter_law{nullptr};
};

template <typename T>
struct BallKinematicState {
  Vec3<T> position = Vec3<T>::Zero();          // b [m]
  Vec3<T> velocity = Vec3<T>::Zero();          // ḃ [m/s]
  Vec3<T> angular_velocity = Vec3<T>::Zero();  // ω_b, absolute [rad/s]
  T orbital_rate{};                            // θ̇ [rad/s]
};

template <typename T>
struct RaceKinematicState {
  RacePose<T> pose;
  Vec3<T> velocity = Vec3<T>::Zero();          // ṗ_R [m/s]
  Vec3<T> angular_velocity = Vec3<T>::Zero();  // ω_R [rad/s]
};

template <typename T>
struct BallRaceContact {
  Vec3<T> force_on_ball = Vec3<T>::Zero();   // normal + damping + traction [N]
  Vec3<T> moment_on_ball = Vec3<T>::Zero();  // about the ball centre [N m]
  Vec3<T> force_on_race = Vec3<T>::Zero();   // [N]
  Vec3<T> moment_on_race = Vec3<T>::Zero();  // about the race centre p_R [N m]
  Vec3<T> normal_force = Vec3<T>::Zero();    // F_N = Q_total u on the ball (incl. k_ε) [N]
  Vec3<T> traction_force = Vec3<T>::Zero();  // on the ball [N]
  Vec3<T> groove_centre = Vec3<T>::Zero();   // c [m]
  Vec3<T> direction = Vec3<T>::Zero();       // u, ball centre → groove centre [-]
  Vec3<T> contact_point = Vec3<T>::Zero();   // P0 [m]
  T load{};                                  // Hertz load K δ^1.5 (0 when open) [N]
  T approach{};                              // δ [m] (< 0: gap)
  T stiffness{};                             // dQ/dδ incl. k_ε [N/m]
  T contact_angle{};                         // α [rad], docs/physics.md §2.5
  T semi_major_axis{};                       // a [m]
  T semi_minor_axis{};                       // b [m]
  T max_pressure{};                          // p_max [Pa]
  T entrainment_speed{};                     // u_r [m/s], signed
  T isothermal_film{};                       // h_c, Hamrock–Dowson central [m]
  T film{};                                  // h = φ_T φ_s h_iso [m]
  T thermal_factor{1};                       // φ_T [-]
  T starvation_factor{1};                    // φ_s [-]
  T spin{};                                  // ω_s [rad/s]
  T roll{};                                  // ω_roll [rad/s]
  T slide_roll_ratio{};                      // |Δv(P0)|/|u_r| [-]
  T power_loss{};                            // Σ |dF·Δv| [W]
  T load_slip{};                             // Σ dQ |Δv| [N m/s]
  T centre_traction_coefficient{};           // κ at the contact centre [-]
};

// Geometry of a ball/race contact: groove centre, normal, approach, contact angle and the
// contact frame (n, t_r, t_s) at the contact centre P0 (docs/physics.md §2.5, §6 item 1).
template <typename T>
struct BallRaceFrame {
  Vec3<T> groove_centre;    // c [m]
  Vec3<T> direction;        // u = (c − b)/|c − b| [-]
  T approach{};             // δ = |c − b| − (f − ½) D [m]
  T contact_angle{};        // α [rad]
  Vec3<T> contact_point;    // P0 = b − (D/2 − δ/2) u [m]
  Vec3<T> normal;           // n = −u, outward ball normal [-]
  Vec3<T> rolling;          // t_r, circumferential [-]
  Vec3<T> transverse;       // t_s = n × t_r, along the major axis [-]
  T race_rolling_radius{};  // R_race = ±ρ/cos α [m]
};

template <typename T>
BallRaceFrame<T> ComputeBallRaceFrame(double ball_diameter, const RaceContactConstants& race,
                                      const Vec3<T>& ball_position, const RacePose<T>& pose) {
  using std::abs;
  using std::atan2;
  using std::max;
  using std::sqrt;
  BallRaceFrame<T> fr;
  const Vec3<T>& b = ball_position;
  fr.groove_centre = GrooveCentre(race.locus, pose, b);
  const Vec3<T> dvec = fr.groove_centre - b;
  const T ell = dvec.norm();
  fr.direction = dvec / ell;
  const Vec3<T>& u = fr.direction;
  fr.approach = ell - (race.curvature_factor - 0.5) * ball_diameter;
  // Contact angle in the ball's azimuth plane (e_1 = e_x, e_2 radial through the ball centre).
  const T radial = sqrt(b(1) * b(1) + b(2) * b(2));
  const Vec3<T> e2(T(0), b(1) / radial, b(2) / radial);
  const T sign = race.inner ? T(1) : T(-1);
  fr.contact_angle = atan2(sign * u(0), sign * u.dot(e2));
  fr.contact_point = b - (0.5 * ball_diameter - 0.5 * fr.approach) * u;
  fr.normal = -u;
  const Vec3<T> axis = pose.rotation.col(0);
  const Vec3<T> rel = fr.contact_point - pose.position;
  const Vec3<T> from_axis = rel - axis * axis.dot(rel);
  const T rho = from_axis.norm();
  const T cos_normal = max(T(1e-3), abs(u.dot(from_axis) / rho));  // normal vs radial
  fr.race_rolling_radius = sign * rho / cos_normal;
  fr.rolling = axis.cross(rel);
  fr.rolling.normalize();
  fr.transverse = fr.normal.cross(fr.rolling);
  return fr;
}

// Traction integral over the contact ellipse (docs/physics.md §5.4; the quadrature of the header
// comment), in the right-handed contact frame (t_r, t_s, n) at P0. The slip at a point P is
// exactly Δv(P) = Δv(P0) + Δω × (P − P0) (both surfaces are rigid-body fields), so the integral
// depends on 11 scalars only:
//   x = [Δv(P0) (3), Δω = ω_b − ω_R (3), a, b, p_max, |u_r|, h]   (frame components, SI)
// and returns [F on the ball (3), its moment about P0 (3), Σ|dF·Δv| [W], Σ dQ |Δv| [N m/s]].
// Templated on the scalar S of x (double or Jet): the reference implementation, which the
// kernels evaluate through the faster EvaluateTraction below.
inline constexpr int kTractionInputs = 11;
inline constexpr int kTractionOutputs = 8;

// The integral with the local law `law(u_s, p)` → κ (a ContactTractionLaw, or the law in
// the traction parameters of TractionParameterJacobian).
template <typename S, typename Law>
std::array<S, kTractionOutputs> IntegrateTractionWith(const BallRaceConstants& k,
                                                      const RaceContactConstants& race,
                                                      const std::array<S, kTractionInputs>& x,
                                                      const Law& law) {
  using std::abs;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Vec3<S> slip_p0(x[0], x[1], x[2]);
  const Vec3<S> rel_omega(x[3], x[4], x[5]);
  const S& a = x[6];
  const S& b = x[7];
  const S& p_max = x[8];
  const Lubricant& lub = *k.lubricant;
  const double f = race.curvature_factor;
  const double r_d = 2.0 * f * k.ball_diameter / (2.0 * f + 1.0);
  const EllipseQuadrature& quad = k.quadrature;
  const double eps2 = k.options.slip_regularization * k.options.slip_regularization;
  const S load_scale = p_max * a * b;
  std::array<S, kTractionOutputs> out;
  out.fill(S(0.0));
  for (size_t i = 0; i < quad.strip_abscissa.size(); ++i) {
    const double xi = quad.strip_abscissa[i];
    // Strip centre relative to P0 and the surface normal there: on the transverse arc of
    // radius R_d centred at P0 − R_d n (conformal), or in the tangent plane.
    Vec3<S> centre(S(0.0), a * xi, S(0.0));
    Vec3<S> normal(S(0.0), S(0.0), S(1.0));
    if (k.options.conformal_surface) {
      const S phi = a * xi / r_d;
      const S c = cos(phi), s = sin(phi);
      centre = Vec3<S>(S(0.0), r_d * s, r_d * (c - 1.0));
      normal = Vec3<S>(S(0.0), s, c);
    }
    const double strip_shape = std::sqrt(1.0 - xi * xi);
    const S half_width = b * strip_shape;
    for (size_t m = 0; m < quad.point_abscissa.size(); ++m) {
      const double t = quad.point_abscissa[m];
      Vec3<S> offset = centre;  // P − P0
      offset(0) = half_width * t;
      const S d_load =
          load_scale * ((strip_shape * strip_shape) * quad.strip_weight[i] * quad.point_weight[m]);
      // Local Hertz pressure; the code-3 law may ask for the one-point mean 2 p_max/3.
      const S local_pressure = p_max * (strip_shape * std::sqrt(1.0 - t * t));
      const S pressure = lub.traction_model == TractionModel::kCode3Candidate
                             ? Code3EvaluationPressure(lub.code3, local_pressure, p_max)
                             : local_pressure;
      const Vec3<S> raw = slip_p0 + rel_omega.cross(offset);
      const Vec3<S> slip = raw - normal * normal.dot(raw);
      const S slip_speed = sqrt(slip.squaredNorm() + eps2);
      const S kappa = law(slip_speed, pressure);
      const Vec3<S> d_force = -(kappa * d_load / slip_speed) * slip;
      const Vec3<S> d_moment = offset.cross(d_force);
      for (int c = 0; c < 3; ++c) {
        out[c] += d_force(c);
        out[3 + c] += d_moment(c);
      }
      out[6] += abs(d_force.dot(slip));
      out[7] += d_load * slip_speed;
    }
  }
  return out;
}

template <typename S>
std::array<S, kTractionOutputs> IntegrateTraction(const BallRaceConstants& k,
                                                  const RaceContactConstants& race,
                                                  const std::array<S, kTractionInputs>& x) {
  const ContactTractionLaw<S> law(*k.lubricant, k.dry_curve, S(race.temperature), x[9], x[10]);
  return IntegrateTractionWith(k, race, x, law);
}

// ∂y/∂θ of IntegrateTraction's outputs y in the traction parameters θ of k.parameter_law at
// the inputs x (kTractionOutputs × θ, row-major into `jacobian`, kTractionOutputs ×
// kMaxTractionParameters entries): IntegrateTractionWith on Jets in θ, with
// κ = w κ_EHL(θ) + (1 − w) κ_dry (the regime blend of traction_models.h §4, w(h) free of θ).
void TractionParameterJacobian(const BallRaceConstants& k, const RaceContactConstants& race,
                               const std::array<double, kTractionInputs>& x, double* jacobian);

// IntegrateTraction at double inputs, with its Jacobian ∂y/∂x (kTractionOutputs × kTractionInputs,
// row-major) when `jacobian` is not null. The derivative is chained per point by hand through
// the law's analytic partials (TractionPartials, lubrication/traction_models.h) instead of Jets:
// at a point P = P0 + o(a, b) with normal ν(a),
//   Δv = Π (Δv0 + Δω × o), Π = I − ν νᵀ;  u_s = √(|Δv|² + ε_v²);  dQ = p_max a b W;
//   dF = −f Δv, f = κ(u_s, p_max c, u_r, h) dQ/u_s;  dM = o × dF,
// so ∂Δv/∂Δv0 = Π, ∂Δv/∂Δω_j = Π (e_j × o), ∂Δv/∂a = Π (Δω × ∂o/∂a) − ∂ν/∂a (ν·Δv_raw)
// − ν (∂ν/∂a · Δv_raw), ∂Δv/∂b = Π (Δω × ∂o/∂b), and the rest by the product rule. It is
// IntegrateTraction<double> and IntegrateTraction<Jet> to rounding (tests/interactions), which
// remain the reference implementation.
void EvaluateTraction(const BallRaceConstants& k, const RaceContactConstants& race,
                      const std::array<double, kTractionInputs>& x,
                      std::array<double, kTractionOutputs>& value, double* jacobian);

// The traction outputs for T = double (value only) or T = Jet (value and the derivative
// chained from EvaluateTraction's Jacobian: dy_o = Σ_i ∂y_o/∂x_i dx_i).
template <typename T>
std::array<T, kTractionOutputs> TractionOutputs(const BallRaceConstants& k,
                                                const RaceContactConstants& race,
                                                const std::array<T, kTractionInputs>& x) {
  std::array<double, kTractionOutputs> value;
  if constexpr (std::is_same_v<T, double>) {
    EvaluateTraction(k, race, x, value, nullptr);
    return value;
  } else {
    std::array<double, kTractionInputs> xd;
    for (int i = 0; i < kTractionInputs; ++i) xd[i] = x[i].a;
    std::array<double, kTractionOutputs * kTractionInputs> jacobian;
    EvaluateTraction(k, race, xd, value, jacobian.data());
    std::array<T, kTractionOutputs> out =
        ChainThroughJacobian<kTractionInputs, kTractionOutputs>(x, value, jacobian);
    if (k.parameter_law != nullptr) {
      const int n = static_cast<int>(k.parameter_law->parameters().size());
      if (n > T::DIMENSION) {
        throw std::invalid_argument("TractionOutputs: more traction parameters than Jet slots");
      }
      std::array<double, kTractionOutputs * kMaxTractionParameters> by_parameter;
      TractionParameterJacobian(k, race, xd, by_parameter.data());
      for (int o = 0; o < kTractionOutputs; ++o) {
        for (int i = 0; i < n; ++i) out[o].v[i] += by_parameter[o * kMaxTractionParameters + i];
      }
    }
    return out;
  }
}

// Contact of one ball with one race.
// `with_traction = false` skips the traction integral (normal force, film and kinematics only),
// e.g. for the race-control quasi-static hypotheses.
template <typename T>
BallRaceContact<T> EvaluateBallRace(const BallRaceConstants& k, const RaceContactConstants& race,
                                    const BallKinematicState<T>& ball,
                                    const RaceKinematicState<T>& race_state,
                                    bool with_traction = true) {
  using std::abs;
  using std::cos;
  using std::max;
  using std::sin;
  using std::sqrt;
  BallRaceContact<T> out;
  const double d_ball = k.ball_diameter;
  const double f = race.curvature_factor;
  const Vec3<T>& b = ball.position;
  const BallRaceFrame<T> fr = ComputeBallRaceFrame(d_ball, race, b, race_state.pose);
  const Vec3<T>& c = fr.groove_centre;
  const Vec3<T>& u = fr.direction;
  const T& delta = fr.approach;
  const Vec3<T>& p0 = fr.contact_point;
  const Vec3<T> e1 = Vec3<T>::UnitX();
  out.groove_centre = c;
  out.direction = u;
  out.approach = delta;
  out.contact_angle = fr.contact_angle;
  const T& race_radius = fr.race_rolling_radius;
  const auto radii = BallRaceEffectiveRadii(T(d_ball), T(f), race_radius);
  HertzConstants<T> hertz;
  if (race.frozen_hertz) {
    const HertzConstants<double>& h = *race.frozen_hertz;
    hertz.radius_x = T(h.radius_x);
    hertz.radius_y = T(h.radius_y);
    hertz.equivalent_radius = T(h.equivalent_radius);
    hertz.curvature_difference = T(h.curvature_difference);
    hertz.ellipticity = T(h.ellipticity);
    hertz.elliptic_first_kind = T(h.elliptic_first_kind);
    hertz.elliptic_second_kind = T(h.elliptic_second_kind);
    hertz.effective_modulus = T(h.effective_modulus);
    hertz.load_deflection_constant = T(h.load_deflection_constant);
  } else {
    hertz = ComputeHertzConstants(radii, T(k.effective_modulus), k.options.hertz_method);
  }
  const T k_eps = k.options.regularization_ratio * hertz.load_deflection_constant *
                  std::sqrt(k.options.regularization_approach);
  // Smooth onset: the Hertz law acts on s(δ) = ε ln(1 + e^{δ/ε}) (softplus), ε = smoothing
  // length (smooth_functions.h); s → δ for δ ≫ ε and → 0 exponentially for δ ≪ −ε.
  const SmoothRamp<T> onset = Softplus(delta, k.options.contact_smoothing_length);
  const HertzContact<T> contact = HertzContactFromApproach(hertz, onset.value);
  out.load = contact.load;
  out.stiffness = contact.stiffness * onset.slope + k_eps;
  out.semi_major_axis = contact.semi_major_axis;
  out.semi_minor_axis = contact.semi_minor_axis;
  out.max_pressure = contact.max_pressure;
  out.contact_point = p0;
  T q_total = contact.load + k_eps * delta;

  // Velocities of both surfaces.
  const RaceKinematicState<T>& rs = race_state;
  auto v_ball = [&](const Vec3<T>& p) -> Vec3<T> {
    return ball.velocity + ball.angular_velocity.cross(p - b);
  };
  auto v_race = [&](const Vec3<T>& p) -> Vec3<T> {
    return rs.velocity + rs.angular_velocity.cross(p - rs.pose.position);
  };

  // Fictitious damping along u with the true approach rate.
  if (k.options.damping_ratio > 0.0 && ScalarValue(contact.load) > 0.0) {
    const Vec3<T> c_dot = rs.velocity + rs.angular_velocity.cross(c - rs.pose.position);
    const T approach_rate = u.dot(c_dot - ball.velocity);
    const T damping =
        2.0 * k.options.damping_ratio * sqrt(contact.stiffness * k.options.effective_mass);
    q_total = max(T(0), q_total + damping * approach_rate);
  }
  out.normal_force = q_total * u;

  const Vec3<T>& n = fr.normal;
  const Vec3<T>& t_r = fr.rolling;
  const Vec3<T>& t_s = fr.transverse;
  const Vec3<T> rel_omega = ball.angular_velocity - rs.angular_velocity;
  out.spin = rel_omega.dot(n);
  out.roll = rel_omega.dot(t_s);
  const Vec3<T> v_contact_point = ball.velocity + ball.orbital_rate * e1.cross(p0 - b);
  out.entrainment_speed =
      0.5 * ((v_ball(p0) - v_contact_point) + (v_race(p0) - v_contact_point)).dot(t_r);
  const Vec3<T> slip_centre_raw = v_ball(p0) - v_race(p0);
  const Vec3<T> slip_centre = slip_centre_raw - n * n.dot(slip_centre_raw);
  const T abs_ur = sqrt(out.entrainment_speed * out.entrainment_speed + T(1e-12));
  out.slide_roll_ratio = slip_centre.norm() / abs_ur;

  Vec3<T> traction = Vec3<T>::Zero();
  Vec3<T> traction_moment_ball = Vec3<T>::Zero();
  Vec3<T> traction_moment_race = Vec3<T>::Zero();
  if (ScalarValue(contact.load) > 0.0) {
    const Lubricant& lub = *k.lubricant;
    const T temperature(race.temperature);
    const T eta0 = Viscosity(lub.viscosity, T(0), temperature);
    EhlContactInputs<T> ehl;
    ehl.entrainment_speed = abs_ur;
    ehl.rx = radii.x;
    ehl.ellipticity = hertz.ellipticity;
    ehl.reduced_modulus = T(k.effective_modulus);
    ehl.load = contact.load;
    ehl.viscosity = eta0;
    ehl.pressure_viscosity = T(lub.viscosity.pressure_viscosity);
    out.isothermal_film = HamrockDowsonCentralFilm(ehl);
    const T thermal_loading =
        ThermalLoadingParameter(ViscosityTemperatureDerivative(lub.viscosity, T(0), temperature),
                                abs_ur, T(lub.thermal_conductivity));
    switch (k.options.thermal_model) {
      case ThermalFilmModel::kGupta1992:
        out.thermal_factor = GuptaThermalFactor(thermal_loading, out.slide_roll_ratio,
                                                T(contact.max_pressure / k.effective_modulus));
        break;
      case ThermalFilmModel::kWilsonSheu:
        out.thermal_factor = WilsonSheuThermalFactor(thermal_loading, out.slide_roll_ratio);
        break;
      case ThermalFilmModel::kNone:
        break;
    }
    if (k.options.starvation) {
      out.starvation_factor = AdoreStarvationFactor(
          T(race.starvation_parameter), contact.semi_minor_axis, out.isothermal_film, radii.x);
    }
    out.film = out.thermal_factor * out.starvation_factor * out.isothermal_film;

    if (k.options.traction && with_traction) {
      // In the contact frame (t_r, t_s, n) at P0; Jets chain through EvaluateTraction's Jacobian.
      const std::array<T, kTractionInputs> in = {slip_centre_raw.dot(t_r),
                                                 slip_centre_raw.dot(t_s),
                                                 slip_centre_raw.dot(n),
                                                 rel_omega.dot(t_r),
                                                 rel_omega.dot(t_s),
                                                 rel_omega.dot(n),
                                                 contact.semi_major_axis,
                                                 contact.semi_minor_axis,
                                                 contact.max_pressure,
                                                 abs_ur,
                                                 out.film};
      const std::array<T, kTractionOutputs> tr = TractionOutputs(k, race, in);
      traction = tr[0] * t_r + tr[1] * t_s + tr[2] * n;
      const Vec3<T> moment_p0 = tr[3] * t_r + tr[4] * t_s + tr[5] * n;
      traction_moment_ball = moment_p0 + (p0 - b).cross(traction);
      traction_moment_race = -(moment_p0 + (p0 - rs.pose.position).cross(traction));
      out.power_loss = tr[6];
      out.load_slip = tr[7];
      const T centre_slip = sqrt(slip_centre.squaredNorm() +
                                 k.options.slip_regularization * k.options.slip_regularization);
      out.centre_traction_coefficient = TractionCoefficient(
          lub, k.dry_curve, centre_slip, T(contact.max_pressure), temperature, abs_ur, out.film);
    }
  }
  out.traction_force = traction;
  out.force_on_ball = out.normal_force + traction;
  out.moment_on_ball = traction_moment_ball;
  out.force_on_race = -out.force_on_ball;
  // Normal force acts on the race along −u through the groove centre c.
  out.moment_on_race = traction_moment_race + (c - rs.pose.position).cross(-out.normal_force);
  return out;
}

// Applies f(x, y) to every field of two contacts, in one fixed order (vectors entrywise).
template <typename A, typename B, typename F>
void ForEachContactValue(const BallRaceContact<A>& x, BallRaceContact<B>& y, const F& f) {
  auto vec = [&](const Vec3<A>& u, Vec3<B>& v) {
    for (int i = 0; i < 3; ++i) f(u(i), v(i));
  };
  vec(x.force_on_ball, y.force_on_ball);
  vec(x.moment_on_ball, y.moment_on_ball);
  vec(x.force_on_race, y.force_on_race);
  vec(x.moment_on_race, y.moment_on_race);
  vec(x.normal_force, y.normal_force);
  vec(x.traction_force, y.traction_force);
  vec(x.groove_centre, y.groove_centre);
  vec(x.direction, y.direction);
  vec(x.contact_point, y.contact_point);
  for (auto [u, v] : {std::pair<const A*, B*>{&x.load, &y.load}, {&x.approach, &y.approach},
                      {&x.stiffness, &y.stiffness}, {&x.contact_angle, &y.contact_angle},
                      {&x.semi_major_axis, &y.semi_major_axis},
                      {&x.semi_minor_axis, &y.semi_minor_axis}, {&x.max_pressure, &y.max_pressure},
                      {&x.entrainment_speed, &y.entrainment_speed},
                      {&x.isothermal_film, &y.isothermal_film}, {&x.film, &y.film},
                      {&x.thermal_factor, &y.thermal_factor},
                      {&x.starvation_factor, &y.starvation_factor}, {&x.spin, &y.spin},
                      {&x.roll, &y.roll}, {&x.slide_roll_ratio, &y.slide_roll_ratio},
                      {&x.power_loss, &y.power_loss}, {&x.load_slip, &y.load_slip},
                      {&x.centre_traction_coefficient, &y.centre_traction_coefficient}}) {
    f(*u, *v);
  }
}

// EvaluateBallRace for a Jacobian in ceres::Jet<double, N>: when the race's state carries no
// derivative (a prescribed race), the contact depends on the ball's 10 kinematic inputs
// (b, ḃ, ω_b, θ̇) only, so it is evaluated in Jet<10> over them and every field chained back
// (ChainThroughJacobian's rule, dy = Σ_i ∂y/∂x_i dx_i): the same derivatives to rounding at
// 10 instead of N directions through the kernel. Otherwise, and for double, EvaluateBallRace.
template <typename T>
BallRaceContact<T> EvaluateBallRaceOnBallDirections(const BallRaceConstants& k,
                                                   const RaceContactConstants& race,
                                                   const BallKinematicState<T>& ball,
                                                   const RaceKinematicState<T>& race_state) {
  constexpr int kBallInputs = 10;
  using Rebind = contact_internal::JetRebind<T, kBallInputs>;
  if constexpr (!Rebind::kIsJet || Rebind::kSize <= kBallInputs) {
    return EvaluateBallRace(k, race, ball, race_state);
  } else {
    using Local = typename Rebind::type;
    bool race_constant = true;
    for (int i = 0; i < 3; ++i) {
      race_constant = race_constant && race_state.pose.position(i).v.isZero() &&
                      race_state.velocity(i).v.isZero() &&
                      race_state.angular_velocity(i).v.isZero();
      for (int j = 0; j < 3; ++j) {
        race_constant = race_constant && race_state.pose.rotation(i, j).v.isZero();
      }
    }
    if (!race_constant) return EvaluateBallRace(k, race, ball, race_state);
    std::array<const T*, kBallInputs> inputs;
    BallKinematicState<Local> local;
    for (int i = 0; i < 3; ++i) {
      inputs[i] = &ball.position(i);
      inputs[3 + i] = &ball.velocity(i);
      inputs[6 + i] = &ball.angular_velocity(i);
      local.position(i) = Local(ball.position(i).a, i);
      local.velocity(i) = Local(ball.velocity(i).a, 3 + i);
      local.angular_velocity(i) = Local(ball.angular_velocity(i).a, 6 + i);
    }
    inputs[9] = &ball.orbital_rate;
    local.orbital_rate = Local(ball.orbital_rate.a, 9);
    RaceKinematicState<Local> local_race;
    for (int i = 0; i < 3; ++i) {
      local_race.pose.position(i) = Local(race_state.pose.position(i).a);
      local_race.velocity(i) = Local(race_state.velocity(i).a);
      local_race.angular_velocity(i) = Local(race_state.angular_velocity(i).a);
      for (int j = 0; j < 3; ++j) {
        local_race.pose.rotation(i, j) = Local(race_state.pose.rotation(i, j).a);
      }
    }
    const BallRaceContact<Local> c = EvaluateBallRace(k, race, local, local_race);
    BallRaceContact<T> out;
    ForEachContactValue(c, out, [&](const Local& from, T& to) {
      to.a = from.a;
      to.v.setZero();
      for (int i = 0; i < kBallInputs; ++i) {
        if (from.v[i] != 0.0) to.v += from.v[i] * inputs[i]->v;
      }
    });
    return out;
  }
}

}  // namespace rebdyn
