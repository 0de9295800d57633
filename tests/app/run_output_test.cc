// Outputs of a dynamic run: time series (HDF5/CSV) round trip, streaming with bounded memory,
// files readable after a failed run, summary.json, run.log, progress bar and `rebdyn plot`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "src/app/plot_command.h"
#include "src/app/progress.h"
#include "src/io/run_summary.h"
#include "src/io/time_series.h"
#include "tests/io/test_support.h"

namespace rebdyn {
namespace {

namespace fs = std::filesystem;

// A fresh, empty directory per test.
fs::path TestDir() { return rebdyn_test::FreshTestDir("rebdyn_run_output"); }
using rebdyn_test::ReadText;

// Doubles compared bit for bit (NaN payloads and signed zeros included).
std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Resident set size of this process [bytes].
std::int64_t ResidentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::int64_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

// A small schema: a scalar, a per-ball channel and a channel with named columns.
struct SmallSchema {
  TimeSeriesSchema schema;
  ChannelId torque, load, ring;
  SmallSchema() {
    torque = schema.Add(TimeSeriesChannel::Scalar("bearing/power_loss", "W", "power loss"));
    load = schema.Add(TimeSeriesChannel::Numbered("ball/inner_load", "N", "inner load", 3));
    ring = schema.Add({"bearing/torque", "N*m", "torque on each ring", {"inner", "outer"}});
  }
};

// Row r of the round-trip data: awkward values (subnormal, -0, inf, NaN, 1/3).
double Value(int row, int column) {
  switch ((row + column) % 7) {
    case 0:
      return std::numeric_limits<double>::denorm_min() * (row + 1);
    case 1:
      return -0.0;
    case 2:
      return row % 2 ? std::numeric_limits<double>::infinity() : -1e300;
    case 3:
      return std::numeric_limits<double>::quiet_NaN();
    default:
      return (row + 1.0) / 3.0 + column * std::numbers::pi;
  }
}
double Time(int row) { return row * 1.0e-5 / 3.0; }  // [s], not representable exactly

void AppendRows(TimeSeriesWriter& w, const SmallSchema& s, int first, int count) {
  TimeSeriesRow row = w.MakeRow();
  for (int r = first; r < first + count; ++r) {
    row.Set(s.torque, Value(r, 0));
    const std::vector<double> loads = {Value(r, 1), Value(r, 2), Value(r, 3)};
    row.Set(s.load, loads);
    const std::span<double> ring = row.Slot(s.ring);
    ring[0] = Value(r, 4);
    ring[1] = Value(r, 5);
    w.Append(Time(r), row);
  }
}

void ExpectRows(const TimeSeriesData& d, int rows) {
  ASSERT_EQ(d.rows(), rows);
  for (int r = 0; r < rows; ++r) {
    ASSERT_EQ(Bits(d.time[r]), Bits(Time(r))) << "row " << r;
    ASSERT_EQ(Bits(d.Channel("bearing/power_loss").at(r)), Bits(Value(r, 0))) << "row " << r;
    for (int b = 0; b < 3; ++b) {
      ASSERT_EQ(Bits(d.Channel("ball/inner_load").at(r, b)), Bits(Value(r, 1 + b)));
    }
    ASSERT_EQ(Bits(d.Channel("bearing/torque").at(r, 0)), Bits(Value(r, 4)));
    ASSERT_EQ(Bits(d.Channel("bearing/torque").at(r, 1)), Bits(Value(r, 5)));
  }
}

TEST(TimeSeries, RoundTripIsBitwiseExactWithUnitsColumnsAndAttributes) {
  const fs::path dir = TestDir();
  SmallSchema s;
  TimeSeriesWriterOptions o;
  o.hdf5_path = dir / kTimeSeriesFileName;
  o.chunk_rows = 64;
  o.file_attributes = {{"case_name", "100MM ENGINE BRG"}, {"formulation", "full"}};
  {
    TimeSeriesWriter w(s.schema, o);
    AppendRows(w, s, 0, 1000);  // 15 full chunks and 40 rows in the last one
    EXPECT_EQ(w.rows(), 1000);
    w.Close();
  }
  const TimeSeriesData d = ReadTimeSeries(o.hdf5_path);
  ExpectRows(d, 1000);
  ASSERT_EQ(d.channels.size(), 3u);
  EXPECT_EQ(d.channels[0].channel.name, "bearing/power_loss");  // schema order kept
  EXPECT_EQ(d.channels[1].channel.name, "ball/inner_load");
  EXPECT_EQ(d.channels[2].channel.name, "bearing/torque");
  EXPECT_EQ(d.Channel("bearing/power_loss").channel.unit, "W");
  EXPECT_EQ(d.Channel("bearing/power_loss").channel.description, "power loss");
  EXPECT_TRUE(d.Channel("bearing/power_loss").channel.columns.empty());
  EXPECT_EQ(d.Channel("ball/inner_load").channel.unit, "N");
  EXPECT_EQ(d.Channel("ball/inner_load").channel.columns,
            (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(d.Channel("bearing/torque").channel.unit, "N*m");
  EXPECT_EQ(d.Channel("bearing/torque").channel.columns,
            (std::vector<std::string>{"inner", "outer"}));
  EXPECT_EQ(d.file_attributes.at("case_name"), "100MM ENGINE BRG");
  EXPECT_EQ(d.file_attributes.at("formulation"), "full");
  EXPECT_THROW(d.Channel("cage/whirl_ratio"), std::out_of_range);
}

TEST(TimeSeries, CompressedFileRoundTrips) {
  const fs::path dir = TestDir();
  SmallSchema s;
  TimeSeriesWriterOptions o;
  o.hdf5_path = dir / kTimeSeriesFileName;
  o.chunk_rows = 100;
  o.deflate_level = 6;
  {
    TimeSeriesWriter w(s.schema, o);
    AppendRows(w, s, 0, 450);
  }
  ExpectRows(ReadTimeSeries(o.hdf5_path), 450);
}

TEST(TimeSeries, StreamingKeepsMemoryBoundedOverOneHundredThousandRows) {
  const fs::path dir = TestDir();
  TimeSeriesSchema schema;
  const ChannelId a = schema.Add(TimeSeriesChannel::Numbered("ball/a", "N", "a", 25));
  const ChannelId b = schema.Add(TimeSeriesChannel::Numbered("ball/b", "N", "b", 25));
  TimeSeriesWriterOptions o;
  o.hdf5_path = dir / kTimeSeriesFileName;
  o.chunk_rows = 500;
  constexpr int kRows = 100000;  // 100 000 rows × 51 values = 40.8 MB if accumulated
  std::int64_t rss_after_warmup = 0, rss_growth = 0;
  int max_buffered = 0;
  {
    TimeSeriesWriter w(schema, o);
    TimeSeriesRow row = w.MakeRow();
    std::vector<double> values(25);
    for (int r = 0; r < kRows; ++r) {
      for (int i = 0; i < 25; ++i) values[i] = r + 0.01 * i;
      row.Set(a, values);
      for (double& v : values) v = -v;
      row.Set(b, values);
      w.Append(1e-6 * r, row);
      max_buffered = std::max(max_buffered, w.buffered_rows());
      if (r == 5000) rss_after_warmup = ResidentBytes();
    }
    rss_growth = ResidentBytes() - rss_after_warmup;
  }
  EXPECT_EQ(max_buffered, o.chunk_rows - 1);  // flushed each time the chunk fills
  EXPECT_LT(rss_growth, 8 << 20) << "the writer's memory grows with the run";
  const TimeSeriesData d = ReadTimeSeries(o.hdf5_path);
  ASSERT_EQ(d.rows(), kRows);
  EXPECT_EQ(d.time.back(), 1e-6 * (kRows - 1));
  EXPECT_EQ(d.Channel("ball/a").at(kRows - 1, 24), (kRows - 1) + 0.01 * 24);
  EXPECT_EQ(d.Channel("ball/b").at(77777, 3), -(77777 + 0.01 * 3));
}

TEST(TimeSeries, FileIsReadableAfterTheWriterDiesMidRun) {
  const fs::path dir = TestDir();
  SmallSchema s;
  TimeSeriesWriterOptions o;
  o.hdf5_path = dir / kTimeSeriesFileName;
  o.csv_path = dir / kTimeSeriesCsvFileName;
  o.chunk_rows = 256;
  // A solver failure unwinds through the writer: its destructor writes every row.
  try {
    TimeSeriesWriter w(s.schema, o);
    AppendRows(w, s, 0, 1000);
    ASSERT_EQ(w.buffered_rows(), 1000 - 3 * 256);
    throw std::runtime_error("IDASolve failed: error test failed repeatedly");
  } catch (const std::runtime_error&) {
  }
  ExpectRows(ReadTimeSeries(o.hdf5_path), 1000);
  const std::string csv = ReadText(o.csv_path);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1000);  // header and every row
}

TEST(TimeSeries, FileIsReadableAfterTheProcessIsKilled) {
  const fs::path dir = TestDir();
  SmallSchema s;
  TimeSeriesWriterOptions o;
  o.hdf5_path = dir / kTimeSeriesFileName;
  o.chunk_rows = 256;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // No destructor, no atexit handlers: only what the writer flushed reaches the disk.
    TimeSeriesWriter* w = new TimeSeriesWriter(s.schema, o);
    AppendRows(*w, s, 0, 700);
    _exit(2);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 2);
  ExpectRows(ReadTimeSeries(o.hdf5_path), 2 * 256);  // the two full chunks
}

TEST(TimeSeries, CsvHasUnitsInTheHeaderAndRoundTripValues) {
  const fs::path dir = TestDir();
  SmallSchema s;
  TimeSeriesWriterOptions o;
  o.csv_path = dir / kTimeSeriesCsvFileName;  // CSV only
  {
    TimeSeriesWriter w(s.schema, o);
    AppendRows(w, s, 0, 20);
  }
  std::istringstream csv(ReadText(o.csv_path));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "time [s],bearing/power_loss [W],ball/inner_load/1 [N],ball/inner_load/2 [N],"
            "ball/inner_load/3 [N],bearing/torque/inner [N*m],bearing/torque/outer [N*m]");
  int r = 0;
  while (std::getline(csv, line)) {
    std::vector<double> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) {
      double v = 0.0;
      if (cell == "nan" || cell == "-nan") {
        v = std::numeric_limits<double>::quiet_NaN();
      } else if (cell == "inf" || cell == "-inf") {
        v = cell[0] == '-' ? -HUGE_VAL : HUGE_VAL;
      } else {
        const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        ASSERT_EQ(ec, std::errc()) << cell;
      }
      cells.push_back(v);
    }
    ASSERT_EQ(cells.size(), 7u);
    EXPECT_EQ(Bits(cells[0]), Bits(Time(r)));
    for (int c = 0; c < 6; ++c) {
      if (std::isnan(Value(r, c))) {
        EXPECT_TRUE(std::isnan(cells[1 + c]));
      } else {
        EXPECT_EQ(Bits(cells[1 + c]), Bits(Value(r, c))) << "row " << r << " column " << c;
      }
    }
    ++r;
  }
  EXPECT_EQ(r, 20);
}

