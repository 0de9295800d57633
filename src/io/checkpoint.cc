#include "src/io/checkpoint.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>

#include "src/base/errors.h"
#include "src/io/atomic_write.h"

namespace rebdyn {

// Both written and read field by field under their own names (nlohmann's macros: one list).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RunStatistics, load_slip_integral, previous_load_slip,
                                   has_previous, cage_speed_sum, rows, max_pocket_force,
                                   max_land_force)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(IntegratorStats, steps, rhs_evaluations, jacobian_evaluations,
                                   nonlinear_iterations, nonlinear_failures, error_test_failures,
                                   linear_setups, restarts, last_step, last_order,
                                   jacobian_nonzeros)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CheckpointOwner, rebdyn_version, case_hash, formulation,
                                   integrator, rtol, output_interval, output_digits, state_layout,
                                   state_size, workspace_size)

namespace {

using nlohmann::json;

constexpr char kSchema[] = "rebdyn-checkpoint-6";

std::vector<double> ToVector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

Eigen::VectorXd FromVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// The file's keys: the owner's flat at the top level, beside the position and the state.
json CheckpointJson(const Checkpoint& c) {
  json j = c.owner;
  j.update({{"schema", kSchema},
            {"case_file", c.case_file},
            {"time", c.time},
            {"rows", c.rows},
            {"tau", c.state.t},
            {"k_next", c.k_next},
            {"boundary", c.boundary},
            {"y", ToVector(c.state.y)},
            {"yp", ToVector(c.state.yp)},
            {"workspace", c.workspace},
            {"statistics", c.statistics},
            {"stats", c.integrator_stats},
            {"interval_peaks", c.interval_peaks}});
  return j;
}

// A value as the message shows it: JSON text, cut at 40 characters.
std::string Shown(const json& v) {
  const std::string s = v.dump();
  return s.size() <= 40 ? s : s.substr(0, 37) + "...";
}

bool IsFiniteNumber(const json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

// Every key of `model` (the JSON of a default Checkpoint) present in `found` with its kind:
// objects recursively, arrays of finite numbers, strings, booleans, integers >= 0 where the model
// holds an integer, finite numbers where it holds a double.
void CheckLike(const json& found, const json& model, const std::string& prefix,
               std::vector<std::string>* problems) {
  for (const auto& [key, m] : model.items()) {
    const std::string name = prefix + key;
    if (!found.contains(key)) {
      problems->push_back(name + ": missing");
      continue;
    }
    const json& f = found.at(key);
    auto bad = [&](const std::string& expected) {
      problems->push_back(name + " = " + Shown(f) + ", expected " + expected);
    };
    if (m.is_object()) {
      f.is_object() ? CheckLike(f, m, name + ".", problems) : bad("an object");
    } else if (m.is_array()) {
      if (!f.is_array()) {
        bad("a list of numbers");
        continue;
      }
      for (size_t i = 0; i < f.size(); ++i) {
        if (!IsFiniteNumber(f[i])) {
          problems->push_back(name + "[" + std::to_string(i) + "] = " + Shown(f[i]) +
                              ", expected a finite number (NaN and infinity are written as null)");
          break;
        }
      }
    } else if (m.is_string()) {
      if (!f.is_string()) bad("a string");
    } else if (m.is_boolean()) {
      if (!f.is_boolean()) bad("true or false");
    } else if (m.is_number_integer()) {
      if (!f.is_number_integer() || f.get<double>() < 0) bad("an integer >= 0");
    } else if (!IsFiniteNumber(f)) {
      bad("a finite number");
    }
  }
}

// Where a parse stopped: "byte N of M" and the last key before it.
std::string ParseStop(const std::string& text, std::size_t byte) {
  const std::string before = text.substr(0, std::min(byte, text.size()));
  static const std::regex kKey("\"([A-Za-z0-9_]+)\"\\s*:");
  std::string key;
  for (auto it = std::sregex_iterator(before.begin(), before.end(), kKey);
       it != std::sregex_iterator(); ++it) {
    key = (*it)[1];
  }
  return "byte " + std::to_string(byte) + " of " + std::to_string(text.size()) +
         (key.empty() ? "" : ", in key \"" + key + "\"");
}

[[noreturn]] void ThrowProblems(const std::filesystem::path& path,
                                const std::vector<std::string>& problems) {
  std::vector<std::string> messages;
  for (const std::string& p : problems) messages.push_back(path.string() + ": " + p);
  throw InputError(messages);
}

std::string Seconds(double t) {
  std::ostringstream s;
  s.precision(17);
  s << t << " s";
  return s.str();
}

}  // namespace

std::string CaseTextHash(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis and prime
  for (const char ch : text) {
    h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + hex;
}

const char* RebdynVersion() { return REBDYN_VERSION; }
const char* RebdynGitCommit() { return REBDYN_GIT_COMMIT; }

void WriteCheckpoint(const Checkpoint& c, const std::filesystem::path& path) {
  WriteFileAtomically(path, CheckpointJson(c).dump());
}

Checkpoint ReadCheckpoint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string() + ": no checkpoint to resume from"});
  std::stringstream text;
  text << in.rdbuf();
  return ParseCheckpoint(text.str(), path);
}

