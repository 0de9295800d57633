// Tests of the quasi-static (Jones–Harris) solution: closed-form static axial solution, force
// balances, symmetry, speed effects, robustness over loads and speeds, Jacobian vs finite
// differences, and the seed's Appendix A values at t = 0.
#include "src/quasistatic/quasistatic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "src/io/case_reader.h"
#include "src/numerics/finite_differences.h"
#include "src/quasistatic/analysis.h"
#include "tests/quasistatic/engine_cases.h"

namespace rebdyn {
namespace {

// Σ of the forces the balls exert on the inner ring.
Vec3<double> BallForceOnInnerRing(const QuasiStaticSolution& s) {
  Vec3<double> f = Vec3<double>::Zero();
  for (const auto& b : s.balls) f += b.inner.force_on_race;
  return f;
}

TEST(QuasiStatic, PureAxialStaticLoadMatchesHarrisAxialLoadEquation) {
  // Harris 2001, eq. 7.x (rigid rings, pure thrust, no speed):
  //   F_a = Z K_n (A)^1.5 sin α (cos α0/cos α − 1)^1.5,  K_n = (K_i^−2/3 + K_o^−2/3)^−3/2,
  // δ_i + δ_o = A (cos α0/cos α − 1). K_i, K_o are the Hertz constants at the solved contacts
  // (they depend on α through the rolling radius), so this checks the equilibrium and geometry.
  const BearingCase c = EngineCase(18000.0, 0.0, 0.0);
  const BearingModel model(c, ExactContacts());
  const QuasiStaticSolution s = SolveQuasiStatic(model, RaceControl());
  const auto& b0 = s.balls.front();
  for (const auto& b : s.balls) {
    EXPECT_NEAR(b.inner.load, b0.inner.load, 1e-9 * b0.inner.load);
    EXPECT_NEAR(b.outer.load, b0.outer.load, 1e-9 * b0.outer.load);
    EXPECT_NEAR(b.inner.contact_angle, b.outer.contact_angle, 1e-12);  // collinear at rest
  }
  double axial = 0.0;
  for (const auto& b : s.balls) axial += b.inner.load * std::sin(b.inner.contact_angle);
  EXPECT_NEAR(axial, 18000.0, 1e-9 * 18000.0);
  const double kn = SeriesContactConstant(b0);
  const double a = model.geometry().groove_centre_distance;
  const double a0 = model.geometry().free_contact_angle;
  const int z = model.ball_count();
  auto harris = [&](double alpha) {
    return z * kn * std::pow(a, 1.5) * std::sin(alpha) *
               std::pow(std::cos(a0) / std::cos(alpha) - 1.0, 1.5) -
           18000.0;
  };
  boost::uintmax_t iterations = 100;
  const auto root = boost::math::tools::toms748_solve(
      harris, a0 + 1e-6, 60.0 * kDeg, boost::math::tools::eps_tolerance<double>(50), iterations);
  const double alpha = 0.5 * (root.first + root.second);
  EXPECT_NEAR(b0.inner.contact_angle, alpha, 1e-6 * alpha);
  EXPECT_NEAR(b0.inner.approach + b0.outer.approach, a * (std::cos(a0) / std::cos(alpha) - 1.0),
              1e-6 * (b0.inner.approach + b0.outer.approach));
}

TEST(QuasiStatic, CombinedLoadBalancesForcesAndIsSymmetricAboutTheLoadLine) {
  for (const double speed : {0.0, 20000.0}) {
    const BearingCase c = EngineCase(18000.0, 4500.0, speed);
    const BearingModel model(c, ExactContacts());
    const QuasiStaticSolution s = SolveQuasiStatic(model, RaceControl());
    const Vec3<double> total = BallForceOnInnerRing(s) + Vec3<double>(18000.0, 0.0, 4500.0);
    EXPECT_LT(total.norm(), 1e-9 * 18000.0) << speed;
    // Ball j at ψ = 90° + 20° j mirrors ball Z − j about the load line (+z).
    const int z = model.ball_count();
    for (int j = 1; j < z; ++j) {
      const auto& b = s.balls[j];
      const auto& m = s.balls[z - j];
      EXPECT_NEAR(b.inner.load, m.inner.load, 1e-9 * b.inner.load) << speed << " " << j;
      EXPECT_NEAR(b.outer.load, m.outer.load, 1e-9 * b.outer.load) << speed << " " << j;
    }
    // Most loaded ball on the load line, least loaded opposite it.
    EXPECT_GT(s.balls[0].inner.load, s.balls[1].inner.load);
    EXPECT_LT(s.balls[9].inner.load, s.balls[8].inner.load);
  }
}

TEST(QuasiStatic, SpeedLowersTheOuterAndRaisesTheInnerContactAngle) {
  double previous_outer = 1e9, previous_inner = -1e9;
  for (const double speed : {0.0, 10000.0, 20000.0, 30000.0}) {
    const BearingModel model(EngineCase(18000.0, 0.0, speed), ExactContacts());
    const QuasiStaticSolution s = SolveQuasiStatic(model, RaceControl());
    const auto& b = s.balls.front();
    EXPECT_LT(b.outer.contact_angle, previous_outer) << speed;
    EXPECT_GT(b.inner.contact_angle, previous_inner) << speed;
    previous_outer = b.outer.contact_angle;
    previous_inner = b.inner.contact_angle;
    // Per-ball radial balance: normal forces + gyroscopic friction (outer control) + m r θ̇².
    for (const auto& ball : s.balls) {
      const Vec3<double> e_r(0.0, std::cos(ball.azimuth), std::sin(ball.azimuth));
      const Vec3<double> e_t(0.0, -std::sin(ball.azimuth), std::cos(ball.azimuth));
      const Vec3<double> friction =
          -(2.0 * ball.gyroscopic_moment / model.ball_diameter()) * e_t.cross(ball.outer.direction);
      const double radial =
          (ball.inner.normal_force + ball.outer.normal_force + friction).dot(e_r) +
          ball.centrifugal_force;
      EXPECT_NEAR(radial, 0.0, 1e-9 * std::max(ball.centrifugal_force, ball.outer.load)) << speed;
      if (speed > 0.0) {
        EXPECT_NEAR(ball.centrifugal_force,
                    model.ball_mass() * ball.radial_position * std::pow(ball.orbital_speed, 2),
                    1e-12 * ball.centrifugal_force);
      }
    }
  }
}

TEST(QuasiStatic, TractionSolutionConvergesOverSpeedsAndLoads) {
  struct Case {
    double axial, radial, speed;
  };
  // Pure axial, pure radial (balls leave the load zone), combined, up to 30 000 rpm, and the
  // heavy 30 kN pure radial load.
  for (const Case& k : {Case{18000, 0, 20000}, Case{0, 4500, 20000}, Case{18000, 4500, 10000},
                        Case{18000, 4500, 30000}, Case{0, 30000, 20000}}) {
    BearingCase c = EngineCase(k.axial, k.radial, k.speed);
    c.solver.traction_strips = 8;  // balances do not need the converged quadrature
    c.solver.traction_points = 2;
    const BearingModel model(c, QuasiStaticModelOptions(c));
    const QuasiStaticSolution s = SolveQuasiStatic(model);
    ASSERT_EQ(s.speed_hypothesis, SpeedHypothesis::kTraction);
    const Vec3<double> total = BallForceOnInnerRing(s) + Vec3<double>(k.axial, 0.0, k.radial);
    EXPECT_LT(total.norm(), 1e-8 * std::max(k.axial, k.radial)) << k.axial << " " << k.radial;
    // The cage turns below half the inner-ring speed (epicyclic (1 − γ)/2 ≈ 0.44).
    EXPECT_GT(s.cage_speed, 0.40 * c.operating.inner_speed);
    EXPECT_LT(s.cage_speed, 0.47 * c.operating.inner_speed);
    if (k.axial == 0.0) {
      int unloaded = 0;
      for (const auto& b : s.balls) unloaded += b.inner.load < 1.0 ? 1 : 0;
      EXPECT_GT(unloaded, 0) << "pure radial load: some balls leave the inner race";
    }
  }
}

// The pseudo-transient continuation with one Newton iteration per step (an option) reaches
// the solution of the one that solves every step to convergence, in fewer iterations; where a
// short step fails (a first short step of 1e-3 s on the engine case), it starts over with
// converged steps and gives exactly their solution.
TEST(QuasiStatic, ShortPseudoTransientStepsReachTheConvergedStepsSolution) {
  BearingCase c = EngineCase(18000, 4500, 20000);
  c.solver.traction_strips = 8;  // the paths do not need the converged quadrature (and the
  c.solver.traction_points = 2;  // test runs under the sanitizers in CI)
  const BearingModel model(c, QuasiStaticModelOptions(c));
  QuasiStaticOptions converged;
  converged.pseudo_newton_iterations = 0;
  const QuasiStaticSolution a = SolveQuasiStatic(model, converged);
  QuasiStaticOptions short_steps;
  short_steps.pseudo_newton_iterations = 1;
  const QuasiStaticSolution b = SolveQuasiStatic(model, short_steps);
  EXPECT_LT(b.total_iterations, a.total_iterations / 2) << a.total_iterations;
  EXPECT_NEAR(b.cage_speed, a.cage_speed, 1e-10 * a.cage_speed);
  for (size_t j = 0; j < a.balls.size(); ++j) {
    EXPECT_NEAR(b.balls[j].inner.load, a.balls[j].inner.load, 1e-9 * a.balls[j].inner.load) << j;
    EXPECT_NEAR(b.balls[j].orbital_speed, a.balls[j].orbital_speed, 1e-10 * a.cage_speed) << j;
  }
  QuasiStaticOptions fallback = short_steps;
  fallback.short_pseudo_time_step = 1e-3;
  const QuasiStaticSolution& d = a;
  const QuasiStaticSolution e = SolveQuasiStatic(model, fallback);
  EXPECT_GT(e.total_iterations, d.total_iterations);  // the failed short steps cost iterations
  EXPECT_EQ(e.pseudo_steps, d.pseudo_steps);
  EXPECT_EQ(e.cage_speed, d.cage_speed);
  for (size_t j = 0; j < d.balls.size(); ++j)
    EXPECT_EQ(e.balls[j].inner.load, d.balls[j].inner.load);
}

// Largest |J_ad − J_fd| relative to each row's largest entry, with Richardson-extrapolated
// central differences and steps chosen per kind of unknown (positions 1e-8 m, speeds
// 1e-3 rad/s, forces 1e-4 N).
double JacobianError(const NonlinearSystem& system, const Eigen::VectorXd& x,
                     const Eigen::VectorXd& steps) {
  Eigen::MatrixXd ad;
  system.Jacobian(x, &ad);
  const Eigen::MatrixXd fd = RichardsonJacobian(system.size(), system.size(), steps,
                                                [&](int k, double d, Eigen::VectorXd* f) {
                                                  Eigen::VectorXd xx = x;
                                                  xx(k) += d;
                                                  system.Residual(xx, f);
                                                });
  int row = 0, col = 0;
  return WorstRowRelativeError(ad, fd, &row, &col);
}

TEST(QuasiStatic, JacobianMatchesFiniteDifferences) {
  BearingCase c = EngineCase(18000.0, 4500.0, 20000.0);
  c.solver.traction_strips = 8;
  c.solver.traction_points = 2;
  const BearingModel model(c, QuasiStaticModelOptions(c));
  const QuasiStaticOptions options;
  for (const SpeedHypothesis h : {SpeedHypothesis::kOuterRaceControl, SpeedHypothesis::kTraction}) {
    Eigen::VectorXd x;
    const auto system = MakeQuasiStaticSystem(model, options, h, 1.0, &x);
    const int per_ball = h == SpeedHypothesis::kTraction ? 6 : 2;
    Eigen::VectorXd steps = Eigen::VectorXd::Constant(x.size(), 1e-8);
    if (per_ball == 6) {
      for (int j = 0; j < model.ball_count(); ++j) {
        steps.segment<3>(3 + 6 * j + 2).setConstant(1e-3);
        steps(3 + 6 * j + 5) = 1e-4;
      }
      steps(x.size() - 1) = 1e-3;
    }
    EXPECT_LT(JacobianError(*system, x, steps), 1e-6) << static_cast<int>(h);
  }
}

// The thermal Eyring law (lubrication/thermal_eyring.h) through the same kernel: the traction
// solution balances the load, the cage runs in the epicyclic band, the Jacobian (analytic
// partials through the thermal root) matches finite differences as for the code-3 law, and the
// cage speed differs from the code-3 candidate's (the law is used, not ignored).
TEST(QuasiStatic, ThermalEyringLubricantSolvesWithAnExactJacobian) {
  BearingCase c = EngineCase(18000.0, 4500.0, 20000.0);
  c.solver.traction_strips = 8;
  c.solver.traction_points = 2;
  const double code3_cage_speed =
      SolveQuasiStatic(BearingModel(c, QuasiStaticModelOptions(c))).cage_speed;
  c.lubricant.traction_model = TractionModel::kThermalEyring;
  c.lubricant.thermal_eyring = {
      .eyring_stress = 20e6,
      .limiting_shear_stress = 3e6,
      .limiting_shear_pressure_slope = 0.06,
      .temperature_coefficient = 0.004,
      .pressure_index = 0.6,
      .temperature_index = RoelandsTemperatureIndex(c.lubricant.viscosity)};
  const BearingModel model(c, QuasiStaticModelOptions(c));
  const QuasiStaticSolution s = SolveQuasiStatic(model);
  ASSERT_EQ(s.speed_hypothesis, SpeedHypothesis::kTraction);
  const Vec3<double> total = BallForceOnInnerRing(s) + Vec3<double>(18000.0, 0.0, 4500.0);
  EXPECT_LT(total.norm(), 1e-8 * 18000.0);
  EXPECT_GT(s.cage_speed, 0.40 * c.operating.inner_speed);
  EXPECT_LT(s.cage_speed, 0.47 * c.operating.inner_speed);
  EXPECT_GT(std::abs(s.cage_speed - code3_cage_speed), 1e-6 * code3_cage_speed);
  Eigen::VectorXd x;
  // Named: the system keeps a reference to its options (a temporary here was a
  // stack-use-after-scope that ASan found, scripts/sanitize-and-fuzz.sh).
  const QuasiStaticOptions options;
  const auto system = MakeQuasiStaticSystem(model, options, SpeedHypothesis::kTraction, 1.0, &x);
  Eigen::VectorXd steps = Eigen::VectorXd::Constant(x.size(), 1e-8);
  for (int j = 0; j < model.ball_count(); ++j) {
    steps.segment<3>(3 + 6 * j + 2).setConstant(1e-3);
    steps(3 + 6 * j + 5) = 1e-4;
  }
  steps(x.size() - 1) = 1e-3;
  EXPECT_LT(JacobianError(*system, x, steps), 1e-6);
}

// The seed's Appendix A values at t = 0 (docs/physics.md §15.2) against ours, with the case's own
// (converged) traction quadrature. Tolerances: the seed's traction law is not published
// (docs/physics.md §5.2: rebdyn's code-3 law is a candidate), so speeds, angles and losses that
// depend on traction are compared at a few per cent; geometric/elastic results tighter.
// Values we do not reproduce are asserted at our measured value (known deviations), with
// the reason, so that a change is noticed.
class SeedAppendixA : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const BearingCase c = ReadCaseFile(kCase);
    analysis_ = new QuasiStaticAnalysis(AnalyzeQuasiStatic(c, QuasiStaticOptions{}));
  }
  static void TearDownTestSuite() { delete analysis_; }
  static QuasiStaticAnalysis* analysis_;
};
QuasiStaticAnalysis* SeedAppendixA::analysis_ = nullptr;