TEST(TimeSeries, RejectsBadSchemasRowsAndTimes) {
  TimeSeriesSchema schema;
  using C = TimeSeriesChannel;
  schema.Add(C::Scalar("cage/whirl_ratio", "-", "whirl"));
  EXPECT_THROW(schema.Add(C::Scalar("cage/whirl_ratio", "-", "again")), std::invalid_argument);
  EXPECT_THROW(schema.Add(C::Scalar("Cage/Whirl", "-", "")), std::invalid_argument);
  EXPECT_THROW(schema.Add(C::Scalar("cage//x", "-", "")), std::invalid_argument);
  EXPECT_THROW(schema.Add(C::Scalar("/cage/x", "-", "")), std::invalid_argument);
  EXPECT_THROW(schema.Add(C::Scalar("time", "s", "")), std::invalid_argument);
  EXPECT_THROW(schema.Add(C::Scalar("cage", "-", "")), std::invalid_argument);  // a group
  EXPECT_THROW(schema.Add(C::Scalar("cage/whirl_ratio/x", "-", "")), std::invalid_argument);
  EXPECT_THROW(schema.Add(C::Scalar("cage/x", "", "")), std::invalid_argument);
  EXPECT_THROW(schema.Add(C{"cage/x", "N", "", {"1", "1"}}), std::invalid_argument);
  const ChannelId lands = schema.Add(C::Numbered("cage_land/normal_force", "N", "", 2));
  EXPECT_EQ(schema.total_width(), 3);

  const fs::path dir = TestDir();
  TimeSeriesWriterOptions o;
  o.hdf5_path = dir / kTimeSeriesFileName;
  TimeSeriesWriter w(schema, o);
  TimeSeriesRow row = w.MakeRow();
  EXPECT_THROW(row.Set(lands, 1.0), std::invalid_argument);  // 1 value for 2 columns
  EXPECT_THROW(row.Set(ChannelId{7}, 1.0), std::invalid_argument);
  row.Set(ChannelId{0}, 1.0);
  EXPECT_EQ(row.FirstUnset(), "cage_land/normal_force");
  EXPECT_THROW(w.Append(0.0, row), std::invalid_argument);  // a channel not set
  const std::vector<double> forces = {10.0, 20.0};
  row.Set(lands, forces);
  w.Append(1.0, row);
  EXPECT_EQ(row.FirstUnset(), "cage/whirl_ratio");  // Append clears the row
  row.Set(ChannelId{0}, 2.0);
  row.Set(lands, forces);
  EXPECT_THROW(w.Append(0.5, row), std::invalid_argument);  // before the previous row
  EXPECT_THROW(w.Append(std::nan(""), row), std::invalid_argument);
  w.Append(1.0, row);  // same time again is allowed (an event at an output time)
  w.Close();
  EXPECT_THROW(w.Append(2.0, row), std::logic_error);
  EXPECT_EQ(ReadTimeSeries(o.hdf5_path).rows(), 2);

  TimeSeriesWriterOptions missing_dir;
  missing_dir.hdf5_path = dir / "no_such_dir" / kTimeSeriesFileName;
  EXPECT_THROW(TimeSeriesWriter(schema, missing_dir), std::runtime_error);
  EXPECT_THROW(TimeSeriesWriter(schema, TimeSeriesWriterOptions{}), std::invalid_argument);
  EXPECT_THROW(ReadTimeSeries(dir / "absent.h5"), std::runtime_error);
}

