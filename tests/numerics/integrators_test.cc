// One typed suite over every TimeIntegrator (ARKODE ERK, CVODE BDF + KLU, IDA + KLU; Drake's
// generic_integrator_test.h): accuracy against exact solutions, tolerance proportionality, the
// derivative each integrator reports, stiffness, and the error paths (recoverable domain errors
// stepped around, fatal ones stopping at once). An ODE y' = f(t, y) is
// given to IDA as the DAE F = y' − f(t, y) with every component differential. The fixed-step
// orders of ERK (5) and backward Euler (1) follow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "src/numerics/ida_integrator.h"
#include "src/numerics/sundials_support.h"
#include "src/numerics/time_integrator.h"

namespace rebdyn {
namespace {

// Harmonic oscillator y'' = −ω² y as a first-order system; exact y = cos ωt, y' = −ω sin ωt.
class Oscillator : public OdeSystem {
 public:
  explicit Oscillator(double omega) : omega_(omega), pattern_(2, {{0, 1}, {1, 0}}) {}
  int size() const override { return 2; }
  void Rhs(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -omega_ * omega_ * y[0];
  }
  const SparsePattern& JacobianPattern() const override { return pattern_; }
  void Jacobian(double, const double*, double* values) override {
    // Column-major on the pattern with its diagonal: (0,0) (1,0) (0,1) (1,1).
    values[pattern_.Offset(0, 0)] = 0.0;
    values[pattern_.Offset(1, 0)] = -omega_ * omega_;
    values[pattern_.Offset(0, 1)] = 1.0;
    values[pattern_.Offset(1, 1)] = 0.0;
  }
  Eigen::Vector2d Exact(double t) const {
    return {std::cos(omega_ * t), -omega_ * std::sin(omega_ * t)};
  }

 private:
  double omega_;
  SparsePattern pattern_;
};

// Stiff linear test problem y' = λ (y − cos t) − sin t, exact y = cos t (Prothero–Robinson).
class ProtheroRobinson : public OdeSystem {
 public:
  int size() const override { return 1; }
  void Rhs(double t, const double* y, double* ydot) override {
    ydot[0] = kLambda * (y[0] - std::cos(t)) - std::sin(t);
  }
  const SparsePattern& JacobianPattern() const override { return pattern_; }
  void Jacobian(double, const double*, double* values) override { values[0] = kLambda; }
  static constexpr double kLambda = -1e4;

 private:
  SparsePattern pattern_{1, {}};
};

// y' = 1 until the model refuses t > 0.5 by throwing `Error` (counted).
template <typename Error>
class Refusing : public OdeSystem {
 public:
  int size() const override { return 1; }
  void Rhs(double t, const double*, double* ydot) override {
    if (t > 0.5) {
      ++refusals;
      throw Error("model refused t > 0.5");
    }
    ydot[0] = 1.0;
  }
  const SparsePattern& JacobianPattern() const override { return pattern_; }
  void Jacobian(double, const double*, double* values) override { values[0] = 0.0; }
  int refusals{0};

 private:
  SparsePattern pattern_{1, {}};
};

// y' = −y, exact e^(−t), defined for y ≥ 0 only (like a contact approach): a trial state with
// y < 0 is a domain error, which a smaller step avoids.
class DecayDefinedForPositiveY : public OdeSystem {
 public:
  int size() const override { return 1; }
  void Rhs(double, const double* y, double* ydot) override {
    if (y[0] < 0.0) {
      ++domain_errors;
      throw std::domain_error("y = " + std::to_string(y[0]) + " < 0 is outside the model");
    }
    ydot[0] = -y[0];
  }
  const SparsePattern& JacobianPattern() const override { return pattern_; }
  void Jacobian(double, const double*, double* values) override { values[0] = -1.0; }
  int domain_errors{0};

 private:
  SparsePattern pattern_{1, {}};
};

// F = y' − f(t, y): the ODE as an index-0 DAE for IDA; ∂F/∂y + c_j ∂F/∂y' = c_j I − ∂f/∂y.
class OdeAsDae : public DaeSystem {
 public:
  explicit OdeAsDae(OdeSystem& ode) : ode_(ode) {}
  int size() const override { return ode_.size(); }
  std::vector<double> DifferentialIds() const override { return std::vector<double>(size(), 1.0); }
  void Residual(double t, const double* y, const double* yp, double* f) override {
    ode_.Rhs(t, y, f);
    for (int i = 0; i < size(); ++i) f[i] = yp[i] - f[i];
  }
  const SparsePattern& JacobianPattern() const override { return ode_.JacobianPattern(); }
  void Jacobian(double t, double cj, const double* y, const double*, double* values) override {
    ode_.Jacobian(t, y, values);
    const SparsePattern& p = ode_.JacobianPattern();
    for (long k = 0; k < p.nonzeros(); ++k) values[k] = -values[k];
    for (int i = 0; i < size(); ++i) values[p.Offset(i, i)] += cj;
  }

