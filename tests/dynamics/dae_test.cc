// Tests of the IDA + KLU wrapper and of the index-1 DAE formulation of the bearing.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <numbers>
#include <utility>

#include "src/base/errors.h"
#include "src/dynamics/formulation_choice.h"
#include "src/dynamics/formulations.h"
#include "src/io/case_reader.h"
#include "src/numerics/finite_differences.h"
#include "src/numerics/ida_integrator.h"
#include "src/quasistatic/analysis.h"
#include "tests/dynamics/finite_difference_steps.h"

namespace rebdyn {
namespace {

// Robertson's chemical kinetics as an index-1 DAE (the SUNDIALS example idaRoberts_klu.c):
//   y1' = −0.04 y1 + 1e4 y2 y3,  y2' = 0.04 y1 − 1e4 y2 y3 − 3e7 y2²,  0 = y1 + y2 + y3 − 1.
class Robertson : public DaeSystem {
 public:
  int size() const override { return 3; }
  std::vector<double> DifferentialIds() const override { return {1.0, 1.0, 0.0}; }
  void Residual(double, const double* y, const double* yp, double* f) override {
    f[0] = yp[0] + 0.04 * y[0] - 1e4 * y[1] * y[2];
    f[1] = yp[1] - 0.04 * y[0] + 1e4 * y[1] * y[2] + 3e7 * y[1] * y[1];
    f[2] = y[0] + y[1] + y[2] - 1.0;
  }
  const SparsePattern& JacobianPattern() const override { return pattern_; }
  void Jacobian(double, double cj, const double* y, const double*, double* values) override {
    auto at = [&](int r, int c) -> double& { return values[pattern_.Offset(r, c)]; };
    at(0, 0) = 0.04 + cj;
    at(0, 1) = -1e4 * y[2];
    at(0, 2) = -1e4 * y[1];
    at(1, 0) = -0.04;
    at(1, 1) = 1e4 * y[2] + 6e7 * y[1] + cj;
    at(1, 2) = 1e4 * y[1];
    at(2, 0) = 1.0;
    at(2, 1) = 1.0;
    at(2, 2) = 1.0;
  }

 private:
  SparsePattern pattern_{3,
                         {{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}, {2, 0}, {2, 1}, {2, 2}}};
};

TEST(Ida, RobertsonMatchesTheSundialsReferenceValues) {
  // Reference: the printed output of the SUNDIALS example idaRoberts_klu (rtol 1e-4 there,
  // 5 digits; here rtol 1e-8, so the tolerances are those of the example's digits):
  //   t = 0.4:   y = (9.8517e-01, 3.3864e-05, 1.4794e-02)
  //   t = 4e4:   y = (3.8992e-02, 1.6221e-07, 9.6101e-01)
  Robertson r;
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = Eigen::Vector3d(1e-12, 1e-16, 1e-10);
  IntegratorState s{0.0, Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(-0.04, 0.04, 0.0)};
  IdaIntegrator ida(r, s, o);
  ida.CalcInitialConditions(1e-4, &s);
  EXPECT_NEAR(s.yp(0), -0.04, 1e-12);
  ida.Advance(0.4, &s);
  EXPECT_NEAR(s.y(0), 9.8517e-01, 1e-5);
  EXPECT_NEAR(s.y(1), 3.3864e-05, 1e-9);
  EXPECT_NEAR(s.y(2), 1.4794e-02, 1e-6);
  ida.Advance(4e4, &s);
  EXPECT_NEAR(s.y(0), 3.8992e-02, 2e-5);
  EXPECT_NEAR(s.y(1), 1.6221e-07, 1e-10);
  EXPECT_NEAR(s.y(2), 9.6101e-01, 2e-5);
  EXPECT_NEAR(s.y(0) + s.y(1) + s.y(2), 1.0, 1e-12);  // the algebraic constraint holds exactly
  EXPECT_GT(ida.Stats().jacobian_evaluations, 0);
}

// A DAE whose algebraic root ends at a fold (the cusp normal form):
//   u' = 1,  0 = g(u, z) = u + z − z³.
// From u = −1 on the lower branch (z ≈ −1.3247), the branch ends where ∂g/∂z = 1 − 3z² = 0,
// z = −1/√3, u = 2/(3√3) ≈ 0.3849; past it the only root is on the upper branch, which at u = 1
// is the real root of z³ − z − 1 = 0, the plastic number 1.324717957244746.
class FoldDae : public DaeSystem {
 public:
  explicit FoldDae(bool rejoins) : rejoins_(rejoins) {}
  int size() const override { return 2; }
  std::vector<double> DifferentialIds() const override { return {1.0, 0.0}; }
  void Residual(double, const double* y, const double* yp, double* f) override {
    f[0] = yp[0] - 1.0;
    f[1] = y[0] + y[1] - y[1] * y[1] * y[1];
  }
  const SparsePattern& JacobianPattern() const override { return pattern_; }
  void Jacobian(double, double cj, const double* y, const double*, double* values) override {
    values[pattern_.Offset(0, 0)] = cj;
    values[pattern_.Offset(0, 1)] = 0.0;
    values[pattern_.Offset(1, 0)] = 1.0;
    values[pattern_.Offset(1, 1)] = 1.0 - 3.0 * y[1] * y[1];
  }
  // The jump: u moved 1e-3 ahead, z to the one real root there (by Newton from z = 2).
  bool RejoinAlgebraic(double* t, double t_max, double* y, double* yp, std::string* note) override {
    if (!rejoins_) return false;
    const double d = std::min(1e-3, 0.5 * (t_max - *t));
    *t += d;
    y[0] += d * yp[0];
    double z = 2.0;
    for (int it = 0; it < 50; ++it) z -= (y[0] + z - z * z * z) / (1.0 - 3.0 * z * z);
    y[1] = z;
    yp[1] = 0.0;
    jumped_from_ = y[0];
    *note = "jumped";
    return true;
  }
  double jumped_from() const { return jumped_from_; }

