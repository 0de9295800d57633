#include "src/io/lubricant_writer.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "src/io/atomic_write.h"
#include "src/lubrication/traction_parameters.h"

namespace rebdyn {
namespace {

// Shortest decimal that reads back to exactly `v`.
std::string RoundTrip(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  if (ec != std::errc()) throw std::runtime_error("FormatLubricantYaml: cannot format a number");
  return std::string(buffer, end);
}

class YamlLines {
 public:
  void Key(int indent, const std::string& key, const std::string& value,
           const std::string& comment = "") {
    Line(indent, key + ": " + value, comment);
  }
  // One line as given (a list item, a section with a comment).
  void Line(int indent, const std::string& text, const std::string& comment = "") {
    std::string line = std::string(indent, ' ') + text;
    if (!comment.empty()) {
      if (line.size() < 40) line.resize(40, ' ');
      line += "  # " + comment;
    }
    out_ << line << "\n";
  }
  void Number(int indent, const std::string& key, double value, const std::string& unit,
              const std::string& what) {
    Key(indent, key, RoundTrip(value), unit + " " + what);
  }
  void Section(int indent, const std::string& key) {
    out_ << std::string(indent, ' ') << key << ":\n";
  }
  void Comment(const std::string& text) { out_ << "# " << text << "\n"; }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

std::string Quoted(const std::string& text) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << text;
  return e.c_str();
}

}  // namespace

std::string FormatLubricantYaml(const Lubricant& lub, const std::vector<std::string>& comments) {
  lub.Validate();
  YamlLines y;
  for (const std::string& c : comments) y.Comment(c);
  y.Key(0, "name", Quoted(lub.name));
  const ViscosityLaw& v = lub.viscosity;
  y.Number(0, "reference_temperature", v.reference_temperature, "K", "(T0)");
  y.Number(0, "viscosity", v.inlet_viscosity, "Pa s", "(eta0 at T0)");
  y.Number(0, "pressure_viscosity", v.pressure_viscosity, "m2/N", "(alpha)");
  y.Number(0, "temperature_viscosity", v.temperature_viscosity, "K", "(B)");
  y.Number(0, "thermal_conductivity", lub.thermal_conductivity, "W/(m K)", "(K_f)");
  if (lub.density) y.Number(0, "density", *lub.density, "kg/m3", "(rho)");
  y.Section(0, "traction");
  switch (lub.traction_model) {
    case TractionModel::kGuptaCurve: {
      y.Key(2, "model", "gupta_curve", "kappa(u) = (A + B u) exp(-C u) + D");
      y.Section(2, "gupta_curve");
      const GuptaCurveCoefficients& g = lub.gupta_curve;
      y.Number(4, "a", g.a, "-", "(A)");
      y.Number(4, "b", g.b, "s/m", "(B)");
      y.Number(4, "c", g.c, "s/m", "(C)");
      y.Number(4, "d", g.d, "-", "(D)");
      break;
    }
    case TractionModel::kCode3Candidate: {
      y.Key(2, "model", "code3_candidate", "docs/physics.md §5.2 candidate, not the seed's model");
      y.Section(2, "code3");
      const Code3TractionParams& c = lub.code3;
      y.Number(4, "viscosity", c.traction_viscosity, "Pa s", "(eta*)");
      y.Number(4, "pressure_coefficient", c.pressure_coefficient, "m2/N", "(alpha*)");
      y.Number(4, "temperature_coefficient", c.temperature_coefficient, "1/K", "(beta*)");
      y.Number(4, "reference_speed", c.reference_speed, "m/s", "(V_R)");
      y.Number(4, "speed_exponent", c.speed_exponent, "-", "(V_N)");
      y.Number(4, "reference_temperature", c.reference_temperature, "K", "(T0 of eta*, beta*)");
      y.Number(4, "minimum_rolling_speed", c.minimum_rolling_speed, "m/s", "(u_min)");
      y.Key(4, "pressure", c.pressure_mode == Code3PressureMode::kMean ? "mean" : "local");
      y.Key(4, "rolling_speed", c.rolling_speed_mode == RollingSpeedMode::kSum ? "sum" : "mean");
      break;
    }
    case TractionModel::kEyring:
      y.Key(2, "model", "eyring", "tau = tau0 asinh(eta gamma_dot/tau0)");
      y.Section(2, "eyring");
      y.Number(4, "eyring_stress", lub.eyring.eyring_stress, "Pa", "(tau0)");
      y.Number(4, "max_coefficient", lub.eyring.max_coefficient, "-", "(cap, 0 = none)");
      break;
    case TractionModel::kLimitingShear:
      y.Key(2, "model", "limiting_shear", "tau = tau_L (1 - exp(-eta gamma_dot/tau_L))");
      y.Section(2, "limiting_shear");
      y.Number(4, "limiting_shear_stress", lub.eyring.limiting_shear_stress, "Pa", "(tau_L0)");
      y.Number(4, "pressure_slope", lub.eyring.limiting_shear_pressure_slope, "-", "(Lambda)");
      y.Number(4, "max_coefficient", lub.eyring.max_coefficient, "-", "(cap, 0 = none)");
      break;
    case TractionModel::kThermalEyring: {
      y.Key(2, "model", "thermal_eyring",
            "tau = tau_E tau_L/(tau_E^3 + tau_L^3)^(1/3), docs/physics.md §5.6");
      y.Section(2, "thermal_eyring");
      const ThermalEyringParams& e = lub.thermal_eyring;
      y.Number(4, "eyring_stress", e.eyring_stress, "Pa", "(tau0)");
      y.Number(4, "limiting_shear_stress", e.limiting_shear_stress, "Pa", "(tau_L0 at p = 0, T0)");
      y.Number(4, "pressure_slope", e.limiting_shear_pressure_slope, "-", "(Lambda)");
      y.Number(4, "temperature_coefficient", e.temperature_coefficient, "1/K", "(gamma_L)");
      y.Number(4, "roelands_pressure_index", e.pressure_index, "-", "(Z)");
      y.Number(4, "roelands_temperature_index", e.temperature_index, "-", "(S0)");
      break;
    }
  }
  y.Section(2, "fallback");
  const DryTractionCurve& f = lub.fallback_dry_curve;
  y.Number(4, "zero_slip", f.zero_slip_coefficient, "-", "(kappa0)");
  y.Number(4, "infinite_slip", f.infinite_slip_coefficient, "-", "(kappa_inf)");
  y.Number(4, "maximum", f.max_coefficient, "-", "(kappa_max)");
  y.Number(4, "slip_at_maximum", f.slip_at_max, "m/s", "(u_max)");
  if (lub.traction_covariance) {
    const TractionCovariance& c = *lub.traction_covariance;
    y.Line(2, "covariance:", "of the fitted parameters above, in their units (unit_i unit_j)");
    if (!c.source.empty()) y.Key(4, "source", Quoted(c.source));
    std::ostringstream names, units;
    names << "[";
    units << "[";
    for (size_t i = 0; i < c.parameters.size(); ++i) {
      const TractionParameterInfo& p = TractionParameter(lub.traction_model, c.parameters[i]);
      names << (i > 0 ? ", " : "") << c.parameters[i];
      units << (i > 0 ? ", " : "") << Quoted(std::string(p.unit));
    }
    names << "]";
    units << "]";
    y.Key(4, "parameters", names.str());
    y.Key(4, "units", units.str());
    y.Section(4, "matrix");
    for (Eigen::Index i = 0; i < c.matrix.rows(); ++i) {
      std::ostringstream row, comment;
      row << "- [";
      for (Eigen::Index j = 0; j < c.matrix.cols(); ++j) {
        row << (j > 0 ? ", " : "") << RoundTrip(c.matrix(i, j));
      }
      row << "]";
      comment << c.parameters[i] << ": standard error " << std::setprecision(3)
              << std::sqrt(c.matrix(i, i)) << " "
              << TractionParameter(lub.traction_model, c.parameters[i]).unit;
      y.Line(6, row.str(), comment.str());
    }
  }
  return y.str();
}

void WriteLubricantFile(const std::string& path, const Lubricant& lubricant,
                        const std::vector<std::string>& comment_lines) {
  WriteFileAtomically(path, FormatLubricantYaml(lubricant, comment_lines));
}

}  // namespace rebdyn