 private:
  OdeSystem& ode_;
};

// The integrators as the typed suite sees them: each makes its integrator for an ODE, owning
// the DAE adapter where it needs one.
struct Erk {
  // SUNDIALS 6.4 ERKStep does not retry a recoverable right-hand-side failure: it stops
  // (ARK_UNREC_RHSFUNC_ERR) with the model's message. CVODE and IDA retry with a smaller step.
  static constexpr bool kStepsAroundDomainErrors = false;
  static constexpr bool kImplicit = false;
  static constexpr const char* kFunction = "ERKStepEvolve";
  std::unique_ptr<TimeIntegrator> Make(OdeSystem& ode, const IntegratorState& s,
                                       const IntegratorOptions& o) {
    return MakeErkIntegrator(ode, s, o);
  }
};
struct Bdf {
  static constexpr bool kStepsAroundDomainErrors = true;
  static constexpr bool kImplicit = true;
  static constexpr const char* kFunction = "CVode failed";
  std::unique_ptr<TimeIntegrator> Make(OdeSystem& ode, const IntegratorState& s,
                                       const IntegratorOptions& o) {
    return MakeBdfIntegrator(ode, s, o);
  }
};
struct Ida {
  static constexpr bool kStepsAroundDomainErrors = true;
  static constexpr bool kImplicit = true;
  static constexpr const char* kFunction = "IDASolve failed";
  std::unique_ptr<OdeAsDae> dae;
  std::unique_ptr<TimeIntegrator> Make(OdeSystem& ode, IntegratorState s,
                                       const IntegratorOptions& o) {
    dae = std::make_unique<OdeAsDae>(ode);
    s.yp.resize(ode.size());
    ode.Rhs(s.t, s.y.data(), s.yp.data());  // consistent y'(t0)
    return std::make_unique<IdaIntegrator>(*dae, s, o);
  }
};

template <typename Kind>
class TimeIntegratorTest : public ::testing::Test {
 protected:
  // Error of the oscillator (ω = 2π) at t_end and the final state.
  double OscillatorError(const IntegratorOptions& o, double t_end,
                         IntegratorState* final_state = nullptr) {
    Oscillator osc(2.0 * std::numbers::pi);
    IntegratorState s{0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()};
    auto integrator = kind_.Make(osc, s, o);
    integrator->Advance(t_end, &s);
    EXPECT_DOUBLE_EQ(s.t, t_end);
    if (final_state) *final_state = s;
    return (s.y - osc.Exact(t_end)).norm();
  }
  // Integrates `model` from y = 0 at t = 0 to t = 1, expecting a SolverError that names the
  // SUNDIALS function; its message. *s is what Advance left.
  std::string FailureMessage(OdeSystem& model, IntegratorState* s) {
    IntegratorOptions o;
    o.max_steps = 2000;
    *s = {0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)};
    auto integrator = kind_.Make(model, *s, o);
    try {
      integrator->Advance(1.0, s);
    } catch (const SolverError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(Kind::kFunction), std::string::npos) << m;
      return m;
    }
    ADD_FAILURE() << "expected a SolverError";
    return "";
  }
  Kind kind_;
};

using Kinds = ::testing::Types<Erk, Bdf, Ida>;
TYPED_TEST_SUITE(TimeIntegratorTest, Kinds);

TYPED_TEST(TimeIntegratorTest, MeetsItsToleranceOnTheOscillator) {
  IntegratorOptions o;
  o.rtol = 1e-10;
  o.atol = Eigen::Vector2d(1e-12, 1e-12);
  // Ten periods; global error grows linearly, so 1e-6 is generous for rtol 1e-10.
  EXPECT_LT(this->OscillatorError(o, 10.0), 1e-6);
}