TEST_F(SeedAppendixA, CageSpeed) {
  // Seed 8841 rpm; ours 8985 rpm (+1.6 %): traction-balance speed with the candidate law.
  EXPECT_NEAR(analysis_->solution.cage_speed / kRpm, 8841.0, 0.025 * 8841.0);
}

TEST_F(SeedAppendixA, OuterContactAngleOfBallOne) {
  // Seed ball 1 (on the load line): α_o = 15.99°; ours 16.1° at our operating clearance.
  EXPECT_NEAR(analysis_->solution.balls.front().outer.contact_angle / kDeg, 15.99, 0.5);
}

TEST_F(SeedAppendixA, InnerRingOperatingFitAndHoopStresses) {
  const MountedBearing& m = analysis_->mounting;
  EXPECT_NEAR(m.inner_fit, 9.767e-7,
              0.05 * 9.767e-7);  // ours 9.47e-7 (−3 %, docs/physics.md §14.4)
  EXPECT_NEAR(m.inner_ring_hoop_stress, 1.183e8, 0.01 * 1.183e8);
  // Cage hoop ∝ ω_c²: ours at 8985 rpm is (8985/8841)² = 1.033 × the seed's 3.511e7.
  EXPECT_NEAR(m.cage_hoop_stress, 3.511e7, 0.05 * 3.511e7);
}

