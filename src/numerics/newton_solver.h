// Newton's method with line search for F(x) = 0 by SUNDIALS KINSOL (KIN_LINESEARCH), dense
// exact Jacobian supplied by the caller (AD blocks), a fresh Jacobian every iteration.
#pragma once

#include <Eigen/Core>
#include <string>

#include "src/numerics/sparse_pattern.h"

namespace rebdyn {

class NonlinearSystem {
 public:
  virtual ~NonlinearSystem() = default;
  virtual int size() const = 0;
  // F(x); throw std::domain_error (or SolverError) for a recoverable failure (KINSOL then
  // shortens the step); any other exception stops it (callback_guard.h).
  virtual void Residual(const Eigen::VectorXd& x, Eigen::VectorXd* f) const = 0;
  // dF/dx (dense, size × size).
  virtual void Jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd* jacobian) const = 0;
  // The entries of dF/dx that can be nonzero. Empty (the default): KINSOL's dense LU; else KLU
  // on this pattern (symbolic factorisation once), and a Jacobian entry outside it is a fatal
  // callback error naming the entry.
  virtual SparsePattern JacobianPattern() const { return {}; }
};

struct NewtonOptions {
  double function_tolerance{1e-11};  // ‖F_scale · F‖∞ at convergence [-]
  double step_tolerance{1e-15};      // scaled step below which KINSOL stops [-]
  int max_iterations{2000};
  double max_step{0.0};  // max scaled Newton step (0: KINSOL default 1000 ‖x0‖)

  // Empty if valid, else what is wrong.
  std::string IsValid() const;
};

struct NewtonResult {
  bool converged{false};
  bool iteration_limit{false};  // stopped at options.max_iterations (KIN_MAXITER_REACHED)
  int flag{0};                  // KINSol return flag
  std::string flag_name;        // e.g. KIN_SUCCESS
  long iterations{0};           // nonlinear iterations
  long residual_evaluations{0};
  long jacobian_evaluations{0};
  long backtracks{0};               // line-search backtracks
  double residual_norm{0.0};        // scaled ‖F‖ at return
  std::string last_solver_message;  // KINSOL's last error message, if any
  std::string last_callback_error;  // last failure reported by a residual/Jacobian call
};

// Solves system(x) = 0 from the start value in *x. x_scale and f_scale are KINSOL's diagonal
// scalings (1/typical magnitude of each unknown and residual). Never throws on non-convergence:
// inspect NewtonResult.converged. Throws SolverError on setup errors.
NewtonResult SolveNonlinearSystem(const NonlinearSystem& system, Eigen::VectorXd* x,
                                  const Eigen::VectorXd& x_scale, const Eigen::VectorXd& f_scale,
                                  const NewtonOptions& options = {});

}  // namespace rebdyn
