// End to end, the faults a long unattended run meets and what `rebdyn run` does about each: a
// checkpoint of another run or edited by hand, two runs on one folder, a reused folder, a full
// disk, SIGINT and SIGTERM.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "src/io/run_folder.h"
#include "tests/cli/run_case.h"
#include "tests/cli/run_rebdyn.h"
#include "tests/io/tiny_disk.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using rebdyn_cli_test::ExpectIdentical;
using rebdyn_cli_test::ExpectSameSummary;
using rebdyn_cli_test::FastCase;
using rebdyn_cli_test::ReadText;
using rebdyn_cli_test::RunRebdyn;
using rebdyn_cli_test::StartRebdyn;
using rebdyn_cli_test::WaitRebdyn;

constexpr char kDae[] = " --formulation dae --no-progress";

// Every file of a run's folder with its bytes, but the lock (it holds the last run's process id).
std::map<std::string, std::string> Contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name != rebdyn::kRunLockFileName) files[name] = ReadText(e.path());
  }
  return files;
}

// The names of the files that differ between two Contents (for short failure messages).
std::string Changed(const std::map<std::string, std::string>& a,
                    const std::map<std::string, std::string>& b) {
  std::string names;
  for (const auto& [name, text] : a) {
    if (!b.contains(name) || b.at(name) != text) names += name + " ";
  }
  for (const auto& [name, text] : b) {
    if (!a.contains(name)) names += name + " ";
  }
  return names;
}

// Waits until `path` exists (at most a minute).
void AwaitFile(const fs::path& path) {
  for (int i = 0; i < 60000 && !fs::exists(path); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(fs::exists(path)) << path;
}

// The lines of `text` that start with "error:".
std::vector<std::string> ErrorLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("error:", 0) == 0) lines.push_back(line);
  }
  return lines;
}

// A checkpoint that does not belong to the run that resumes it, or was edited: how the folder
// is changed, the options of the resume, and what the message must name.
struct ForeignCheckpoint {
  const char* name;
  std::function<void(const fs::path& case_file, json& checkpoint)> edit;
  const char* resume_options;
  const char* message;
};
void PrintTo(const ForeignCheckpoint& p, std::ostream* os) { *os << p.name; }

class ResumeRefused : public ::testing::TestWithParam<ForeignCheckpoint> {};

// Every such resume is exit 1 naming the field with the value found and the one expected, and
// leaves the run's files as they were (nothing is rewritten before the checks).
TEST_P(ResumeRefused, IsBadInputNamingTheFieldAndTouchesNothing) {
  const fs::path dir = FastCase();
  const fs::path c = dir / "case.yaml";
  const fs::path run = dir / "run";
  ASSERT_EQ(
      RunRebdyn("run " + c.string() + " --revs 1 --checkpoint-every 1 --out " + run.string() + kDae)
          .exit_code,
      0);
  json checkpoint = json::parse(ReadText(run / "checkpoint.json"));
  GetParam().edit(c, checkpoint);
  std::ofstream(run / "checkpoint.json") << checkpoint.dump();
  const auto before = Contents(run);
  const auto resumed = RunRebdyn("run " + c.string() + " --resume " + run.string() +
                                 " --no-progress " + GetParam().resume_options);
  EXPECT_EQ(resumed.exit_code, 1) << resumed.output;
  EXPECT_NE(resumed.output.find("error: " + (run / "checkpoint.json").string() + ": "),
            std::string::npos)
      << resumed.output;
  EXPECT_NE(resumed.output.find(GetParam().message), std::string::npos) << resumed.output;
  auto after = Contents(run);
  after.erase("run.log");  // the refusal is logged
  auto before_but_log = before;
  before_but_log.erase("run.log");
  EXPECT_EQ(Changed(before_but_log, after), "");
}

