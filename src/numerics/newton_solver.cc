#include "src/numerics/newton_solver.h"

#include <kinsol/kinsol.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <cstdlib>
#include <exception>

#include "src/numerics/callback_guard.h"
#include "src/numerics/sundials_support.h"

namespace rebdyn {
namespace {

struct Callbacks {
  const NonlinearSystem* system;
  const SparsePattern* pattern;     // empty: dense
  std::string last_error;           // what the last failed callback reported
  std::string last_solver_message;  // KINSOL's last error message
};

Eigen::Map<const Eigen::VectorXd> View(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<Eigen::Index>(N_VGetLength(v))};
}

// C callbacks: no C++ exception may cross into KINSOL (callback_guard.h).
int ResidualCallback(N_Vector u, N_Vector f, void* user_data) {
  auto* cb = static_cast<Callbacks*>(user_data);
  return GuardedCallback(&cb->last_error, "residual", [&] {
    Eigen::VectorXd out;
    cb->system->Residual(View(u), &out);
    if (const int code = RequireFiniteValues(out.data(), out.size(), "residual", &cb->last_error)) {
      return code;  // recoverable: KINSOL backtracks
    }
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(f), out.size()) = out;
    return 0;
  });
}

int JacobianCallback(N_Vector u, N_Vector /*fu*/, SUNMatrix jac, void* user_data, N_Vector /*tmp1*/,
                     N_Vector /*tmp2*/) {
  auto* cb = static_cast<Callbacks*>(user_data);
  return GuardedCallback(&cb->last_error, "Jacobian", [&] {
    Eigen::MatrixXd j;
    cb->system->Jacobian(View(u), &j);
    if (const int code = RequireFiniteValues(j.data(), j.size(), "Jacobian", &cb->last_error)) {
      return code;
    }
    const SparsePattern& pattern = *cb->pattern;
    if (pattern.empty()) {
      const long n = SUNDenseMatrix_Columns(jac);
      for (long col = 0; col < n; ++col) {
        double* column = SUNDenseMatrix_Column(jac, col);
        for (long row = 0; row < n; ++row) column[row] = j(row, col);
      }
      return 0;
    }
    pattern.WriteStructure(jac);
    double* values = SUNSparseMatrix_Data(jac);
    const std::vector<long>& starts = pattern.column_starts();
    const std::vector<int>& rows = pattern.rows();
    for (int col = 0; col < pattern.size(); ++col) {
      long k = starts[col];
      for (int row = 0; row < pattern.size(); ++row) {
        if (k < starts[col + 1] && rows[k] == row) {
          values[k++] = j(row, col);
        } else if (j(row, col) != 0.0) {
          cb->last_error = "Jacobian entry (" + std::to_string(row) + ", " + std::to_string(col) +
                           ") = " + std::to_string(j(row, col)) + " is outside its pattern";
          return kCallbackFatal;  // the system's pattern is wrong
        }
      }
    }
    return 0;
  });
}

// KINSOL's messages go into the result (last_solver_message), not to stderr: failed pseudo-steps
// are retried by the callers, and a final failure is reported with the message.
void ErrorHandler(int /*error_code*/, const char* /*module*/, const char* function, char* msg,
                  void* user_data) {
  auto* cb = static_cast<Callbacks*>(user_data);
  cb->last_solver_message = std::string(function) + ": " + msg;
}

struct KinsolDeleter {
  void operator()(void* mem) const { KINFree(&mem); }
};

}  // namespace

std::string NewtonOptions::IsValid() const {
  if (!(function_tolerance > 0.0)) return "function_tolerance must be > 0";
  if (!(step_tolerance > 0.0)) return "step_tolerance must be > 0";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (max_step < 0.0) return "max_step must be >= 0";
  return {};
}