 private:
  bool rejoins_;
  double jumped_from_{0};
  SparsePattern pattern_{2, {{0, 0}, {0, 1}, {1, 0}, {1, 1}}};
};

// IDA on `fold` from the lower root at u = −1 (z³ − z + 1 = 0: −1.324717957244746, the negated
// plastic number), advanced to t = 1.3, before the fold at t = 1 + 2/(3√3) = 1.3849; *s: there.
std::unique_ptr<IdaIntegrator> IdaBeforeTheFold(FoldDae& fold, IntegratorState* s) {
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = Eigen::Vector2d(1e-10, 1e-10);
  *s = {0.0, Eigen::Vector2d(-1.0, -1.324717957244746), Eigen::Vector2d(1.0, 0.0)};
  auto ida = std::make_unique<IdaIntegrator>(fold, *s, o);
  ida->CalcInitialConditions(0.1, s);
  ida->Advance(1.3, s);
  return ida;
}

TEST(Ida, FoldOfTheAlgebraicRootFailsWithoutARejoin) {
  FoldDae fold(false);
  IntegratorState s;
  const auto ida = IdaBeforeTheFold(fold, &s);
  EXPECT_NEAR(s.y(1) - s.y(1) * s.y(1) * s.y(1) + s.y(0), 0.0, 1e-8);
  EXPECT_LT(s.y(1), -1.0 / std::sqrt(3.0));
  try {
    ida->Advance(2.0, &s);
    ADD_FAILURE() << "IDA passed the fold without a rejoin";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("IDA_CONV_FAIL"), std::string::npos) << e.what();
  }
}

TEST(Ida, FoldOfTheAlgebraicRootRestartsOnTheOtherBranch) {
  FoldDae fold(true);
  IntegratorState s;
  const auto ida = IdaBeforeTheFold(fold, &s);
  const long steps_before_fold = ida->Stats().steps;
  EXPECT_EQ(ida->Stats().restarts, 0);
  ida->Advance(2.0, &s);
  // It jumped just past the fold, u = 2/(3√3) (within IDA's last steps before it and the 1e-3
  // step of the jump), and ends on the upper branch at the plastic number.
  EXPECT_NEAR(fold.jumped_from(), 2.0 / (3.0 * std::sqrt(3.0)), 2e-3);
  EXPECT_GT(fold.jumped_from(), 2.0 / (3.0 * std::sqrt(3.0)));
  EXPECT_NEAR(s.t, 2.0, 1e-14);
  EXPECT_NEAR(s.y(0), 1.0, 1e-8);
  EXPECT_NEAR(s.y(1), 1.324717957244746, 1e-7);
  EXPECT_NEAR(s.yp(0), 1.0, 1e-12);
  const IntegratorStats st = ida->Stats();
  EXPECT_EQ(st.restarts, 1);
  EXPECT_EQ(ida->TakeNotes(), std::vector<std::string>{"jumped (IDA_CONV_FAIL)"});
  EXPECT_TRUE(ida->TakeNotes().empty());
  // The counters span the restart (IDAReInit zeroes IDA's own).
  EXPECT_GT(st.steps, steps_before_fold);
}

const std::string kCase = std::string(REBDYN_SOURCE_DIR) + "/data/cases/engine_100mm.yaml";

struct EngineDae {
  BearingCase c;
  std::unique_ptr<BearingModel> model;
  QuasiStaticSolution qs;
  std::unique_ptr<DaeFormulation> dae;
  const BearingSystem& system() const { return dae->system(); }
  // IDA from the quasi-static start, IDACalcIC over τ ∈ [0, 1]; *state: the consistent start.
  std::unique_ptr<TimeIntegrator> Start(double rtol, IntegratorState* state) {
    IntegratorOptions o;
    o.rtol = rtol;
    o.atol = o.rtol * TypicalStateMagnitudes(system().layout());
    StartReport report;
    return dae->Start("ida", o, 1.0, qs, state, &report);
  }
};

EngineDae MakeEngineDae(double axial = 18000.0, double radial = 4500.0,
                        BallConstraint constraint = BallConstraint::kComplete) {
  EngineDae e;
  e.c = ReadCaseFile(kCase);
  e.c.operating.axial_load = axial;
  e.c.operating.radial_load = radial;
  e.c.solver.traction_strips = 8;
  e.c.solver.traction_points = 2;
  e.model = std::make_unique<BearingModel>(e.c, QuasiStaticModelOptions(e.c));
  e.qs = SolveQuasiStatic(*e.model);
  DynamicsOptions options;
  options.dae_constraint = constraint;
  e.dae = std::make_unique<DaeFormulation>(*e.model, options, e.qs);
  return e;
}

IntegratorState At(double t, const Eigen::VectorXd& y) {
  return {t, y, Eigen::VectorXd::Zero(y.size())};
}

TEST(BearingDae, ConsistentInitialValuesSatisfyTheBallEquilibrium) {
  EngineDae e = MakeEngineDae(18000.0, 4500.0, BallConstraint::kRapidreb);
  const Eigen::VectorXd y = e.system().InitialState(e.qs);
  const std::vector<double> ids = e.dae->DifferentialIds();
  const double before = e.dae->ConstraintResidual(0.0, y);
  IntegratorState s;
  e.Start(1e-6, &s);
  const double after = e.dae->ConstraintResidual(0.0, s.y);
  for (int i = 0; i < y.size(); ++i) {
    // IDA_YA_YDP_INIT keeps the differential components.
    if (ids[i] == 1.0) {
      EXPECT_EQ(s.y(i), y(i)) << e.system().layout().Name(i);
    }
  }
  // The quasi-static start includes traction and gyroscopic friction, which the RAPIDREB
  // constraint neglects: g ≠ 0 before; after IDACalcIC ‖g‖/F* is at the Newton tolerance.
  EXPECT_GT(before, 1e-5);
  EXPECT_LT(after, 1e-7);
}

// The engine case prescribes the inner ring (the seed's dynamic mode); it is held where it
// carries the applied load at the start:
// - full dynamics starts in the quasi-static state, so at the quasi-static displacement;
// - the RAPIDREB constraint drops traction from each ball's axial/radial balance: at the
//   quasi-static displacement its balls would carry 16 803 N of the 18 000 N axial load (8×2
//   quadrature; the traction it neglects, ≈ 66 N per ball), so the ring is moved until they
//   carry all of it (BalancePrescribedRing), and after IDACalcIC the reaction is the load.
TEST(BearingDae, PrescribedRingCarriesTheAppliedLoadWithAndWithoutTheConstraint) {
  EngineDae e = MakeEngineDae(18000.0, 4500.0, BallConstraint::kRapidreb);
  const OperatingConditions& op = e.c.operating;
  const BearingSystem full(*e.model, FormulationKind::kFull, DynamicsOptions{}, e.qs);
  ASSERT_EQ(full.layout().ring_size(), 0);
  EXPECT_EQ(full.prescribed_ring_position(), e.qs.ring_displacement.head<3>());
  const Eigen::VectorXd yf = full.InitialState(e.qs);
  const Vec3<double> at_qs = full.ForceOnInnerRing(0.0, yf.data());
  EXPECT_NEAR(at_qs(0), -op.axial_load, 1e-3 * op.axial_load);
  EXPECT_NEAR(at_qs(1), 0.0, 1e-3 * op.radial_load);
  EXPECT_NEAR(at_qs(2), -op.radial_load, 1e-3 * op.radial_load);

  IntegratorState s;
  e.Start(1e-6, &s);
  const Vec3<double> balanced = e.system().ForceOnInnerRing(0.0, s.y.data());
  EXPECT_NEAR(balanced(0), -op.axial_load, 1e-6 * op.axial_load);
  EXPECT_NEAR(balanced(1), 0.0, 1e-6 * op.axial_load);
  EXPECT_NEAR(balanced(2), -op.radial_load, 1e-6 * op.axial_load);
  // The ring moves by a fraction of the contact approach (≈ 20 µm), away from the load.
  const Vec3<double> shift =
      e.system().prescribed_ring_position() - e.qs.ring_displacement.head<3>();
  EXPECT_GT(shift.norm(), 0.1e-6);
  EXPECT_LT(shift.norm(), 5e-6);
  EXPECT_GT(shift(0), 0.0);
}

// The complete balance keeps what the quasi-static solution balances (traction, drag, the
// pocket force along e_θ): its residual at the quasi-static start is far below the RAPIDREB
// one, the prescribed ring stays at the quasi-static displacement (as in full dynamics), and
// after IDACalcIC the contact forces on it balance the applied load.
TEST(BearingDae, CompleteBalanceStartsAtTheQuasiStaticState) {
  EngineDae complete = MakeEngineDae();
  EngineDae rapidreb = MakeEngineDae(18000.0, 4500.0, BallConstraint::kRapidreb);
  const Eigen::VectorXd y = complete.system().InitialState(complete.qs);
  const double g_complete = complete.dae->ConstraintResidual(0.0, y);
  const double g_rapidreb = rapidreb.dae->ConstraintResidual(0.0, y);
  // Measured 1.5e-5 against 2.0e-2: what is left is the ball's weight (0.27 N = 1.5e-5 F*), which
  // the quasi-static balance leaves out.
  EXPECT_LT(g_complete, 1e-3 * g_rapidreb);
  EXPECT_EQ(complete.system().prescribed_ring_position(), complete.qs.ring_displacement.head<3>());
  IntegratorState s;
  complete.Start(1e-6, &s);
  EXPECT_LT(complete.dae->ConstraintResidual(0.0, s.y), 1e-7);
  const OperatingConditions& op = complete.c.operating;
  const Vec3<double> f = complete.system().ForceOnInnerRing(0.0, s.y.data());
  EXPECT_NEAR(f(0), -op.axial_load, 1e-3 * op.axial_load);
  EXPECT_NEAR(f(1), 0.0, 1e-3 * op.axial_load);
  EXPECT_NEAR(f(2), -op.radial_load, 1e-3 * op.axial_load);
}

// Largest eigenvalue of the constrained system at the quasi-static start of the engine bearing
// at `rpm` (8×2 quadrature), in units of 1/T*.
std::complex<double> LargestConstrainedEigenvalueAt(double rpm) {
  BearingCase c = ReadCaseFile(kCase);
  c.solver.traction_strips = 8;
  c.solver.traction_points = 2;
  c.operating.inner_speed = rpm * 2.0 * std::numbers::pi / 60.0;
  const BearingModel model(c, QuasiStaticModelOptions(c));
  return LargestConstrainedEigenvalue(model, SolveQuasiStatic(model)) * c.solver.time_scale;
}

// The constraint leaves the traction stiffness of ball spin and orbit: the slope of the traction
// curve at zero slip, η_t/(p h), grows as the film thins with the speed (h ∝ u^0.67). At the
// seed's 20 000 rpm the constrained system is not stiff (|λ| T* ≈ 4 at the start with the full
// quadrature, ≈ 3 later; explicit RK is then accuracy-limited); at 2000 rpm |λ| T* ≈ 310 on the
// negative real axis (ball spin), which forces explicit RK to ≈ 2.3e4 steps per revolution
// (studies/dae_vs_ode).
TEST(BearingDae, ConstrainedSystemIsStiffAtLowSpeedOnly) {
  const std::complex<double> fast = LargestConstrainedEigenvalueAt(20000.0);
  const std::complex<double> slow = LargestConstrainedEigenvalueAt(2000.0);
  EXPECT_LT(std::abs(fast), 10.0) << fast;
  EXPECT_GT(std::abs(slow), 100.0) << slow;
  EXPECT_GT(std::abs(slow) / std::abs(fast), 30.0);
  EXPECT_LT(slow.real(), 0.0);
  EXPECT_LT(std::abs(slow.imag()), 1e-3 * std::abs(slow)) << "traction damping is real";
}

TEST(BearingDae, JacobianMatchesFiniteDifferencesOfTheResidualIncludingCj) {
  EngineDae e = MakeEngineDae();
  DaeFormulation& dae = *e.dae;
  const int n = dae.size();
  const Eigen::VectorXd y = e.system().InitialState(e.qs);
  Eigen::VectorXd yp(n);
  e.system().Rhs(0.0, y.data(), nullptr, yp.data());
  const double cj = 37.5;  // any c_j: the Jacobian is ∂F/∂y + c_j ∂F/∂y'
  std::vector<double> values(dae.JacobianPattern().nonzeros());
  dae.Jacobian(0.2, cj, y.data(), yp.data(), values.data());
  const Eigen::MatrixXd ad(dae.JacobianPattern().ToMatrix(values.data()));
  const Eigen::MatrixXd fd = RichardsonJacobian(
      n, n, FiniteDifferenceSteps(e.system().layout()), [&](int k, double d, Eigen::VectorXd* f) {
        Eigen::VectorXd yy = y, yyp = yp;
        yy(k) += d;
        yyp(k) += cj * d;  // F(y + d e_k, y' + c_j d e_k): the directional derivative IDA uses
        dae.Residual(0.2, yy.data(), yyp.data(), f->data());
      });
  int wr = 0, wc = 0;
  const double worst = WorstRowRelativeError(ad, fd, &wr, &wc);
  EXPECT_LT(worst, 1e-6) << e.system().layout().Name(wr) << " / " << e.system().layout().Name(wc);
}

// Quarter shaft revolution from the same quasi-static start, dae (either constraint) against
// full dynamics: the cage speed and the total inner-race load. Returns their relative
// differences.
std::pair<double, double> DaeVersusFullDynamics(BallConstraint constraint) {
  EngineDae e = MakeEngineDae(18000.0, 4500.0, constraint);
  IntegratorState s;
  auto ida = e.Start(1e-6, &s);
  const double quarter =
      0.25 * 2 * std::numbers::pi / e.c.operating.inner_speed / e.system().scales().time;
  ida->Advance(quarter, &s);
  const double t = s.t;
  const Eigen::VectorXd& y = s.y;
  FullFormulation full(*e.model, DynamicsOptions{}, e.qs);
  const BearingSystem& full_system = full.system();
  IntegratorOptions o;
  o.rtol = 1e-6;
  o.atol = o.rtol * TypicalStateMagnitudes(full_system.layout());
  IntegratorState sf = At(0.0, full_system.InitialState(e.qs));
  MakeBdfIntegrator(full, sf, o)->Advance(quarter, &sf);
  const Eigen::VectorXd& yf = sf.y;
  const double w_dae = e.system().Cage(y.data() + e.system().layout().Cage()).body_rate(0);
  const double w_full = full_system.Cage(yf.data() + full_system.layout().Cage()).body_rate(0);
  double sum_dae = 0.0, sum_full = 0.0;
  for (int j = 0; j < 18; ++j) {
    sum_dae += e.system().BallDiagnostics(j, t, y.data()).inner.load;
    sum_full += full_system.BallDiagnostics(j, t, yf.data()).inner.load;
  }
  return {std::fabs(w_dae / w_full - 1.0), std::fabs(sum_dae / sum_full - 1.0)};
}

TEST(BearingDae, DaeAndFullDynamicsAgreeOnTheCageSpeed) {
  // The dae drops the balls' radial/axial vibration, which affects the cage only through small
  // traction changes. With the RAPIDREB constraint the total inner-race load differs by a
  // measured 1.1 % (cage speed 9e-5): it neglects traction in the ball's axial/radial balance
  // (seed; docs/physics.md §11.1), while at 20 000 rpm the traction that carries the gyroscopic
  // moment (2 M_g/D ≈ 1e2 N per ball) shifts the contact loads; the undamped full model also
  // keeps the balls' contact vibration (seed damping 0). The complete balance keeps every force:
  // measured 3.2e-4 on the load and 6e-7 on the cage speed.
  const auto [speed_rapidreb, load_rapidreb] = DaeVersusFullDynamics(BallConstraint::kRapidreb);
  const auto [speed_complete, load_complete] = DaeVersusFullDynamics(BallConstraint::kComplete);
  EXPECT_LT(speed_rapidreb, 2e-3);
  EXPECT_LT(load_rapidreb, 0.08);
  EXPECT_LT(speed_complete, 1e-5);
  EXPECT_LT(load_complete, 2e-3);
  EXPECT_LT(10.0 * speed_complete, speed_rapidreb);
  EXPECT_LT(10.0 * load_complete, load_rapidreb);
}

}  // namespace
}  // namespace rebdyn

