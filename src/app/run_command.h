// A dynamic run (`rebdyn run`): quasi-static start → chosen formulation and integrator →
// time series of every quantity of the seed's Figs. 6–14 streamed to DIR/timeseries.h5
// (optionally CSV), summary.json and run.log, with a progress bar on a terminal.
// The run owns DIR while it runs (run_folder.h). A solver failure leaves every output flushed and
// readable and is exit code 2; so is a file that cannot be written (full disk), with one line on
// stderr naming it and what was kept. SIGINT/SIGTERM end the run after the current output row
// with a checkpoint at the last segment boundary and summary.json "exit_status": "interrupted",
// exit code 130/143; --resume then continues bit-identically.
#pragma once

#include <string>

#include "src/dynamics/formulations.h"
#include "src/model/bearing_case.h"

namespace rebdyn {

struct RunOptions {
  std::string formulation{"full"};  // auto | full | constrained | dae ("" : the case's
                                    // solver.formulation); auto: ChooseFormulation
  std::string integrator{"bdf"};    // erk | bdf (full); erk (constrained); ida (dae) ("" : the
                                    // formulation's, for full the case's solver.integrator)
  double revolutions{0};            // shaft revolutions to simulate (if > 0)
  double end_time{0};               // [s] (if > 0 and revolutions == 0)
  double output_interval{0};        // [s] between output rows (if > 0); 0: the case's
                                    // solver.output_interval × T*
  double rtol{0};                   // 0: the case's solver.rtol
  // Significant decimal digits kept per value of timeseries.h5 (not /time): 2..7 store float32
  // rounded to OutputSignificandBits(digits) bits (7: float32 as is), 8..15 float64 rounded,
  // 16 every double. Default 4 (relative error <= 3.1e-5): 13.5 KB per revolution of the
  // engine case, where float32 takes 20 KB and float64 61 KB (studies/long_run).
  int output_digits{4};
  // Steady-state statistics (summary.json "steady_state") from this shaft revolution on [-];
  // < 0: after the transient detected from the cage speed (src/analysis/steady_state.h).
  double settle_revolutions{-1};
  int threads{0};                   // 0: the case's solver.threads (0 there: every core)
  std::string output_dir;           // "" : out/<case file stem>
  bool csv{false};
  bool progress{true};
  // The run is integrated in segments of this many shaft revolutions; the integrator is
  // restarted at every boundary and, when checkpoint_every > 0, DIR/checkpoint.json is written
  // there every checkpoint_every segments [-].
  double segment_revolutions{1.0};
  int checkpoint_every{0};
  // Continue the run in output_dir from its checkpoint.json; the output is bit-identical to
  // an uninterrupted run.
  bool resume{false};
  // Delete the run files already in output_dir first (without it, or resume, a folder that
  // holds a run's output is refused).
  bool overwrite{false};
  // The command that started the run, recorded in its provenance ("" : a library call).
  std::string command_line;

  std::string IsValid() const;
};

// Significand bits that keep `digits` significant decimal digits: ceil(digits log2 10), at most
// 23 for digits <= 7 (float32) and 52.
int OutputSignificandBits(int digits);

// Runs the case; returns the process exit code (0 ok, 2 solver failure or a file not written,
// 130/143 interrupted). Throws InputError for bad options, a folder in use or holding another
// run, and a checkpoint that does not belong to this run.
int RunDynamics(const BearingCase& c, const RunOptions& options);

// `options` with the case's defaults for an empty formulation (solver.formulation) and an empty
// integrator (dae: ida, constrained: erk, full: solver.integrator; auto chooses its own).
RunOptions WithCaseDefaults(const BearingCase& c, RunOptions options);

// `rebdyn run CASE.yaml ...`: reads the case, fills the defaults of an empty formulation and
// integrator (WithCaseDefaults), and runs it.
int RunRunCommand(const std::string& case_path, RunOptions options);

}  // namespace rebdyn
