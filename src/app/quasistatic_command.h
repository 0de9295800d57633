// `rebdyn quasistatic CASE.yaml [--json F] [--speeds traction|outer|inner]
// [--traction-uncertainty]`: the Jones–Harris
// solution with life, fits and stresses (src/quasistatic/analysis.h), printed as the report of
// src/io/quasistatic_report.h and optionally written as JSON (DESIGN.md §6 keys).
#pragma once

#include <string>

#include "src/quasistatic/quasistatic.h"

namespace rebdyn {

struct QuasiStaticCommandOptions {
  std::string case_path;
  std::string json_path;  // "" : no JSON
  SpeedHypothesis hypothesis{SpeedHypothesis::kTraction};
  // --traction-uncertainty: propagate the lubricant file's traction.covariance
  // (src/quasistatic/traction_uncertainty.h); the case's lubricant must have one (else
  // InputError naming the file) and the hypothesis must be traction.
  bool traction_uncertainty{false};
};

// Returns the exit code (0); throws InputError for bad input and SolverError for a failed solve.
int RunQuasiStaticCommand(const QuasiStaticCommandOptions& options);

}  // namespace rebdyn
