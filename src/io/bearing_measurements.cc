#include "src/io/bearing_measurements.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "src/base/csv_text.h"
#include "src/base/errors.h"
#include "src/base/units.h"

namespace rebdyn {
namespace {

struct Column {
  const char* name;
  const char* unit;
  double low, high;  // allowed range [low, high], in the column's unit
  bool required;
};

enum Index {
  kInner,
  kOuter,
  kAxial,
  kRadial,
  kCage,
  kCageSigma,
  kTorque,
  kTorqueSigma,
  kPower,
  kPowerSigma,
  kColumns
};

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::array<Column, kColumns> kColumnSpecs = {{
    {"inner_speed_rpm", "rpm", -1e6, 1e6, true},
    {"outer_speed_rpm", "rpm", -1e6, 1e6, false},
    {"axial_load_N", "N", 0.0, 1e8, true},
    {"radial_load_N", "N", 0.0, 1e8, true},
    {"cage_speed_rpm", "rpm", -1e6, 1e6, true},
    {"cage_speed_sigma_rpm", "rpm", 0.0, kInf, true},
    {"torque_Nm", "N m", -1e6, 1e6, false},
    {"torque_sigma_Nm", "N m", 0.0, kInf, false},
    {"power_loss_W", "W", -1e9, 1e9, false},
    {"power_loss_sigma_W", "W", 0.0, kInf, false},
}};

std::string AllowedRange(const Column& c) {
  std::ostringstream s;
  const bool positive_sigma = c.low == 0.0 && c.high == kInf;
  if (positive_sigma) {
    s << "(0, inf) " << c.unit;
  } else {
    s << "[" << c.low << ", " << c.high << "] " << c.unit;
  }
  return s.str();
}

}  // namespace

BearingMeasurements ParseBearingMeasurements(const std::string& text, const std::string& source) {
  BearingMeasurements m;
  m.source = source;
  std::vector<std::string> problems;
  const std::vector<NumberedLine> lines = NumberedCsvLines(text, &m.comments);
  if (lines.empty()) throw InputError({source + ": no header line (empty, or only # comments)"});
  const int header_line = lines.front().number;
  const auto header = SplitCsvFields(lines.front().text);
  std::array<int, kColumns> field_of;
  field_of.fill(-1);
  for (size_t i = 0; i < header.size(); ++i) {
    int found = -1;
    for (int c = 0; c < kColumns; ++c) {
      if (header[i].text == kColumnSpecs[c].name) found = c;
    }
    const std::string where =
        SourceAt(source, header_line, header[i].column) + "column '" + header[i].text + "'";
    if (found < 0) {
      std::ostringstream known;
      for (const Column& c : kColumnSpecs) known << " " << c.name;
      problems.push_back(where +
                         ": unknown column (each name ends in its unit); known:" + known.str());
    } else if (field_of[found] >= 0) {
      problems.push_back(where + ": duplicate column");
    } else {
      field_of[found] = static_cast<int>(i);
    }
  }
  for (int c = 0; c < kColumns; ++c) {
    if (kColumnSpecs[c].required && field_of[c] < 0) {
      std::ostringstream msg;
      msg << SourceAt(source, header_line) << "missing column '" << kColumnSpecs[c].name << "' ["
          << kColumnSpecs[c].unit << "]";
      problems.push_back(msg.str());
    }
  }
  for (const auto& [value, sigma] : {std::pair{kTorque, kTorqueSigma}, {kPower, kPowerSigma}}) {
    if ((field_of[value] >= 0) != (field_of[sigma] >= 0)) {
      problems.push_back(SourceAt(source, header_line) + "column '" + kColumnSpecs[value].name +
                         "' needs '" + kColumnSpecs[sigma].name + "' and the other way round");
    }
  }
  if (!problems.empty()) throw InputError(problems);

  for (size_t r = 1; r < lines.size(); ++r) {
    const auto& [number, line] = lines[r];
    const auto fields = SplitCsvFields(line);
    if (fields.size() != header.size()) {
      problems.push_back(SourceAt(source, number) + std::to_string(fields.size()) +
                         " fields, the header (line " + std::to_string(header_line) + ") has " +
                         std::to_string(header.size()));
      continue;
    }
    std::array<std::optional<double>, kColumns> v;
    bool ok = true;
    for (int c = 0; c < kColumns; ++c) {
      if (field_of[c] < 0) continue;
      const auto& [cell, column] = fields[field_of[c]];
      const Column& spec = kColumnSpecs[c];
      if (cell.empty() && !spec.required && c != kOuter) continue;
      double x = 0.0;
      const char* begin = cell.data() + (!cell.empty() && cell.front() == '+' ? 1 : 0);
      const auto [ptr, ec] = std::from_chars(begin, cell.data() + cell.size(), x);
      const bool sigma = spec.high == kInf;
      if (cell.empty() || ec != std::errc() || ptr != cell.data() + cell.size() ||
          !std::isfinite(x) || x < spec.low || x > spec.high || (sigma && !(x > 0.0))) {
        problems.push_back(SourceAt(source, number, column) + spec.name + " = '" + cell +
                           "': must be a number in " + AllowedRange(spec));
        ok = false;
        continue;
      }
      v[c] = x;
    }
    for (const auto& [value, sigma] : {std::pair{kTorque, kTorqueSigma}, {kPower, kPowerSigma}}) {
      if (field_of[value] >= 0 && v[value].has_value() != v[sigma].has_value()) {
        problems.push_back(SourceAt(source, number) + kColumnSpecs[value].name + " and " +
                           kColumnSpecs[sigma].name + " must both be given or both be empty");
        ok = false;
      }
    }
    if (!ok) continue;
    BearingMeasurement p;
    p.line = number;
    p.inner_speed = RadPerS(*v[kInner]);
    p.outer_speed = RadPerS(v[kOuter].value_or(0.0));
    p.axial_load = *v[kAxial];
    p.radial_load = *v[kRadial];
    p.cage_speed = RadPerS(*v[kCage]);
    p.cage_speed_sigma = RadPerS(*v[kCageSigma]);
    p.torque = v[kTorque];
    p.torque_sigma = v[kTorqueSigma];
    p.power_loss = v[kPower];
    p.power_loss_sigma = v[kPowerSigma];
    m.points.push_back(p);
  }
  if (m.points.empty() && problems.empty()) {
    problems.push_back(source + ": no data rows after the header (line " +
                       std::to_string(header_line) + ")");
  }
  if (!problems.empty()) throw InputError(problems);
  return m;
}

BearingMeasurements ReadBearingMeasurements(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path + ": cannot open file"});
  std::ostringstream text;
  text << in.rdbuf();
  return ParseBearingMeasurements(text.str(), path);
}