NewtonResult SolveNonlinearSystem(const NonlinearSystem& system, Eigen::VectorXd* x,
                                  const Eigen::VectorXd& x_scale, const Eigen::VectorXd& f_scale,
                                  const NewtonOptions& options) {
  if (const std::string problem = options.IsValid(); !problem.empty()) {
    throw std::invalid_argument("NewtonOptions: " + problem);
  }
  const long n = system.size();
  if (x->size() != n || x_scale.size() != n || f_scale.size() != n) {
    throw std::invalid_argument("SolveNonlinearSystem: vector sizes differ from system.size()");
  }
  SunContextPtr ctx = MakeSunContext();
  NVectorPtr u = MakeSerialVector(n, ctx.get());
  NVectorPtr us = MakeSerialVector(n, ctx.get());
  NVectorPtr fs = MakeSerialVector(n, ctx.get());
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(u.get()), n) = *x;
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(us.get()), n) = x_scale;
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(fs.get()), n) = f_scale;

  std::unique_ptr<void, KinsolDeleter> mem(KINCreate(ctx.get()));
  CheckNotNull(mem.get(), "KINCreate");
  CheckSundials(KINInit(mem.get(), ResidualCallback, u.get()), "KINInit", KINGetReturnFlagName);
  const SparsePattern pattern = system.JacobianPattern();
  Callbacks callbacks{&system, &pattern, {}, {}};
  CheckSundials(KINSetUserData(mem.get(), &callbacks), "KINSetUserData", KINGetReturnFlagName);
  CheckSundials(KINSetErrHandlerFn(mem.get(), ErrorHandler, &callbacks), "KINSetErrHandlerFn",
                KINGetReturnFlagName);
  CheckSundials(KINSetFuncNormTol(mem.get(), options.function_tolerance), "KINSetFuncNormTol",
                KINGetReturnFlagName);
  CheckSundials(KINSetScaledStepTol(mem.get(), options.step_tolerance), "KINSetScaledStepTol",
                KINGetReturnFlagName);
  CheckSundials(KINSetNumMaxIters(mem.get(), options.max_iterations), "KINSetNumMaxIters",
                KINGetReturnFlagName);
  CheckSundials(KINSetMaxSetupCalls(mem.get(), 1), "KINSetMaxSetupCalls", KINGetReturnFlagName);
  if (options.max_step > 0.0) {
    CheckSundials(KINSetMaxNewtonStep(mem.get(), options.max_step), "KINSetMaxNewtonStep",
                  KINGetReturnFlagName);
  }
  SunMatrixPtr jac;
  SunLinearSolverPtr ls;
  if (pattern.empty()) {
    jac.reset(SUNDenseMatrix(n, n, ctx.get()));
    CheckNotNull(jac.get(), "SUNDenseMatrix");
    ls.reset(SUNLinSol_Dense(u.get(), jac.get(), ctx.get()));
    CheckNotNull(ls.get(), "SUNLinSol_Dense");
  } else {
    if (pattern.size() != n) {
      throw SolverError("KINSOL: Jacobian pattern of size " + std::to_string(pattern.size()) +
                        " for a system of size " + std::to_string(n));
    }
    jac.reset(SUNSparseMatrix(n, n, pattern.nonzeros(), CSC_MAT, ctx.get()));
    CheckNotNull(jac.get(), "SUNSparseMatrix");
    pattern.WriteStructure(jac.get());
    ls.reset(SUNLinSol_KLU(u.get(), jac.get(), ctx.get()));
    CheckNotNull(ls.get(), "SUNLinSol_KLU");
  }
  CheckSundials(KINSetLinearSolver(mem.get(), ls.get(), jac.get()), "KINSetLinearSolver",
                KINGetReturnFlagName);
  CheckSundials(KINSetJacFn(mem.get(), JacobianCallback), "KINSetJacFn", KINGetReturnFlagName);

  NewtonResult result;
  result.flag = KINSol(mem.get(), u.get(), KIN_LINESEARCH, us.get(), fs.get());
  char* name = KINGetReturnFlagName(result.flag);
  result.flag_name = name ? name : std::to_string(result.flag);
  std::free(name);
  result.converged = result.flag >= 0;
  result.iteration_limit = result.flag == KIN_MAXITER_REACHED;
  KINGetNumNonlinSolvIters(mem.get(), &result.iterations);
  KINGetNumFuncEvals(mem.get(), &result.residual_evaluations);
  KINGetNumJacEvals(mem.get(), &result.jacobian_evaluations);
  KINGetNumBacktrackOps(mem.get(), &result.backtracks);
  KINGetFuncNorm(mem.get(), &result.residual_norm);
  result.last_callback_error = callbacks.last_error;
  result.last_solver_message = callbacks.last_solver_message;
  *x = Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(u.get()), n);
  return result;
}

}  // namespace rebdyn
