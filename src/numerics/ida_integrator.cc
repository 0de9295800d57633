#include "src/numerics/ida_integrator.h"

#include <ida/ida.h>
#include <ida/ida_ls.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "src/numerics/callback_guard.h"
#include "src/numerics/sundials_support.h"

namespace rebdyn {

class IdaIntegrator::Impl {
 public:
  DaeSystem* system;
  SunContextPtr ctx;
  NVectorPtr y, yp, atol, id;
  SunMatrixPtr jac;
  SunLinearSolverPtr ls;
  void* mem{nullptr};
  long nnz{0};
  std::string last_error, last_message;
  IntegratorStats before_restarts;  // counters up to the last restart (IDAReInit zeroes IDA's)
  std::vector<std::string> notes;
  RootFunction roots;
  bool restart_at_roots{false};
  long roots_found{0};

  static int Residual(double t, N_Vector y, N_Vector yp, N_Vector r, void* data) {
    auto* self = static_cast<Impl*>(data);
    return GuardedCallback(&self->last_error, "residual", [&] {
      self->system->Residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                             N_VGetArrayPointer(r));
      return RequireFiniteValues(N_VGetArrayPointer(r), N_VGetLength(r), "residual",
                                 &self->last_error);
    });
  }

  static int Jacobian(double t, double cj, N_Vector y, N_Vector yp, N_Vector /*r*/, SUNMatrix j,
                      void* data, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    return GuardedCallback(&self->last_error, "Jacobian", [&] {
      self->system->JacobianPattern().WriteStructure(j);
      self->system->Jacobian(t, cj, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                             SUNSparseMatrix_Data(j));
      return 0;
    });
  }

  static int Root(double t, N_Vector y, N_Vector /*yp*/, double* g, void* data) {
    auto* self = static_cast<Impl*>(data);
    return GuardedCallback(&self->last_error, "root function", [&] {
      self->roots(t, N_VGetArrayPointer(y), g);
      return 0;
    });
  }

  static void Error(int, const char*, const char* function, char* msg, void* data) {
    static_cast<Impl*>(data)->last_message = std::string(function) + ": " + msg;
  }

  [[noreturn]] void Fail(const char* function, int flag, double t) const {
    char* name = IDAGetReturnFlagName(flag);
    std::string msg = std::string("IDA + KLU: ") + function +
                      " failed at t = " + std::to_string(t) + ": " + (name ? name : "?") + " (" +
                      std::to_string(flag) + ")";
    std::free(name);
    if (!last_message.empty()) msg += "; " + last_message;
    if (!last_error.empty()) msg += "; last model error: " + last_error;
    throw SolverError(msg);
  }

  void Set(const IntegratorState& s) {
    const long n = N_VGetLength(y.get());
    if (s.y.size() != n || s.yp.size() != n) {
      throw std::invalid_argument("IDA state: y and y' need " + std::to_string(n) +
                                  " entries each, got " + std::to_string(s.y.size()) + " and " +
                                  std::to_string(s.yp.size()));
    }
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y.get()), n) = s.y;
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(yp.get()), n) = s.yp;
  }
  IntegratorStats Counters() const;

  // After IDA_CONV_FAIL, IDA_ERR_FAIL or IDA_REP_RES_ERR (`failure`, named in the note) with y, y'
  // at the last step's *t: the system's jump to another branch of
  // its algebraic equations, and a restart there. False if the system finds none, or if IDA
  // failed again before its first step after the previous restart.
  bool Rejoin(double* t, double t_out, int failure) {
    long steps = 0;
    IDAGetNumSteps(mem, &steps);
    if (steps == 0 && before_restarts.restarts > 0) return false;
    double t_new = *t;
    std::string note;
    if (!system->RejoinAlgebraic(&t_new, t_out, N_VGetArrayPointer(y.get()),
                                 N_VGetArrayPointer(yp.get()), &note)) {
      return false;
    }
    before_restarts = before_restarts + Counters();
    ++before_restarts.restarts;
    CheckSundials(IDAReInit(mem, t_new, y.get(), yp.get()), "IDAReInit", IDAGetReturnFlagName);
    const int flag = IDACalcIC(mem, IDA_YA_YDP_INIT, t_out);
    if (flag < 0) Fail("IDACalcIC after a restart", flag, t_new);
    CheckSundials(IDAGetConsistentIC(mem, y.get(), yp.get()), "IDAGetConsistentIC",
                  IDAGetReturnFlagName);
    char* name = IDAGetReturnFlagName(failure);
    notes.push_back(note + " (" + (name ? name : "?") + ")");
    std::free(name);
    *t = t_new;
    return true;
  }

  void Get(double t, IntegratorState* s) const {
    const long n = N_VGetLength(y.get());
    s->t = t;
    s->y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y.get()), n);
    s->yp = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yp.get()), n);
  }
};

