// Tests of the dynamic bearing model (full formulation): exact Jacobian, energy conservation,
// steady state against the quasi-static solution, rolling kinematics, integrator agreement.
#include "src/dynamics/bearing_system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "src/dynamics/formulations.h"
#include "src/io/case_reader.h"
#include "src/numerics/finite_differences.h"
#include "src/quasistatic/analysis.h"
#include "tests/dynamics/finite_difference_steps.h"

namespace rebdyn {
namespace {

constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;
const std::string kCase = std::string(REBDYN_SOURCE_DIR) + "/data/cases/engine_100mm.yaml";

struct BearingSetup {
  BearingCase c;
  std::unique_ptr<BearingModel> model;
  QuasiStaticSolution qs;
};

// A housing support for a free outer ring: 200 N/µm radial and axial (ω_n ≈ 9.3e3 rad/s on the
// 2.329 kg ring, below the ball/race contact frequencies), 2e6 N m/rad in tilt.
RingSupport Housing(double damping_ratio) { return {2e8, 2e8, 2e6, damping_ratio}; }

// The engine bearing (optionally modified), its model and quasi-static solution; the case's
// inner ring is prescribed (the seed's dynamic mode) and its outer ring fixed.
BearingSetup Make(double axial, double radial, double speed_rpm, ModelOptions mo,
                  QuasiStaticOptions qo = {}, RingMotion ring = RingMotion::kPrescribed,
                  OuterRingMotion outer = OuterRingMotion::kFixed, double support_damping = 0.1) {
  BearingSetup s;
  s.c = ReadCaseFile(kCase);
  s.c.operating.inner_ring_motion = ring;
  s.c.operating.outer_ring_motion = outer;
  s.c.operating.outer_ring_support = Housing(support_damping);
  s.c.operating.axial_load = axial;
  s.c.operating.radial_load = radial;
  s.c.operating.inner_speed = speed_rpm * kRpm;
  mo.diametral_play = QuasiStaticModelOptions(s.c).diametral_play;
  s.model = std::make_unique<BearingModel>(s.c, mo);
  s.qs = SolveQuasiStatic(*s.model, qo);
  return s;
}

IntegratorState At(double t, const Eigen::VectorXd& y) {
  return {t, y, Eigen::VectorXd::Zero(y.size())};
}

ModelOptions Coarse() {
  ModelOptions mo;
  mo.traction_strips = 8;
  mo.traction_points = 2;
  return mo;
}

struct Rings {
  RingMotion inner;
  OuterRingMotion outer;
};

class BearingSystemRing : public ::testing::TestWithParam<Rings> {};

TEST_P(BearingSystemRing, JacobianMatchesFiniteDifferences) {
  const BearingSetup s =
      Make(18000, 4500, 20000, Coarse(), {}, GetParam().inner, GetParam().outer);
  const BearingSystem sys(*s.model, FormulationKind::kFull, DynamicsOptions{}, s.qs);
  ASSERT_EQ(sys.layout().ring_size(), GetParam().inner == RingMotion::kFree ? 6 : 0);
  ASSERT_EQ(sys.layout().outer_ring_size(), GetParam().outer == OuterRingMotion::kFree ? 10 : 0);
  const Eigen::VectorXd y = sys.InitialState(s.qs);
  const int n = sys.layout().size();
  std::vector<double> values(sys.jacobian_pattern().nonzeros());
  sys.Jacobian(0.3, y.data(), values.data());
  const Eigen::SparseMatrix<double> jac = sys.jacobian_pattern().ToMatrix(values.data());
  const Eigen::MatrixXd ad = Eigen::MatrixXd(jac);
  const Eigen::MatrixXd fd = RichardsonJacobian(n, n, FiniteDifferenceSteps(sys.layout()),
                                                [&](int k, double d, Eigen::VectorXd* f) {
                                                  Eigen::VectorXd yy = y;
                                                  yy(k) += d;
                                                  sys.Rhs(0.3, yy.data(), nullptr, f->data());
                                                });
  int wr = 0, wc = 0;
  const double worst = WorstRowRelativeError(ad, fd, &wr, &wc);
  EXPECT_LT(worst, 1e-6) << sys.layout().Name(wr) << " / " << sys.layout().Name(wc);
  // Every structural nonzero of the finite differences lies inside the pattern.
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < n; ++r) {
      if (std::fabs(fd(r, c)) > 1e-9 * std::max(1.0, fd.row(r).cwiseAbs().maxCoeff())) {
        EXPECT_GE(sys.jacobian_pattern().Offset(r, c), 0)
            << sys.layout().Name(r) << " / " << sys.layout().Name(c);
      }
    }
  }
}

