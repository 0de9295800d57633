#include "src/io/case_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "src/base/errors.h"

namespace rebdyn {
namespace {

namespace fs = std::filesystem;

const std::string kCase = std::string(REBDYN_SOURCE_DIR) + "/data/cases/engine_100mm.yaml";

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` as a case file in a temporary data/cases folder whose data/lubricants
// holds the real lubricant files, and returns its path.
std::string WriteCase(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / (std::string("rebdyn_io_test_") + std::to_string(getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir / "cases");
  fs::create_directories(dir / "lubricants");
  fs::copy_file(std::string(REBDYN_SOURCE_DIR) + "/data/lubricants/mil_l_7808.yaml",
                dir / "lubricants" / "mil_l_7808.yaml", fs::copy_options::overwrite_existing);
  const fs::path p = dir / "cases" / (name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

// The engine case with the first occurrence of `from` replaced by `to`.
std::string MutatedCase(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = ReadText(kCase);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return WriteCase(name, text);
}

// Problems reported for a case file (empty if it reads).
std::vector<std::string> Problems(const std::string& path) {
  try {
    ReadCaseFile(path);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(CaseReader, EngineBearingReadsWithSeedValuesInSi) {
  const BearingCase c = ReadCaseFile(kCase);
  EXPECT_EQ(c.geometry.ball_count, 18);
  EXPECT_DOUBLE_EQ(c.geometry.ball_diameter, 0.01905);
  EXPECT_NEAR(c.geometry.contact_angle, 25.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(c.operating.inner_speed, 20000.0 * 2.0 * std::numbers::pi / 60.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.operating.gravity[2], 9.81);
  EXPECT_EQ(c.cage.lands.size(), 2u);
  EXPECT_EQ(c.cage.guidance, CageGuidance::kInnerRace);
  EXPECT_DOUBLE_EQ(c.cage_body.mass, 0.470585);
  EXPECT_DOUBLE_EQ(c.lubricant.viscosity.inlet_viscosity, 7.12466e-3);
  // T* = sqrt(m_b L*/F*) = 1.21843e-4 s (seed).
  EXPECT_NEAR(c.solver.time_scale, 1.21843e-4, 1e-9);
}

TEST(CaseReader, TextReadsAsTheFileAndFindsTheLubricantFromItsNamedFolder) {
  const std::string text = ReadText(kCase);
  const BearingCase c = ReadCaseText(text, kCase);
  EXPECT_EQ(c.source_text, text);
  EXPECT_EQ(ReadCaseFile(kCase).source_text, text);
  EXPECT_DOUBLE_EQ(c.lubricant.viscosity.inlet_viscosity, 7.12466e-3);
  // A problem in the text is named at the text's path and line, with its key.
  const std::string edited = std::regex_replace(
      text, std::regex("radial_load: 4500 "), "radial_load: -1e9 ");
  try {
    ReadCaseText(edited, kCase);
    ADD_FAILURE() << "radial_load -1e9 N accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_TRUE(Contains(e.problems()[0], "engine_100mm.yaml:")) << e.problems()[0];
    EXPECT_TRUE(Contains(e.problems()[0], "operating.radial_load")) << e.problems()[0];
  }
}

TEST(CaseReader, UnbalanceLoadNeedsAFreeRing) {
  const auto problems = Problems(MutatedCase(
      "unbalance", "  misalignment_deg: 0 ", "  unbalance_force: 250\n  misalignment_deg: 0 "));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(Contains(problems[0], "operating.unbalance_force = 250 N needs inner_ring_motion: free"))
      << problems[0];
  const BearingCase c = ReadCaseFile(MutatedCase(
      "free", "inner_ring_motion: prescribed", "inner_ring_motion: free\n  unbalance_force: 250\n"
                                              "  unbalance_phase_deg: 90"));
  EXPECT_EQ(c.operating.unbalance_force, 250.0);
  EXPECT_NEAR(c.operating.unbalance_phase, std::numbers::pi / 2, 1e-15);
}

// A free outer ring needs its housing support (nothing else carries the load to ground); the
// support is read only for a free ring; each value names its key, unit and range.
TEST(CaseReader, FreeOuterRingNeedsItsSupport) {
  const std::string at = "inner_ring_motion: prescribed";
  auto problems = Problems(MutatedCase("outer_nosupport", at, at + "\n  outer_ring_motion: free"));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(Contains(problems[0], "operating.outer_ring_support")) << problems[0];
  const std::string support =
      "\n  outer_ring_support: {axial_stiffness: 3.0e8, radial_stiffness: 2.0e8, "
      "tilt_stiffness: 2.0e6, damping_ratio: 0.05}";
  problems = Problems(MutatedCase("outer_fixed_support", at, at + support));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(Contains(problems[0], "operating.outer_ring_support is read only with "
                                    "outer_ring_motion: free"))
      << problems[0];
  problems = Problems(MutatedCase(
      "outer_soft", at,
      at + "\n  outer_ring_motion: free" +
          std::regex_replace(support, std::regex("radial_stiffness: 2.0e8"),
                             "radial_stiffness: 10")));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(Contains(problems[0], "operating.outer_ring_support.radial_stiffness")) << problems[0];
  EXPECT_TRUE(Contains(problems[0], "N/m")) << problems[0];
  const BearingCase c =
      ReadCaseFile(MutatedCase("outer_free", at, at + "\n  outer_ring_motion: free" + support));
  EXPECT_EQ(c.operating.outer_ring_motion, OuterRingMotion::kFree);
  EXPECT_EQ(c.operating.outer_ring_support.axial_stiffness, 3.0e8);
  EXPECT_EQ(c.operating.outer_ring_support.radial_stiffness, 2.0e8);
  EXPECT_EQ(c.operating.outer_ring_support.tilt_stiffness, 2.0e6);
  EXPECT_EQ(c.operating.outer_ring_support.damping_ratio, 0.05);
  EXPECT_EQ(ReadCaseFile(kCase).operating.outer_ring_motion, OuterRingMotion::kFixed);
}

// The engine case (20 000 rpm, 18 000 N / 4500 N) with `schedule` appended and `ring` for its
// inner_ring_motion.
std::string ScheduledCase(const std::string& name, const std::string& schedule,
                          const std::string& ring = "prescribed") {
  std::string text = ReadText(kCase);
  text.replace(text.find("inner_ring_motion: prescribed"), 29, "inner_ring_motion: " + ring);
  return WriteCase(name, text + "\nschedule:\n" + schedule);
}

TEST(CaseReader, ScheduleInRevolutionsBecomesTimesOfTheRamps) {
  // 20 000 → 5000 rpm over 100 revolutions: Δt = 4π N/(ω_1 + ω_2) = 60 × 2 × 100 / 25 000 s;
  // then 10 revolutions at 5000 rpm (0.12 s) and a step of the loads there.
  const BearingCase c = ReadCaseFile(ScheduledCase("revs", R"(  by: revolutions
  points:
    - {at: 0}
    - {at: 100, inner_speed_rpm: 5000}
    - {at: 110}
    - {at: 110, axial_load: 9000, radial_load: 1000}
)",
                                                   "free"));
  const std::vector<OperatingSchedule::Point>& p = c.operating.schedule.points();
  ASSERT_EQ(p.size(), 4u);
  const double rpm = 2.0 * std::numbers::pi / 60.0;
  EXPECT_EQ(p[0].time, 0.0);
  EXPECT_EQ(p[0].inner_speed, c.operating.inner_speed);
  EXPECT_NEAR(p[1].time, 0.48, 1e-15);
  EXPECT_NEAR(p[1].inner_speed, 5000 * rpm, 1e-12);
  EXPECT_EQ(p[1].axial_load, 18000.0);  // held from operating
  EXPECT_NEAR(p[2].time, 0.6, 1e-14);
  EXPECT_EQ(p[3].time, p[2].time);
  EXPECT_EQ(p[3].axial_load, 9000.0);
  EXPECT_EQ(p[3].radial_load, 1000.0);
  EXPECT_EQ(p[3].inner_speed, p[1].inner_speed);  // held from the previous point
  EXPECT_NEAR(c.operating.ShaftAngle(p[3].time) / (2.0 * std::numbers::pi), 110.0, 1e-10);
  EXPECT_EQ(c.operating.At(0.3).axial_load, 18000.0);
  EXPECT_EQ(c.operating.At(0.7).axial_load, 9000.0);
  // In seconds.
  const BearingCase t = ReadCaseFile(ScheduledCase("time", R"(  by: time_s
  points:
    - {at: 0, inner_speed_rpm: 20000}
    - {at: 0.25, inner_speed_rpm: 10000}
)"));
  EXPECT_EQ(t.operating.schedule.points()[1].time, 0.25);
  EXPECT_NEAR(t.operating.At(0.125).inner_speed, 15000 * rpm, 1e-9);
  EXPECT_NEAR(t.operating.At(0.125).inner_acceleration, -10000 * rpm / 0.25, 1e-9);
  EXPECT_TRUE(ReadCaseFile(kCase).operating.schedule.empty());
}

TEST(CaseReader, ScheduleProblemsNameKeyValueUnitAndRange) {
  const auto p = Problems(ScheduledCase("bad", R"(  by: revolutions
  points:
    - {at: 1, inner_speed_rpm: 5000}
    - {at: 50, inner_speed_rpm: 2e7}
    - {at: 40, axial_load: 100}
    - {at: 60, inner_speed_rpm: 0}
)"));
  auto has = [&p](const std::string& part) {
    return std::any_of(p.begin(), p.end(), [&](const std::string& m) { return Contains(m, part); });
  };
  std::string all;
  for (const std::string& m : p) all += m + "\n";
  EXPECT_TRUE(has("schedule.points[0].at = 1 [rev] is out of range: allowed [0, 0]")) << all;
  EXPECT_TRUE(
      has("schedule.points[0].inner_speed_rpm = 5000 [rpm] is out of range: allowed "
          "[20000, 20000]: operating.inner_speed_rpm, the start's"))
      << all;
  EXPECT_TRUE(
      has("schedule.points[1].inner_speed_rpm = 2e+07 [rpm] is out of range: allowed "
          "[-1e+06, 1e+06]"))
      << all;
  EXPECT_TRUE(has("schedule.points[2].at = 40 [rev] is out of range: allowed [50, 1e+09]")) << all;
  EXPECT_TRUE(has("schedule.points[2].axial_load needs operating.inner_ring_motion: free")) << all;
  EXPECT_TRUE(has("bad.yaml:")) << all;  // file:line:column
  // A shaft that stops (0 rpm from the previous point on) never reaches a later revolution.
  const auto stop = Problems(ScheduledCase("stop", R"(  by: revolutions
  points:
    - {at: 0}
    - {at: 10, inner_speed_rpm: 0}
    - {at: 20}
)"));
  ASSERT_EQ(stop.size(), 1u);
  EXPECT_TRUE(Contains(stop[0],
                       "schedule.points[2].at = 20 [rev] is out of range: allowed "
                       "[10, 10]: the shaft does not turn"))
      << stop[0];
  const auto by = Problems(ScheduledCase("by", "  by: minutes\n  points: [{at: 0}]\n"));
  ASSERT_EQ(by.size(), 1u);
  EXPECT_TRUE(Contains(by[0], "schedule.by")) << by[0];
}

TEST(CaseReader, InnerRingMotionIsPrescribedInTheSeedCaseAndChecked) {
  EXPECT_EQ(ReadCaseFile(kCase).operating.inner_ring_motion, RingMotion::kPrescribed);
  const BearingCase free = ReadCaseFile(
      MutatedCase("free_ring", "inner_ring_motion: prescribed", "inner_ring_motion: free"));
  EXPECT_EQ(free.operating.inner_ring_motion, RingMotion::kFree);
  const auto p = Problems(
      MutatedCase("bad_ring", "inner_ring_motion: prescribed", "inner_ring_motion: fixed"));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "operating.inner_ring_motion")) << p[0];
  EXPECT_TRUE(Contains(p[0], "prescribed")) << p[0];
}

TEST(CaseReader, MissingKeyIsNamedWithLineUnitAndRange) {
  const auto p = Problems(MutatedCase("missing", "  ball_diameter: 0.01905", "  # removed"));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "missing key bearing.ball_diameter")) << p[0];
  EXPECT_TRUE(Contains(p[0], "[m]")) << p[0];
  EXPECT_TRUE(Contains(p[0], "(0, 1]")) << p[0];
  EXPECT_TRUE(Contains(p[0], "missing.yaml:11:3")) << p[0];  // first line of the `bearing` map
}

TEST(CaseReader, WrongTypeIsNamedWithValue) {
  const auto p = Problems(MutatedCase("type", "ball_count: 18", "ball_count: eighteen"));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "bearing.ball_count = \"eighteen\" is not an integer")) << p[0];
  EXPECT_TRUE(Contains(p[0], "type.yaml:11:")) << p[0];
  const auto q = Problems(MutatedCase("type2", "bore: 0.1 ", "bore: [0.1] "));
  ASSERT_EQ(q.size(), 1u) << ::testing::PrintToString(q);
  EXPECT_TRUE(Contains(q[0], "bearing.bore = (a list) is not a number")) << q[0];
}

TEST(CaseReader, NegativeValueIsRejectedWithAllowedRange) {
  const auto p =
      Problems(MutatedCase("negative", "pocket_clearance: 8.26e-4", "pocket_clearance: -8.26e-4"));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_TRUE(
      Contains(p[0], "cage.pocket_clearance = -0.000826 [m] is out of range: allowed (0, 0.01]"))
      << p[0];
}

TEST(CaseReader, OutOfRangeValuesAreEachReported) {
  std::string text = ReadText(kCase);
  auto replace = [&text](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("inner_curvature: 0.54", "inner_curvature: 0.45");      // f must exceed 0.5
  replace("ball_count: 18", "ball_count: 2");                     // Z ≥ 3
  replace("diametral_play: 2.1418e-4", "diametral_play: -1e-5");  // P_d ≥ 0
  const auto p = Problems(WriteCase("range", text));
  ASSERT_EQ(p.size(), 3u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "bearing.ball_count = 2 [-] is out of range: allowed [3, 1000]"))
      << p[0];
  EXPECT_TRUE(
      Contains(p[1], "bearing.inner_curvature = 0.45 [-] is out of range: allowed (0.5, 1]"))
      << p[1];
  EXPECT_TRUE(Contains(p[2], "bearing.diametral_play = -1e-05 [m] is out of range")) << p[2];
}

TEST(CaseReader, CrossFieldConsistencyPitchBetweenBoreAndOd) {
  const auto p = Problems(MutatedCase("pitch", "pitch_diameter: 0.14 ", "pitch_diameter: 0.19 "));
  ASSERT_FALSE(p.empty());
  EXPECT_TRUE(Contains(p[0], "bearing.pitch_diameter = 0.19 m must lie between bearing.bore"))
      << p[0];
}

TEST(CaseReader, UnknownKeyIsReportedWithSuggestion) {
  const auto p = Problems(MutatedCase("unknown", "  pitch_diameter:", "  pitch_diamter:"));
  // The typo leaves pitch_diameter missing too: both are reported.
  ASSERT_EQ(p.size(), 2u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "missing key bearing.pitch_diameter")) << p[0];
  EXPECT_TRUE(Contains(p[1], "unknown key bearing.pitch_diamter (did you mean pitch_diameter?)"))
      << p[1];
  EXPECT_TRUE(Contains(p[1], "unknown.yaml:12:3")) << p[1];
}

TEST(CaseReader, DuplicateKeyIsAnErrorNamingBothLines) {
  // yaml-cpp would use the first radial_load and ignore the second without a word.
  const auto p = Problems(MutatedCase("duplicate", "  radial_load: 4500 ",
                                      "  radial_load: 9000\n  radial_load: 4500 "));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "duplicate key operating.radial_load (first given at line 86)"))
      << p[0];
  EXPECT_TRUE(Contains(p[0], "duplicate.yaml:87:3")) << p[0];
}

TEST(CaseReader, MalformedYamlGivesPosition) {
  const auto p = Problems(MutatedCase("malformed", "  ball_count: 18", "  ball_count: [18"));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "malformed YAML")) << p[0];
  EXPECT_TRUE(Contains(p[0], "malformed.yaml:")) << p[0];
}

TEST(CaseReader, EmptyAndCommentOnlyFilesAreReported) {
  auto p = Problems(WriteCase("empty", ""));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(Contains(p[0], "empty.yaml: file is empty")) << p[0];
  p = Problems(WriteCase("comments", "# nothing here\n"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(Contains(p[0], "file holds no data")) << p[0];
  p = Problems(WriteCase("scalar", "42\n"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(Contains(p[0], "expected a YAML map of sections")) << p[0];
  p = Problems("/nonexistent/case.yaml");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(Contains(p[0], "cannot open file")) << p[0];
}

TEST(CaseReader, GivenValuesInconsistentWithDerivedOnesAreReported) {
  auto p = Problems(MutatedCase("endplay", "end_play: 9.66105e-4", "end_play: 9.0e-4"));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "bearing.end_play = 0.0009 [m] is out of range: allowed P_e = "))
      << p[0];
  // A wrong ball mass also contradicts the printed time scale sqrt(m_b L*/F*): both reported.
  p = Problems(MutatedCase("mass", "mass: 2.80547e-2", "mass: 3.5e-2"));
  ASSERT_EQ(p.size(), 2u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0],
                       "solver.time_scale = 0.000121843 [s] is out of range: allowed "
                       "sqrt(m_b L*/F*) = "))
      << p[0];
  EXPECT_TRUE(Contains(p[1], "bodies.ball.mass = 0.035 [kg] is out of range: allowed ρ π D³/6 = "))
      << p[1];
}

TEST(CaseReader, LubricantProblemsNameTheLubricantFile) {
  // A lubricant file that is not anywhere: every place tried is named, in the search order.
  const auto p = Problems(MutatedCase("lub", "lubricant: mil_l_7808", "lubricant: no_such_oil"));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "lubricant: 'no_such_oil' not found: no no_such_oil.yaml in any of: "))
      << p[0];
  const size_t folder = p[0].find("cases/no_such_oil.yaml");
  const size_t beside = p[0].find("lubricants/no_such_oil.yaml");
  const size_t source =
      p[0].find(std::string(REBDYN_SOURCE_DIR) + "/data/lubricants/no_such_oil.yaml");
  EXPECT_NE(folder, std::string::npos) << p[0];
  EXPECT_LT(folder, beside) << p[0];
  EXPECT_NE(source, std::string::npos) << p[0];
  // A lubricant file that is found but broken: its own problem, named with the file.
  const auto broken =
      Problems(MutatedCase("lub2", "lubricant: mil_l_7808", "lubricant: broken.yaml"));
  ASSERT_EQ(broken.size(), 1u) << ::testing::PrintToString(broken);
  EXPECT_TRUE(Contains(broken[0], "broken.yaml: cannot open file")) << broken[0];
}

// The thermal_eyring section (docs/physics.md §5.6): its keys, the Roelands temperature index
// defaulting to the viscosity law's slope at T0, and a value out of range named with its key.
TEST(CaseReader, ThermalEyringLubricantKeysDefaultsAndRanges) {
  std::string text = ReadText(std::string(REBDYN_SOURCE_DIR) + "/data/lubricants/mil_l_7808.yaml");
  const size_t start = text.find("  model: code3_candidate");
  const size_t end = text.find("  # \"3. TRACTION PARAMETERS OUT OF LUB MODEL BOUNDS\"");
  ASSERT_NE(start, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string section =
      "  model: thermal_eyring\n"
      "  thermal_eyring:\n"
      "    eyring_stress: 2.0e7\n"
      "    limiting_shear_stress: 3.0e6\n"
      "    pressure_slope: SLOPE\n"
      "    temperature_coefficient: 0.004\n"
      "    roelands_pressure_index: 0.6\n";
  const fs::path dir = fs::path(WriteCase("thermal", "")).parent_path();
  auto write = [&](const std::string& slope) {
    std::string t = text;
    std::string sec = section;
    sec.replace(sec.find("SLOPE"), 5, slope);
    t.replace(start, end - start, sec);
    const fs::path p = dir / ("thermal_" + slope + ".yaml");
    std::ofstream(p) << t;
    return p.string();
  };
  const Lubricant lub = ReadLubricantFile(write("0.06"));
  ASSERT_EQ(lub.traction_model, TractionModel::kThermalEyring);
  EXPECT_EQ(lub.thermal_eyring.eyring_stress, 2.0e7);
  EXPECT_EQ(lub.thermal_eyring.limiting_shear_stress, 3.0e6);
  EXPECT_EQ(lub.thermal_eyring.limiting_shear_pressure_slope, 0.06);
  EXPECT_EQ(lub.thermal_eyring.temperature_coefficient, 0.004);
  EXPECT_EQ(lub.thermal_eyring.pressure_index, 0.6);
  EXPECT_DOUBLE_EQ(lub.thermal_eyring.temperature_index, RoelandsTemperatureIndex(lub.viscosity));
  EXPECT_NEAR(lub.thermal_eyring.temperature_index, 1.06385, 1e-5);
  try {
    ReadLubricantFile(write("1.5"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_TRUE(Contains(e.problems()[0], "traction.thermal_eyring.pressure_slope = 1.5"))
        << e.problems()[0];
  }
}

TEST(CaseReader, ACaseCopiedOutOfTheRepositoryFindsItsLubricant) {
  // The engine case alone in a fresh folder: its `lubricant: mil_l_7808` resolves through the
  // search order (here the source tree's data/lubricants) instead of failing.
  // One level down in a folder of its own, so that its ../lubricants is not the shared temp
  // folder's (where another user's lubricants may lie).
  const fs::path root = fs::temp_directory_path() / "rebdyn_copied_case";
  const fs::path dir = root / "case";
  fs::remove_all(root);
  fs::create_directories(dir);
  fs::copy_file(kCase, dir / "engine.yaml");
  const BearingCase c = ReadCaseFile((dir / "engine.yaml").string());
  EXPECT_EQ(c.lubricant.name, ReadCaseFile(kCase).lubricant.name);
  EXPECT_EQ(FindLubricantFile("mil_l_7808", dir.string()),
            fs::path(std::string(REBDYN_SOURCE_DIR) + "/data/lubricants/mil_l_7808.yaml")
                .lexically_normal()
                .string());
}

TEST(CaseReader, ArbitraryGarbageNeverCrashes) {
  // A crude fuzz: every prefix of the case file either reads with the whole file's bearing and
  // loads (possible only once the required solver section has begun; its keys have defaults) or
  // gives InputError with problems that each name the file; nothing else may escape.
  const std::string text = ReadText(kCase);
  const BearingCase whole = ReadCaseFile(WriteCase("whole", text));
  const size_t solver = text.find("\nsolver:");
  ASSERT_NE(solver, std::string::npos);
  for (size_t n = 0; n < text.size(); n += 97) {
    const std::string path = WriteCase("prefix", text.substr(0, n));
    try {
      const BearingCase c = ReadCaseFile(path);
      EXPECT_GT(n, solver) << "a prefix without the solver section read";
      EXPECT_EQ(c.operating.radial_load, whole.operating.radial_load) << n;
      EXPECT_EQ(c.geometry.diametral_play, whole.geometry.diametral_play) << n;
    } catch (const InputError& e) {
      ASSERT_FALSE(e.problems().empty()) << n;
      for (const std::string& p : e.problems()) EXPECT_EQ(p.rfind(path, 0), 0u) << p;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "prefix of " << n << " characters: not an InputError: " << e.what();
    }
  }
}

// The line (1-based) of the first occurrence of `text` in the file at `path`.
int LineOf(const std::string& path, const std::string& text) {
  const std::string s = ReadText(path);
  const size_t at = s.find(text);
  EXPECT_NE(at, std::string::npos) << text;
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + at, '\n'));
}

// The one problem of a case file, checked to start with "<path>:<line of `at`>:".
std::string OnlyProblemAt(const std::string& path, const std::string& at) {
  const auto p = Problems(path);
  EXPECT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  if (p.empty()) return "";
  const std::string where = path + ":" + std::to_string(LineOf(path, at)) + ":";
  EXPECT_EQ(p[0].rfind(where, 0), 0u) << p[0] << " does not start with " << where;
  return p[0];
}

TEST(CaseReader, ContactAngleMustAgreeWithThePlay) {
  const std::string path = MutatedCase("angle", "contact_angle_deg: 25 ", "contact_angle_deg: 30 ");
  const std::string p = OnlyProblemAt(path, "contact_angle_deg: 30");
  EXPECT_NE(p.find("bearing.contact_angle_deg = 30 [deg] is out of range"), std::string::npos) << p;
  EXPECT_NE(p.find("bearing.diametral_play = 0.00021418 m"), std::string::npos) << p;
  EXPECT_NE(p.find("α0 = 25 deg"), std::string::npos) << p;
  // Within 0.1 deg, and the nominal 0 of a radial bearing, are accepted.
  EXPECT_TRUE(Problems(MutatedCase("close", "contact_angle_deg: 25 ", "contact_angle_deg: 25.05 "))
                  .empty());
  EXPECT_TRUE(
      Problems(MutatedCase("radial", "contact_angle_deg: 25 ", "contact_angle_deg: 0 ")).empty());
}

TEST(CaseReader, LoadBeyondTheElasticContactIsNamedWithItsLine) {
  const std::string path = MutatedCase("huge", "radial_load: 4500 ", "radial_load: 1e8 ");
  const std::string p = OnlyProblemAt(path, "radial_load: 1e8");
  EXPECT_NE(p.find("operating.radial_load = 1e+08 [N] is out of range"), std::string::npos)
      << p;
  EXPECT_NE(p.find("8.4e+09 Pa"), std::string::npos) << p;
  // The bound it states is the one applied: 0.99 × and 1.01 × of it.
  const size_t at = p.find("|operating.radial_load| ≤ ");
  ASSERT_NE(at, std::string::npos) << p;
  const double bound = std::stod(p.substr(at + std::string("|operating.radial_load| ≤ ").size()));
  const auto with_radial = [&](double f) {
    return Problems(
        MutatedCase("bound", "radial_load: 4500 ", "radial_load: " + std::to_string(f) + " "));
  };
  EXPECT_TRUE(with_radial(0.99 * bound).empty());
  EXPECT_EQ(with_radial(1.01 * bound).size(), 1u);
}

TEST(CaseReader, OperatingTemperatureOfTheDesignFormatIsAcceptedAndRangeChecked) {
  const std::string ok = MutatedCase("temperature", "  misalignment_deg: 0 ",
                                     "  temperature: 330\n  misalignment_deg: 0 ");
  EXPECT_NO_THROW(ReadCaseFile(ok));
  const std::string bad = MutatedCase("temperature_bad", "  misalignment_deg: 0 ",
                                      "  temperature: -5\n  misalignment_deg: 0 ");
  const std::string p = OnlyProblemAt(bad, "  temperature: -5");
  EXPECT_NE(p.find("operating.temperature = -5 [K] is out of range"), std::string::npos) << p;
}

TEST(CaseReader, ContaminationFactorDefaultsToNormalCleanlinessAndIsRangeChecked) {
  // life.contamination_factor: e_C of ISO 281 (docs/physics.md §13.7), in [0, 1], default 0.6.
  EXPECT_EQ(ReadCaseFile(kCase).life.contamination_factor, 0.6);
  const std::string text = ReadText(kCase);
  EXPECT_EQ(ReadCaseFile(WriteCase("ec", text + "life:\n  contamination_factor: 0.3\n"))
                .life.contamination_factor,
            0.3);
  const auto p = Problems(WriteCase("ec_bad", text + "life:\n  contamination_factor: 1.5\n"));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_TRUE(Contains(p[0], "life.contamination_factor = 1.5 [-] is out of range: allowed [0, 1]"))
      << p[0];
}

TEST(CaseReader, APureMomentIsALoadAndSetsTheLoadScale) {
  std::string text = ReadText(kCase);
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"axial_load: 18000 ", "axial_load: 0 "},
                                                        {"radial_load: 4500 ", "radial_load: 0 "},
                                                        {"misalignment_deg: 0 ", "moment: 700 "},
                                                        {"  load_scale:", "  # load_scale:"},
                                                        {"  time_scale:", "  # time_scale:"}}) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  }
  const BearingCase c = ReadCaseFile(WriteCase("moment", text));
  EXPECT_TRUE(c.operating.moment_given);
  EXPECT_DOUBLE_EQ(c.solver.load_scale, 2.0 * 700.0 / c.geometry.pitch_diameter);
  EXPECT_TRUE(std::isfinite(c.solver.time_scale));
  // No force and no moment: no equilibrium.
  const std::string none = text.replace(text.find("moment: 700 "), 12, "moment: 0   ");
  const auto p = Problems(WriteCase("unloaded", none));
  ASSERT_EQ(p.size(), 1u) << ::testing::PrintToString(p);
  EXPECT_NE(p[0].find("an unloaded bearing has no defined equilibrium"), std::string::npos) << p[0];
}

}  // namespace
}  // namespace rebdyn