namespace rebdyn {
namespace {

TEST(BearingDae, DaeAndConstrainedFormulationsAgree) {
  // The same constraint solved two ways (IDA's Newton on the whole DAE vs a nested 2×2 Newton
  // per ball inside explicit RK), half a shaft revolution at rtol 1e-6. Both must give the
  // same low-frequency motion: cage speed within 1e-4 relative, and the same ball loads
  // within 0.5 % (the residual differences are integration errors of order rtol × the
  // traction time constants).
  EngineDae e = MakeEngineDae(18000.0, 4500.0, BallConstraint::kRapidreb);
  const double half =
      0.5 * 2 * std::numbers::pi / e.c.operating.inner_speed / e.system().scales().time;
  IntegratorState s;
  e.Start(1e-6, &s)->Advance(half, &s);
  const double t = s.t;
  const Eigen::VectorXd& y = s.y;

  ConstrainedFormulation constrained(*e.model, DynamicsOptions{}, e.qs);
  const BearingSystem& con = constrained.system();
  IntegratorOptions o;
  o.rtol = 1e-6;
  o.atol = o.rtol * TypicalStateMagnitudes(con.layout());
  StartReport report;
  IntegratorState sc;
  constrained.Start("erk", o, 1.0, e.qs, &sc, &report)->Advance(half, &sc);
  const Eigen::VectorXd& yc = sc.y;
  BallPositions z = constrained.warm_start();
  con.SolveBallPositions(t, yc.data(), &z);
  const double w_dae = e.system().Cage(y.data() + e.system().layout().Cage()).body_rate(0);
  const double w_con = con.Cage(yc.data() + con.layout().Cage()).body_rate(0);
  EXPECT_NEAR(w_dae, w_con, 1e-4 * w_con);
  for (int j = 0; j < 18; j += 3) {
    const double q_dae = e.system().BallDiagnostics(j, t, y.data()).inner.load;
    const double q_con = con.BallDiagnostics(j, t, yc.data(), &z).inner.load;
    EXPECT_NEAR(q_dae, q_con, 5e-3 * q_con) << j;
  }
}

}  // namespace
}  // namespace rebdyn

