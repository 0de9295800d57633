#include "src/numerics/time_integrator.h"

#include <stdexcept>

namespace rebdyn {

const SparsePattern& OdeSystem::JacobianPattern() const {
  static const SparsePattern kNone;
  return kNone;
}

void OdeSystem::Jacobian(double, const double*, double*) {
  throw std::logic_error("this OdeSystem has no Jacobian");
}

bool DaeSystem::RejoinAlgebraic(double*, double, double*, double*, std::string*) { return false; }

IntegratorStats operator+(const IntegratorStats& a, const IntegratorStats& b) {
  IntegratorStats s = b;
  s.steps += a.steps;
  s.rhs_evaluations += a.rhs_evaluations;
  s.jacobian_evaluations += a.jacobian_evaluations;
  s.nonlinear_iterations += a.nonlinear_iterations;
  s.nonlinear_failures += a.nonlinear_failures;
  s.error_test_failures += a.error_test_failures;
  s.linear_setups += a.linear_setups;
  s.restarts += a.restarts;
  s.roots += a.roots;
  return s;
}

std::string IntegratorOptions::IsValid(int size) const {
  if (!(rtol > 0.0 && rtol < 1.0)) return "rtol must be in (0, 1)";
  if (atol.size() != 0 && atol.size() != size) return "atol must have one entry per state";
  if (atol.size() != 0 && !(atol.array() > 0.0).all()) return "atol entries must be > 0";
  if (!(min_step >= 0 && max_step >= 0 && initial_step >= 0 && fixed_step >= 0)) {
    return "step sizes must be >= 0";
  }
  if (max_order < 1 || max_order > 5) return "max_order must be in [1, 5]";
  if (max_nonlinear_iterations < 1) return "max_nonlinear_iterations must be >= 1";
  if (!(nonlinear_convergence_coefficient > 0.0)) {
    return "nonlinear_convergence_coefficient must be > 0";
  }
  return {};
}

}  // namespace rebdyn