// Mechanical energy of a conservative bearing (no traction, drag, damping or cage contact;
// Hertz constants frozen so that the contact force derives from a potential).
double Energy(const BearingSystem& sys, double tau, const Eigen::VectorXd& y) {
  const BearingModel& m = sys.model();
  const BearingCase& in = m.input();
  const StateLayout& l = sys.layout();
  const Vec3<double> g(in.operating.gravity[0], in.operating.gravity[1], in.operating.gravity[2]);
  double e = 0.0;
  for (int j = 0; j < l.balls(); ++j) {
    const BallState<double> b = sys.Ball(j, y.data() + l.Ball(j), tau);
    const double v2 = b.axial_rate * b.axial_rate + b.radial_rate * b.radial_rate +
                      std::pow(b.radial * b.orbit_rate, 2);
    e += 0.5 * m.ball_mass() * v2 + 0.5 * m.ball_inertia() * b.spin.squaredNorm();
    const Vec3<double> p(b.axial, b.radial * std::cos(b.orbit_angle),
                         b.radial * std::sin(b.orbit_angle));
    e -= m.ball_mass() * g.dot(p);
    const BallDynamics<double> d = sys.BallDiagnostics(j, tau, y.data());
    for (const auto* c : {&d.inner, &d.outer}) {
      const bool inner = c == &d.inner;
      const auto& race = inner ? m.inner_contact() : m.outer_contact();
      const double k_eps = m.ball_race().options.regularization_ratio *
                           race.frozen_hertz->load_deflection_constant *
                           std::sqrt(m.ball_race().options.regularization_approach);
      e += 0.4 * c->load * std::max(c->approach, 0.0) + 0.5 * k_eps * c->approach * c->approach;
    }
  }
  const CageState<double> cage = sys.Cage(y.data() + l.Cage());
  const RigidBodyInertia& cb = in.cage_body;
  const Vec3<double>& w = cage.body_rate;
  e += 0.5 * cb.mass * cage.velocity.squaredNorm() - cb.mass * g.dot(cage.position) +
       0.5 * (cb.axial_inertia * w(0) * w(0) + cb.transverse_inertia * (w(1) * w(1) + w(2) * w(2)));
  const RingState<double> ring = sys.Ring(y.data() + l.Ring());
  const Vec3<double> applied(in.operating.axial_load, 0.0, in.operating.radial_load);
  e += 0.5 * in.inner_race.mass * ring.velocity.squaredNorm() -
       (in.inner_race.mass * g + applied).dot(ring.position);
  // A free outer ring: kinetic energy, its weight and the housing springs.
  const RingState<double> outer = sys.OuterRing(y.data() + l.OuterRing());
  const RigidBodyInertia& ob = in.outer_race;
  const RingSupport& k = in.operating.outer_ring_support;
  e += 0.5 * ob.mass * outer.velocity.squaredNorm() +
       0.5 * ob.transverse_inertia * outer.tilt_rate.squaredNorm() - ob.mass * g.dot(outer.position) +
       0.5 * k.axial_stiffness * outer.position(0) * outer.position(0) +
       0.5 * k.radial_stiffness * outer.position.tail<2>().squaredNorm() +
       0.5 * k.tilt_stiffness * outer.tilt.squaredNorm();
  return e;
}