namespace rebdyn {
namespace {

TEST(BearingDae, IntegratesWhenBallsLeaveTheLoadZone) {
  // 30 kN pure radial load on the engine bearing: the balls opposite the load lose the inner
  // contact. The smooth contact onset (softplus, 10 nm) and the 1e-6 regularisation
  // stiffness keep ∂g/∂z nonsingular (index 1); IDA must integrate through the unloading.
  EngineDae e = MakeEngineDae(0.0, 30000.0);
  const BearingSystem& system = e.system();
  IntegratorState s;
  auto ida = e.Start(1e-5, &s);
  const double quarter =
      0.25 * 2 * std::numbers::pi / e.c.operating.inner_speed / system.scales().time;
  ASSERT_NO_THROW(ida->Advance(quarter, &s));
  const double t = s.t;
  const Eigen::VectorXd& y = s.y;
  int unloaded = 0;
  for (int j = 0; j < 18; ++j) {
    const auto d = system.BallDiagnostics(j, t, y.data());
    unloaded += d.inner.load < 1.0 ? 1 : 0;
    // Every ball stays in equilibrium on the outer race (centrifugal force).
    EXPECT_GT(d.outer.load, 100.0) << j;
  }
  EXPECT_GT(unloaded, 2);
}

}  // namespace
}  // namespace rebdyn