TEST_F(SeedAppendixA, KnownDeviationOuterRingHoopStress) {
  // Seed −1.427e7 Pa; ours −6.40e6 Pa: Lamé with the 0.205 m housing (the seed's 2.05e-2 m
  // is read as a typo). The seed's value equals the thin-ring −E Δ_d/d_m (docs/physics.md §14.4).
  EXPECT_NEAR(analysis_->mounting.outer_ring_hoop_stress, -6.404e6, 0.01 * 6.404e6);
}

TEST_F(SeedAppendixA, KnownDeviationOperatingClearance) {
  // Seed 1.062e-4 m; ours 1.525e-4 m: the seed's ring-expansion model is not known (§14.4).
  EXPECT_NEAR(analysis_->mounting.operating_diametral_play, 1.52508e-4, 1e-3 * 1.52508e-4);
}

TEST_F(SeedAppendixA, KnownDeviationLife) {
  // Seed 1536 h; ours ≈ 50 h: basic Lundberg–Palmgren life without the seed's (unstated)
  // life-adjustment factors, which docs/physics.md §13.5 estimates at ≈ 40.
  const double life = analysis_->life.basic_life_hours;
  EXPECT_GT(life, 30.0);
  EXPECT_LT(life, 80.0);
}

TEST_F(SeedAppendixA, KnownDeviationNetLossAndCageChurning) {
  // Seed net loss 6182 W; ours 7757 W (+25 %): candidate traction law and drag (ball drag
  // alone is ≈ 18 × 2.6 N × 64.5 m/s = 3.0 kW). Seed cage churning 615 W; ours (lands +
  // outer-face Couette) ≈ 3.3e2 W: the seed's churning law is not stated (§9.3).
  EXPECT_NEAR(analysis_->solution.power_loss, 7757.0, 0.03 * 7757.0);
  EXPECT_NEAR(analysis_->solution.cage_power_loss, 333.0, 0.05 * 333.0);
}