TEST_P(BearingSystemRing, EnergyIsConservedWithoutDissipation) {
  ModelOptions mo = Coarse();
  mo.ball_race.traction = false;
  mo.ball_race.contact_smoothing_length = 0.0;
  mo.freeze_hertz_constants = true;
  QuasiStaticOptions qo;
  qo.speed_hypothesis = SpeedHypothesis::kOuterRaceControl;
  BearingSetup s = Make(18000, 4500, 20000, mo, qo, GetParam().inner, GetParam().outer, 0.0);
  DynamicsOptions dop;
  dop.ball_drag = false;
  dop.cage_interactions = false;
  FullFormulation full(*s.model, dop, s.qs);
  const BearingSystem& sys = full.system();
  Eigen::VectorXd y = sys.InitialState(s.qs);
  // Kick the balls so that they vibrate against the races (contact periods ≈ 1e-4 s).
  for (int j = 0; j < sys.layout().balls(); ++j) y(sys.layout().Ball(j) + sys.layout().AxialRate()) = 1e-3;
  // A free outer ring rocks and shakes on its support and the balls (tilt ≈ 1e-5 rad).
  if (sys.layout().free_outer_ring()) {
    const int o = sys.layout().OuterRing();
    y(o + RingSlice::kTiltRate) = 0.2 * sys.scales().time;
    y(o + RingSlice::kTiltRate + 1) = -0.1 * sys.scales().time;
    y(o + RingSlice::kVelocity + 1) = 1e-3 / sys.scales().velocity;
  }
  IntegratorOptions io;
  io.rtol = 1e-10;
  io.atol = 1e-10 * TypicalStateMagnitudes(sys.layout());
  IntegratorState state = At(0.0, y);
  auto erk = MakeErkIntegrator(full, state, io);
  const double e0 = Energy(sys, 0.0, y);
  // Energy stored in the contacts: the scale of what is exchanged.
  double potential = 0.0;
  for (int j = 0; j < sys.layout().balls(); ++j) {
    const auto d = sys.BallDiagnostics(j, 0.0, y.data());
    potential += 0.4 * (d.inner.load * d.inner.approach + d.outer.load * d.outer.approach);
  }
  double worst = 0.0;
  for (int k = 1; k <= 40; ++k) {  // 40 × 1 τ ≈ 4.9 ms ≈ 40 contact periods
    erk->Advance(k * 1.0, &state);
    worst = std::max(worst, std::fabs(Energy(sys, state.t, state.y) - e0));
  }
  EXPECT_LT(worst, 1e-5 * potential) << "E0 = " << e0 << " J, contact energy " << potential;
}

INSTANTIATE_TEST_SUITE_P(
    Rings, BearingSystemRing,
    ::testing::Values(Rings{RingMotion::kFree, OuterRingMotion::kFixed},
                      Rings{RingMotion::kPrescribed, OuterRingMotion::kFixed},
                      Rings{RingMotion::kFree, OuterRingMotion::kFree},
                      Rings{RingMotion::kPrescribed, OuterRingMotion::kFree}),
    [](const auto& info) {
      return std::string(info.param.inner == RingMotion::kFree ? "Free" : "Prescribed") +
             (info.param.outer == OuterRingMotion::kFree ? "InnerFreeOuter" : "InnerFixedOuter");
    });