TYPED_TEST(TimeIntegratorTest, ReportsTheDerivativeOfItsState) {
  // y' of the state an integrator returns is f(t, y) (ERK, BDF: from their interpolants; IDA:
  // its own y'), to the integration tolerance.
  IntegratorOptions o;
  o.rtol = 1e-10;
  o.atol = Eigen::Vector2d(1e-12, 1e-12);
  IntegratorState s;
  this->OscillatorError(o, 1.3, &s);
  Oscillator osc(2.0 * std::numbers::pi);
  Eigen::Vector2d f;
  osc.Rhs(s.t, s.y.data(), f.data());
  EXPECT_LT((s.yp - f).norm(), 1e-5 * f.norm()) << s.yp.transpose() << " vs " << f.transpose();
}

TYPED_TEST(TimeIntegratorTest, ErrorIsProportionalToTheTolerance) {
  // Over four decades of rtol the global error falls by at least 10× per 100× in rtol
  // (≈ rtol^0.5…1 for stable step-size controllers).
  double previous = 0.0;
  for (const double rtol : {1e-5, 1e-7, 1e-9}) {
    IntegratorOptions o;
    o.rtol = rtol;
    o.atol = Eigen::Vector2d(rtol, rtol);
    const double e = this->OscillatorError(o, 2.0);
    if (previous > 0.0) {
      EXPECT_LT(e, 0.1 * previous) << rtol;
    }
    previous = e;
  }
}

TYPED_TEST(TimeIntegratorTest, RestartContinuesFromTheGivenState) {
  // Reinit at t = 1 from the state reached there, then on to t = 2: the same accuracy as one
  // pass (a restart costs steps, not accuracy), and the counters restart from zero.
  IntegratorOptions o;
  o.rtol = 1e-10;
  o.atol = Eigen::Vector2d(1e-12, 1e-12);
  Oscillator osc(2.0 * std::numbers::pi);
  IntegratorState s{0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()};
  auto integrator = this->kind_.Make(osc, s, o);
  integrator->Advance(1.0, &s);
  const long steps_before = integrator->Stats().steps;
  integrator->Reinit(s);
  EXPECT_EQ(integrator->Stats().steps, 0);
  integrator->Advance(2.0, &s);
  EXPECT_DOUBLE_EQ(s.t, 2.0);
  EXPECT_LT((s.y - osc.Exact(2.0)).norm(), 1e-6);
  EXPECT_GT(steps_before, 0);
}

TYPED_TEST(TimeIntegratorTest, StepObserverSeesEveryStepAndChangesNothing) {
  // With an observer the integrator takes the same steps one at a time: the same counters and a
  // bit-identical state at every output; the observer sees each step's end, in order, on the
  // exact solution to the tolerance, the last at the output time itself.
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = Eigen::Vector2d(1e-10, 1e-10);
  Oscillator osc(2.0 * std::numbers::pi);
  IntegratorState plain{0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()};
  IntegratorState seen = plain;
  TypeParam other_kind;  // a kind owns the adapter of the integrator it made last
  auto a = this->kind_.Make(osc, plain, o);
  auto b = other_kind.Make(osc, seen, o);
  std::vector<double> times;
  double worst = 0.0;
  b->set_step_observer([&](double t, const double* y) {
    times.push_back(t);
    worst = std::max(worst, (Eigen::Vector2d(y[0], y[1]) - osc.Exact(t)).norm());
  });
  for (const double t_out : {0.3, 0.7, 1.5}) {
    a->Advance(t_out, &plain);
    b->Advance(t_out, &seen);
    EXPECT_EQ(plain.t, seen.t);
    EXPECT_EQ(plain.y, seen.y);
    EXPECT_EQ(plain.yp, seen.yp);
    ASSERT_FALSE(times.empty());
    EXPECT_EQ(times.back(), t_out);
  }
  EXPECT_EQ(static_cast<long>(times.size()), b->Stats().steps);
  EXPECT_EQ(a->Stats().steps, b->Stats().steps);
  EXPECT_EQ(a->Stats().rhs_evaluations, b->Stats().rhs_evaluations);
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
  EXPECT_LT(worst, 1e-5);
}

TYPED_TEST(TimeIntegratorTest, ImplicitOnesHandleAStiffProblemInFewSteps) {
  if (!TypeParam::kImplicit) GTEST_SKIP() << "explicit: stability-bound by λ";
  ProtheroRobinson p;
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = Eigen::VectorXd::Constant(1, 1e-10);
  IntegratorState s{0.0, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1)};
  auto integrator = this->kind_.Make(p, s, o);
  integrator->Advance(10.0, &s);
  EXPECT_NEAR(s.y(0), std::cos(10.0), 1e-6);
  // An explicit method would need > 10 × |λ| = 1e5 steps for stability alone.
  EXPECT_LT(integrator->Stats().steps, 5000);
  EXPECT_GT(integrator->Stats().jacobian_evaluations, 0);
}

