// DIR/checkpoint.json: what a run needs to continue bit-identically from a segment boundary
// (`rebdyn run --resume DIR`): the integrator state {τ, y, y'}, the formulation's workspace,
// the output position (rows kept, next output index, segment boundary), the running statistics
// and the integrator counters of the segments before it, and what it belongs to (CheckpointOwner).
// Doubles are written with 17 significant digits (nlohmann::json), which read back exactly; the
// file is written by WriteFileAtomically, so it is either the previous checkpoint or complete.
//
// Keys (schema "rebdyn-checkpoint-5"; older schemas are refused):
//   what it belongs to, each compared with the resuming run (CheckpointMismatches):
//     rebdyn_version, case_hash (CaseTextHash of the case file's full text), formulation,
//     integrator, rtol, output_interval [s] (--output-interval or solver.output_interval × T*),
//     state_layout (StateLayout::Describe), state_size (entries of y and of yp), workspace_size;
//   case_file (where the hashed text was read; named in messages, a moved case file resumes);
//   time [s] (of the last row kept), rows, tau, k_next, boundary, y [state_size],
//   yp [state_size], workspace [workspace_size], statistics {RunStatistics fields},
//   stats {IntegratorStats fields}, interval_peaks [pockets + 2].
// ReadCheckpoint checks every key's presence and type, every number (finite; counters integers
// >= 0) and the sizes and counters against each other; CheckCheckpointFitsRun checks the counters
// against the run's time grid and the rows already in timeseries.h5.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "src/dynamics/run_statistics.h"
#include "src/io/time_series.h"
#include "src/numerics/time_integrator.h"

namespace rebdyn {

inline constexpr char kCheckpointFileName[] = "checkpoint.json";

// What a checkpoint belongs to: a run resumes it only if every field is the same.
struct CheckpointOwner {
  std::string rebdyn_version;  // REBDYN_VERSION of the build that wrote it
  std::string case_hash;       // CaseTextHash
  std::string formulation;     // full | constrained | dae
  std::string integrator;      // erk | bdf | ida
  double rtol{};               // [-]
  double output_interval{};    // [s] between output rows
  int output_digits{16};       // significant digits of timeseries.h5 (--output-digits)
  std::string state_layout;    // StateLayout::Describe
  std::int64_t state_size{};   // entries of y (and of yp)
  std::int64_t workspace_size{};
};

struct Checkpoint {
  CheckpointOwner owner;
  std::string case_file;
  double time{};          // [s] time of the last output row kept
  std::int64_t rows{};    // output rows that belong to the run up to the boundary (= k_next)
  long k_next{};          // index of the next output row
  long boundary{};        // index of the segment boundary it was written at
  IntegratorState state;  // at the boundary (scaled time τ)
  std::vector<double> workspace;
  RunStatistics statistics;          // after the rows kept
  IntegratorStats integrator_stats;  // of the segments before the boundary
  // The peaks since the last row kept, up to the boundary: per pocket the signed normal load of
  // largest magnitude, then per land the largest normal force [N] (pockets + 2 entries).
  std::vector<double> interval_peaks;
};

// "fnv1a64:<16 hex digits>" of a case file's bytes (FNV-1a, 64 bit: an identity, not a
// signature).
std::string CaseTextHash(std::string_view text);
// The version of this build (CMake's PROJECT_VERSION).
const char* RebdynVersion();
// The git commit the build was configured at (12 hex digits, or "unknown").
const char* RebdynGitCommit();

// Throws OutputError naming the file if it cannot be written (the previous one is kept).
void WriteCheckpoint(const Checkpoint& c, const std::filesystem::path& path);
// Throws InputError naming the file and every key that is wrong: missing file, not complete JSON
// (the byte and the key where it stops), another schema, a missing or mistyped key, a number that
// is not finite (NaN is written as null) or a counter that is not an integer >= 0, y or yp of
// other length than state_size, workspace of other length than workspace_size, rows != k_next,
// statistics.rows != rows.
Checkpoint ReadCheckpoint(const std::filesystem::path& path);
// The same checks on a checkpoint's text; `path` names it in messages.
Checkpoint ParseCheckpoint(const std::string& text, const std::filesystem::path& path);

// One message per field of `found` that differs from `expected`:
// "<key> = <found>, this run's is <expected>".
std::vector<std::string> CheckpointMismatches(const CheckpointOwner& found,
                                              const CheckpointOwner& expected);

// The resuming run's time grid.
struct RunGrid {
  double time_scale{};       // T* [s]: t = τ T*
  double output_interval{};  // [s]
  double segment{};          // [s] between boundaries (the first two, with boundary_time)
  double end_time{};         // [s]
  // Time of boundary b [s] when the boundaries are not evenly spaced in time (a schedule of the
  // shaft speed); empty: b × segment.
  std::function<double(long)> boundary_time;
};

// Throws InputError naming `path` and each counter that does not fit: τ T* must be the
// boundary's time and not after end_time; the last row kept (`time`) within one output interval
// before it; rows at most the rows of `series` (the run's timeseries.h5), whose row rows−1 is at
// `time`; the statistics' maxima, sums and load-slip integral those of the rows kept.
void CheckCheckpointFitsRun(const Checkpoint& c, const RunGrid& grid,
                            const TimeSeriesReader& series, const std::filesystem::path& path);

}  // namespace rebdyn