// A free outer ring starts where its housing support carries the applied load, p = K⁻¹F, with
// every body translated by p: the contact forces are those of the fixed-outer start, so the inner
// ring's and the cage's accelerations are the same to round-off, and the momentum rates of all
// bodies sum to the external forces, here zero (the support cancels the load).
TEST(BearingSystem, FreeOuterRingStartsWhereItsSupportCarriesTheLoad) {
  const double axial = 18000, radial = 4500;
  const BearingSetup fixed_setup = Make(axial, radial, 20000, Coarse(), {}, RingMotion::kFree);
  const BearingSetup free_setup = Make(axial, radial, 20000, Coarse(), {}, RingMotion::kFree,
                                       OuterRingMotion::kFree);
  DynamicsOptions dop;
  dop.gravity = false;
  dop.ball_drag = false;
  const BearingSystem fixed(*fixed_setup.model, FormulationKind::kFull, dop, fixed_setup.qs);
  const BearingSystem free(*free_setup.model, FormulationKind::kFull, dop, free_setup.qs);
  const RingSupport k = Housing(0.1);
  EXPECT_DOUBLE_EQ(free.outer_ring_start()(0), axial / k.axial_stiffness);
  EXPECT_EQ(free.outer_ring_start()(1), 0.0);
  EXPECT_DOUBLE_EQ(free.outer_ring_start()(2), radial / k.radial_stiffness);
  const Eigen::VectorXd ya = fixed.InitialState(fixed_setup.qs);
  const Eigen::VectorXd yb = free.InitialState(free_setup.qs);
  Eigen::VectorXd fa(ya.size()), fb(yb.size());
  fixed.Rhs(0.0, ya.data(), nullptr, fa.data());
  free.Rhs(0.0, yb.data(), nullptr, fb.data());
  const StateLayout& la = fixed.layout();
  const StateLayout& lb = free.layout();
  const Scales& sc = free.scales();
  // Every body moved by p: the cage, the inner ring, the outer ring.
  const Vec3<double> p = free.outer_ring_start();
  EXPECT_NEAR((free.Cage(yb.data() + lb.Cage()).position - p).norm(), 0.0, 1e-18);
  EXPECT_NEAR((free.Ring(yb.data() + lb.Ring()).position -
               fixed.Ring(ya.data() + la.Ring()).position - p)
                  .norm(),
              0.0, 1e-18);
  // Accelerations [m/s²] of the inner ring and the cage, physical.
  const double to_acceleration = sc.velocity / sc.time;
  const double ring_scale = (axial + radial) / free_setup.c.inner_race.mass;
  for (int k3 = 0; k3 < 3; ++k3) {
    const double a = fa(la.Ring() + RingSlice::kVelocity + k3) * to_acceleration;
    const double b = fb(lb.Ring() + RingSlice::kVelocity + k3) * to_acceleration;
    EXPECT_NEAR(a, b, 1e-7 * ring_scale) << "inner ring " << k3;
    const double ca = fa(la.Cage() + CageSlice::kVelocity + k3) * to_acceleration;
    const double cb = fb(lb.Cage() + CageSlice::kVelocity + k3) * to_acceleration;
    EXPECT_NEAR(ca, cb, 1e-6 * std::max(1.0, std::fabs(ca))) << "cage " << k3;
  }
  // Momentum: with p = K⁻¹F the support cancels the applied load, so the bodies' momentum rates
  // sum to zero (no drag, no gravity: every other force is internal). The balls' net force at
  // the quasi-static start (tangential, 20–34 N a ball) is what the outer ring feels.
  const double m_o = free_setup.c.outer_race.mass;
  Vec3<double> momentum_rate = Vec3<double>::Zero(), balls = Vec3<double>::Zero();
  for (int j = 0; j < lb.balls(); ++j) {
    const BallDynamics<double> d = free.BallDiagnostics(j, 0.0, yb.data());
    const BallState<double> b = free.Ball(j, yb.data() + lb.Ball(j), 0.0);
    const double c = std::cos(b.orbit_angle), sn = std::sin(b.orbit_angle);
    balls += d.force(0) * Vec3<double>::UnitX() + d.force(1) * Vec3<double>(0.0, c, sn) +
             d.force(2) * Vec3<double>(0.0, -sn, c);
  }
  for (int k3 = 0; k3 < 3; ++k3) {
    momentum_rate(k3) =
        balls(k3) +
        (m_o * fb(lb.OuterRing() + RingSlice::kVelocity + k3) +
         free_setup.c.inner_race.mass * fb(lb.Ring() + RingSlice::kVelocity + k3) +
         free_setup.c.cage_body.mass * fb(lb.Cage() + CageSlice::kVelocity + k3)) *
            to_acceleration;
  }
  EXPECT_LT(momentum_rate.norm(), 1e-9 * (axial + radial)) << momentum_rate.transpose();
  EXPECT_GT(balls.norm(), 1.0);  // the check is not empty
  // Its positions do not move at the start (at rest), its tilts neither.
  for (int k3 = 0; k3 < 3; ++k3) EXPECT_EQ(fb(lb.OuterRing() + RingSlice::kPosition + k3), 0.0);
}