INSTANTIATE_TEST_SUITE_P(
    EveryField, ResumeRefused,
    ::testing::Values(
        ForeignCheckpoint{"AnotherCase",
                          [](const fs::path& c, json&) {
                            std::string text = ReadText(c);
                            const std::string load = "radial_load: 4500";
                            text.replace(text.find(load), load.size(), "radial_load: 4600");
                            std::ofstream(c) << text;
                          },
                          "--formulation dae --revs 2", "case_hash = \"fnv1a64:"},
        ForeignCheckpoint{"AnotherRtol", [](const fs::path&, json&) {},
                          "--formulation dae --revs 2 --rtol 1e-5",
                          "rtol = 0.0001, this run's is 1e-05"},
        ForeignCheckpoint{"AnotherFormulation", [](const fs::path&, json&) {},
                          "--revs 2 --formulation full --integrator bdf",
                          "formulation = \"dae\", this run's is \"full\""},
        ForeignCheckpoint{
            "AnotherVersion", [](const fs::path&, json& j) { j["rebdyn_version"] = "0.0.1"; },
            "--formulation dae --revs 2", "rebdyn_version = \"0.0.1\", this run's is \"0.1.0\""},
        ForeignCheckpoint{
            "StateLongerThanTheLayout", [](const fs::path&, json& j) { j["y"].push_back(0.0); },
            "--formulation dae --revs 2", "y has 140 entries, expected state_size = 139"},
        ForeignCheckpoint{"StateAndSizeLonger",
                          [](const fs::path&, json& j) {
                            j["y"].push_back(0.0);
                            j["yp"].push_back(0.0);
                            j["state_size"] = 140;
                          },
                          "--formulation dae --revs 2", "state_size = 140, this run's is 139"},
        ForeignCheckpoint{"NanInTheState", [](const fs::path&, json& j) { j["yp"][7] = nullptr; },
                          "--formulation dae --revs 2", "yp[7] = null, expected a finite number"},
        ForeignCheckpoint{
            "OlderSchema", [](const fs::path&, json& j) { j["schema"] = "rebdyn-checkpoint-2"; },
            "--formulation dae --revs 2", "schema = \"rebdyn-checkpoint-2\", expected"},
        ForeignCheckpoint{"RowsEdited", [](const fs::path&, json& j) { j["rows"] = 20; },
                          "--formulation dae --revs 2", "rows = 20, expected k_next = 25"},
        ForeignCheckpoint{"CountersEditedTogether",
                          [](const fs::path&, json& j) {
                            for (const char* key : {"rows", "k_next"}) j[key] = 20;
                            j["statistics"]["rows"] = 20;
                          },
                          "--formulation dae --revs 2",
                          "s, expected the time of row 19 of timeseries.h5"},
        ForeignCheckpoint{"BoundaryEdited", [](const fs::path&, json& j) { j["boundary"] = 2; },
                          "--formulation dae --revs 3",
                          "expected boundary 2 x segment 0.0030000000000000001 s"},
        ForeignCheckpoint{"StatisticEdited",
                          [](const fs::path&, json& j) {
                            j["statistics"]["max_land_force"] =
                                2.0 * j["statistics"]["max_land_force"].get<double>();
                          },
                          "--formulation dae --revs 2", "statistics.max_land_force = "},
        ForeignCheckpoint{
            "EndBeforeTheCheckpoint", [](const fs::path&, json&) {}, "--formulation dae --revs 0.5",
            "the checkpoint is at t = 0.0030000000000000001 s, after this run's end at 0.0015 s"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RunFolder, ASecondRunOnALockedFolderIsRefusedAndTouchesNothing) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const fs::path run = dir / "run";
  ASSERT_EQ(RunRebdyn("run " + c + " --revs 0.2 --out " + run.string() + kDae).exit_code, 0);
  const auto before = Contents(run);
  const rebdyn::RunFolderLock held(run);  // as a run in progress holds it
  const auto second =
      RunRebdyn("run " + c + " --revs 0.2 --overwrite --out " + run.string() + kDae);
  EXPECT_EQ(second.exit_code, 1) << second.output;
  EXPECT_NE(second.output.find("the folder is in use by another rebdyn run (process " +
                               std::to_string(::getpid()) + ")"),
            std::string::npos)
      << second.output;
  EXPECT_EQ(Changed(before, Contents(run)), "");
}

TEST(RunFolder, TwoRunsAtOnceOnOneFolderLeaveTheFirstComplete) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const fs::path run = dir / "run";
  const pid_t first =
      StartRebdyn("run " + c + " --revs 2 --out " + run.string() + kDae, (dir / "first").string());
  AwaitFile(run / "run.log");  // written after the lock is taken
  const auto second = RunRebdyn("run " + c + " --revs 1 --out " + run.string() + kDae);
  EXPECT_EQ(second.exit_code, 1) << second.output;
  EXPECT_NE(second.output.find("in use by another rebdyn run (process " + std::to_string(first)),
            std::string::npos)
      << second.output;
  ASSERT_EQ(WaitRebdyn(first), 0) << ReadText(dir / "first");
  EXPECT_EQ(rebdyn::ReadTimeSeries(run / "timeseries.h5").rows(), 2 * 25 + 1);
  EXPECT_EQ(json::parse(ReadText(run / "summary.json")).at("exit_status"), "ok");
}