Checkpoint ParseCheckpoint(const std::string& text, const std::filesystem::path& path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    ThrowProblems(path, {"not a complete checkpoint: the JSON stops or breaks at " +
                         ParseStop(text, e.byte) + " (a truncated or edited file)"});
  } catch (const json::out_of_range& e) {
    // nlohmann's 406, "number overflow parsing '<number>'": a number beyond the doubles (found
    // by tests/fuzz/checkpoint_fuzz; it escaped as the library's exception).
    const std::string what = e.what();
    const size_t open = what.find('\'');
    const std::string number =
        open == std::string::npos ? "" : what.substr(open + 1, what.rfind('\'') - open - 1);
    const size_t at = number.empty() ? std::string::npos : text.find(number);
    ThrowProblems(
        path, {"not a checkpoint: the number " + number.substr(0, 40) +
               " is beyond the range of a double, at " +
               ParseStop(text, at == std::string::npos ? text.size() : at) + " (an edited file)"});
  }
  if (!j.is_object() || !j.contains("schema")) {
    ThrowProblems(path, {"schema: missing, expected \"" + std::string(kSchema) +
                         "\" (not a rebdyn checkpoint)"});
  }
  if (j.at("schema") != kSchema) {
    ThrowProblems(path, {"schema = " + Shown(j.at("schema")) + ", expected \"" + kSchema +
                         "\": written by another rebdyn version, it cannot be resumed by this "
                         "one (start the run again with --overwrite)"});
  }
  std::vector<std::string> problems;
  CheckLike(j, CheckpointJson(Checkpoint{}), "", &problems);
  if (!problems.empty()) ThrowProblems(path, problems);

  Checkpoint c;
  c.owner = j.get<CheckpointOwner>();
  c.case_file = j.at("case_file");
  c.time = j.at("time");
  c.rows = j.at("rows");
  c.state.t = j.at("tau");
  c.k_next = j.at("k_next");
  c.boundary = j.at("boundary");
  c.state.y = FromVector(j.at("y").get<std::vector<double>>());
  c.state.yp = FromVector(j.at("yp").get<std::vector<double>>());
  c.workspace = j.at("workspace").get<std::vector<double>>();
  c.statistics = j.at("statistics").get<RunStatistics>();
  c.integrator_stats = j.at("stats").get<IntegratorStats>();
  c.interval_peaks = j.at("interval_peaks").get<std::vector<double>>();

  auto length = [&](const char* key, std::int64_t size, const char* size_key) {
    if (static_cast<std::int64_t>(j.at(key).size()) != size) {
      problems.push_back(std::string(key) + " has " + std::to_string(j.at(key).size()) +
                         " entries, expected " + size_key + " = " + std::to_string(size));
    }
  };
  length("y", c.owner.state_size, "state_size");
  length("yp", c.owner.state_size, "state_size");
  length("workspace", c.owner.workspace_size, "workspace_size");
  if (c.k_next < 1) problems.push_back("k_next = 0, expected >= 1 (row 0 is always kept)");
  if (c.rows != c.k_next) {
    problems.push_back("rows = " + std::to_string(c.rows) + ", expected k_next = " +
                       std::to_string(c.k_next) + " (rows 0 .. k_next - 1 are kept)");
  }
  if (c.statistics.rows != c.rows) {
    problems.push_back("statistics.rows = " + std::to_string(c.statistics.rows) +
                       ", expected rows = " + std::to_string(c.rows));
  }
  if (c.statistics.has_previous != (c.rows > 0)) {
    problems.push_back("statistics.has_previous does not match rows = " + std::to_string(c.rows));
  }
  if (!problems.empty()) ThrowProblems(path, problems);
  return c;
}

std::vector<std::string> CheckpointMismatches(const CheckpointOwner& found,
                                              const CheckpointOwner& expected) {
  const json f = found;
  const json e = expected;
  std::vector<std::string> problems;
  for (const auto& [key, value] : e.items()) {
    if (f.at(key) != value) {
      problems.push_back(key + " = " + Shown(f.at(key)) + ", this run's is " + Shown(value));
    }
  }
  return problems;
}

