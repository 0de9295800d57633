// Bearing measurements for `rebdyn calibrate-bearing` (docs/contracts.md, "Bearing
// measurements"): what a bearing test rig records at a set of operating points.
//
// Format: lines starting with '#' and blank lines are comments (kept as the file's provenance);
// the first other line is the header; one row per operating point. Columns, in any order, each
// name ending in its unit:
//   inner_speed_rpm         inner-ring speed [rpm], finite, |n| ≤ 1e6
//   outer_speed_rpm         optional: outer-ring speed [rpm] (default 0)
//   axial_load_N            axial load on the inner ring [N], in [0, 1e8]
//   radial_load_N           radial load [N], in [0, 1e8]
//   cage_speed_rpm          measured cage speed [rpm], finite
//   cage_speed_sigma_rpm    its standard uncertainty [rpm] > 0
//   torque_Nm, torque_sigma_Nm            optional pair: bearing friction torque [N m], σ > 0
//   power_loss_W, power_loss_sigma_W      optional pair: bearing power loss [W], σ > 0
// An optional pair's cells may both be empty on a row (not measured there). Every problem is
// reported as "FILE:LINE:COLUMN: column = 'text': reason (allowed range, unit)", all at once
// (InputError).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rebdyn {

struct BearingMeasurement {
  int line{};                             // line in the file (1-based; 0 when generated)
  double inner_speed{};                   // ω_i [rad/s]
  double outer_speed{};                   // ω_o [rad/s]
  double axial_load{};                    // [N]
  double radial_load{};                   // [N]
  double cage_speed{};                    // ω_c measured [rad/s]
  double cage_speed_sigma{};              // [rad/s] > 0
  std::optional<double> torque;           // [N m]
  std::optional<double> torque_sigma;     // [N m] > 0
  std::optional<double> power_loss;       // [W]
  std::optional<double> power_loss_sigma;  // [W] > 0
};

struct BearingMeasurements {
  std::string source;                 // file name used in messages
  std::vector<std::string> comments;  // the '#' lines, without "# "
  std::vector<BearingMeasurement> points;
};

// Throws InputError listing every problem.
BearingMeasurements ReadBearingMeasurements(const std::string& path);
BearingMeasurements ParseBearingMeasurements(const std::string& text, const std::string& source);

// The CSV text of `m` (comments first, then the header with the columns the points use, 17
// significant digits), which ParseBearingMeasurements reads back to the same numbers.
std::string FormatBearingMeasurements(const BearingMeasurements& m);

}  // namespace rebdyn
