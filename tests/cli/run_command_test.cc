// End-to-end tests of `rebdyn run`: outputs, exit codes and bit-identical checkpoint/resume.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "src/io/case_reader.h"
#include "src/io/time_series.h"
#include "tests/cli/run_case.h"
#include "tests/cli/run_rebdyn.h"

namespace {

namespace fs = std::filesystem;

using rebdyn_cli_test::ExpectIdentical;
using rebdyn_cli_test::ExpectSameSummary;
using rebdyn_cli_test::FastCase;
using rebdyn_cli_test::ReadText;
using rebdyn_cli_test::RunRebdyn;

// Runs `revs` revolutions of DIR/case.yaml into DIR/a and `part` into DIR/b (with `options`,
// which checkpoint every revolution), resumes DIR/b to `revs`, and expects both folders the
// same: time series, final checkpoint and every summary field but the clocks.
void ExpectResumeIsBitIdentical(const fs::path& dir, const std::string& options, int revs,
                                int part) {
  const std::string c = (dir / "case.yaml").string();
  const auto a = RunRebdyn("run " + c + " --revs " + std::to_string(revs) + options + " --out " +
                           (dir / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(RunRebdyn("run " + c + " --revs " + std::to_string(part) + options + " --out " +
                      (dir / "b").string())
                .exit_code,
            0);
  const auto resumed = RunRebdyn("run " + c + " --revs " + std::to_string(revs) + options +
                                 " --resume " + (dir / "b").string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  ExpectIdentical(dir / "a", dir / "b");
  EXPECT_EQ(ReadText(dir / "a" / "checkpoint.json"), ReadText(dir / "b" / "checkpoint.json"));
  ExpectSameSummary(dir / "a", dir / "b");
}

// Every formulation with its integrator: run 4 revs; run 2 revs with a checkpoint, resume to 4
// revs; the time series, the final checkpoints (state, workspace, statistics, counters) and every
// summary field but the clocks are identical.
class ResumeTest : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(ResumeTest, ResumedRunIsBitIdenticalToAnUninterruptedOne) {
  const fs::path dir = FastCase();
  const std::string common = std::string(" --formulation ") + GetParam().first + " --integrator " +
                             GetParam().second + " --checkpoint-every 1 --no-progress";
  ExpectResumeIsBitIdentical(dir, common, 4, 2);
  if (HasFatalFailure()) return;
  // The running statistics continue from the checkpoint: the resumed run's maxima and mean cage
  // speed are those of its whole time series, and the largest land force comes before the
  // checkpoint (rev 2; the largest pocket force after it), so that a resume that dropped the
  // land force's running maximum would be seen here and above.
  const rebdyn::TimeSeriesData d = rebdyn::ReadTimeSeries(dir / "b" / rebdyn::kTimeSeriesFileName);
  const nlohmann::json summary = nlohmann::json::parse(ReadText(dir / "b" / "summary.json"));
  const auto& land = d.Channel("cage_land/normal_force");
  const auto& pocket = d.Channel("ball_cage/normal_force");
  const auto& cage = d.Channel("cage/angular_velocity_x");
  const double t_checkpoint = 2.0 * 60.0 / 20000.0;  // 2 revs at 20 000 rpm [s]
  double land_max = 0, land_max_before = 0, pocket_max = 0, cage_sum = 0;
  for (std::int64_t i = 0; i < d.rows(); ++i) {
    const bool before = d.time[i] <= t_checkpoint * (1 + 1e-9);
    for (int k = 0; k < land.channel.width(); ++k) {
      land_max = std::max(land_max, land.at(i, k));
      if (before) land_max_before = std::max(land_max_before, land.at(i, k));
    }
    for (int k = 0; k < pocket.channel.width(); ++k) {
      pocket_max = std::max(pocket_max, std::fabs(pocket.at(i, k)));
    }
    cage_sum += cage.at(i);
  }
  EXPECT_EQ(summary.at("max_cage_land_force_N").get<double>(), land_max);
  EXPECT_EQ(summary.at("max_ball_cage_force_N").get<double>(), pocket_max);
  EXPECT_EQ(land_max_before, land_max);
  // Summed in the same order as the run's running sum: equal to rounding of the division.
  const double mean_rpm = cage_sum / static_cast<double>(d.rows()) * 30.0 / M_PI;
  EXPECT_NEAR(summary.at("mean_cage_speed_rpm").get<double>(), mean_rpm, 1e-12 * mean_rpm);
}

INSTANTIATE_TEST_SUITE_P(EveryFormulation, ResumeTest,
                         ::testing::Values(std::pair{"dae", "ida"}, std::pair{"constrained", "erk"},
                                           std::pair{"full", "bdf"}),
                         [](const auto& info) {
                           return std::string(info.param.first) + "_" + info.param.second;
                         });

// The engine case with its outer ring free on a housing support (docs/physics.md §10.4): the run
// starts the ring where the support carries the load, K⁻¹F ≈ (90, 0, 22.5) µm; on average its
// support carries what the balls put on it; a resumed run is bit-identical to an uninterrupted
// one.
TEST(RunCommand, FreeOuterRingCarriesTheLoadToItsSupportAndResumesBitIdentically) {
  const fs::path dir = FastCase(
      "inner_ring_motion: prescribed",
      "inner_ring_motion: prescribed\n  outer_ring_motion: free\n  outer_ring_support: "
      "{axial_stiffness: 2.0e8, radial_stiffness: 2.0e8, tilt_stiffness: 2.0e6, "
      "damping_ratio: 0.05}");
  ExpectResumeIsBitIdentical(dir, " --formulation dae --checkpoint-every 1 --no-progress", 3, 2);
  if (HasFatalFailure()) return;
  EXPECT_NE(ReadText(dir / "a" / "run.log").find("outer ring free on its housing support"),
            std::string::npos);
  const rebdyn::TimeSeriesData d = rebdyn::ReadTimeSeries(dir / "a" / rebdyn::kTimeSeriesFileName);
  const auto& position = d.Channel("outer_ring/position");
  const auto& force = d.Channel("bearing/outer_ring_force");
  const double k = 2.0e8;  // N/m
  // Over the run the ring's mean acceleration and velocity vanish, so its support's mean force
  // K p̄ is the mean load the balls put on it (±1 %); that load is the applied one within 10 %
  // (the prescribed inner ring's reaction varies with the balls' and the cage's dynamics: the
  // same case with a fixed outer ring gives 16 990 N and 4756 N).
  const double applied[3] = {18000.0, 0.0, 4500.0};  // N
  for (int j = 0; j < 3; j += 2) {
    double p = 0, f = 0;
    for (std::int64_t i = 0; i < d.rows(); ++i) {
      p += position.at(i, j) / static_cast<double>(d.rows());
      f += force.at(i, j) / static_cast<double>(d.rows());
    }
    EXPECT_NEAR(k * p, f, 0.01 * f) << j;
    EXPECT_NEAR(f, applied[j], 0.1 * applied[j]) << j;
  }
}

// The engine case under a schedule of the inner-ring speed (docs/contracts.md "Operating
// schedule"): a ramp 20 000 → 21 000 rpm over 0.7 revolutions (a kink between output rows), held
// to revolution 1, a step to 20 500 rpm there (on a segment boundary) and a ramp down to 20 000 rpm
// at revolution 2.5 (after a checkpoint at revolution 2).
const char* kSpeedSchedule = R"(
schedule:
  by: revolutions
  points:
    - {at: 0}
    - {at: 0.7, inner_speed_rpm: 21000}
    - {at: 1}
    - {at: 1, inner_speed_rpm: 20500}
    - {at: 2.5, inner_speed_rpm: 20000}
solver:)";

fs::path ScheduledCase() { return FastCase("\nsolver:", kSpeedSchedule); }

// Every formulation: a scheduled run resumed from a checkpoint inside a ramp is bit-identical to
// the uninterrupted one, and crosses the breakpoint after the checkpoint as it does.
TEST_P(ResumeTest, ScheduledRunResumesBitIdentically) {
  const fs::path dir = ScheduledCase();
  const std::string common = std::string(" --formulation ") + GetParam().first + " --integrator " +
                             GetParam().second + " --checkpoint-every 1 --no-progress";
  ExpectResumeIsBitIdentical(dir, common, 3, 2);
  if (HasFatalFailure()) return;
  const std::string log = ReadText(dir / "b" / "run.log");
  EXPECT_NE(log.find("(revolution 2.5)"), std::string::npos) << log;
  // The schedule ends at revolution 2.5: a 3-revolution run has no whole revolution after it.
  const nlohmann::json st =
      nlohmann::json::parse(ReadText(dir / "a" / "summary.json")).at("steady_state");
  EXPECT_NE(st.at("error").get<std::string>().find("before the schedule's last point"),
            std::string::npos)
      << st;
}

// The integrator stops at each breakpoint and restarts there (run.log names the time and
// revolution of each), the inner-speed channel follows the schedule, the race angular
// acceleration is the ramp's, and the statistics start after the schedule's last point.
TEST(RunCommand, ScheduledRunStopsAtEveryBreakpointAndRecordsTheSpeed) {
  const fs::path dir = ScheduledCase();
  const std::string c = (dir / "case.yaml").string();
  const auto run = RunRebdyn("run " + c + " --formulation dae --revs 7 --output-digits 16" +
                             " --no-progress --out " + (dir / "r").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const rebdyn::BearingCase bc = rebdyn::ReadCaseFile(c);
  const rebdyn::OperatingConditions& op = bc.operating;
  const std::vector<double>& breaks = op.schedule.breakpoints();
  ASSERT_EQ(breaks.size(), 3u);
  const std::string log = ReadText(dir / "r" / "run.log");
  for (const char* revolution : {"(revolution 0.7)", "(revolution 1)", "(revolution 2.5)"}) {
    EXPECT_NE(log.find(revolution), std::string::npos) << revolution << "\n" << log;
  }
  // Logged with 17 digits: the restart times are the breakpoints to rounding.
  size_t at = 0;
  for (const double t_b : breaks) {
    at = log.find("schedule: t = ", at);
    ASSERT_NE(at, std::string::npos) << log;
    at += 14;
    EXPECT_NEAR(std::stod(log.substr(at)), t_b, 4e-16 * t_b);
  }
  const rebdyn::TimeSeriesData d = rebdyn::ReadTimeSeries(dir / "r" / rebdyn::kTimeSeriesFileName);
  const auto& speed = d.Channel("bearing/inner_speed");
  const auto& acceleration = d.Channel("bearing/inner_acceleration");
  const double rpm = 2.0 * M_PI / 60.0;
  double peak = 0.0;
  for (std::int64_t i = 0; i < d.rows(); ++i) {
    const rebdyn::OperatingPoint p = op.At(d.time[i]);
    EXPECT_NEAR(speed.at(i), p.inner_speed, 1e-13 * p.inner_speed) << d.time[i];
    EXPECT_EQ(acceleration.at(i), p.inner_acceleration) << d.time[i];
    peak = std::max(peak, speed.at(i));
  }
  EXPECT_NEAR(speed.at(0), 20000 * rpm, 1e-9);
  EXPECT_NEAR(peak, 21000 * rpm, 1e-9);
  EXPECT_NEAR(speed.at(d.rows() - 1), 20000 * rpm, 1e-9);
  // The first ramp: 1000 rpm over 0.7 revolutions at a mean 20 500 rpm, Δt = 4π 0.7/(ω_1 + ω_2).
  const double ramp = 4 * M_PI * 0.7 / (41000 * rpm);
  EXPECT_NEAR(breaks[0], ramp, 1e-15);
  EXPECT_NEAR(acceleration.at(1), 1000 * rpm / ramp, 1e-9);
  const nlohmann::json summary = nlohmann::json::parse(ReadText(dir / "r" / "summary.json"));
  const nlohmann::json& st = summary.at("steady_state");
  EXPECT_NEAR(st.at("schedule_end_revolutions").get<double>(), 2.5, 1e-9);
  EXPECT_GE(st.at("settle_revolutions").get<double>(), 3.0);
  EXPECT_NE(st.at("settle_source").get<std::string>().find("after the schedule's last point"),
            std::string::npos)
      << st;
  EXPECT_NEAR(summary.at("shaft_revolutions").get<double>(), 7.0, 1e-9);
  // The epicyclic speed of the statistics is at the schedule's last speed, 20 000 rpm.
  EXPECT_NEAR(st.at("epicyclic_cage_speed_rpm").get<double>(), 8967.0, 2.0);
}

// A schedule that changes nothing (one point, the case's operating values; or points that hold
// them) gives a run identical to the run without one: every dataset equal.
TEST(RunCommand, ConstantScheduleRunsAsWithoutSchedule) {
  const fs::path plain = FastCase();
  const fs::path held = plain / "held";
  fs::create_directories(held);
  std::string text = ReadText(plain / "case.yaml");
  text.replace(text.find("\nsolver:"), 8, R"(
schedule:
  by: time_s
  points:
    - {at: 0, inner_speed_rpm: 20000, axial_load: 18000, radial_load: 4500}
    - {at: 1e-3}
    - {at: 2e-3, inner_speed_rpm: 20000}
solver:)");
  std::ofstream(held / "case.yaml") << text;
  for (const fs::path& dir : {plain, held}) {
    const auto run =
        RunRebdyn("run " + (dir / "case.yaml").string() +
                  " --formulation dae --revs 1.5 --no-progress --out " + (dir / "r").string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  const rebdyn::TimeSeriesData a =
      rebdyn::ReadTimeSeries(plain / "r" / rebdyn::kTimeSeriesFileName);
  const rebdyn::TimeSeriesData b = rebdyn::ReadTimeSeries(held / "r" / rebdyn::kTimeSeriesFileName);
  ASSERT_GT(a.rows(), 10);
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.channels.size(), b.channels.size());
  for (size_t k = 0; k < a.channels.size(); ++k) {
    EXPECT_EQ(a.channels[k].channel.name, b.channels[k].channel.name);
    EXPECT_TRUE(a.channels[k].values == b.channels[k].values) << a.channels[k].channel.name;
  }
}

// The balls' terms are evaluated on 1, 2 or 3 threads with the reductions in ball order: every
// formulation's time series and checkpoint are the same bit for bit.
TEST_P(ResumeTest, OutputsDoNotDependOnTheThreadCount) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const std::string common = std::string(" --formulation ") + GetParam().first + " --integrator " +
                             GetParam().second + " --revs 1 --checkpoint-every 1 --no-progress";
  for (const char* threads : {"1", "2", "3"}) {
    const auto run = RunRebdyn("run " + c + common + " --threads " + threads + " --out " +
                               (dir / threads).string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  for (const char* threads : {"2", "3"}) {
    ExpectIdentical(dir / "1", dir / threads);
    EXPECT_EQ(ReadText(dir / "1" / "checkpoint.json"), ReadText(dir / threads / "checkpoint.json"));
  }
  EXPECT_NE(ReadText(dir / "3" / "run.log").find("threads: 3"), std::string::npos);
}

// The power the drag of the balls and the lands dissipate in a dynamic run, row by row from the
// time series, against the laws written out here (textbook forms; the same laws as the quasi-
// static check in tests/quasistatic/closed_forms_test.cc): per ball Schiller–Naumann drag in
// Newton's regime (Re ≈ 1800), F_d v with F_d = ½ ρ_e 0.44 (π D²/4) v² at v = ω_cage d_m/2, plus
// the churning 8π η_e (D/2)³ |ω_b|²; per land Petroff's 2π η R³ L Δω²/C over √(1 − ε²) (Ocvirk
// film, ε = (C − h_min)/C from cage_land/min_film), Δω = ω_inner − ω_cage, in every row where
// both lands' ε < 0.9 (no soft clip, no metal friction), and at least the centred Petroff power in
// every row. Measured: drag + churning within 5.2e-4 over revolution 2 (asserted 5e-3: the
// balls' orbital speed is the cage's only on average, their radius d_m/2 only to 1e-4), the lands
// to 4e-16 in the 20 of 51 rows with both lands below ε = 0.9 (asserted 1e-6). Doubling the ball
// drag moves the first by 95 %, removing the land drag zeroes the second. (This test found that
// the run's power loss left out the balls' churning, 4 % of the drag: observables.cc.)
TEST(RunCommand, BallAndLandDragPowerAreTheirLawsRowByRow) {
  const fs::path dir = FastCase();
  // --output-digits 16: the rows as computed, so the laws hold to rounding.
  const auto run = RunRebdyn("run " + (dir / "case.yaml").string() +
                             " --formulation dae --revs 2 --output-digits 16 --no-progress --out " +
                             (dir / "r").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const rebdyn::TimeSeriesData d = rebdyn::ReadTimeSeries(dir / "r" / rebdyn::kTimeSeriesFileName);
  const auto& power = d.Channel("bearing/power_loss_by_interaction");  // race, pocket, drag, land
  const auto& cage = d.Channel("cage/angular_velocity_x");
  const auto& film = d.Channel("cage_land/min_film");
  const auto& wx = d.Channel("ball/angular_velocity_x");
  const auto& wy = d.Channel("ball/angular_velocity_y");
  const auto& wz = d.Channel("ball/angular_velocity_z");
  // data/cases/engine_100mm.yaml
  const double shaft = 20000.0 * 2.0 * M_PI / 60.0, dm = 0.14, ball = 0.01905;
  const double rho = 10.0, eta_mix = 7.12466e-3, eta_land = 7.12466e-3;
  const double land_r = 6.4235e-2, land_w = 4.0e-3, land_c = 6.485e-2 - 6.4235e-2;
  const double churning = 8.0 * M_PI * eta_mix * std::pow(0.5 * ball, 3);
  double drag_run = 0, drag_law = 0;
  int exact_rows = 0;
  for (std::int64_t i = 1; i < d.rows(); ++i) {
    const double v = cage.at(i) * 0.5 * dm;
    double drag = 0;
    for (int j = 0; j < wx.channel.width(); ++j) {
      drag += 0.5 * rho * 0.44 * (M_PI * ball * ball / 4.0) * v * v * v +
              churning * (std::pow(wx.at(i, j), 2) + std::pow(wy.at(i, j), 2) +
                          std::pow(wz.at(i, j), 2));
    }
    ASSERT_GT(rho * v * ball / eta_mix, 1200.0);
    if (d.time[i] > 2.0 * M_PI / shaft) {
      drag_run += power.at(i, 2);
      drag_law += drag;
    }
    const double dw = shaft - cage.at(i);
    const double centred = 2.0 * M_PI * eta_land * std::pow(land_r, 3) * land_w * dw * dw / land_c;
    EXPECT_GE(power.at(i, 3), 2.0 * centred * (1.0 - 1e-9)) << d.time[i];
    double ocvirk = 0;
    bool centred_enough = true;
    for (int l = 0; l < 2; ++l) {
      const double eps = (land_c - film.at(i, l)) / land_c;
      centred_enough = centred_enough && eps < 0.9;
      ocvirk += centred / std::sqrt(1.0 - eps * eps);
    }
    if (centred_enough) {
      ++exact_rows;
      EXPECT_NEAR(power.at(i, 3), ocvirk, 1e-6 * ocvirk) << d.time[i];
    }
  }
  EXPECT_NEAR(drag_run, drag_law, 5e-3 * drag_law);
  EXPECT_GE(exact_rows, 10);
}

// summary.json "steady_state" against the run's own time series, recomputed here from the
// definitions (src/analysis/steady_state.h): rows after --settle, rectangle rule; the power by
// interaction adds up to the total in every row; --settle beyond the run is bad input.
TEST(RunCommand, SteadyStateStatisticsAreThoseOfTheTimeSeries) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const auto run = RunRebdyn("run " + c + " --formulation dae --revs 4 --settle 1 --no-progress" +
                             " --out " + (dir / "r").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("steady state over 3 revolutions from revolution 1"),
            std::string::npos)
      << run.output;
  const nlohmann::json st =
      nlohmann::json::parse(ReadText(dir / "r" / "summary.json")).at("steady_state");
  const rebdyn::TimeSeriesData d = rebdyn::ReadTimeSeries(dir / "r" / rebdyn::kTimeSeriesFileName);
  const double shaft = 20000.0 * 2.0 * M_PI / 60.0;
  const double t_settle = 2.0 * M_PI / shaft;
  const auto& y = d.Channel("cage/position_y");
  const auto& z = d.Channel("cage/position_z");
  const auto& w = d.Channel("cage/angular_velocity_x");
  const auto& pocket = d.Channel("ball_cage/normal_force");
  const auto& power = d.Channel("bearing/power_loss_by_interaction");
  const auto& total = d.Channel("bearing/power_loss");
  double duration = 0, cage = 0, whirl = 0, pocket2 = 0, drag = 0;
  for (std::int64_t i = 1; i < d.rows(); ++i) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) sum += power.at(i, k);
    // Each value is stored with 14 significand bits (--output-digits 4): relative error
    // <= 2^-15 + 2^-24 per value, so the stored sum and total differ by at most twice that.
    EXPECT_NEAR(sum, total.at(i), 2 * (std::ldexp(1.0, -15) + std::ldexp(1.0, -24)) * total.at(i))
        << i;
    if (d.time[i] <= t_settle * (1 + 1e-9)) continue;
    const double dt = d.time[i] - d.time[i - 1];
    duration += dt;
    cage += w.at(i) * dt;
    whirl += std::remainder(std::atan2(z.at(i), y.at(i)) - std::atan2(z.at(i - 1), y.at(i - 1)),
                            2 * M_PI);
    for (int j = 0; j < pocket.channel.width(); ++j) pocket2 += std::pow(pocket.at(i, j), 2) * dt;
    drag += power.at(i, 2) * dt;
  }
  // Peaks: every row's peak channel holds at least its sample (the steps between rows are
  // included), and the statistics' peaks are the largest peaks after --settle; an impact falls
  // between two rows, so the true peak exceeds the largest sample.
  const auto& pocket_peak = d.Channel("ball_cage/peak_normal_force");
  const auto& land = d.Channel("cage_land/normal_force");
  const auto& land_peak = d.Channel("cage_land/peak_normal_force");
  double pocket_max = 0, land_max = 0, pocket_sampled_max = 0;
  for (std::int64_t i = 0; i < d.rows(); ++i) {
    for (int j = 0; j < pocket.channel.width(); ++j) {
      EXPECT_GE(std::fabs(pocket_peak.at(i, j)), std::fabs(pocket.at(i, j))) << i << " " << j;
      if (d.time[i] <= t_settle * (1 + 1e-9)) continue;
      pocket_max = std::max(pocket_max, std::fabs(pocket_peak.at(i, j)));
      pocket_sampled_max = std::max(pocket_sampled_max, std::fabs(pocket.at(i, j)));
    }
    for (int k = 0; k < land.channel.width(); ++k) {
      EXPECT_GE(land_peak.at(i, k), land.at(i, k)) << i << " " << k;
      if (d.time[i] > t_settle * (1 + 1e-9)) land_max = std::max(land_max, land_peak.at(i, k));
    }
  }
  EXPECT_EQ(st.at("pocket_force_peak_N").get<double>(), pocket_max);
  EXPECT_EQ(st.at("land_force_peak_N").get<double>(), land_max);
  // The largest impact falls between rows (by how much depends on the impact pattern, which
  // moves with any change at rounding level: 1.18 times the largest sample on 2026-12-21).
  EXPECT_GT(pocket_max, 1.1 * pocket_sampled_max);
  EXPECT_EQ(st.at("settle_revolutions").get<double>(), 1.0);
  EXPECT_FALSE(st.at("settle_detected").get<bool>());
  EXPECT_NEAR(st.at("revolutions").get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(st.at("duration_s").get<double>(), duration, 1e-12);
  EXPECT_NEAR(st.at("cage_speed_rpm").get<double>(), cage / duration * 30 / M_PI, 1e-9);
  EXPECT_NEAR(st.at("whirl_speed_rpm").get<double>(), whirl / duration * 30 / M_PI, 1e-9);
  EXPECT_NEAR(st.at("pocket_force_rms_N").get<double>(),
              std::sqrt(pocket2 / (duration * pocket.channel.width())), 1e-9);
  EXPECT_NEAR(st.at("power_loss_drag_W").get<double>(), drag / duration, 1e-9);
  EXPECT_NEAR(st.at("cage_skid").get<double>(),
              1.0 - st.at("cage_speed_rpm").get<double>() /
                        st.at("epicyclic_cage_speed_rpm").get<double>(),
              1e-12);
  // The engine case's kinematic cage speed at the start's contact angles (spectrum.h):
  // 8967 rpm, within 0.2 % of the textbook epicyclic speed at 25° (8979 rpm).
  EXPECT_NEAR(st.at("epicyclic_cage_speed_rpm").get<double>(), 8967.0, 2.0);
  const auto late = RunRebdyn("run " + c + " --formulation dae --revs 2 --settle 2 --no-progress" +
                              " --out " + (dir / "late").string());
  EXPECT_EQ(late.exit_code, 1) << late.output;
  EXPECT_NE(late.output.find("--settle = 2 [rev] is out of range: allowed [0, 2)"),
            std::string::npos)
      << late.output;
}

// Provenance: summary.json and the root attributes of timeseries.h5 carry the version, commit,
// command line, case text and hash, and solver options; the rows have /time as their dimension
// scale and are written uncompressed (time_series.h: why).
TEST(RunCommand, RunsRecordWhereTheyComeFrom) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const std::string out = (dir / "p").string();
  const auto run = RunRebdyn("run " + c + " --formulation dae --revs 0.2 --no-progress --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json p = nlohmann::json::parse(ReadText(dir / "p" / "summary.json")).at("provenance");
  EXPECT_EQ(p.at("case_text").get<std::string>(), ReadText(dir / "case.yaml"));
  EXPECT_EQ(p.at("case_hash").get<std::string>().rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(p.at("case_file").get<std::string>(), c);
  EXPECT_NE(p.at("command_line").get<std::string>().find(" run " + c + " --formulation dae --revs 0.2"),
            std::string::npos)
      << p.dump(1);
  EXPECT_EQ(p.at("git_commit").get<std::string>().size(), 12u);
  EXPECT_EQ(p.at("solver_options").at("formulation"), "dae");
  EXPECT_EQ(p.at("solver_options").at("rtol"), 1e-4);
  const rebdyn::TimeSeriesData d = rebdyn::ReadTimeSeries(dir / "p" / rebdyn::kTimeSeriesFileName);
  for (const char* key : {"rebdyn_version", "git_commit", "command_line", "case_hash", "case_text"}) {
    EXPECT_EQ(d.file_attributes.at(key), p.at(key).get<std::string>()) << key;
  }
  EXPECT_EQ(nlohmann::json::parse(d.file_attributes.at("solver_options")), p.at("solver_options"));
  const hid_t f = H5Fopen((dir / "p" / rebdyn::kTimeSeriesFileName).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t time = H5Dopen2(f, "time", H5P_DEFAULT);
  const hid_t load = H5Dopen2(f, "ball/inner_load", H5P_DEFAULT);
  EXPECT_GT(H5DSis_scale(time), 0);
  EXPECT_GT(H5DSis_attached(load, time, 0), 0);
  // Default storage (--output-digits 4): float32 rounded to 14 significand bits, shuffled and
  // deflated, the partial last chunk unfiltered; /time float64.
  EXPECT_EQ(d.file_attributes.at("significand_bits"), "14");
  EXPECT_EQ(p.at("solver_options").at("output_digits"), 4);
  const hid_t dcpl = H5Dget_create_plist(load);
  ASSERT_EQ(H5Pget_nfilters(dcpl), 2);
  auto filter = [dcpl](unsigned index) {
    unsigned flags = 0, config = 0, level = 0;
    size_t elements = 1;  // in: room for one parameter (deflate's level); out: its count
    return H5Pget_filter2(dcpl, index, &flags, &elements, &level, 0, nullptr, &config);
  };
  EXPECT_EQ(filter(0), H5Z_FILTER_SHUFFLE);
  EXPECT_EQ(filter(1), H5Z_FILTER_DEFLATE);
  unsigned chunk_options = 0;
  EXPECT_GE(H5Pget_chunk_opts(dcpl, &chunk_options), 0);
  EXPECT_EQ(chunk_options, H5D_CHUNK_DONT_FILTER_PARTIAL_CHUNKS);
  H5Pclose(dcpl);
  const hid_t load_type = H5Dget_type(load), time_type = H5Dget_type(time);
  EXPECT_EQ(H5Tget_size(load_type), 4u);
  EXPECT_EQ(H5Tget_size(time_type), 8u);
  H5Tclose(load_type);
  H5Tclose(time_type);
  for (std::int64_t i = 0; i < d.rows(); ++i) {
    const double v = d.Channel("ball/inner_load").at(i, 0);
    EXPECT_EQ(rebdyn::RoundToStored(v, 14), v) << i;
  }
  H5Dclose(load);
  H5Dclose(time);
  H5Fclose(f);
}

// `rebdyn compare`: over the same window the statistics are each run's own summary values, the
// relative differences are (x − x₁)/|x₁|; a folder that holds no run is bad input naming it.
TEST(CompareCommand, StatisticsOfEachRunSideBySide) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const std::string common = " --formulation dae --revs 3 --settle 1 --no-progress --out ";
  ASSERT_EQ(RunRebdyn("run " + c + common + (dir / "a").string()).exit_code, 0);
  ASSERT_EQ(RunRebdyn("run " + c + common + (dir / "b").string() + " --rtol 1e-5").exit_code, 0);
  const auto r = RunRebdyn("compare " + (dir / "a").string() + " " + (dir / "b").string() +
                           " --settle 1 --no-plot --out " + (dir / "cmp").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("statistics over --settle 1"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(ReadText(dir / "cmp" / "compare.json"));
  const nlohmann::json sa =
      nlohmann::json::parse(ReadText(dir / "a" / "summary.json")).at("steady_state");
  const nlohmann::json sb =
      nlohmann::json::parse(ReadText(dir / "b" / "summary.json")).at("steady_state");
  int checked = 0;
  for (const auto& m : j.at("metrics")) {
    const std::string key = m.at("key");
    if (!sa.contains(key)) continue;
    const double a = m.at("values")[0], b = m.at("values")[1];
    EXPECT_EQ(a, sa.at(key).get<double>()) << key;
    EXPECT_EQ(b, sb.at(key).get<double>()) << key;
    if (a != 0.0) {
      EXPECT_DOUBLE_EQ(m.at("relative_to_first")[1].get<double>(), (b - a) / std::fabs(a)) << key;
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
  EXPECT_TRUE(fs::exists(dir / "cmp" / "compare.csv"));
  const auto bad = RunRebdyn("compare " + (dir / "a").string() + " " + dir.string() +
                             " --no-plot --out " + (dir / "cmp2").string());
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find((dir / "summary.json").string() + ": cannot open file"),
            std::string::npos)
      << bad.output;
}

TEST(RunCommand, VersionNamesTheProjectVersionAndCommit) {
  const auto v = RunRebdyn("--version");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_EQ(v.output.rfind("rebdyn 0.1.0 (git commit ", 0), 0u) << v.output;
}

TEST(RunCommand, ACorruptCheckpointIsBadInputAndKeepsTheRun) {
  // A truncated checkpoint is exit 1 naming the file; the run's time series is not touched.
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const std::string common = " --formulation dae --checkpoint-every 1 --no-progress";
  ASSERT_EQ(
      RunRebdyn("run " + c + " --revs 1" + common + " --out " + (dir / "b").string()).exit_code, 0);
  const std::string rows = ReadText(dir / "b" / "timeseries.h5");
  const std::string text = ReadText(dir / "b" / "checkpoint.json");
  std::ofstream(dir / "b" / "checkpoint.json") << text.substr(0, text.size() / 2);
  const auto resumed =
      RunRebdyn("run " + c + " --revs 2" + common + " --resume " + (dir / "b").string());
  EXPECT_EQ(resumed.exit_code, 1) << resumed.output;
  EXPECT_NE(resumed.output.find("checkpoint.json: not a complete checkpoint"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(ReadText(dir / "b" / "timeseries.h5"), rows);
}

TEST(RunCommand, WritesTheSummaryAndRejectsBadOptions) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  ASSERT_EQ(RunRebdyn("run " + c +
                      " --formulation full --integrator erk --revs 0.2 --no-progress"
                      " --out " +
                      (dir / "full").string())
                .exit_code,
            0);
  nlohmann::json s;
  std::ifstream(dir / "full" / "summary.json") >> s;
  EXPECT_EQ(s.at("exit_status"), "ok");
  EXPECT_NEAR(s.at("shaft_revolutions").get<double>(), 0.2, 1e-12);
  EXPECT_GT(s.at("steps").get<long>(), 10);
  // The cage starts at the quasi-static speed (8985 rpm with this quadrature ± 1 %).
  EXPECT_NEAR(s.at("mean_cage_speed_rpm").get<double>(), 8985.0, 90.0);
  const auto wrong = RunRebdyn("run " + c + " --formulation dae --integrator bdf");
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.output.find("--formulation dae integrates with --integrator ida"),
            std::string::npos);
  // Command-line numbers are checked like case values: NaN, 0 and negatives are bad input
  // naming the option and the value (they used to fall back to the case's values).
  for (const std::string option :
       {"--revs nan", "--revs 0", "--rtol nan", "--rtol 0", "--t-end -1", "--threads 0"}) {
    const auto bad = RunRebdyn("run " + c + " " + option + " --out " + (dir / "bad").string());
    EXPECT_EQ(bad.exit_code, 1) << option << ": " << bad.output;
    EXPECT_NE(bad.output.find(option.substr(0, option.find(' '))), std::string::npos)
        << option << ": " << bad.output;
  }
  const auto missing = RunRebdyn("run " + c + " --revs 1 --resume " + (dir / "nowhere").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("no checkpoint to resume from"), std::string::npos)
      << missing.output;
}

// --output-interval [s] overrides the case's solver.output_interval (1 T* = 121.843 µs): one
// revolution at 20 000 rpm (3 ms) at 70 µs is 43 outputs after the start, at k × 70 µs and
// the last at t_end; the checkpoint records the interval and a resume with another (given, or
// the case's) is refused naming the field; 0, negatives and NaN are bad input.
TEST(RunCommand, OutputIntervalSetsTheRowSpacing) {
  const fs::path dir = FastCase();
  const std::string c = (dir / "case.yaml").string();
  const std::string common = " --formulation dae --checkpoint-every 1 --no-progress";
  const auto run = RunRebdyn("run " + c + " --revs 1 --output-interval 7e-5" + common + " --out " +
                             (dir / "a").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const rebdyn::TimeSeriesData d = rebdyn::ReadTimeSeries(dir / "a" / rebdyn::kTimeSeriesFileName);
  ASSERT_EQ(d.rows(), 44);
  for (int k = 0; k < 43; ++k) EXPECT_NEAR(d.time[k], k * 7e-5, 1e-12 * 7e-5) << k;
  EXPECT_NEAR(d.time[43], 60.0 / 20000.0, 1e-12);
  EXPECT_NE(ReadText(dir / "a" / "run.log").find("output interval: 7e-05 s (--output-interval)"),
            std::string::npos);
  for (const std::string interval : {" --output-interval 5e-5", ""}) {
    const auto other = RunRebdyn("run " + c + " --revs 2" + interval + common + " --resume " +
                                 (dir / "a").string());
    EXPECT_EQ(other.exit_code, 1) << other.output;
    const std::string expected = interval.empty() ? "0.000121" : "5e-05";
    EXPECT_NE(
        other.output.find("checkpoint.json: output_interval = 7e-05, this run's is " + expected),
        std::string::npos)
        << other.output;
  }
  for (const std::string value : {"0", "-1e-5", "nan", "1e-5s"}) {
    const auto bad = RunRebdyn("run " + c + " --output-interval " + value);
    EXPECT_EQ(bad.exit_code, 1) << value;
    EXPECT_NE(bad.output.find("--output-interval: must be a number > 0, got " + value),
              std::string::npos)
        << bad.output;
  }
}

}  // namespace

namespace {

TEST(QuasiStaticCommand, JsonHasTheContractKeysWithTheSolution) {
  // DESIGN.md §6 JSON contract, on the fast (race-control) hypothesis.
  const fs::path dir = FastCase();
  const fs::path json = dir / "qs.json";
  const auto qs = RunRebdyn("quasistatic " + (dir / "case.yaml").string() +
                            " --speeds outer --json " + json.string());
  ASSERT_EQ(qs.exit_code, 0) << qs.output;
  EXPECT_NE(qs.output.find("Rolling elements"), std::string::npos);
  nlohmann::json j;
  std::ifstream(json) >> j;
  for (const char* key : {"cage_speed_rpm", "inner_ring_displacement", "reaction_moment_Nm",
                          "operating_clearance", "life_L10_h", "power_loss_W", "balls"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"axial", "radial", "tilt_deg"}) {
    EXPECT_TRUE(j["inner_ring_displacement"].contains(key)) << key;
  }
  ASSERT_EQ(j["balls"].size(), 18u);
  EXPECT_DOUBLE_EQ(j["balls"][0]["azimuth_deg"].get<double>(), 90.0);  // on the load line
  double axial = 0.0;
  for (const auto& b : j["balls"]) {
    for (const char* side : {"inner", "outer"}) {
      for (const char* key :
           {"load_N", "contact_angle_deg", "max_pressure_Pa", "film_thickness_m"}) {
        EXPECT_TRUE(b[side].contains(key)) << side << "." << key;
      }
    }
    axial += b["inner"]["load_N"].get<double>() *
             std::sin(b["inner"]["contact_angle_deg"].get<double>() * M_PI / 180.0);
  }
  // Axial balance through the JSON (gyroscopic friction adds < 2 % at 20 000 rpm).
  EXPECT_NEAR(axial, 18000.0, 0.02 * 18000.0);
  EXPECT_NEAR(j["operating_clearance"].get<double>(), 1.52508e-4, 1e-3 * 1.52508e-4);
  // Outer-race control kinematics at the loaded contact angles: 9000 ± 100 rpm.
  EXPECT_NEAR(j["cage_speed_rpm"].get<double>(), 9000.0, 100.0);
}

}  // namespace