TEST(RunFolder, AReusedFolderIsRefusedUnlessOverwritten) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const std::string out = " --out " + (dir / "run").string() + kDae;
  ASSERT_EQ(RunRebdyn("run " + c + " --revs 1 --csv --checkpoint-every 1" + out).exit_code, 0);
  const auto before = Contents(dir / "run");
  const auto again = RunRebdyn("run " + c + " --revs 0.2" + out);
  EXPECT_EQ(again.exit_code, 1) << again.output;
  EXPECT_NE(again.output.find("the folder already holds a run's output (timeseries.h5, "
                              "timeseries.csv, summary.json, run.log, checkpoint.json); use "
                              "--overwrite to replace it or --resume"),
            std::string::npos)
      << again.output;
  EXPECT_EQ(Changed(before, Contents(dir / "run")), "");
  const auto both = RunRebdyn("run " + c + " --overwrite --resume " + (dir / "run").string());
  EXPECT_EQ(both.exit_code, 1) << both.output;
  EXPECT_NE(both.output.find("--resume excludes --overwrite"), std::string::npos) << both.output;
  // --overwrite: the stale CSV and checkpoint of the first run are gone with its other files.
  ASSERT_EQ(RunRebdyn("run " + c + " --revs 0.2 --overwrite" + out).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "run" / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(dir / "run" / "checkpoint.json"));
  EXPECT_EQ(rebdyn::ReadTimeSeries(dir / "run" / "timeseries.h5").rows(), 6);
  const std::string log = ReadText(dir / "run" / "run.log");  // the first run's log is gone
  EXPECT_EQ(log.find("rebdyn run "), log.rfind("rebdyn run ")) << log;
}

// --- full disk

TEST(FullDisk, ARunOnATinyDiskIsExitTwoWithOneLineAndNoHdf5Diagnostics) {
  const fs::path dir = FastCase();
  const rebdyn_test::TinyDisk disk(dir / "disk", "200k");
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const fs::path run = disk.path() / "run";
  const auto r = RunRebdyn("run " + (dir / "case.yaml").string() +
                           " --revs 2 --checkpoint-every 1 --out " + run.string() + kDae);
  EXPECT_EQ(r.exit_code, 2) << r.output;  // not a signal (-1), not 0
  const std::vector<std::string> errors = ErrorLines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  // The file, or one of its datasets (the write that found the disk full), then the reason.
  EXPECT_EQ(errors[0].find("error: "), 0u) << errors[0];
  EXPECT_NE(errors[0].find((run / "timeseries.h5").string()), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find(" (No space left on device); kept: no rows of timeseries.h5"),
            std::string::npos)
      << errors[0];
  EXPECT_EQ(r.output.find("HDF5-DIAG"), std::string::npos) << r.output;
  EXPECT_LT(std::count(r.output.begin(), r.output.end(), '\n'), 5) << r.output;
}

