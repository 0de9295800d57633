// The one wrapper around every C callback that SUNDIALS calls (right-hand sides, residuals,
// Jacobians of ARKODE, CVODE, IDA and KINSOL): no C++ exception may cross into C (Cantera's
// FuncEval does the same). SUNDIALS' return-code convention: 0 success, > 0 recoverable (the
// integrator retries with a smaller step, KINSOL backtracks), < 0 fatal (the solver stops and
// reports). Recoverable are the failures a smaller step can avoid: a model evaluated outside
// its domain (std::domain_error: a contact with no valid ellipse, an elliptic parameter outside
// [0, 1)), a nested solve that did not converge at this trial point (SolverError), non-finite
// values (RequireFiniteValues). Everything else (std::invalid_argument, std::logic_error,
// std::bad_alloc, ...) is a bug or bad configuration that no step size cures: fatal. Either way
// the message is kept in *last_error for the solver's failure report.
#pragma once

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

#include "src/base/errors.h"

namespace rebdyn {

// SUNDIALS return codes of a callback.
inline constexpr int kCallbackRecoverable = 1;
inline constexpr int kCallbackFatal = -1;

// Runs `body` (returning 0 or a recoverable code) and maps exceptions as above.
template <typename Body>
int GuardedCallback(std::string* last_error, const char* what, const Body& body) noexcept {
  try {
    return body();
  } catch (const std::domain_error& e) {
    *last_error = e.what();
    return kCallbackRecoverable;
  } catch (const SolverError& e) {
    *last_error = e.what();
    return kCallbackRecoverable;
  } catch (const std::exception& e) {
    *last_error = std::string("fatal error in the ") + what + ": " + e.what();
    return kCallbackFatal;
  } catch (...) {
    *last_error = std::string("unknown exception in the ") + what;
    return kCallbackFatal;
  }
}

// 0 if every v[i] is finite, else recoverable with "<what> not finite (k of n entries, the
// first i)" in *last_error (the state layout names entry i).
inline int RequireFiniteValues(const double* v, long n, const char* what, std::string* last_error) {
  long bad = 0, first = -1;
  for (long i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      ++bad;
      if (first < 0) first = i;
    }
  }
  if (bad == 0) return 0;
  *last_error = std::string(what) + " not finite (" + std::to_string(bad) + " of " +
                std::to_string(n) + " entries, the first " + std::to_string(first) + ")";
  return kCallbackRecoverable;
}

}  // namespace rebdyn