TYPED_TEST(TimeIntegratorTest, DomainErrorsAreSteppedAround) {
  // A first step of 5 (y' = −y from y = 1) sends the trial state below 0: each such trial is a
  // recoverable domain error, the step is retried smaller, and the run finishes accurately
  // (ERK: stops at once, naming it; see kStepsAroundDomainErrors).
  DecayDefinedForPositiveY decay;
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = Eigen::VectorXd::Constant(1, 1e-12);
  o.initial_step = 5.0;
  IntegratorState s{0.0, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1)};
  auto integrator = this->kind_.Make(decay, s, o);
  if (TypeParam::kStepsAroundDomainErrors) {
    integrator->Advance(2.0, &s);
    EXPECT_DOUBLE_EQ(s.t, 2.0);
    EXPECT_NEAR(s.y(0), std::exp(-2.0), 1e-6);
    EXPECT_GT(decay.domain_errors, 0) << "the test must provoke a domain error";
  } else {
    try {
      integrator->Advance(2.0, &s);
      FAIL() << "expected a SolverError";
    } catch (const SolverError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("ARK_UNREC_RHSFUNC_ERR"), std::string::npos) << m;
      EXPECT_NE(m.find("outside the model"), std::string::npos) << m;
    }
    EXPECT_EQ(decay.domain_errors, 1);
  }
}

TYPED_TEST(TimeIntegratorTest, RepeatedDomainErrorsAreRetriedThenNamed) {
  // The model refuses t > 0.5 with a domain error: the step is retried smaller (recoverable,
  // so more than one refusal; not by ERK) until the integrator gives up (repeated failures, or the
  // step budget as the steps creep up to 0.5), and the SolverError names the SUNDIALS function and
  // the model's message. The state is left as it was.
  Refusing<std::domain_error> refusing;
  IntegratorState s;
  const std::string m = this->FailureMessage(refusing, &s);
  EXPECT_NE(m.find("model refused t > 0.5"), std::string::npos) << m;
  EXPECT_GT(refusing.refusals, TypeParam::kStepsAroundDomainErrors ? 1 : 0);
  EXPECT_EQ(s.t, 0.0);
  EXPECT_EQ(s.y(0), 0.0);
}

TYPED_TEST(TimeIntegratorTest, OtherErrorsAreFatalAtOnceWithTheirMessage) {
  // Anything but a domain error (here a std::logic_error, as a bookkeeping bug would throw)
  // stops the integrator at its first occurrence, and the failure carries the message.
  Refusing<std::logic_error> refusing;
  IntegratorState s;
  const std::string m = this->FailureMessage(refusing, &s);
  EXPECT_NE(m.find("fatal error in the"), std::string::npos) << m;
  EXPECT_NE(m.find("model refused t > 0.5"), std::string::npos) << m;
  EXPECT_EQ(refusing.refusals, 1);
  EXPECT_EQ(s.t, 0.0);
}

TYPED_TEST(TimeIntegratorTest, RejectsInvalidOptionsAndStates) {
  Oscillator osc(1.0);
  IntegratorOptions bad;
  bad.rtol = 0.0;
  const IntegratorState s{0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()};
  EXPECT_THROW(this->kind_.Make(osc, s, bad), std::invalid_argument);
  bad = IntegratorOptions{};
  bad.atol = Eigen::Vector2d(1e-9, -1.0);
  EXPECT_THROW(this->kind_.Make(osc, s, bad), std::invalid_argument);
  const IntegratorState wrong{0.0, Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d::Zero()};
  EXPECT_THROW(this->kind_.Make(osc, wrong, IntegratorOptions{}), std::invalid_argument);
  auto integrator = this->kind_.Make(osc, s, IntegratorOptions{});
  EXPECT_THROW(integrator->Reinit(wrong), std::invalid_argument);
}

// Fixed-step orders (not typed: each integrator is held at a fixed step its own way).
double FixedStepOscillatorError(bool erk, double h) {
  Oscillator osc(2.0 * std::numbers::pi);
  IntegratorOptions o;
  if (erk) {
    o.rtol = 1e-3;
    o.fixed_step = h;
  } else {
    // CVODE with the order capped at 1 and the step held fixed (min = max = initial step, loose
    // tolerances so that the error test never rejects). (CVODE cannot be held at a fixed order
    // above 1 with a fixed step: its order selection stays at 1 when every candidate step is
    // clipped to h_max; the adaptive order is checked by tolerance proportionality above.)
    o.rtol = 0.5;
    o.atol = Eigen::Vector2d(1.0, 1.0);
    o.max_order = 1;
    o.initial_step = o.min_step = o.max_step = h;
  }
  IntegratorState s{0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()};
  auto integrator = erk ? MakeErkIntegrator(osc, s, o) : MakeBdfIntegrator(osc, s, o);
  integrator->Advance(1.0, &s);
  return (s.y - osc.Exact(1.0)).norm();
}

