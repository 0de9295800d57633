#include "src/app/compare_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>

#include "src/analysis/steady_state.h"
#include "src/app/plot_command.h"
#include "src/app/steady_reference.h"
#include "src/base/errors.h"
#include "src/io/atomic_write.h"
#include "src/io/case_reader.h"
#include "src/io/run_summary.h"
#include "src/io/time_series.h"

namespace rebdyn {
namespace {

namespace fs = std::filesystem;
constexpr double kDegToRad = std::numbers::pi / 180.0;

struct RunData {
  fs::path dir;
  nlohmann::json summary;
  BearingCase c;
  SteadyStateAccumulator statistics{SteadyStateReference{}};
};

nlohmann::json ReadJsonFile(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path.string() + ": cannot open file (not a run folder?)"});
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError({path.string() + ": not a complete summary (" + e.what() + ")"});
  }
}

// The run in `dir`: its summary, its case and its rows streamed into the statistics.
RunData ReadRun(const fs::path& dir, const std::string& case_path) {
  RunData r;
  r.dir = dir;
  r.summary = ReadJsonFile(dir / kRunSummaryFileName);
  const nlohmann::json p = r.summary.value("provenance", nlohmann::json::object());
  if (p.contains("case_text") && p["case_text"].is_string()) {
    r.c = ReadCaseText(p["case_text"].get<std::string>(),
                       p.value("case_file", (dir / "case.yaml").string()));
  } else if (!case_path.empty()) {
    r.c = ReadCaseFile(case_path);
  } else {
    throw InputError({(dir / kRunSummaryFileName).string() +
                      ": no provenance.case_text (a run of an older rebdyn): give its case with "
                      "--case CASE.yaml"});
  }
  TimeSeriesData d;
  try {
    d = ReadTimeSeries(dir / kTimeSeriesFileName);
  } catch (const std::runtime_error& e) {
    throw InputError({e.what()});
  }
  if (d.rows() < 2) {
    throw InputError({(dir / kTimeSeriesFileName).string() + ": fewer than 2 rows"});
  }
  try {
    const auto& inner = d.Channel("ball/inner_contact_angle");
    const auto& outer = d.Channel("ball/outer_contact_angle");
    double si = 0.0, so = 0.0;
    for (int j = 0; j < inner.channel.width(); ++j) {
      si += inner.at(0, j);
      so += outer.at(0, j);
    }
    const double n = inner.channel.width();
    SteadyStateReference reference = SteadyReference(r.c, si / n * kDegToRad, so / n * kDegToRad);
    // The run's own kinematic cage speed (at the quasi-static contact angles) where it has one.
    const nlohmann::json steady = r.summary.value("steady_state", nlohmann::json::object());
    if (steady.is_object() &&
        steady.value("epicyclic_cage_speed_rpm", nlohmann::json()).is_number()) {
      // π/30 rather than RadPerS: the inverse of Rpm's rounding that gives back the run's
      // own double (CompareCommand.StatisticsOfEachRunSideBySide checks equality).
      reference.epicyclic_cage_speed =
          steady["epicyclic_cage_speed_rpm"].get<double>() * std::numbers::pi / 30.0;
    }
    r.statistics = SteadyStateAccumulator(reference);
    for (std::int64_t row = 0; row < d.rows(); ++row) {
      r.statistics.Add(SampleOfRow(d, row, r.c.operating.ShaftAngle(d.time[row])));
    }
  } catch (const std::out_of_range& e) {
    throw InputError({(dir / kTimeSeriesFileName).string() + ": " + e.what() +
                      " (a run of an older rebdyn: run it again)"});
  }
  return r;
}

std::string Format(double v) {
  std::ostringstream o;
  o << std::setprecision(6) << v;
  return o.str();
}

}  // namespace