void CheckCheckpointFitsRun(const Checkpoint& c, const RunGrid& grid,
                            const TimeSeriesReader& series, const std::filesystem::path& path) {
  std::vector<std::string> problems;
  const double t = c.state.t * grid.time_scale;  // [s]
  const double boundary_time = grid.boundary_time ? grid.boundary_time(c.boundary)
                                                  : static_cast<double>(c.boundary) * grid.segment;
  const double tolerance = 1e-9 * std::max(grid.segment, grid.output_interval);
  if (!(std::fabs(t - boundary_time) <= tolerance)) {
    problems.push_back("tau = " + Shown(c.state.t) + " (t = " + Seconds(t) +
                       "), expected boundary " + std::to_string(c.boundary) +
                       (grid.boundary_time ? " of the schedule's revolutions"
                                           : " x segment " + Seconds(grid.segment)) +
                       " = " + Seconds(boundary_time));
  }
  if (t > grid.end_time + tolerance) {
    problems.push_back("tau = " + Shown(c.state.t) + ": the checkpoint is at t = " + Seconds(t) +
                       ", after this run's end at " + Seconds(grid.end_time) +
                       " (give a larger --revs or --t-end)");
  }
  if (!(c.time <= t + tolerance && c.time > t - grid.output_interval - tolerance)) {
    problems.push_back("time = " + Seconds(c.time) +
                       ", expected the last row within one output interval (" +
                       Seconds(grid.output_interval) + ") before t = " + Seconds(t));
  }
  const double last_time = c.rows >= 1 && c.rows <= series.rows()
                               ? series.Read(c.rows - 1, 1).time.at(0)
                               : std::numeric_limits<double>::quiet_NaN();
  if (c.rows > series.rows()) {
    problems.push_back("rows = " + std::to_string(c.rows) + ", expected at most the " +
                       std::to_string(series.rows()) + " rows of " + kTimeSeriesFileName);
  } else if (last_time != c.time) {
    problems.push_back("time = " + Seconds(c.time) + ", expected the time of row " +
                       std::to_string(c.rows - 1) + " of " + kTimeSeriesFileName + ", " +
                       Seconds(last_time));
  } else {
    // The statistics are running sums and maxima of channels: the rows kept give them exactly,
    // read in blocks (constant memory for any run length). The maxima and the cage speeds were
    // taken as stored; the integral was kept unrounded and the file holds it rounded
    // (RoundToStored is idempotent and monotone, so a rounded maximum compares exactly).
    RunChannels ids;
    const TimeSeriesSchema schema = RunOutputSchema(1, &ids);
    auto column = [&](ChannelId id) -> std::optional<size_t> {
      const std::string& name = schema.channel(id).name;
      for (size_t i = 0; i < series.channels().size(); ++i) {
        if (series.channels()[i].name == name) return i;
      }
      problems.push_back(std::string(kTimeSeriesFileName) + " has no channel " + name);
      return std::nullopt;
    };
    const auto pocket = column(ids.ball_cage_force);
    const auto land = column(ids.cage_land_normal_force);
    const auto cage = column(ids.cage_angular_velocity_x);
    const auto slip = column(ids.load_slip_integral);
    if (pocket && land && cage && slip) {
      const size_t peaks = series.channels()[*pocket].width() + series.channels()[*land].width();
      if (c.interval_peaks.size() != peaks) {
        problems.push_back("interval_peaks has " + std::to_string(c.interval_peaks.size()) +
                           " entries, expected " + std::to_string(peaks) +
                           " (a pocket's and a "
                           "land's per column of " +
                           kTimeSeriesFileName + ")");
      }
      RunStatistics rows;
      constexpr std::int64_t kBlock = 4096;
      for (std::int64_t first = 0; first < c.rows; first += kBlock) {
        const TimeSeriesData block = series.Read(first, std::min(kBlock, c.rows - first));
        for (double v : block.channels[*pocket].values) {
          rows.max_pocket_force = std::max(rows.max_pocket_force, std::fabs(v));
        }
        for (double v : block.channels[*land].values) {
          rows.max_land_force = std::max(rows.max_land_force, v);
        }
        for (double v : block.channels[*cage].values) rows.cage_speed_sum += v;
        rows.load_slip_integral = block.channels[*slip].values.back();
      }
      const int bits = series.significand_bits();
      auto same = [&](const char* field, double found, double expected) {
        if (found != expected) {
          problems.push_back(std::string("statistics.") + field + " = " + Shown(found) +
                             ", expected " + Shown(expected) + " from rows 0 .. " +
                             std::to_string(c.rows - 1) + " of " + kTimeSeriesFileName);
        }
      };
      same("max_pocket_force", RoundToStored(c.statistics.max_pocket_force, bits),
           rows.max_pocket_force);
      same("max_land_force", RoundToStored(c.statistics.max_land_force, bits), rows.max_land_force);
      same("cage_speed_sum", c.statistics.cage_speed_sum, rows.cage_speed_sum);
      same("load_slip_integral", RoundToStored(c.statistics.load_slip_integral, bits),
           rows.load_slip_integral);
    }
  }
  if (!problems.empty()) ThrowProblems(path, problems);
}

}  // namespace rebdyn