// The Baomaokuan/Bearing port's MIL-L-7808 traction constants (docs/physics.md §5.2 "Which
// constants"): the file holds the port's correlations at the seed's 330 K, and on the engine case
// they give the cage speed and loss that studies/code3_constants/README.md reports (seed's
// constants: 8985.0 rpm, 7757 W).
TEST(EngineCaseCode3Constants, PortConstantsAtTheSeedTemperatureAndTheirCageSpeedAndLoss) {
  BearingCase c = ReadCaseFile(kCase);
  c.lubricant = ReadLubricantFile(std::string(REBDYN_SOURCE_DIR) +
                                  "/data/lubricants/mil_l_7808_baomaokuan.yaml");
  const Code3TractionParams& p = c.lubricant.code3;
  // Oil_properties.py: trac_vis = 0.11431 exp(0.033723 (313 − T)), trac_beta = 0.041745
  // (T/313)^0.60873.
  EXPECT_NEAR(p.traction_viscosity, 0.11431 * std::exp(0.033723 * (313.0 - 330.0)), 1e-6 * 0.0644);
  EXPECT_NEAR(p.temperature_coefficient, 0.041745 * std::pow(330.0 / 313.0, 0.60873),
              1e-6 * 0.0431);
  EXPECT_EQ(p.pressure_coefficient, 5.2214e-9);
  EXPECT_EQ(p.speed_exponent, 0.0);
  const QuasiStaticAnalysis a = AnalyzeQuasiStatic(c, QuasiStaticOptions{});
  EXPECT_NEAR(a.solution.cage_speed / kRpm, 8930.3, 0.5);
  EXPECT_NEAR(a.solution.power_loss, 8090.2, 1e-3 * 8090.2);
  EXPECT_NEAR(a.solution.contact_power_loss, 4452.9, 1e-3 * 4452.9);
}

}  // namespace
}  // namespace rebdyn