int RunCompareCommand(const CompareCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.dirs.size() < 2) throw InputError({"compare needs at least two run folders"});
  std::vector<RunData> runs;
  for (const std::string& dir : options.dirs) runs.push_back(ReadRun(dir, options.case_path));
  // The common window: --settle, else the latest detected transient.
  double settle = options.settle_revolutions;
  std::string window = "--settle " + Format(settle);
  if (settle < 0) {
    settle = 0.0;
    for (const RunData& r : runs) {
      settle = std::max(settle, r.statistics.Statistics().settle_revolutions);
    }
    window = "the latest detected transient: from revolution " + Format(settle);
  }
  std::vector<nlohmann::json> stats;
  for (const RunData& r : runs) {
    try {
      stats.push_back(r.statistics.Statistics(settle).Json());
    } catch (const std::invalid_argument& e) {
      throw InputError({r.dir.string() + ": " + e.what()});
    }
  }
  // Metrics: every number of the statistics, then the cost.
  std::vector<std::string> keys;
  for (const auto& [key, value] : stats.front().items()) {
    if (value.is_number() && key != "settle_revolutions") keys.push_back(key);
  }
  nlohmann::json result = {{"window", window}, {"settle_revolutions", settle}};
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunData& r = runs[i];
    result["runs"].push_back(
        {{"dir", r.dir.string()},
         {"settle_time_s", stats[i].value("settle_time_s", 0.0)},
         {"land_clearance_m", stats[i].value("land_clearance_m", 0.0)},
         {"formulation", r.summary.value("formulation", "")},
         {"integrator", r.summary.value("integrator", "")},
         {"rtol", r.summary.value("rtol", 0.0)},
         {"case_hash",
          r.summary.value("provenance", nlohmann::json::object()).value("case_hash", "")}});
  }
  auto add = [&](const std::string& key, const std::vector<double>& v) {
    std::vector<double> rel;
    for (double x : v) rel.push_back(v[0] != 0.0 ? (x - v[0]) / std::fabs(v[0]) : 0.0);
    result["metrics"].push_back({{"key", key}, {"values", v}, {"relative_to_first", rel}});
  };
  for (const std::string& k : keys) {
    std::vector<double> v;
    for (const nlohmann::json& s : stats) v.push_back(s.value(k, std::nan("")));
    add(k, v);
  }
  for (const char* k : {"wall_time_s", "steps", "rhs_evaluations"}) {
    std::vector<double> v;
    for (const RunData& r : runs) v.push_back(r.summary.value(k, std::nan("")));
    add(k, v);
  }
  // Console table and files.
  out << "rebdyn compare: " << runs.size() << " runs, statistics over " << window << "\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    out << "  [" << i + 1 << "] " << runs[i].dir.string() << " ("
        << runs[i].summary.value("formulation", "?") << ", rtol "
        << runs[i].summary.value("rtol", 0.0) << ")\n";
  }
  std::ostringstream csv;
  csv << "metric";
  for (size_t i = 0; i < runs.size(); ++i) csv << ",run" << i + 1;
  for (size_t i = 1; i < runs.size(); ++i) csv << ",run" << i + 1 << "_relative_to_run1";
  csv << "\n";
  out << std::left << std::setw(38) << "  metric";
  for (size_t i = 0; i < runs.size(); ++i) {
    std::ostringstream label;  // (not "[" + ... + "]": GCC 12's -Wrestrict false positive)
    label << "[" << i + 1 << "]";
    out << std::setw(i == 0 ? 14 : 24) << label.str();
  }
  out << "\n";
  for (const nlohmann::json& m : result["metrics"]) {
    out << "  " << std::setw(36) << m["key"].get<std::string>();
    csv << m["key"].get<std::string>();
    const auto& v = m["values"];
    const auto& rel = m["relative_to_first"];
    for (size_t i = 0; i < v.size(); ++i) {
      std::ostringstream cell;
      cell << Format(v[i].get<double>());
      if (i > 0) cell << " (" << Format(100.0 * rel[i].get<double>()) << " %)";
      out << std::setw(i == 0 ? 14 : 24) << cell.str();
      csv << "," << std::setprecision(17) << v[i].get<double>();
    }
    for (size_t i = 1; i < v.size(); ++i)
      csv << "," << std::setprecision(17) << rel[i].get<double>();
    out << "\n";
    csv << "\n";
  }
  const fs::path dir = options.out;
  try {
    fs::create_directories(dir);
  } catch (const fs::filesystem_error& e) {
    throw InputError(
        {"--out " + dir.string() + ": cannot create the folder (" + e.code().message() + ")"});
  }
  try {
    WriteFileAtomically(dir / "compare.json", result.dump(2) + "\n");
    WriteFileAtomically(dir / "compare.csv", csv.str());
  } catch (const OutputError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  }
  out << "wrote " << (dir / "compare.json").string() << ", " << (dir / "compare.csv").string()
      << "\n";
  if (!options.plot) return 0;
  const std::string script = FindPlotScript("plot_compare.py", "REBDYN_COMPARE_PLOT_SCRIPT");
  if (script.empty()) {
    err << "error: plot_compare.py not found; the table is complete\n";
    return 2;
  }
  std::vector<std::string> args = {(dir / "compare.json").string(),
                                   (dir / "plots" / "compare.png").string()};
  const int plotted = RunPlotScript(script, args, (dir / "compare.json").string(), {}, err);
  if (plotted != 0) {
    err << "error: the comparison plot was not drawn; compare.json and compare.csv are complete\n";
    return 2;
  }
  out << "plot: " << (dir / "plots" / "compare.png").string() << "\n";
  return 0;
}

}  // namespace rebdyn
