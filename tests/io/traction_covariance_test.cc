// The lubricant file's traction.covariance (lubricant_writer.h, case_reader.h): written and read
// back to the same numbers, with the keys of the model's parameters; bad keys, units, sizes and
// asymmetric matrices refused naming the field. The bearing-measurement CSV
// (bearing_measurements.h): read back to the same numbers; bad cells named with line, column,
// value, unit and range.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "src/base/errors.h"
#include "src/io/bearing_measurements.h"
#include "src/io/case_reader.h"
#include "src/io/lubricant_writer.h"

namespace rebdyn {
namespace {

namespace fs = std::filesystem;

fs::path TempFile(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("rebdyn_covariance_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

Lubricant SeedWithCovariance() {
  Lubricant lub =
      ReadLubricantFile(std::string(REBDYN_SOURCE_DIR) + "/data/lubricants/mil_l_7808.yaml");
  TractionCovariance c;
  c.parameters = {"viscosity", "temperature_coefficient"};
  c.matrix.resize(2, 2);
  c.matrix << 1.2345678901234567e-6, -3.1e-7, -3.1e-7, 4.0e-6;
  c.source = "test";
  lub.traction_covariance = c;
  return lub;
}

std::vector<std::string> Problems(const std::string& text) {
  const fs::path p = TempFile("bad.yaml");
  std::ofstream(p) << text;
  try {
    ReadLubricantFile(p.string());
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

TEST(TractionCovariance, WrittenAndReadBackToTheSameNumbers) {
  const Lubricant lub = SeedWithCovariance();
  const fs::path p = TempFile("fitted.yaml");
  WriteLubricantFile(p.string(), lub);
  const Lubricant back = ReadLubricantFile(p.string());
  ASSERT_TRUE(back.traction_covariance.has_value());
  EXPECT_EQ(back.traction_covariance->parameters, lub.traction_covariance->parameters);
  EXPECT_EQ(back.traction_covariance->matrix, lub.traction_covariance->matrix);
  EXPECT_EQ(back.traction_covariance->source, "test");
  EXPECT_EQ(back.source_file, p.string());
  const std::string text = FormatLubricantYaml(lub);
  EXPECT_NE(text.find("units: [\"Pa s\", \"1/K\"]"), std::string::npos) << text;
  EXPECT_NE(text.find("viscosity: standard error 0.00111 Pa s"), std::string::npos) << text;
}

TEST(TractionCovariance, BadKeysUnitsSizesAndAsymmetryAreNamed) {
  const std::string good = FormatLubricantYaml(SeedWithCovariance());
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    return t;
  };
  auto p = Problems(replaced("[viscosity, temperature_coefficient]", "[viscosity, eyring_stress]"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("traction.covariance.parameters[1] = 'eyring_stress' is not a parameter of "
                      "the code3_candidate model"),
            std::string::npos)
      << p[0];
  p = Problems(replaced("\"1/K\"]", "\"1/C\"]"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("units[1] = '1/C' for temperature_coefficient (must be '1/K')"),
            std::string::npos)
      << p[0];
  p = Problems(replaced("[-3.1e-07, 4e-06]", "[-3.2e-07, 4e-06]"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("matrix[0][1] = -3.1e-07"), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("symmetric"), std::string::npos) << p[0];
  p = Problems(replaced("[-3.1e-07, 4e-06]", "[-3.1e-07]"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("matrix[1]: not a row of 2 numbers"), std::string::npos) << p[0];
}

TEST(BearingMeasurements, FormattedAndReadBackToTheSameNumbers) {
  BearingMeasurements m;
  m.comments = {"SYNTHETIC test data"};
  BearingMeasurement a;
  a.inner_speed = 20000.0 * 2.0 * std::numbers::pi / 60.0;
  a.axial_load = 18000.0;
  a.radial_load = 4500.0;
  a.cage_speed = 941.2345678;
  a.cage_speed_sigma = 0.5;
  a.power_loss = 7757.25;
  a.power_loss_sigma = 20.0;
  BearingMeasurement b = a;
  b.power_loss.reset();
  b.power_loss_sigma.reset();
  m.points = {a, b};
  const BearingMeasurements back = ParseBearingMeasurements(FormatBearingMeasurements(m), "m.csv");
  ASSERT_EQ(back.points.size(), 2u);
  EXPECT_EQ(back.comments, m.comments);
  EXPECT_DOUBLE_EQ(back.points[0].inner_speed, a.inner_speed);
  EXPECT_DOUBLE_EQ(back.points[0].cage_speed, a.cage_speed);
  EXPECT_EQ(back.points[0].power_loss, a.power_loss);
  EXPECT_FALSE(back.points[1].power_loss.has_value());
  EXPECT_FALSE(back.points[1].torque.has_value());
  EXPECT_EQ(back.points[1].line, 4);
}

TEST(BearingMeasurements, BadCellsAndHeadersAreNamedWithUnitAndRange) {
  const std::string header =
      "inner_speed_rpm,axial_load_N,radial_load_N,cage_speed_rpm,cage_speed_sigma_rpm\n";
  try {
    ParseBearingMeasurements(header + "20000,-5,4500,8985,abc\n", "m.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u);
    EXPECT_EQ(e.problems()[0], "m.csv:2:7: axial_load_N = '-5': must be a number in [0, 1e+08] N");
    EXPECT_EQ(e.problems()[1],
              "m.csv:2:20: cage_speed_sigma_rpm = 'abc': must be a number in (0, inf) rpm");
  }
  try {
    ParseBearingMeasurements("inner_speed_rpm,axial_load_kN,cage_speed_rpm,power_loss_W\n1,2,3,4\n",
                             "m.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string all = e.what();
    EXPECT_NE(all.find("m.csv:1:17: column 'axial_load_kN': unknown column"), std::string::npos)
        << all;
    EXPECT_NE(all.find("missing column 'radial_load_N' [N]"), std::string::npos) << all;
    EXPECT_NE(all.find("missing column 'cage_speed_sigma_rpm' [rpm]"), std::string::npos) << all;
    EXPECT_NE(all.find("column 'power_loss_W' needs 'power_loss_sigma_W'"), std::string::npos)
        << all;
  }
}

}  // namespace
}  // namespace rebdyn