namespace rebdyn {
namespace {

// The second bearing of the benchmark matrix, a 6305-type deep-groove bearing (nominal contact
// angle 0°, ball-guided cage; data/cases/deep_groove_6305.yaml), with its case's loads and
// speed and the default traction-balance speeds: the ball forces balance the applied load, and
// the cage runs within 0.5 % of the epicyclic speed ω_i (1 − D cos α/d_m)/2 at the most loaded
// ball's contact angle (near-pure rolling at 10 000 rpm).
TEST(QuasiStatic, DeepGroove6305BalancesItsLoadAndRollsNearTheEpicyclicSpeed) {
  const BearingCase c =
      ReadCaseFile(std::string(REBDYN_SOURCE_DIR) + "/data/cases/deep_groove_6305.yaml");
  const QuasiStaticAnalysis a = AnalyzeQuasiStatic(c, QuasiStaticOptions{});
  const QuasiStaticSolution& s = a.solution;
  const Vec3<double> applied(c.operating.axial_load, 0.0, c.operating.radial_load);
  EXPECT_LT((BallForceOnInnerRing(s) + applied).norm(), 1e-3 * applied.norm());
  const QuasiStaticBall* most = &s.balls.front();
  for (const QuasiStaticBall& b : s.balls) {
    if (b.inner.load > most->inner.load) most = &b;
  }
  EXPECT_GT(most->inner.contact_angle, 0.0);  // the axial load turns the 0° contact
  const double dm = c.geometry.pitch_diameter;
  const double epicyclic =
      0.5 * c.operating.inner_speed *
      (1.0 - c.geometry.ball_diameter * std::cos(most->inner.contact_angle) / dm);
  EXPECT_NEAR(s.cage_speed, epicyclic, 5e-3 * epicyclic);
}

const std::string k6305 = std::string(REBDYN_SOURCE_DIR) + "/data/cases/deep_groove_6305.yaml";

// docs/physics.md §13.6–13.7 on the 6305 case at its 2 kN + 0.5 kN and 10 000 rpm: the ISO/TS
// 16281 life is b_m³ = 2.197 times the Lundberg–Palmgren one on the same loads, and the modified
// life chains the hand-checkable ISO numbers: ν = η(330 K)/ρ = 7.12466e-3/930 = 7.66093e-6 m²/s,
// ν1 = 6.822882e-6 m²/s, κ = 1.122828; C_0r = 11505.16 N, C_u = 522.962 N; e_C = 0.6 (the case).
TEST(QuasiStaticLife, DeepGroove6305ReferenceAndModifiedLife) {
  const BearingCase c = ReadCaseFile(k6305);
  const QuasiStaticAnalysis a = AnalyzeQuasiStatic(c, QuasiStaticOptions{});
  EXPECT_NEAR(a.reference_life.life / a.life.basic_life, 2.197, 1e-12);
  EXPECT_NEAR(a.reference_life.life_hours / a.life.basic_life_hours, 2.197, 1e-12);
  ASSERT_EQ(a.modified_life_note, "");
  const IsoModifiedLife& m = a.modified_life;
  EXPECT_NEAR(m.operating_viscosity, 7.66093e-6, 1e-6 * 7.66093e-6);
  EXPECT_NEAR(m.reference_viscosity, 6.822882e-6, 1e-6 * 6.822882e-6);
  EXPECT_NEAR(m.viscosity_ratio, 1.122828, 1e-6);
  EXPECT_NEAR(m.static_rating, 11505.16, 1e-2);
  EXPECT_NEAR(m.fatigue_load_limit, 522.962, 1e-3);
  EXPECT_NEAR(std::pow(m.dynamic_rating / m.equivalent_load, 3.0), a.reference_life.life,
              1e-9 * a.reference_life.life);
  EXPECT_DOUBLE_EQ(
      m.life_modification,
      IsoLifeModificationFactor(m.viscosity_ratio, 0.6, m.fatigue_load_limit, m.equivalent_load));
  EXPECT_NEAR(a.modified_life_hours / a.reference_life.life_hours, m.life_modification, 1e-12);
  // A lubricant without a density: no modified life, and the report says why.
  BearingCase no_density = c;
  no_density.lubricant.density.reset();
  const QuasiStaticAnalysis b = AnalyzeQuasiStatic(no_density, QuasiStaticOptions{});
  EXPECT_TRUE(std::isnan(b.modified_life_hours));
  EXPECT_NE(b.modified_life_note.find("density"), std::string::npos);
}

// ISO 281's C_r comes from Lundberg–Palmgren's ratings with Stribeck's Q_max = 5 F_r/(Z cos α),
// the textbook allowance for a normal clearance (zero clearance gives 4.37; Harris 2001, ch. 6):
// a bearing with zero clearance under a pure radial load should outlive ISO 281's (C_r/F_r)^3
// somewhat in ISO/TS 16281. The 6305 at 100 rpm (no centrifugal effect to speak of), zero
// operating play, 2 kN radial: C_r = 1.3 · 57.971 · 7^(2/3) · 11.509^1.8 = 22409 N (f_c(γ =
// 0.26457) = 58.2 + 0.45747 (57.7 − 58.2) = 57.971), (C_r/F_r)^3 = 1406.6 · 10^6 rev. Measured:
// L10r = 1594.8 · 10^6 rev, 1.134 times that.
TEST(QuasiStaticLife, ZeroClearanceRadialLoadOutlivesTheIso281CatalogueLifeALittle) {
  BearingCase c = ReadCaseFile(k6305);
  c.operating.axial_load = 0.0;
  c.operating.radial_load = 2000.0;
  c.operating.inner_speed = 100.0 * kRpm;
  c.geometry.operating_diametral_play = 0.0;
  const QuasiStaticAnalysis a = AnalyzeQuasiStatic(c, RaceControl());
  IsoRatingInput r;
  r.ball_diameter = c.geometry.ball_diameter;
  r.pitch_diameter = c.geometry.pitch_diameter;
  r.ball_count = c.geometry.ball_count;
  const double cr = IsoBasicDynamicRadialRating(r);
  EXPECT_NEAR(cr, 22409.0, 1.0);
  const double ratio = a.reference_life.life / std::pow(cr / 2000.0, 3.0);
  EXPECT_GT(ratio, 1.0);
  EXPECT_LT(ratio, 1.25);
}

TEST(QuasiStatic, NegativeOperatingPlayPreloadsEveryBall) {
  // docs/physics.md §2.2. The engine bearing at 40 000 rpm: its fits and the rings' growth leave
  // an operating play of −1.41e-5 m (a preload); it solves and balances the applied load.
  {
    const BearingCase c = EngineCase(18000.0, 4500.0, 40000.0);
    const double play = QuasiStaticModelOptions(c).diametral_play;
    EXPECT_NEAR(play, -1.41e-5, 1e-7);
    const QuasiStaticAnalysis a = AnalyzeQuasiStatic(c, QuasiStaticOptions{});
    EXPECT_EQ(a.contact_diametral_play, play);
    const Vec3<double> applied(18000.0, 0.0, 4500.0);
    EXPECT_LT((BallForceOnInnerRing(a.solution) + applied).norm(), 1e-6 * applied.norm());
    for (const QuasiStaticBall& b : a.solution.balls) EXPECT_GT(b.inner.load, 1e3);
    EXPECT_TRUE(std::isfinite(a.life.basic_life_hours)) << a.life.basic_life_hours;
  }
  // Pure radial load at low speed: with a play of +2e-5 m the balls opposite the load are free;
  // with −2e-5 m every ball is pressed in on both contacts.
  BearingCase c = EngineCase(0.0, 4500.0, 1000.0);
  int unloaded_with_play = 0;
  for (const double play : {2e-5, -2e-5}) {
    c.geometry.operating_diametral_play = play;
    const QuasiStaticSolution s = AnalyzeQuasiStatic(c, QuasiStaticOptions{}).solution;
    EXPECT_LT((BallForceOnInnerRing(s) + Vec3<double>(0.0, 0.0, 4500.0)).norm(), 1e-6 * 4500.0);
    for (const QuasiStaticBall& b : s.balls) {
      if (play > 0.0) {
        unloaded_with_play += b.inner.load < 1.0;
      } else {
        EXPECT_GT(b.inner.load, 1.0) << b.azimuth;
        EXPECT_GT(b.outer.load, 1.0) << b.azimuth;
      }
    }
  }
  EXPECT_GT(unloaded_with_play, 0);
}

TEST(QuasiStatic, PureMomentOnThe6305BalancesTheMoment) {
  // A pure tilting moment (ISO/TS 16281's pure-moment case of a 6305-type bearing): no force,
  // tilt free. Σ of the balls' moments on the inner ring equals the applied moment, the forces
  // cancel, the ring tilts, and the largest ball load is of the size of Harris' estimate.
  BearingCase c = ReadCaseFile(k6305);
  c.operating.axial_load = 0.0;
  c.operating.radial_load = 0.0;
  c.operating.moment_given = true;
  c.operating.moment = 20.0;  // [N m]
  c.operating.misalignment = 0.0;
  c.solver.load_scale = 2.0 * c.operating.moment / c.geometry.pitch_diameter;
  const QuasiStaticSolution s = AnalyzeQuasiStatic(c, QuasiStaticOptions{}).solution;
  Vec3<double> moment = Vec3<double>::Zero();
  double largest = 0.0;
  for (const auto& b : s.balls) {
    moment += b.inner.moment_on_race;
    largest = std::max(largest, b.inner.load);
  }
  EXPECT_NEAR(moment(1) + c.operating.moment, 0.0, 1e-6 * c.operating.moment);
  EXPECT_NEAR(moment(2), 0.0, 1e-6 * c.operating.moment);
  EXPECT_LT(BallForceOnInnerRing(s).norm(), 1e-6 * c.solver.load_scale);
  EXPECT_TRUE(s.ring_displacement.allFinite());
  EXPECT_GT(std::fabs(s.ring_displacement(3)) + std::fabs(s.ring_displacement(4)), 1e-6);
  // Harris' pure-moment estimate Q_max = 4M/(Z d_m sin α) brackets the largest load for any
  // angle between 10 and 40 degrees.
  const double z = c.geometry.ball_count;
  const double dm = c.geometry.pitch_diameter;
  EXPECT_GT(largest, 4.0 * c.operating.moment / (z * dm * std::sin(40.0 * kDeg)));
  EXPECT_LT(largest, 4.0 * c.operating.moment / (z * dm * std::sin(10.0 * kDeg)));
}

}  // namespace
}  // namespace rebdyn
