// System-level checks of `rebdyn quasistatic` (AnalyzeQuasiStatic, the case's own model options)
// against calculations written out here from the textbooks, independent of src/: the Hertz
// load–deflection constant from Harris's dimensionless δ* and the elliptic integrals of the
// standard library, Harris's pure-thrust equation, Stribeck's radial load distribution, the
// Schiller–Naumann drag of the balls and the Petroff drag of the lands. A physics change (1 % on
// the Hertz constant, the ball drag doubled, the land drag removed) moves the loads, angles,
// approaches or losses users read beyond these tolerances.
#include <gtest/gtest.h>

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "src/io/case_reader.h"
#include "src/quasistatic/analysis.h"
#include "tests/quasistatic/engine_cases.h"

namespace rebdyn {
namespace {

constexpr double kPi = std::numbers::pi;

double Root(const auto& f, double lo, double hi) {
  boost::uintmax_t iterations = 200;
  const auto r = boost::math::tools::toms748_solve(f, lo, hi,
                                                   boost::math::tools::eps_tolerance<double>(52),
                                                   iterations);
  return 0.5 * (r.first + r.second);
}

// Hertz point contact after Harris (Rolling Bearing Analysis, 4th ed., 2001, §6.2–6.3), from the
// four principal curvatures ρ [1/m] (convex +): Σρ, F(ρ) = ((ρ_I1 − ρ_I2) + (ρ_II1 − ρ_II2))/Σρ;
// κ = a/b from F(ρ) = ((κ² + 1) ℰ − 2𝒦)/((κ² − 1) ℰ) (modulus e = √(1 − 1/κ²)); δ* =
// (2𝒦/π) (π/(2κ²ℰ))^(1/3); δ = (δ*/2) (3Q η/(2Σρ))^(2/3) Σρ with η = Σ (1 − ν²)/E, i.e.
// Q = K δ^1.5, K = (2Σρ/(3η)) (2/(δ* Σρ))^1.5. Sphere on a flat (κ = 1, δ* = 1) gives Johnson's
// δ = (3QR/(4E*))^(2/3)/R.
double HarrisHertzConstant(double rho_i1, double rho_i2, double rho_ii1, double rho_ii2,
                           double eta) {
  const double sum = rho_i1 + rho_i2 + rho_ii1 + rho_ii2;
  const double f_rho = std::fabs((rho_i1 - rho_i2) + (rho_ii1 - rho_ii2)) / sum;
  auto integrals = [](double kappa) {
    const double e = std::sqrt(1.0 - 1.0 / (kappa * kappa));
    return std::pair{std::comp_ellint_1(e), std::comp_ellint_2(e)};
  };
  const double kappa = Root(
      [&](double k) {
        const auto [kk, ee] = integrals(k);
        return ((k * k + 1.0) * ee - 2.0 * kk) / ((k * k - 1.0) * ee) - f_rho;
      },
      1.0 + 1e-9, 100.0);
  const auto [kk, ee] = integrals(kappa);
  const double delta_star = 2.0 * kk / kPi * std::cbrt(kPi / (2.0 * kappa * kappa * ee));
  return 2.0 * sum / (3.0 * eta) * std::pow(2.0 / (delta_star * sum), 1.5);
}

// K_n of a ball's inner and outer contacts in series (Harris 2001, eq. 7.3) at contact angle α,
// with γ = D cos α/d_m: ρ_II1 = ±(2/D) γ/(1 ∓ γ), ρ_II2 = −1/(f D).
double SeriesHertzConstant(const BearingCase& c, double alpha) {
  const BearingGeometry& g = c.geometry;
  const double d = g.ball_diameter;
  const double gamma = d * std::cos(alpha) / g.pitch_diameter;
  auto eta = [](const Material& a, const Material& b) {
    return (1.0 - a.poisson_ratio * a.poisson_ratio) / a.elastic_modulus +
           (1.0 - b.poisson_ratio * b.poisson_ratio) / b.elastic_modulus;
  };
  const double e = eta(c.materials.ball, c.materials.races);
  const double ki = HarrisHertzConstant(2.0 / d, 2.0 / d, 2.0 / d * gamma / (1.0 - gamma),
                                        -1.0 / (g.inner_curvature * d), e);
  const double ko = HarrisHertzConstant(2.0 / d, 2.0 / d, -2.0 / d * gamma / (1.0 + gamma),
                                        -1.0 / (g.outer_curvature * d), e);
  return std::pow(std::pow(ki, -2.0 / 3.0) + std::pow(ko, -2.0 / 3.0), -1.5);
}

// The engine bearing (data/cases/engine_100mm.yaml) under its own 18 kN thrust alone, at rest
// (race control: no traction, no centrifugal force): Harris 2001, §7.2, rigid rings,
//   F_a = Z K_n(α) A^1.5 sin α (cos α0/cos α − 1)^1.5,  A = (f_i + f_o − 1) D,
//   cos α0 = 1 − P_d/(2A),  Q = F_a/(Z sin α),  δ_i + δ_o = A (cos α0/cos α − 1),
// with P_d the play after the fits (a.contact_diametral_play; the fits have their own tests).
// Measured agreement: α and Q to 3e-9, the approach to 3e-8 (the contact-onset regularisation
// of the case's options); the tolerances (1e-6 on α and Q, 1e-5 on δ) are far below what 1 % on
// the Hertz constant changes: α by 9e-4, Q by 8e-4, δ by 6e-3 (relative).
TEST(ClosedForms, EngineThrustLoadsAnglesAndApproachesAreHarrisWithHertz) {
  const BearingCase c = EngineCase(18000.0, 0.0, 0.0);
  const QuasiStaticAnalysis a = AnalyzeQuasiStatic(c, RaceControl());
  const BearingGeometry& g = c.geometry;
  const double fa = 18000.0;
  const int z = g.ball_count;
  const double big_a = (g.inner_curvature + g.outer_curvature - 1.0) * g.ball_diameter;
  const double alpha0 = std::acos(1.0 - a.contact_diametral_play / (2.0 * big_a));
  const double alpha = Root(
      [&](double al) {
        return z * SeriesHertzConstant(c, al) * std::pow(big_a, 1.5) * std::sin(al) *
                   std::pow(std::cos(alpha0) / std::cos(al) - 1.0, 1.5) -
               fa;
      },
      alpha0 + 1e-9, 80.0 * kDeg);
  const double load = fa / (z * std::sin(alpha));
  const double approach = big_a * (std::cos(alpha0) / std::cos(alpha) - 1.0);
  ASSERT_EQ(a.solution.balls.size(), static_cast<size_t>(z));
  for (const QuasiStaticBall& b : a.solution.balls) {
    EXPECT_NEAR(b.inner.contact_angle, alpha, 1e-6 * alpha);
    EXPECT_NEAR(b.outer.contact_angle, alpha, 1e-6 * alpha);
    EXPECT_NEAR(b.inner.load, load, 1e-6 * load);
    EXPECT_NEAR(b.outer.load, load, 1e-6 * load);
    EXPECT_NEAR(b.inner.approach + b.outer.approach, approach, 1e-5 * approach);
  }
  // The ring's axial displacement (Harris 2001, §7.2): the groove centres, A cos α0/cos α apart
  // along α, against A along α0: δ_a = A (cos α0 tan α − sin α0) = A sin(α − α0)/cos α.
  const double axial = big_a * (std::sin(alpha) * std::cos(alpha0) / std::cos(alpha) -
                                std::sin(alpha0));
  EXPECT_NEAR(a.solution.ring_displacement(0), axial, 1e-5 * axial);
}

// The 6305 deep-groove case (data/cases/deep_groove_6305.yaml) under a pure radial load with zero
// operating play, at 1 rpm (centrifugal force 1e-8 of the loads): Stribeck (Harris 2001, §7.3),
// α = 0, ball j at angle ψ_j from the load line carries Q_j = K_n (δ_r cos ψ_j)^1.5 (none where
// cos ψ_j ≤ 0), and F_r = Σ Q_j cos ψ_j gives δ_r = (F_r/(K_n Σ cos^2.5 ψ_j))^(2/3). Stribeck
// takes each contact along the ball's radius; in the solution it points at the displaced groove
// centre (ball 2's normal at cos 51.39° instead of cos 51.43°, an angle of order δ_r/A), so
// Σ Q_j cos ψ_j exceeds F_r by 0.8 N: measured 7e-4 of Q_max on the loads and 5e-4 on δ_r,
// asserted to 1.5e-3; 1 % on the Hertz constant moves δ_r by 6.7e-3 (the distribution Q_j/Q_max
// does not depend on it). Q_max Z/F_r is Stribeck's 4.37 for many balls; for these 7 balls with
// one on the load line it is Z/Σ cos^2.5 ψ_j = 4.34.
TEST(ClosedForms, DeepGroove6305RadialLoadsAreStribecksWithHertz) {
  BearingCase c =
      ReadCaseFile(std::string(REBDYN_SOURCE_DIR) + "/data/cases/deep_groove_6305.yaml");
  const double fr = 2000.0;
  c.operating.axial_load = 0.0;
  c.operating.radial_load = fr;
  c.operating.inner_speed = 1.0 * kRpm;
  c.geometry.operating_diametral_play = 0.0;
  const QuasiStaticAnalysis a = AnalyzeQuasiStatic(c, RaceControl());
  const QuasiStaticSolution& s = a.solution;
  const double kn = SeriesHertzConstant(c, 0.0);
  double sum = 0.0;
  for (const QuasiStaticBall& b : s.balls) {
    const double cos_psi = std::sin(b.azimuth);  // load on the inner ring along +z
    if (cos_psi > 0.0) sum += std::pow(cos_psi, 2.5);
  }
  const double dr = std::pow(fr / (kn * sum), 2.0 / 3.0);
  const double q_max = kn * std::pow(dr, 1.5);
  EXPECT_NEAR(s.ring_displacement(2), dr, 1.5e-3 * dr);
  for (const QuasiStaticBall& b : s.balls) {
    const double cos_psi = std::sin(b.azimuth);
    const double q = cos_psi > 0.0 ? q_max * std::pow(cos_psi, 1.5) : 0.0;
    EXPECT_NEAR(b.inner.load, q, 1.5e-3 * q_max) << b.azimuth;
    EXPECT_NEAR(b.outer.load, q, 1.5e-3 * q_max) << b.azimuth;
    if (q > 0.0) {
      EXPECT_NEAR(b.inner.contact_angle, 0.0, 1e-9) << b.azimuth;
    }
  }
  EXPECT_NEAR(q_max * c.geometry.ball_count / fr, 4.34, 0.01);
}

// The engine case as users run it (18 kN + 4.5 kN, 20 000 rpm, traction-balance speeds): the
// losses `rebdyn quasistatic` reports, recomputed from the solved speeds with the textbook laws:
//   ball drag (Harris 2001, ch. 15; Schiller & Naumann 1933): F_d = ½ ρ_e C_d (π D²/4) v²,
//     v = r_j θ̇_j, Re = ρ_e v D/η_e, C_d = 24/Re (1 + 0.15 Re^0.687) below Re 800, 0.44 above
//     1200 (here Re ≈ 1700: Newton's regime);
//   lands (Petroff): P = Σ 2π η R³ L Δω²/C, Δω = ω_inner − ω_cage (inner-race guided), C = R_c − R;
//   cage churning (Couette across half the outer-diameter clearance h): P = 2π η_e r³ w ω_c²/(h/2).
// Each agrees to rounding (1e-9 asserted); the ball drag doubled or the land drag removed changes
// these losses by 100 % and 30 % or more. The reported total is their sum with the contacts', and
// the torque the total over ω_i.
TEST(ClosedForms, EngineCaseDragAndLandLossesAreTheTextbookLaws) {
  const BearingCase c = ReadCaseFile(kCase);
  const QuasiStaticAnalysis a = AnalyzeQuasiStatic(c, QuasiStaticOptions{});
  const QuasiStaticSolution& s = a.solution;
  ASSERT_EQ(s.speed_hypothesis, SpeedHypothesis::kTraction);
  const double d = c.geometry.ball_diameter;
  const double rho = c.lubrication.drag.density;
  const double eta = c.lubrication.drag.viscosity;
  for (const QuasiStaticBall& b : s.balls) {
    const double v = b.radial_position * std::fabs(b.orbital_speed);
    const double re = rho * v * d / eta;
    ASSERT_GT(re, 1200.0);
    const double drag = 0.5 * rho * 0.44 * (kPi * d * d / 4.0) * v * v;
    EXPECT_NEAR(b.drag_force, drag, 1e-9 * drag) << b.azimuth;
  }
  const double wc = s.cage_speed;
  double land = 0.0;
  for (const CageLand& l : c.cage.lands) {
    const double dw = c.operating.inner_speed - wc;
    land += 2.0 * kPi * c.lubrication.cage_race.viscosity * std::pow(l.race_radius, 3) * l.width *
            dw * dw / std::fabs(l.cage_radius - l.race_radius);
  }
  const double r = 0.5 * c.cage.outer_diameter;
  const double churning = 2.0 * kPi * eta * r * r * r * c.cage.width * wc * wc /
                          (0.5 * c.cage.outer_diameter_clearance);
  EXPECT_NEAR(s.cage_power_loss, land + churning, 1e-9 * (land + churning));
  EXPECT_GT(land, 0.3 * s.cage_power_loss);
  EXPECT_NEAR(s.power_loss, s.contact_power_loss + s.drag_power_loss + s.cage_power_loss,
              1e-9 * s.power_loss);
  EXPECT_NEAR(s.torque, s.power_loss / c.operating.inner_speed, 1e-9 * s.torque);
}

}  // namespace
}  // namespace rebdyn