TEST(TimeSeries, HdfErrorsNameTheFailedCall) {
  const fs::path dir = TestDir();
  const fs::path not_hdf5 = dir / "not_hdf5.h5";
  std::ofstream(not_hdf5) << "this is not an HDF5 file\n";
  try {
    ReadTimeSeries(not_hdf5);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("H5Fopen failed for " + not_hdf5.string()),
              std::string::npos)
        << e.what();
  }
}

TEST(TimeSeries, RunOutputSchemaHasEveryFigureChannel) {
  RunChannels ids;
  const TimeSeriesSchema s = RunOutputSchema(18, &ids);
  EXPECT_EQ(s.channel(ids.inner_load).name, "ball/inner_load");
  EXPECT_EQ(s.channel(ids.inner_load).width(), 18);
  EXPECT_EQ(s.channel(ids.inner_contact_angle).unit, "deg");
  EXPECT_EQ(s.channel(ids.ball_angular_velocity_y).unit, "rad/s");
  EXPECT_EQ(s.channel(ids.ball_cage_approach).name, "ball_cage/approach_ratio");
  EXPECT_EQ(s.channel(ids.cage_land_normal_force).width(), 2);
  EXPECT_EQ(s.channel(ids.cage_position_z).width(), 1);
  EXPECT_EQ(s.channel(ids.ring_torque).columns, (std::vector<std::string>{"inner", "outer"}));
  EXPECT_EQ(s.channel(ids.power_loss).unit, "W");
  EXPECT_EQ(s.channel(ids.inner_ring_force).columns, (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(s.channel(ids.cage_land_min_film).unit, "m");
  EXPECT_EQ(s.channel(ids.power_loss_by_interaction).columns,
            (std::vector<std::string>{"race", "pocket", "drag", "land"}));
  EXPECT_EQ(s.channel(ids.ball_cage_peak_force).width(), 18);
  EXPECT_EQ(s.channel(ids.cage_land_peak_force).name, "cage_land/peak_normal_force");
  EXPECT_EQ(s.channel(ids.inner_speed).name, "bearing/inner_speed");
  EXPECT_EQ(s.channel(ids.inner_speed).unit, "rad/s");
  EXPECT_EQ(s.channel(ids.inner_acceleration).unit, "rad/s^2");
  EXPECT_EQ(s.channel(ids.outer_ring_force).columns, (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(s.channel(ids.inner_ring_position).name, "inner_ring/position");
  EXPECT_EQ(s.channel(ids.inner_ring_position).unit, "m");
  EXPECT_EQ(s.channel(ids.outer_ring_tilt).columns, (std::vector<std::string>{"y", "z"}));
  EXPECT_EQ(s.channel(ids.outer_ring_tilt).unit, "rad");
  EXPECT_EQ(s.channels().size(), 44u);
  EXPECT_EQ(s.total_width(), 14 * 18 + 6 * 2 + 16 + 2 + 3 + 4 + 3 + 2 * (3 + 2));
}

// --- summary.json and run.log

TEST(RunSummary, JsonHasEveryKeyWithItsValue) {
  RunSummary s;
  s.formulation = "dae";
  s.integrator = "ida";
  s.rtol = 1e-7;
  s.exit_status = RunExitStatus::kSolverFailure;
  s.exit_code = 2;
  s.message = "IDASolve: the error test failed repeatedly at t = 1.2e-3 s";
  s.steps = 1005;
  s.rhs_evaluations = 1478;
  s.jacobian_evaluations = 58;
  s.nonlinear_iterations = 1400;
  s.error_test_failures = 12;
  s.convergence_failures = 3;
  s.cpu_time = 0.025;
  s.wall_time = 0.026;
  s.simulated_time = 0.021;
  s.shaft_revolutions = 7.0;
  s.mean_cage_speed = 2.0 * std::numbers::pi * 140.0;  // [rad/s] = 8400 rpm
  s.max_ball_cage_force = 950.0;
  s.max_cage_land_force = 1800.0;
  s.details["klu_factorizations"] = 58;
  s.steady_state = {{"cage_speed_rpm", 8390.5}};
  s.provenance = {{"git_commit", "0123456789ab"}};
  const fs::path path = TestDir() / kRunSummaryFileName;
  WriteRunSummary(s, path);
  const nlohmann::json j = nlohmann::json::parse(ReadText(path));
  EXPECT_EQ(j.size(), 23u);
  EXPECT_TRUE(j.at("whirl_onset").is_null());
  EXPECT_EQ(j.at("formulation"), "dae");
  EXPECT_EQ(j.at("integrator"), "ida");
  EXPECT_EQ(j.at("rtol"), 1e-7);
  EXPECT_EQ(j.at("exit_status"), "solver_failure");
  EXPECT_EQ(j.at("exit_code"), 2);
  EXPECT_EQ(j.at("message"), s.message);
  EXPECT_EQ(j.at("steps"), 1005);
  EXPECT_EQ(j.at("rhs_evaluations"), 1478);
  EXPECT_EQ(j.at("jacobian_evaluations"), 58);
  EXPECT_EQ(j.at("nonlinear_iterations"), 1400);
  EXPECT_EQ(j.at("error_test_failures"), 12);
  EXPECT_EQ(j.at("convergence_failures"), 3);
  EXPECT_EQ(j.at("cpu_time_s"), 0.025);
  EXPECT_EQ(j.at("wall_time_s"), 0.026);
  EXPECT_EQ(j.at("simulated_time_s"), 0.021);
  EXPECT_EQ(j.at("shaft_revolutions"), 7.0);
  EXPECT_NEAR(j.at("mean_cage_speed_rpm").get<double>(), 8400.0, 1e-9);
  EXPECT_EQ(j.at("max_ball_cage_force_N"), 950.0);
  EXPECT_EQ(j.at("max_cage_land_force_N"), 1800.0);
  EXPECT_EQ(j.at("details").at("klu_factorizations"), 58);
  EXPECT_EQ(j.at("steady_state").at("cage_speed_rpm"), 8390.5);
  EXPECT_EQ(j.at("provenance").at("git_commit"), "0123456789ab");
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST(RunLog, AppendsTimestampedLinesAndKeepsOlderOnes) {
  const fs::path path = TestDir() / kRunLogFileName;
  // 2025-01-31T14:03:07.250Z = 1738332187.250 s after the epoch.
  std::chrono::system_clock::time_point now{std::chrono::milliseconds(1738332187250)};
  const auto clock = [&now] { return now; };
  {
    RunLog log(path, clock);
    log.Append("rebdyn run engine_100mm.yaml --formulation dae");
  }
  {
    RunLog log(path, clock);  // a resumed run appends
    now += std::chrono::milliseconds(1500);
    log.Append("solver failure: IDASolve\n  at t = 1.2e-3 s");
  }
  EXPECT_EQ(ReadText(path),
            "2025-01-31T14:03:07.250Z  rebdyn run engine_100mm.yaml --formulation dae\n"
            "2025-01-31T14:03:08.750Z  solver failure: IDASolve\n"
            "2025-01-31T14:03:08.750Z    at t = 1.2e-3 s\n");
  EXPECT_EQ(Iso8601Utc(std::chrono::system_clock::time_point{}), "1970-01-01T00:00:00.000Z");
}

// --- progress bar

// A clock the test moves by hand.
struct FakeClock {
  std::chrono::steady_clock::time_point now{};
  void Advance(double seconds) {
    now += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(seconds));
  }
  ProgressBar::Clock Function() {
    return [this] { return now; };
  }
};

ProgressOptions TenMillisecondRun() {
  ProgressOptions o;
  o.t_end = 0.01;                                   // [s]
  o.revolutions = [](double t) { return t * 20000.0 / 60.0; };  // 20 000 rpm
  return o;
}

TEST(Progress, QuietWhenNotATerminal) {
  std::ostringstream out;
  FakeClock clock;
  ProgressBar bar(TenMillisecondRun(), /*is_terminal=*/false, out, clock.Function());
  for (int i = 1; i <= 100; ++i) {
    clock.Advance(1.0);
    bar.Update(1e-4 * i, 10 * i);
  }
  bar.Finish(0.01, 1000, "done");
  EXPECT_EQ(out.str(), "");
}

TEST(Progress, DrawsTimeRevolutionsRateAndEtaAtMostTenTimesASecond) {
  std::ostringstream out;
  FakeClock clock;
  ProgressBar bar(TenMillisecondRun(), /*is_terminal=*/true, out, clock.Function());
  clock.Advance(5.0);
  bar.Update(0.0025, 1000);  // a quarter of the run in 5 s: 15 s to go
  const std::string first = out.str();
  EXPECT_EQ(first,
            "\r[#####...............]  25.0%  t = 2.5000e-03 s  0.83 rev  1000 steps  "
            "2.0e+02 steps/s  ETA 0:00:15");
  clock.Advance(0.05);
  bar.Update(0.0026, 1010);  // 50 ms after the last redraw: skipped
  EXPECT_EQ(out.str(), first);
  clock.Advance(0.05);
  bar.Update(0.005, 2000);  // 100 ms: redrawn
  const std::string two = out.str();
  EXPECT_EQ(std::count(two.begin(), two.end(), '\r'), 2);
  EXPECT_NE(out.str().find("50.0%  t = 5.0000e-03 s  1.67 rev  2000 steps"), std::string::npos);
  EXPECT_NE(out.str().find("ETA 0:00:05"), std::string::npos);
  clock.Advance(9.9);
  bar.Finish(0.01, 4000, "done");
  const std::string text = out.str();
  EXPECT_EQ(text.substr(text.rfind('\r')),
            "\r[####################] 100.0%  t = 1.0000e-02 s  3.33 rev  4000 steps  "
            "2.7e+02 steps/s  done in 0:00:15\n");
  bar.Update(0.01, 4000);  // after Finish: nothing
  EXPECT_EQ(out.str(), text);
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(FormatDuration(0.4), "0:00:00");
  EXPECT_EQ(FormatDuration(3725.0), "1:02:05");
  EXPECT_EQ(FormatDuration(-1.0), "--:--:--");
  EXPECT_EQ(FormatDuration(std::numeric_limits<double>::infinity()), "--:--:--");
  EXPECT_EQ(FormatDuration(1e300), "--:--:--");
}

// --- rebdyn plot

// RunPlotCommand's default interpreters: /usr/bin/python3, then python3 on PATH.
bool PythonCanPlot() {
  return std::system("/usr/bin/python3 -c 'import h5py, matplotlib' >/dev/null 2>&1") == 0 ||
         std::system("python3 -c 'import h5py, matplotlib' >/dev/null 2>&1") == 0;
}

TEST(PlotCommand, ReportsMissingDirectoryFileAndInterpreter) {
  const fs::path dir = TestDir();
  std::ostringstream err;
  EXPECT_EQ(RunPlotCommand((dir / "absent").string(), {}, err), 1);
  EXPECT_NE(err.str().find("no such run directory"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(RunPlotCommand(dir.string(), {}, err), 1);
  EXPECT_NE(err.str().find("timeseries.h5: no such file"), std::string::npos) << err.str();

  SmallSchema s;
  TimeSeriesWriterOptions o;
  o.hdf5_path = dir / kTimeSeriesFileName;
  TimeSeriesWriter(s.schema, o).Close();
  err.str("");
  PlotCommandOptions no_python;
  no_python.python = "/nonexistent/python3";
  EXPECT_EQ(RunPlotCommand(dir.string(), no_python, err), 2);
  EXPECT_NE(err.str().find("cannot run /nonexistent/python3"), std::string::npos) << err.str();

  // An interpreter whose imports fail (plot_run.py then exits with status 3).
  const fs::path fake = dir / "python_without_matplotlib";
  std::ofstream(fake) << "#!/bin/sh\nexit 3\n";
  fs::permissions(fake, fs::perms::owner_all);
  err.str("");
  PlotCommandOptions no_matplotlib;
  no_matplotlib.python = fake.string();
  EXPECT_EQ(RunPlotCommand(dir.string(), no_matplotlib, err), 2);
  EXPECT_NE(err.str().find("lacks matplotlib or h5py"), std::string::npos) << err.str();
  EXPECT_FALSE(FindPlotScript().empty());
}

TEST(PlotCommand, DrawsOneFigurePerSeedFigure) {
  if (!PythonCanPlot()) GTEST_SKIP() << "python3 with h5py and matplotlib is not installed";
  const fs::path dir = TestDir();
  RunChannels ids;
  TimeSeriesWriterOptions o;
  o.hdf5_path = dir / kTimeSeriesFileName;
  o.file_attributes["case_name"] = "100MM ENGINE BRG MOD CAGE 18/4.5KN 20KRPM";
  {
    TimeSeriesWriter w(RunOutputSchema(18, &ids), o);
    TimeSeriesRow row = w.MakeRow();
    for (int r = 0; r < 200; ++r) {
      const double t = 1e-5 * r;
      for (int c = 0; c < static_cast<int>(w.schema().channels().size()); ++c) {
        for (double& v : row.Slot(ChannelId{c})) v = std::sin(2e3 * t + c);
      }
      w.Append(t, row);
    }
  }
  testing::internal::CaptureStdout();
  std::ostringstream err;
  const int code = RunPlotCommand(dir.string(), {}, err);
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0) << err.str();
  for (const char* stem :
       {"fig06_ball_race", "fig07_ball_angular_velocity", "fig08_ball_cage", "fig09_cage_land",
        "fig10_cage_orbit", "fig11_cage_velocity", "fig12_cage_angular_velocity",
        "fig13_cage_whirl_skid", "fig14_torque_power", "fig15_inner_ring_force",
        "fig16_cage_wear", "fig17_rings"}) {
    const fs::path png = dir / "plots" / (std::string(stem) + ".png");
    ASSERT_TRUE(fs::is_regular_file(png)) << png;
    EXPECT_EQ(ReadText(png).substr(1, 3), "PNG");
  }
  // Another ball's figures; a ball the run does not have is bad input naming the range.
  PlotCommandOptions ball;
  ball.ball = 18;
  testing::internal::CaptureStdout();
  EXPECT_EQ(RunPlotCommand(dir.string(), ball, err), 0) << err.str();
  testing::internal::CaptureStderr();
  ball.ball = 19;
  EXPECT_EQ(RunPlotCommand(dir.string(), ball, err), 1);
  const std::string script_err = testing::internal::GetCapturedStderr();
  testing::internal::GetCapturedStdout();
  EXPECT_NE(script_err.find("--ball 19: the run has balls 1..18"), std::string::npos) << script_err;
}

TEST(PlotCommand, SkipsFiguresWhoseChannelsAreAbsent) {
  if (!PythonCanPlot()) GTEST_SKIP() << "python3 with h5py and matplotlib is not installed";
  const fs::path dir = TestDir();
  TimeSeriesSchema schema;
  const ChannelId whirl = schema.Add(TimeSeriesChannel::Scalar("cage/whirl_ratio", "-", "whirl"));
  TimeSeriesWriterOptions o;
  o.hdf5_path = dir / kTimeSeriesFileName;
  {
    TimeSeriesWriter w(schema, o);
    TimeSeriesRow row = w.MakeRow();
    for (int r = 0; r < 10; ++r) {
      row.Set(whirl, 1.0 + 0.01 * r);
      w.Append(1e-4 * r, row);
    }
  }
  testing::internal::CaptureStdout();
  std::ostringstream err;
  ASSERT_EQ(RunPlotCommand(dir.string(), {}, err), 0) << err.str();
  testing::internal::GetCapturedStdout();
  std::vector<std::string> written;
  for (const auto& e : fs::directory_iterator(dir / "plots")) {
    written.push_back(e.path().filename().string());
  }
  EXPECT_EQ(written, std::vector<std::string>{"fig13_cage_whirl_skid.png"});
}

}  // namespace
}  // namespace rebdyn