// The cage's external force F at a point p fixed in I: the cage's rates differ from those without
// it by exactly F/m_c and R^T((p − r_c) × F)/I (every other term is the same), and the Jacobian of
// that difference is its finite differences (the arm moves with the cage centre, the body-frame
// moment with its attitude).
TEST(BearingSystem, CageExternalForceIsAppliedAtItsPointWithItsMoment) {
  const BearingSetup s = Make(18000, 4500, 20000, Coarse());
  BearingCase loaded = s.c;
  loaded.operating.cage_external_force = {10.0, 20.0, -30.0};  // N
  loaded.operating.cage_force_position = {0.01365, 0.02, -0.01};  // m
  ModelOptions mo = Coarse();
  mo.diametral_play = QuasiStaticModelOptions(s.c).diametral_play;
  const BearingModel with_force(loaded, mo);
  const BearingSystem a(*s.model, FormulationKind::kFull, DynamicsOptions{}, s.qs);
  const BearingSystem b(with_force, FormulationKind::kFull, DynamicsOptions{}, s.qs);
  const StateLayout& l = a.layout();
  Eigen::VectorXd y = a.InitialState(s.qs);
  const int cage = l.Cage();
  y(cage + CageSlice::kPosition + 1) += 0.02;  // scaled: 0.19 mm
  y(cage + CageSlice::kPosition + 2) -= 0.01;
  y(cage + CageSlice::kQuaternion + 2) += 0.05;  // tilted attitude
  const int n = l.size();
  auto difference = [&](const Eigen::VectorXd& yy, Eigen::VectorXd* d) {
    Eigen::VectorXd fa(n), fb(n);
    a.Rhs(0.3, yy.data(), nullptr, fa.data());
    b.Rhs(0.3, yy.data(), nullptr, fb.data());
    *d = fb - fa;
  };
  Eigen::VectorXd d(n);
  difference(y, &d);
  const CageState<double> c = a.Cage(y.data() + cage);
  const Vec3<double> f(10.0, 20.0, -30.0), p(0.01365, 0.02, -0.01);
  const Vec3<double> m_body = c.Rotation().transpose() * (p - c.position).cross(f);
  const RigidBodyInertia& cb = s.c.cage_body;
  const Scales& sc = a.scales();
  // To round-off of the rows' other terms (the difference cancels them).
  Eigen::VectorXd fa(n);
  a.Rhs(0.3, y.data(), nullptr, fa.data());
  auto tolerance = [&](int r) { return 1e-13 * std::fabs(fa(r)) + 1e-15 * std::fabs(d(r)); };
  for (int k = 0; k < 3; ++k) {
    const int v = cage + CageSlice::kVelocity + k, w = cage + CageSlice::kBodyRate + k;
    EXPECT_NEAR(d(v), sc.time * f(k) / (sc.velocity * cb.mass), tolerance(v)) << k;
    const double inertia = k == 0 ? cb.axial_inertia : cb.transverse_inertia;
    EXPECT_NEAR(d(w), sc.time * sc.time * m_body(k) / inertia, tolerance(w)) << k;
  }
  for (int r = 0; r < n; ++r) {
    const bool cage_rate = r == cage + CageSlice::kVelocity || r == cage + CageSlice::kVelocity + 1 ||
                           r == cage + CageSlice::kVelocity + 2 || r >= cage + CageSlice::kBodyRate;
    if (r < cage || r >= cage + CageSlice::kSize || !cage_rate) {
      EXPECT_EQ(d(r), 0.0) << l.Name(r);
    }
  }
  EXPECT_NE(m_body(0), 0.0);
  // Jacobian of the difference against central differences.
  std::vector<double> va(a.jacobian_pattern().nonzeros()), vb(b.jacobian_pattern().nonzeros());
  a.Jacobian(0.3, y.data(), va.data());
  b.Jacobian(0.3, y.data(), vb.data());
  const Eigen::MatrixXd jd = Eigen::MatrixXd(b.jacobian_pattern().ToMatrix(vb.data())) -
                             Eigen::MatrixXd(a.jacobian_pattern().ToMatrix(va.data()));
  for (int col = cage; col < cage + CageSlice::kSize; ++col) {
    const double h = 1e-5;
    Eigen::VectorXd yp = y, ym = y, dp(n), dm(n);
    yp(col) += h;
    ym(col) -= h;
    difference(yp, &dp);
    difference(ym, &dm);
    const Eigen::VectorXd fd = (dp - dm) / (2 * h);
    for (int r = cage; r < cage + CageSlice::kSize; ++r) {
      EXPECT_NEAR(jd(r, col), fd(r), 1e-7 * std::max(1.0, fd.cwiseAbs().maxCoeff()))
          << l.Name(r) << " / " << l.Name(col);
    }
  }
}

