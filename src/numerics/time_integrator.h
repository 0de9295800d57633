// One interface over the time integrators (Drake's IntegratorBase, one typed test suite over
// all of them): ARKODE ERKStep (explicit Runge–Kutta, Dormand–Prince 5(4)), CVODE BDF and IDA,
// both with KLU on a fixed sparse pattern. Every integrator advances a state {t, y, y'}; the
// ODE integrators fill y' from their interpolant (no extra right-hand side), IDA gives its own.
// Every SUNDIALS object is owned by RAII, every return code is checked and reported by name, and
// no C++ exception crosses a callback (callback_guard.h).
//
// The systems they integrate:
//   OdeSystem  y' = f(t, y), with ∂f/∂y on a fixed pattern (BDF only);
//   DaeSystem  F(t, y, y') = 0 of index 1, with ∂F/∂y + c_j ∂F/∂y' on a fixed pattern.
// A system may keep a workspace that its evaluations update (the constrained formulation's
// Newton warm start), so evaluation is not const; the system then owns saving it.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "src/numerics/sparse_pattern.h"

namespace rebdyn {

struct IntegratorState {
  double t{0};         // independent variable (scaled time τ in the dynamics)
  Eigen::VectorXd y;   // state
  Eigen::VectorXd yp;  // its derivative dy/dt (algebraic entries of a DAE: their y')
};

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  // Throw std::domain_error (or SolverError) for a recoverable failure: the integrator retries
  // with a smaller step. Any other exception stops it (callback_guard.h).
  virtual void Rhs(double t, const double* y, double* ydot) = 0;
  // Pattern of ∂f/∂y (empty: no Jacobian; BDF needs one).
  virtual const SparsePattern& JacobianPattern() const;
  // Writes ∂f/∂y at (t, y) into `values`, laid out as JacobianPattern().
  virtual void Jacobian(double t, const double* y, double* values);
};

class DaeSystem {
 public:
  virtual ~DaeSystem() = default;
  virtual int size() const = 0;
  // 1 for differential components, 0 for algebraic ones (IDASetId).
  virtual std::vector<double> DifferentialIds() const = 0;
  // F(t, y, y'); throw std::domain_error for a recoverable failure (callback_guard.h).
  virtual void Residual(double t, const double* y, const double* yp, double* f) = 0;
  // Pattern of ∂F/∂y + c_j ∂F/∂y' (every entry that can ever be nonzero, incl. the diagonal).
  virtual const SparsePattern& JacobianPattern() const = 0;
  // ∂F/∂y + c_j ∂F/∂y' into `values`, laid out as JacobianPattern().
  virtual void Jacobian(double t, double cj, const double* y, const double* yp, double* values) = 0;
  // Called when the corrector fails after the last step's (t, y, y') because the algebraic
  // equations lost the root the integrator followed (a fold of their solution branch): moves
  // *t ahead (to at most t_max), the differential entries of y along y', and the algebraic
  // entries to a root on another branch (their y' to 0), describes what jumped in *note and
  // returns true; false (the default) if no root was lost or none is found. IDA then restarts
  // there (IDAReInit, IDACalcIC).
  virtual bool RejoinAlgebraic(double* t, double t_max, double* y, double* yp, std::string* note);
};

struct IntegratorOptions {
  double rtol{1e-6};
  Eigen::VectorXd atol;    // per component (empty: 1e-9 for every component)
  double initial_step{0};  // 0: the integrator's estimate
  double min_step{0};
  double max_step{0};  // 0: unlimited
  long max_steps{100000000};
  int max_order{5};      // BDF (CVODE, IDA)
  double fixed_step{0};  // ERK only: > 0 integrates with this fixed step (order tests)
  // IDA only: relative change of c_j = α/h that triggers a new Jacobian and factorisation
  // (IDASetDeltaCjLSetup; SUNDIALS default 0.25). On the engine bearing one Jacobian costs
  // ≈ 15 residuals; 0.9 cut the Jacobians per revolution from 150 to 46 and the wall time
  // by 1.9× for 4 % more residuals (measured, 1 rev, rtol 1e-4).
  double delta_cj_setup{0.9};
  // IDA only: Newton iterations per step before a convergence failure (IDASetMaxNonlinIters)
  // and the safety factor of the nonlinear convergence test (IDASetNonlinConvCoef); SUNDIALS'
  // defaults (4, 0.33), which studies/benchmarks/ida_options measured against alternatives.
  int max_nonlinear_iterations{4};
  double nonlinear_convergence_coefficient{0.33};