TEST(FullDisk, QuasiStaticJsonKeepsThePreviousFile) {
  const fs::path dir = FastCase();
  const rebdyn_test::TinyDisk disk(dir / "disk", "200k");
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const fs::path json_path = disk.path() / "qs.json";
  std::ofstream(json_path) << "{\"previous\": true}\n";
  disk.Fill();
  const auto r = RunRebdyn("quasistatic " + (dir / "case.yaml").string() +
                           " --speeds outer --json " + json_path.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: " + json_path.string() +
                          ": cannot write (No space left on device); the previous qs.json is "
                          "unchanged"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(ReadText(json_path), "{\"previous\": true}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(disk.path()), fs::directory_iterator()), 2);
}

// The disk fills after the first checkpoint: exit 2 naming what was kept; once there is room
// again, --resume gives the uninterrupted run's outputs bit for bit.
TEST(FullDisk, ADiskThatFillsMidRunLosesNothingOnResume) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const rebdyn_test::TinyDisk disk(dir / "disk", "4m");
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const fs::path run = disk.path() / "run";
  const std::string common = " --revs 4 --checkpoint-every 1" + std::string(kDae);
  const pid_t pid =
      StartRebdyn("run " + c + common + " --out " + run.string(), (dir / "filled.txt").string());
  AwaitFile(run / "checkpoint.json");
  disk.Fill();
  EXPECT_EQ(WaitRebdyn(pid), 2);
  const std::string output = ReadText(dir / "filled.txt");
  const std::vector<std::string> errors = ErrorLines(output);
  ASSERT_EQ(errors.size(), 1u) << output;
  EXPECT_NE(errors[0].find("No space left on device"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("checkpoint.json at t = 0.003 s (--resume continues from it)"),
            std::string::npos)
      << errors[0];
  fs::remove(disk.path() / "filler");
  const auto resumed = RunRebdyn("run " + c + common + " --resume " + run.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  ASSERT_EQ(RunRebdyn("run " + c + common + " --out " + (dir / "whole").string()).exit_code, 0);
  ExpectIdentical(dir / "whole", run);
  ExpectSameSummary(dir / "whole", run);
}

// --- signals

struct Interruption {
  const char* name;
  int signal;
  int exit_code;
  const char* after;  // the file whose appearance triggers the signal
};
void PrintTo(const Interruption& p, std::ostream* os) { *os << p.name; }

class Interrupted : public ::testing::TestWithParam<Interruption> {};

// SIGINT/SIGTERM: exit 130/143 after the current row, with a checkpoint, summary.json
// "interrupted" and a line in run.log; --resume then gives the uninterrupted run bit for bit.
TEST_P(Interrupted, RunWritesACheckpointAndResumesBitIdentically) {
  const Interruption& p = GetParam();
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const fs::path run = dir / "run";
  const std::string common = " --revs 3" + std::string(kDae);
  const pid_t pid = StartRebdyn("run " + c + common + " --checkpoint-every 1 --out " + run.string(),
                                (dir / "interrupted.txt").string());
  AwaitFile(run / p.after);
  ASSERT_EQ(::kill(pid, p.signal), 0);
  ASSERT_EQ(WaitRebdyn(pid), p.exit_code) << ReadText(dir / "interrupted.txt");
  const json summary = json::parse(ReadText(run / "summary.json"));
  EXPECT_EQ(summary.at("exit_status"), "interrupted");
  EXPECT_EQ(summary.at("exit_code"), p.exit_code);
  const std::string signal_name = p.signal == SIGINT ? "SIGINT" : "SIGTERM";
  EXPECT_NE(ReadText(run / "run.log").find("interrupted by " + signal_name), std::string::npos);
  EXPECT_LT(summary.at("shaft_revolutions").get<double>(), 3.0);
  const auto resumed = RunRebdyn("run " + c + common + " --resume " + run.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  ASSERT_EQ(RunRebdyn("run " + c + common + " --out " + (dir / "whole").string()).exit_code, 0);
  ExpectIdentical(dir / "whole", run);
  ExpectSameSummary(dir / "whole", run);
}

INSTANTIATE_TEST_SUITE_P(
    BothSignals, Interrupted,
    ::testing::Values(Interruption{"SigintAfterACheckpoint", SIGINT, 130, "checkpoint.json"},
                      Interruption{"SigtermAfterACheckpoint", SIGTERM, 143, "checkpoint.json"},
                      Interruption{"SigintBeforeTheFirstBoundary", SIGINT, 130, "run.log"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
