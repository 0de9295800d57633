// End-to-end tests of `rebdyn check`: exit codes and messages as a user sees them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/run_rebdyn.h"

namespace {

namespace fs = std::filesystem;

using rebdyn_cli_test::Result;
using rebdyn_cli_test::RunRebdyn;

const std::string kCase = std::string(REBDYN_SOURCE_DIR) + "/data/cases/engine_100mm.yaml";

std::string CaseWith(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(kCase);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  if (!from.empty()) text.replace(text.find(from), from.size(), to);
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("rebdyn_cli_test_") +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name()) /
                       "cases";
  fs::create_directories(dir);
  fs::create_directories(dir.parent_path() / "lubricants");
  fs::copy_file(std::string(REBDYN_SOURCE_DIR) + "/data/lubricants/mil_l_7808.yaml",
                dir.parent_path() / "lubricants" / "mil_l_7808.yaml",
                fs::copy_options::overwrite_existing);
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(CheckCommand, EngineBearingPrintsDerivedGeometryAndHertzConstants) {
  const Result r = RunRebdyn("check " + kCase);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("free contact angle"), std::string::npos);
  EXPECT_NE(r.output.find("24.99998"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("8766.77"), std::string::npos) << r.output;  // epicyclic cage rpm
}

TEST(CheckCommand, EveryClassOfBadInputExitsWithCode1AndNamesTheProblem) {
  struct Case {
    const char* name;
    const char* from;
    const char* to;
    const char* message;
  };
  const Case cases[] = {
      {"missing", "  ball_diameter: 0.01905", "  #", "missing key bearing.ball_diameter"},
      {"type", "ball_count: 18", "ball_count: many",
       "bearing.ball_count = \"many\" is not an integer"},
      {"negative", "pocket_clearance: 8.26e-4", "pocket_clearance: -1e-4",
       "cage.pocket_clearance = -0.0001 [m] is out of range: allowed (0, 0.01]"},
      {"range", "outer_curvature: 0.52", "outer_curvature: 0.5",
       "bearing.outer_curvature = 0.5 [-] is out of range: allowed (0.5, 1]"},
      {"unknown", "  bore: 0.1", "  boer: 0.1", "unknown key bearing.boer (did you mean bore?)"},
      {"malformed", "bearing:", "bearing: [", "malformed YAML"},
      {"empty", "", "", ""},
  };
  for (const Case& c : cases) {
    std::string path;
    if (std::string(c.name) == "empty") {
      path = CaseWith("empty", "", "");
      std::ofstream(path, std::ios::trunc).flush();
    } else {
      path = CaseWith(c.name, c.from, c.to);
    }
    const Result r = RunRebdyn("check " + path);
    EXPECT_EQ(r.exit_code, 1) << c.name << "\n" << r.output;
    const std::string expected = std::string(c.name) == "empty" ? "file is empty" : c.message;
    EXPECT_NE(r.output.find(expected), std::string::npos) << c.name << "\n" << r.output;
    EXPECT_NE(r.output.find(std::string(c.name) + ".yaml"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("The case file is valid"), std::string::npos) << r.output;
  }
}

TEST(CheckCommand, UsageErrorsExitWithCode1) {
  EXPECT_EQ(RunRebdyn("").exit_code, 1);
  EXPECT_EQ(RunRebdyn("check").exit_code, 1);
  EXPECT_EQ(RunRebdyn("frobnicate x").exit_code, 1);
  EXPECT_EQ(RunRebdyn("--help").exit_code, 0);
}

}  // namespace