// A rotating (unbalance) load F_u on a free inner ring: its rates differ from those without it by
// exactly F_u (0, cos ψ, sin ψ)/m_IR, ψ = ψ_0 + ω_IR t, at any time; the Jacobian does not change
// (the load depends on time only).
TEST(BearingSystem, UnbalanceLoadTurnsWithTheInnerRing) {
  const BearingSetup s = Make(18000, 4500, 20000, Coarse(), {}, RingMotion::kFree);
  BearingCase loaded = s.c;
  loaded.operating.unbalance_force = 500.0;                     // N
  loaded.operating.unbalance_phase = 30.0 * std::numbers::pi / 180.0;  // rad
  ModelOptions mo = Coarse();
  mo.diametral_play = QuasiStaticModelOptions(s.c).diametral_play;
  const BearingModel with_load(loaded, mo);
  const BearingSystem a(*s.model, FormulationKind::kFull, DynamicsOptions{}, s.qs);
  const BearingSystem b(with_load, FormulationKind::kFull, DynamicsOptions{}, s.qs);
  const StateLayout& l = a.layout();
  const Eigen::VectorXd y = a.InitialState(s.qs);
  const int n = l.size();
  const Scales& sc = a.scales();
  const double m = s.c.inner_race.mass;
  for (const double tau : {0.3, 7.1}) {
    Eigen::VectorXd fa(n), fb(n);
    a.Rhs(tau, y.data(), nullptr, fa.data());
    b.Rhs(tau, y.data(), nullptr, fb.data());
    const double psi = 30.0 * std::numbers::pi / 180.0 + 20000 * kRpm * tau * sc.time;
    const Vec3<double> f(0.0, 500.0 * std::cos(psi), 500.0 * std::sin(psi));
    for (int r = 0; r < n; ++r) {
      const int k = r - l.Ring() - RingSlice::kVelocity;
      const double expected = k >= 0 && k < 3 ? sc.time * f(k) / (sc.velocity * m) : 0.0;
      EXPECT_NEAR(fb(r) - fa(r), expected, 1e-13 * std::fabs(fa(r)) + 1e-15 * std::fabs(expected))
          << l.Name(r) << " at tau " << tau;
    }
    std::vector<double> va(a.jacobian_pattern().nonzeros()), vb(b.jacobian_pattern().nonzeros());
    a.Jacobian(tau, y.data(), va.data());
    b.Jacobian(tau, y.data(), vb.data());
    EXPECT_EQ(va, vb);
  }
}