// IDA's root functions: cos(2πt) crosses zero at t = 1/4, 3/4, 5/4 and 7/4 in [0, 2]. Stopping
// at the roots leaves IDA's steps as they were (the same final state, bit for bit); restarting
// there finds the same roots and keeps the error within the tolerance.
TEST(IdaRootFunctions, StopAtEveryZeroOfTheOscillatorAndRestartThere) {
  auto run = [](int roots, bool restart, IntegratorStats* stats) {
    Oscillator osc(2.0 * std::numbers::pi);
    OdeAsDae dae(osc);
    IntegratorState s{0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()};
    osc.Rhs(0.0, s.y.data(), s.yp.data());
    IntegratorOptions o;
    o.rtol = 1e-8;
    o.atol = Eigen::Vector2d::Constant(1e-10);
    IdaIntegrator ida(dae, s, o);
    ida.SetRootFunctions(
        roots, [](double, const double* y, double* g) { g[0] = y[0]; }, restart);
    ida.Advance(2.0, &s);
    *stats = ida.Stats();
    return s;
  };
  IntegratorStats plain, stop, restart;
  const IntegratorState a = run(0, false, &plain);
  const IntegratorState b = run(1, false, &stop);
  const IntegratorState c = run(1, true, &restart);
  EXPECT_EQ(plain.roots, 0);
  EXPECT_EQ(stop.roots, 4);
  EXPECT_EQ(restart.roots, 4);
  EXPECT_EQ(a.y, b.y);  // stopping at a root changes no step
  EXPECT_EQ(plain.steps, stop.steps);
  const Eigen::Vector2d exact = Oscillator(2.0 * std::numbers::pi).Exact(2.0);
  EXPECT_LT((c.y - exact).norm(), 1e-5);
  EXPECT_GT(restart.steps, plain.steps);  // each restart begins again at order 1
  Oscillator osc(1.0);
  OdeAsDae dae(osc);
  IdaIntegrator ida(dae, {0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, -1.0)}, {});
  EXPECT_THROW(ida.SetRootFunctions(1, nullptr, false), std::invalid_argument);
}

TEST(FixedStepOrder, DormandPrinceIsFifthOrder) {
  std::vector<double> e;
  for (const double h : {0.01, 0.005, 0.0025}) e.push_back(FixedStepOscillatorError(true, h));
  for (size_t i = 1; i < e.size(); ++i) EXPECT_NEAR(std::log2(e[i - 1] / e[i]), 5.0, 0.3) << i;
}

TEST(FixedStepOrder, BackwardEulerIsFirstOrder) {
  std::vector<double> e;
  for (const double h : {2e-3, 1e-3, 5e-4}) e.push_back(FixedStepOscillatorError(false, h));
  for (size_t i = 1; i < e.size(); ++i) EXPECT_NEAR(std::log2(e[i - 1] / e[i]), 1.0, 0.05) << i;
}

TEST(SparsePattern, OffsetsFollowTheColumnMajorLayoutWithTheDiagonal) {
  const SparsePattern p(3, {{2, 0}, {0, 2}, {2, 0}});
  EXPECT_EQ(p.nonzeros(), 5);  // (0,0) (2,0) (1,1) (0,2) (2,2)
  EXPECT_EQ(p.Offset(0, 0), 0);
  EXPECT_EQ(p.Offset(2, 0), 1);
  EXPECT_EQ(p.Offset(1, 1), 2);
  EXPECT_EQ(p.Offset(0, 2), 3);
  EXPECT_EQ(p.Offset(2, 2), 4);
  EXPECT_EQ(p.Offset(1, 0), -1);
  EXPECT_THROW(SparsePattern(2, {{2, 0}}), std::invalid_argument);
  const double values[] = {1, 2, 3, 4, 5};
  const Eigen::MatrixXd m(p.ToMatrix(values));
  EXPECT_EQ(m(2, 0), 2.0);
  EXPECT_EQ(m(0, 2), 4.0);
  EXPECT_EQ(m(1, 0), 0.0);
}

}  // namespace
}  // namespace rebdyn