  // "" if valid, else what is wrong.
  std::string IsValid(int size) const;
};

struct IntegratorStats {
  long steps{0};
  long rhs_evaluations{0};  // right-hand sides (ODE) or residuals (DAE)
  long jacobian_evaluations{0};
  long nonlinear_iterations{0};
  long nonlinear_failures{0};
  long error_test_failures{0};
  long linear_setups{0};
  double last_step{0};
  long restarts{0};   // IDA: restarts after a fold of the algebraic equations (RejoinAlgebraic)
  long roots{0};      // IDA: roots of IdaIntegrator::SetRootFunctions found
  int last_order{0};  // BDF (CVODE, IDA): order of the last step; ERK: 5
  long jacobian_nonzeros{0};  // BDF, IDA: entries of the sparse pattern
};

// a + b, counter by counter (last_step, last_order and jacobian_nonzeros from b).
IntegratorStats operator+(const IntegratorStats& a, const IntegratorStats& b);

// Called after every internal step with the step's end (t, y): what happens between outputs
// (peaks of the contact forces). It must not change the system's workspace.
using StepObserver = std::function<void(double t, const double* y)>;

class TimeIntegrator {
 public:
  virtual ~TimeIntegrator() = default;
  // With an observer, Advance takes the same steps one at a time (ONE_STEP mode with the same
  // stop time: results are bit-identical) and calls it after each; empty: none.
  void set_step_observer(StepObserver observer) { observer_ = std::move(observer); }
  // Integrates to t_out exactly (stop time); updates every member of `state`. Throws
  // SolverError with the SUNDIALS function, flag name and the system's last error on failure.
  virtual void Advance(double t_out, IntegratorState* state) = 0;
  // Restarts the integration at `state` with the same options (ERKStepReInit, CVodeReInit,
  // IDAReInit; the ODE integrators ignore y'): the segment boundaries of a run, so that a run
  // resumed from a checkpoint there is bit-identical. The counters restart from zero.
  virtual void Reinit(const IntegratorState& state) = 0;
  // Restarts at *state after the system's inputs changed there (a step or kink of a schedule):
  // as Reinit; a DAE integrator also makes its algebraic entries and y' consistent at state->t
  // (IDACalcIC, with t_next the next time it is asked for) and writes them into *state.
  virtual void ReinitAfterJump(double, IntegratorState* state) { Reinit(*state); }
  virtual IntegratorStats Stats() const = 0;
  virtual const char* name() const = 0;
  // What happened since the last call that a run log should say (IDA: each restart after a fold
  // of the algebraic equations, DaeSystem::RejoinAlgebraic); empty for the others.
  virtual std::vector<std::string> TakeNotes() { return {}; }

 protected:
  StepObserver observer_;
};

// The integrators start at `start` (ERK and BDF read t and y; IDA needs a consistent y' too,
// see IdaIntegrator::CalcInitialConditions). The system must outlive the integrator. Throw
// std::invalid_argument for invalid options.
std::unique_ptr<TimeIntegrator> MakeErkIntegrator(OdeSystem& system, const IntegratorState& start,
                                                  const IntegratorOptions& options);
std::unique_ptr<TimeIntegrator> MakeBdfIntegrator(OdeSystem& system, const IntegratorState& start,
                                                  const IntegratorOptions& options);

}  // namespace rebdyn