namespace rebdyn {
namespace {

// --formulation auto on the benchmark matrix (docs: src/dynamics/formulation_choice.h): the
// seed's combined load at 20 000 rpm is not stiff (≈ 30 explicit steps per revolution) and
// every ball is loaded → full BDF; at 2000 rpm it is stiff (> 1e4 steps); under 30 kN pure
// radial balls leave the load zone; under pure thrust every ball carries the same load → dae.
FormulationChoice ChoiceFor(double axial, double radial, double rpm) {
  BearingCase c = ReadCaseFile(kCase);
  c.operating.axial_load = axial;
  c.operating.radial_load = radial;
  c.operating.inner_speed = rpm * 2.0 * std::numbers::pi / 60.0;
  c.solver.traction_strips = 8;
  c.solver.traction_points = 2;
  const BearingModel model(c, QuasiStaticModelOptions(c));
  return ChooseFormulation(model, SolveQuasiStatic(model));
}

TEST(FormulationChoice, FollowsTheStiffnessAndTheLoadZone) {
  const FormulationChoice seed = ChoiceFor(18000, 4500, 20000);
  EXPECT_EQ(seed.formulation, "full");
  EXPECT_EQ(seed.integrator, "bdf");
  EXPECT_LT(seed.explicit_steps_per_rev, kStiffStepsPerRevolution);
  EXPECT_GT(seed.load_zone_ratio, 0.01);
  const FormulationChoice slow = ChoiceFor(18000, 4500, 2000);
  EXPECT_EQ(slow.formulation, "dae");
  EXPECT_GT(slow.explicit_steps_per_rev, 1e4);
  const FormulationChoice radial = ChoiceFor(0, 30000, 20000);
  EXPECT_EQ(radial.formulation, "dae");
  EXPECT_LT(radial.load_zone_ratio, 0.01);
  const FormulationChoice thrust = ChoiceFor(18000, 0, 20000);
  EXPECT_EQ(thrust.formulation, "dae");
  EXPECT_GT(thrust.load_zone_ratio, 0.99);
  EXPECT_NE(thrust.reason.find("pure thrust"), std::string::npos) << thrust.reason;
}

}  // namespace
}  // namespace rebdyn