// Under a schedule (a ramp of the speed and both loads over 10 ms) the system at time t is the
// system of the constant operating point of the schedule at t: the same rates and Jacobian, bit
// for bit (every kernel reads the speed and loads at the current time). With an unbalance load on
// top, the rates differ by F_u (0, cos ψ, sin ψ)/m_IR with ψ = ψ_0 + ω_0 t + α t²/2, the angle
// the ring has turned through on the ramp.
TEST(BearingSystem, ScheduleGivesTheOperatingPointAtTheTime) {
  const BearingSetup s = Make(18000, 4500, 20000, Coarse(), {}, RingMotion::kFree);
  ModelOptions mo = Coarse();
  mo.diametral_play = QuasiStaticModelOptions(s.c).diametral_play;
  const double w0 = 20000 * kRpm, w1 = 26000 * kRpm;  // [rad/s]
  BearingCase ramped = s.c;
  ramped.operating.schedule =
      OperatingSchedule({{0.0, w0, 18000.0, 4500.0}, {0.01, w1, 20000.0, 3000.0}}, 0.0);
  BearingCase unbalanced = ramped;
  unbalanced.operating.unbalance_force = 500.0;                            // N
  unbalanced.operating.unbalance_phase = 30.0 * std::numbers::pi / 180.0;  // rad
  const BearingModel ramp_model(ramped, mo), unbalance_model(unbalanced, mo);
  const BearingSystem ramp(ramp_model, FormulationKind::kFull, DynamicsOptions{}, s.qs);
  const BearingSystem unbalance(unbalance_model, FormulationKind::kFull, DynamicsOptions{}, s.qs);
  const StateLayout& l = ramp.layout();
  const int n = l.size();
  const Scales& sc = ramp.scales();
  const Eigen::VectorXd y = ramp.InitialState(s.qs);
  for (const double t : {0.004, 0.02}) {  // on the ramp, and after it
    const double tau = t / sc.time;
    const OperatingPoint op = ramp.Operating(tau);
    const double f = std::min(t / 0.01, 1.0);
    EXPECT_DOUBLE_EQ(op.inner_speed, w0 + (w1 - w0) * f);
    EXPECT_DOUBLE_EQ(op.axial_load, 18000.0 + 2000.0 * f);
    EXPECT_DOUBLE_EQ(op.radial_load, 4500.0 - 1500.0 * f);
    BearingCase fixed = s.c;
    fixed.operating.inner_speed = op.inner_speed;
    fixed.operating.axial_load = op.axial_load;
    fixed.operating.radial_load = op.radial_load;
    const BearingModel fixed_model(fixed, mo);
    const BearingSystem constant(fixed_model, FormulationKind::kFull, DynamicsOptions{}, s.qs);
    Eigen::VectorXd fr(n), fc(n), fu(n);
    ramp.Rhs(tau, y.data(), nullptr, fr.data());
    constant.Rhs(tau, y.data(), nullptr, fc.data());
    EXPECT_TRUE(fr == fc) << "t = " << t;
    std::vector<double> jr(ramp.jacobian_pattern().nonzeros()), jc(jr.size());
    ramp.Jacobian(tau, y.data(), jr.data());
    constant.Jacobian(tau, y.data(), jc.data());
    EXPECT_EQ(jr, jc) << "t = " << t;
    // The ring's angle: ω_0 t + α t²/2 on the ramp (α = (w1 − w0)/0.01 s), then at w1.
    const double alpha = (w1 - w0) / 0.01;
    const double angle =
        t <= 0.01 ? w0 * t + 0.5 * alpha * t * t : 0.5 * (w0 + w1) * 0.01 + w1 * (t - 0.01);
    EXPECT_NEAR(op.inner_angle, angle, 1e-12 * angle);
    unbalance.Rhs(tau, y.data(), nullptr, fu.data());
    const double psi = 30.0 * std::numbers::pi / 180.0 + angle;
    const Vec3<double> load(0.0, 500.0 * std::cos(psi), 500.0 * std::sin(psi));
    for (int r = 0; r < n; ++r) {
      const int k = r - l.Ring() - RingSlice::kVelocity;
      const double expected =
          k >= 0 && k < 3 ? sc.time * load(k) / (sc.velocity * s.c.inner_race.mass) : 0.0;
      EXPECT_NEAR(fu(r) - fr(r), expected, 1e-13 * std::fabs(fr(r)) + 1e-9 * std::fabs(expected))
          << l.Name(r) << " at t " << t;
    }
  }
}

TEST(BearingSystem, StartsInSteadyStateFromTheQuasiStaticSolution) {
  // Pure axial load, damping on, no cage contact: the dynamic ball loads and contact angles
  // stay within 1 % and 0.1° of the quasi-static ones over a quarter shaft revolution.
  BearingSetup s = Make(18000, 0, 20000, Coarse());
  s.c.solver.damping.ball_race = 0.05;
  ModelOptions mo = Coarse();
  mo.diametral_play = QuasiStaticModelOptions(s.c).diametral_play;
  const BearingModel damped(s.c, mo);
  DynamicsOptions dop;
  dop.cage_interactions = false;
  dop.gravity = false;
  FullFormulation full(damped, dop, s.qs);
  const BearingSystem& sys = full.system();
  IntegratorOptions io;
  io.rtol = 1e-7;
  io.atol = 1e-7 * TypicalStateMagnitudes(sys.layout());
  IntegratorState state = At(0.0, sys.InitialState(s.qs));
  auto bdf = MakeBdfIntegrator(full, state, io);
  const double quarter_rev = 0.25 * 2 * std::numbers::pi / (20000 * kRpm) / sys.scales().time;
  bdf->Advance(quarter_rev, &state);
  const double t = state.t;
  const Eigen::VectorXd& y = state.y;
  for (int j = 0; j < sys.layout().balls(); j += 3) {
    const auto d = sys.BallDiagnostics(j, t, y.data());
    const auto& q = s.qs.balls[j];
    EXPECT_NEAR(d.inner.load, q.inner.load, 0.01 * q.inner.load) << j;
    EXPECT_NEAR(d.outer.load, q.outer.load, 0.01 * q.outer.load) << j;
    EXPECT_NEAR(d.inner.contact_angle, q.inner.contact_angle, 0.1 * std::numbers::pi / 180) << j;
    EXPECT_NEAR(d.outer.contact_angle, q.outer.contact_angle, 0.1 * std::numbers::pi / 180) << j;
  }
}