IdaIntegrator::IdaIntegrator(DaeSystem& system, const IntegratorState& start,
                             const IntegratorOptions& o)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  const int n = system.size();
  if (const auto p = o.IsValid(n); !p.empty()) throw std::invalid_argument("IDA options: " + p);
  const SparsePattern& pattern = system.JacobianPattern();
  if (pattern.size() != n) throw std::invalid_argument("IDA: Jacobian pattern of another size");
  d.system = &system;
  d.ctx = MakeSunContext();
  d.y = MakeSerialVector(n, d.ctx.get());
  d.yp = MakeSerialVector(n, d.ctx.get());
  d.atol = MakeSerialVector(n, d.ctx.get());
  d.id = MakeSerialVector(n, d.ctx.get());
  d.Set(start);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(d.atol.get()), n) =
      o.atol.size() == n ? o.atol : Eigen::VectorXd::Constant(n, 1e-9);
  const std::vector<double> ids = system.DifferentialIds();
  for (int i = 0; i < n; ++i) N_VGetArrayPointer(d.id.get())[i] = ids.at(i);
  d.mem = IDACreate(d.ctx.get());
  CheckNotNull(d.mem, "IDACreate");
  auto check = [](int flag, const char* f) { CheckSundials(flag, f, IDAGetReturnFlagName); };
  check(IDAInit(d.mem, Impl::Residual, start.t, d.y.get(), d.yp.get()), "IDAInit");
  check(IDASetUserData(d.mem, &d), "IDASetUserData");
  check(IDASetErrHandlerFn(d.mem, Impl::Error, &d), "IDASetErrHandlerFn");
  check(IDASVtolerances(d.mem, o.rtol, d.atol.get()), "IDASVtolerances");
  check(IDASetId(d.mem, d.id.get()), "IDASetId");
  check(IDASetMaxNumSteps(d.mem, o.max_steps), "IDASetMaxNumSteps");
  check(IDASetMaxOrd(d.mem, o.max_order), "IDASetMaxOrd");
  check(IDASetDeltaCjLSetup(d.mem, o.delta_cj_setup), "IDASetDeltaCjLSetup");
  check(IDASetMaxNonlinIters(d.mem, o.max_nonlinear_iterations), "IDASetMaxNonlinIters");
  check(IDASetNonlinConvCoef(d.mem, o.nonlinear_convergence_coefficient), "IDASetNonlinConvCoef");
  if (o.initial_step > 0) check(IDASetInitStep(d.mem, o.initial_step), "IDASetInitStep");
  if (o.max_step > 0) check(IDASetMaxStep(d.mem, o.max_step), "IDASetMaxStep");
  d.nnz = pattern.nonzeros();
  d.jac.reset(SUNSparseMatrix(n, n, d.nnz, CSC_MAT, d.ctx.get()));
  CheckNotNull(d.jac.get(), "SUNSparseMatrix");
  pattern.WriteStructure(d.jac.get());
  d.ls.reset(SUNLinSol_KLU(d.y.get(), d.jac.get(), d.ctx.get()));
  CheckNotNull(d.ls.get(), "SUNLinSol_KLU");
  check(IDASetLinearSolver(d.mem, d.ls.get(), d.jac.get()), "IDASetLinearSolver");
  check(IDASetJacFn(d.mem, Impl::Jacobian), "IDASetJacFn");
}

IdaIntegrator::~IdaIntegrator() { IDAFree(&impl_->mem); }

void IdaIntegrator::CalcInitialConditions(double t_first_output, IntegratorState* state) {
  Impl& d = *impl_;
  const int flag = IDACalcIC(d.mem, IDA_YA_YDP_INIT, t_first_output);
  if (flag < 0) d.Fail("IDACalcIC", flag, state->t);
  CheckSundials(IDAGetConsistentIC(d.mem, d.y.get(), d.yp.get()), "IDAGetConsistentIC",
                IDAGetReturnFlagName);
  d.Get(state->t, state);
}