namespace rebdyn {
namespace {

TEST(BearingDae, BallAlgebraicBlockIsTheJacobiansBallBlock) {
  EngineDae e = MakeEngineDae();
  IntegratorState s;
  e.Start(1e-6, &s);
  const BearingSystem& system = e.system();
  const StateLayout& l = system.layout();
  for (int j = 0; j < l.balls(); ++j) {  // off the equilibrium, so that g is not ≈ 0
    s.y(l.Ball(j) + l.Axial()) += 1e-3 * std::sin(j);
    s.y(l.Ball(j) + l.Radial()) += 1e-3 * std::cos(j);
  }
  std::vector<double> values(system.jacobian_pattern().nonzeros());
  system.Jacobian(s.t, s.y.data(), values.data());
  const Eigen::MatrixXd jac(system.jacobian_pattern().ToMatrix(values.data()));
  Eigen::VectorXd f(l.size());
  system.Rhs(s.t, s.y.data(), nullptr, f.data());
  for (int j = 0; j < l.balls(); ++j) {
    Eigen::Vector2d g;
    Eigen::Matrix2d block;
    system.BallAlgebraicBlock(j, s.t, s.y.data(), &g, &block);
    const int x = l.Ball(j) + l.Axial(), r = l.Ball(j) + l.Radial();
    EXPECT_GT(std::fabs(f(x)) + std::fabs(f(r)), 1e-3);
    EXPECT_NEAR(g(0), f(x), 1e-12 * std::fabs(f(x)));
    EXPECT_NEAR(g(1), f(r), 1e-12 * std::fabs(f(r)));
    const Eigen::Matrix2d expected{{jac(x, x), jac(x, r)}, {jac(r, x), jac(r, r)}};
    EXPECT_LT((block - expected).norm(), 1e-12 * expected.norm()) << "ball " << j + 1;
  }
}

TEST(BearingDae, RestartsOnAnotherBranchWhereABallsEquilibriumEnds) {
  // The 6305 deep-groove case: at t = 312.7 T* (about 7 shaft revolutions) ball 6, leaving the
  // load zone at 50 N against its pocket, reaches a fold of its complete balance (the smallest
  // singular value of its 2×2 block falls from 1.8 to 0.2 within 1.3 T*) and IDA failed there
  // with h → 1e-9. Now it jumps: the run continues, each restart is counted and logged, and at
  // the end every ball is on a root of its balance whose 2×2 block is stable (both eigenvalues
  // with negative real part: the branch a relaxing ball stays on).
  const BearingCase c =
      ReadCaseFile(std::string(REBDYN_SOURCE_DIR) + "/data/cases/deep_groove_6305.yaml");
  // The trajectory to the fold is chaotic (the pocket impacts): it is pinned by its start, the
  // quasi-static solution with short pseudo-transient steps (from which ball 6 reaches the fold;
  // from the default path's start, equal to 1e-10, it does not within 330 T*).
  const BearingModel model(c, QuasiStaticModelOptions(c));
  QuasiStaticOptions start;
  start.pseudo_newton_iterations = 1;
  const QuasiStaticSolution qs = SolveQuasiStatic(model, start);
  DaeFormulation dae(model, DynamicsOptions{}, qs);
  IntegratorOptions o;
  o.rtol = c.solver.rtol;
  o.atol = o.rtol * TypicalStateMagnitudes(dae.layout());
  IntegratorState s;
  StartReport report;
  auto ida = dae.Start("ida", o, c.solver.output_interval, qs, &s, &report);
  double t = 0.0;
  while (t < 330.0) {
    t += c.solver.output_interval;
    ida->Advance(t, &s);
  }
  EXPECT_NEAR(s.t, t, 1e-12 * t);
  const IntegratorStats st = ida->Stats();
  EXPECT_GE(st.restarts, 1);
  const std::vector<std::string> notes = ida->TakeNotes();
  ASSERT_EQ(static_cast<long>(notes.size()), st.restarts);
  EXPECT_NE(notes.front().find("ball 6"), std::string::npos) << notes.front();
  EXPECT_NE(notes.front().find("fold"), std::string::npos) << notes.front();
  EXPECT_LT(dae.ConstraintResidual(s.t, s.y), 1e-6);
  for (int j = 0; j < dae.layout().balls(); ++j) {
    Eigen::Vector2d g;
    Eigen::Matrix2d block;
    dae.system().BallAlgebraicBlock(j, s.t, s.y.data(), &g, &block);
    EXPECT_LT(block.trace(), 0.0) << "ball " << j + 1;
    EXPECT_GT(block.determinant(), 0.0) << "ball " << j + 1;
  }
}

}  // namespace
}  // namespace rebdyn