std::string FormatBearingMeasurements(const BearingMeasurements& m) {
  bool torque = false, power = false, outer = false;
  for (const BearingMeasurement& p : m.points) {
    torque = torque || p.torque.has_value();
    power = power || p.power_loss.has_value();
    outer = outer || p.outer_speed != 0.0;
  }
  std::ostringstream out;
  out << std::setprecision(17);
  for (const std::string& c : m.comments) out << "# " << c << "\n";
  out << "inner_speed_rpm" << (outer ? ",outer_speed_rpm" : "")
      << ",axial_load_N,radial_load_N,cage_speed_rpm,cage_speed_sigma_rpm"
      << (torque ? ",torque_Nm,torque_sigma_Nm" : "")
      << (power ? ",power_loss_W,power_loss_sigma_W" : "") << "\n";
  auto optional = [&](const std::optional<double>& v) {
    if (v) out << *v;
  };
  for (const BearingMeasurement& p : m.points) {
    out << Rpm(p.inner_speed);
    if (outer) out << "," << Rpm(p.outer_speed);
    out << "," << p.axial_load << "," << p.radial_load << "," << Rpm(p.cage_speed) << ","
        << Rpm(p.cage_speed_sigma);
    if (torque) {
      out << ",";
      optional(p.torque);
      out << ",";
      optional(p.torque_sigma);
    }
    if (power) {
      out << ",";
      optional(p.power_loss);
      out << ",";
      optional(p.power_loss_sigma);
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace rebdyn