TEST(BearingSystem, ExplicitAndImplicitIntegratorsAgreeOverOneRevolution) {
  // Engine bearing with every interaction (pockets, lands, drag), one shaft revolution from
  // the quasi-static start, ERK and BDF at rtol 1e-7: the cage speed agrees to 1e-4
  // relative and the cage centre to 1 µm (the cage starts to whirl in its land clearance).
  const BearingSetup s = Make(18000, 4500, 20000, Coarse());
  FullFormulation full(*s.model, DynamicsOptions{}, s.qs);
  const BearingSystem& sys = full.system();
  IntegratorOptions io;
  io.rtol = 1e-7;
  io.atol = 1e-7 * TypicalStateMagnitudes(sys.layout());
  const IntegratorState start = At(0.0, sys.InitialState(s.qs));
  const double rev = 2 * std::numbers::pi / (20000 * kRpm) / sys.scales().time;
  IntegratorState se = start, sb = start;
  MakeErkIntegrator(full, start, io)->Advance(rev, &se);
  MakeBdfIntegrator(full, start, io)->Advance(rev, &sb);
  const double t = se.t;
  const Eigen::VectorXd &ye = se.y, &yb = sb.y;
  const CageState<double> ce = sys.Cage(ye.data() + sys.layout().Cage());
  const CageState<double> cb = sys.Cage(yb.data() + sys.layout().Cage());
  EXPECT_NEAR(ce.body_rate(0), cb.body_rate(0), 1e-4 * cb.body_rate(0));
  EXPECT_LT((ce.position - cb.position).norm(), 1e-6);
  for (int j = 0; j < sys.layout().balls(); ++j) {
    const auto be = sys.Ball(j, ye.data() + sys.layout().Ball(j), t);
    const auto bb = sys.Ball(j, yb.data() + sys.layout().Ball(j), t);
    EXPECT_NEAR(be.orbit_rate, bb.orbit_rate, 1e-4 * s.qs.cage_speed) << j;
  }
}

TEST(BearingSystem, PureRollingStartKeepsTheEpicyclicOrbitalSpeed) {
  // Low speed (1000 rpm), pure axial load, no drag, gravity or cage: the contact angles are
  // equal (α_i = α_o = α) and the traction balance is near pure rolling, so every ball orbits
  // at the epicyclic speed θ̇ = ω_i (1 − D cos α/(2 r_b))/2 with r_b its centre radius
  // (pure rolling at both contact centres). Start from the race-control kinematics and check
  // after a tenth of a revolution, to 0.1 %.
  QuasiStaticOptions qo;
  qo.speed_hypothesis = SpeedHypothesis::kOuterRaceControl;
  const BearingSetup s = Make(18000, 0, 1000, Coarse(), qo);
  DynamicsOptions dop;
  dop.ball_drag = false;
  dop.gravity = false;
  dop.cage_interactions = false;
  FullFormulation full(*s.model, dop, s.qs);
  const BearingSystem& sys = full.system();
  IntegratorOptions io;
  io.rtol = 1e-7;
  io.atol = 1e-7 * TypicalStateMagnitudes(sys.layout());
  IntegratorState state = At(0.0, sys.InitialState(s.qs));
  const double tenth = 0.1 * 2 * std::numbers::pi / (1000 * kRpm) / sys.scales().time;
  MakeBdfIntegrator(full, state, io)->Advance(tenth, &state);
  const double t = state.t;
  const Eigen::VectorXd& y = state.y;
  const double wi = 1000 * kRpm;
  for (int j = 0; j < sys.layout().balls(); j += 3) {
    const auto b = sys.Ball(j, y.data() + sys.layout().Ball(j), t);
    const auto d = sys.BallDiagnostics(j, t, y.data());
    EXPECT_NEAR(d.inner.contact_angle, d.outer.contact_angle, 2e-3) << j;  // ≈ 0.1°
    const double alpha = 0.5 * (d.inner.contact_angle + d.outer.contact_angle);
    const double epicyclic =
        0.5 * wi * (1.0 - s.model->ball_diameter() * std::cos(alpha) / (2.0 * b.radial));
    EXPECT_NEAR(b.orbit_rate, epicyclic, 1e-3 * epicyclic) << j;
  }
}

}  // namespace
}  // namespace rebdyn