void IdaIntegrator::Advance(double t_out, IntegratorState* state) {
  Impl& d = *impl_;
  double t = state->t;
  CheckSundials(IDASetStopTime(d.mem, t_out), "IDASetStopTime", IDAGetReturnFlagName);
  for (;;) {
    const int flag =
        IDASolve(d.mem, t_out, &t, d.y.get(), d.yp.get(), observer_ ? IDA_ONE_STEP : IDA_NORMAL);
    if (flag == IDA_ROOT_RETURN) {
      ++d.roots_found;
      if (d.restart_at_roots) {
        // The restart's first step: the last one (IDA's own estimate from y' fails the error
        // test at a contact onset).
        double last_step = 0.0;
        IDAGetLastStep(d.mem, &last_step);
        d.before_restarts = d.before_restarts + d.Counters();
        CheckSundials(IDAReInit(d.mem, t, d.y.get(), d.yp.get()), "IDAReInit",
                      IDAGetReturnFlagName);
        CheckSundials(IDASetInitStep(d.mem, last_step), "IDASetInitStep", IDAGetReturnFlagName);
        CheckSundials(IDASetStopTime(d.mem, t_out), "IDASetStopTime", IDAGetReturnFlagName);
      }
      if (observer_) observer_(t, N_VGetArrayPointer(d.y.get()));
      continue;
    }
    if (flag >= 0) {
      if (!observer_) break;
      observer_(t, N_VGetArrayPointer(d.y.get()));
      if (flag == IDA_TSTOP_RETURN) break;
      continue;
    }
    // On failure IDASolve leaves y, y' and t at its last successful step.
    // A corrector that fails (a fold of an algebraic root), and steps that collapse until the
    // error test fails or y' = (y - y_pred) cj overflows (h fell to 1e-308 after a collision,
    // engine case at revolution 1820): the system rejoins its algebraic roots and IDA restarts
    // from the last good step (docs/physics.md §11.5).
    const bool restartable =
        flag == IDA_CONV_FAIL || flag == IDA_ERR_FAIL || flag == IDA_REP_RES_ERR;
    if (!restartable || !d.Rejoin(&t, t_out, flag)) d.Fail("IDASolve", flag, t);
    CheckSundials(IDASetStopTime(d.mem, t_out), "IDASetStopTime", IDAGetReturnFlagName);
  }
  d.Get(t, state);
}

void IdaIntegrator::SetRootFunctions(int count, RootFunction g, bool restart) {
  Impl& d = *impl_;
  if (count < 0 || (count > 0 && !g)) {
    throw std::invalid_argument("IDA root functions: count must be >= 0, with a function if > 0");
  }
  d.roots = std::move(g);
  d.restart_at_roots = restart;
  CheckSundials(IDARootInit(d.mem, count, count > 0 ? Impl::Root : nullptr), "IDARootInit",
                IDAGetReturnFlagName);
}

std::vector<std::string> IdaIntegrator::TakeNotes() { return std::exchange(impl_->notes, {}); }

void IdaIntegrator::Reinit(const IntegratorState& state) {
  Impl& d = *impl_;
  d.before_restarts = IntegratorStats{};
  d.Set(state);
  CheckSundials(IDAReInit(d.mem, state.t, d.y.get(), d.yp.get()), "IDAReInit",
                IDAGetReturnFlagName);
}

void IdaIntegrator::ReinitAfterJump(double t_next, IntegratorState* state) {
  Reinit(*state);
  CalcInitialConditions(t_next, state);
}

Eigen::VectorXd IdaIntegrator::WeightedLocalErrors() const {
  const Impl& d = *impl_;
  const long n = N_VGetLength(d.y.get());
  NVectorPtr error = MakeSerialVector(n, d.ctx.get());
  NVectorPtr weight = MakeSerialVector(n, d.ctx.get());
  CheckSundials(IDAGetEstLocalErrors(d.mem, error.get()), "IDAGetEstLocalErrors",
                IDAGetReturnFlagName);
  CheckSundials(IDAGetErrWeights(d.mem, weight.get()), "IDAGetErrWeights", IDAGetReturnFlagName);
  return Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(error.get()), n)
      .cwiseAbs()
      .cwiseProduct(Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(weight.get()), n));
}

IntegratorStats IdaIntegrator::Stats() const {
  IntegratorStats s = impl_->before_restarts + impl_->Counters();
  s.roots = impl_->roots_found;
  return s;
}

IntegratorStats IdaIntegrator::Impl::Counters() const {
  const Impl& d = *this;
  IntegratorStats s;
  IDAGetNumSteps(d.mem, &s.steps);
  IDAGetNumResEvals(d.mem, &s.rhs_evaluations);
  IDAGetNumJacEvals(d.mem, &s.jacobian_evaluations);
  IDAGetNumNonlinSolvIters(d.mem, &s.nonlinear_iterations);
  IDAGetNumNonlinSolvConvFails(d.mem, &s.nonlinear_failures);
  IDAGetNumErrTestFails(d.mem, &s.error_test_failures);
  IDAGetNumLinSolvSetups(d.mem, &s.linear_setups);
  IDAGetLastStep(d.mem, &s.last_step);
  IDAGetLastOrder(d.mem, &s.last_order);
  s.jacobian_nonzeros = d.nnz;
  return s;
}

}  // namespace rebdyn
