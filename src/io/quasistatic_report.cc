#include "src/io/quasistatic_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "src/base/table.h"
#include "src/base/units.h"

namespace rebdyn {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Azimuth in [0, 360) deg.
double AzimuthDeg(double psi) {
  const double deg = std::fmod(psi * kRadToDeg, 360.0);
  return deg < 0.0 ? deg + 360.0 : deg;
}

double SpinRoll(const BallRaceContact<double>& c) {
  return std::fabs(c.roll) > 0.0 ? c.spin / std::fabs(c.roll) : 0.0;
}

nlohmann::json ContactJson(const BallRaceContact<double>& c) {
  return {{"load_N", c.load},
          {"contact_angle_deg", c.contact_angle * kRadToDeg},
          {"max_pressure_Pa", c.max_pressure},
          {"film_thickness_m", c.film},
          {"isothermal_film_m", c.isothermal_film},
          {"thermal_factor", c.thermal_factor},
          {"starvation_factor", c.starvation_factor},
          {"approach_m", c.approach},
          {"semi_major_axis_m", c.semi_major_axis},
          {"semi_minor_axis_m", c.semi_minor_axis},
          {"entrainment_speed_m_s", c.entrainment_speed},
          {"spin_rad_s", c.spin},
          {"spin_to_roll", SpinRoll(c)},
          {"power_loss_W", c.power_loss},
          {"load_slip_N_m_s", c.load_slip}};
}

}  // namespace

const char* SpeedHypothesisName(SpeedHypothesis h) {
  switch (h) {
    case SpeedHypothesis::kOuterRaceControl:
      return "outer_race_control";
    case SpeedHypothesis::kInnerRaceControl:
      return "inner_race_control";
    case SpeedHypothesis::kTraction:
      return "traction";
  }
  return "?";
}

std::string QuasiStaticReport(const BearingCase& c, const QuasiStaticAnalysis& a) {
  const QuasiStaticSolution& s = a.solution;
  std::ostringstream out;
  out << "rebdyn quasistatic: " << c.source_file << "\n"
      << "case: " << c.name << "\n"
      << "speed hypothesis: " << SpeedHypothesisName(s.speed_hypothesis)
      << "; KINSOL: " << s.total_iterations << " Newton iterations";
  if (s.pseudo_steps > 0) out << " in " << s.pseudo_steps << " pseudo-transient steps";
  out << "\n\n";

  out << "Rolling elements (azimuth from +y toward +z; ball 1 on the radial-load line)\n";
  TextTable t({"ball", "azimuth", "Q_o", "Q_i", "α_o", "α_i", "p_max,o", "p_max,i", "h_o", "h_i",
               "spin/roll o", "spin/roll i", "orbit", "loss"});
  t.AddRow({"", "[deg]", "[N]", "[N]", "[deg]", "[deg]", "[Pa]", "[Pa]", "[m]", "[m]", "[-]", "[-]",
            "[rpm]", "[W]"});
  for (size_t j = 0; j < s.balls.size(); ++j) {
    const QuasiStaticBall& b = s.balls[j];
    t.AddRow({std::to_string(j + 1), Fixed(AzimuthDeg(b.azimuth), 1), Sci(b.outer.load, 4),
              Sci(b.inner.load, 4), Fixed(b.outer.contact_angle * kRadToDeg, 2),
              Fixed(b.inner.contact_angle * kRadToDeg, 2), Sci(b.outer.max_pressure, 4),
              Sci(b.inner.max_pressure, 4), Sci(b.outer.film, 3), Sci(b.inner.film, 3),
              Sci(SpinRoll(b.outer), 3), Sci(SpinRoll(b.inner), 3), Fixed(Rpm(b.orbital_speed), 1),
              Sci(b.power_loss, 3)});
  }
  out << t.Render() << "\n";

  out << "Bearing\n";
  TextTable bt({"quantity", "value", "unit"});
  const auto& d = s.ring_displacement;
  bt.AddRow({"cage speed", Fixed(Rpm(s.cage_speed), 1), "rpm"});
  bt.AddRow({"inner-ring axial displacement", Sci(d(0), 4), "m"});
  bt.AddRow({"inner-ring radial displacement (y, z)", Sci(d(1), 4) + ", " + Sci(d(2), 4), "m"});
  bt.AddRow({"inner-ring tilt (y, z)", Sci(d(3) * kRadToDeg, 4) + ", " + Sci(d(4) * kRadToDeg, 4),
             "deg"});
  bt.AddRow({"reaction moment (y, z)",
             Sci(s.reaction_moment(0), 4) + ", " + Sci(s.reaction_moment(1), 4), "N m"});
  bt.AddRow({"contact power loss (traction × slip)", Sci(s.contact_power_loss, 4), "W"});
  bt.AddRow({"ball drag and churning loss", Sci(s.drag_power_loss, 4), "W"});
  bt.AddRow({"cage land drag and churning loss", Sci(s.cage_power_loss, 4), "W"});
  bt.AddRow({"net bearing loss", Sci(s.power_loss, 4), "W"});
  bt.AddRow({"bearing torque", Sci(s.torque, 4), "N m"});
  bt.AddRow({"net load × slip", Sci(s.load_slip, 4), "N m/s"});
  bt.AddRow(
      {"L10 life (Lundberg–Palmgren, ISO 281 constants)", Sci(a.life.basic_life_hours, 4), "h"});
  bt.AddRow({"adjusted life a1 a2 a3 L10", Sci(a.life.adjusted_life_hours, 4), "h"});
  bt.AddRow({"L10r reference rating life (ISO/TS 16281, b_m = 1.3)",
             Sci(a.reference_life.life_hours, 4), "h"});
  const IsoModifiedLife& m = a.modified_life;
  if (a.modified_life_note.empty()) {
    bt.AddRow({"viscosity ratio kappa = nu/nu1 (ISO 281)", Sci(m.viscosity_ratio, 4), "-"});
    bt.AddRow({"nu at the operating temperature, nu1 (ISO 281)",
               Sci(m.operating_viscosity * 1e6, 4) + ", " + Sci(m.reference_viscosity * 1e6, 4),
               "mm2/s"});
    bt.AddRow({"C_r, C_0r, C_u (ISO 281, ISO 76, ISO 281 Annex B)",
               Sci(m.dynamic_rating, 4) + ", " + Sci(m.static_rating, 4) + ", " +
                   Sci(m.fatigue_load_limit, 4),
               "N"});
    bt.AddRow({"P_ref = C_r L10r^(-1/3), e_C",
               Sci(m.equivalent_load, 4) + ", " + Fixed(c.life.contamination_factor, 2), "N, -"});
    bt.AddRow({"a_ISO", Sci(m.life_modification, 4), "-"});
    bt.AddRow(
        {"L_nmr = a1 a_ISO L10r (ISO 281 modified life)", Sci(a.modified_life_hours, 4), "h"});
  } else {
    bt.AddRow({"L_nmr (ISO 281 modified life)", "not evaluated: " + a.modified_life_note, ""});
  }
  bt.AddRow({"unmounted diametral play", Sci(c.geometry.diametral_play, 4), "m"});
  bt.AddRow({"operating internal clearance (fits, speed)",
             Sci(a.mounting.operating_diametral_play, 4), "m"});
  bt.AddRow({"diametral play used by the contacts", Sci(a.contact_diametral_play, 4), "m"});
  bt.AddRow({"inner-ring operating fit", Sci(a.mounting.inner_fit, 4), "m"});
  bt.AddRow({"outer-ring operating fit", Sci(a.mounting.outer_fit, 4), "m"});
  bt.AddRow({"inner-ring hoop stress (bore)", Sci(a.mounting.inner_ring_hoop_stress, 4), "Pa"});
  bt.AddRow({"outer-ring hoop stress (raceway)", Sci(a.mounting.outer_ring_hoop_stress, 4), "Pa"});
  bt.AddRow({"cage hoop stress", Sci(a.mounting.cage_hoop_stress, 4), "Pa"});
  bt.AddRow({"cage/land operating diametral clearance", Sci(a.mounting.land_diametral_clearance, 4),
             "m"});
  out << bt.Render();
  return out.str();
}

nlohmann::json QuasiStaticJson(const BearingCase& c, const QuasiStaticAnalysis& a) {
  const QuasiStaticSolution& s = a.solution;
  const auto& d = s.ring_displacement;
  nlohmann::json j;
  j["case"] = c.name;
  j["speed_hypothesis"] = SpeedHypothesisName(s.speed_hypothesis);
  j["cage_speed_rpm"] = Rpm(s.cage_speed);
  j["inner_ring_displacement"] = {{"axial", d(0)},
                                  {"radial", std::hypot(d(1), d(2))},
                                  {"y", d(1)},
                                  {"z", d(2)},
                                  {"tilt_deg", {d(3) * kRadToDeg, d(4) * kRadToDeg}}};
  j["reaction_moment_Nm"] = {s.reaction_moment(0), s.reaction_moment(1)};
  j["operating_clearance"] = a.mounting.operating_diametral_play;
  j["contact_diametral_play"] = a.contact_diametral_play;
  j["life_L10_h"] = a.life.basic_life_hours;
  j["life_adjusted_h"] = a.life.adjusted_life_hours;
  j["life_L10r_h"] = a.reference_life.life_hours;
  j["life_Lnmr_h"] = a.modified_life_hours;
  const IsoModifiedLife& m = a.modified_life;
  j["iso_life"] = {{"rating_factor_bm", a.reference_life.rating_factor},
                   {"L10_Mrev", a.life.basic_life},
                   {"L10r_Mrev", a.reference_life.life},
                   {"inner_race_capacity_N", a.reference_life.inner_race.dynamic_capacity},
                   {"outer_race_capacity_N", a.reference_life.outer_race.dynamic_capacity},
                   {"inner_equivalent_load_N", a.reference_life.inner_race.equivalent_load},
                   {"outer_equivalent_load_N", a.reference_life.outer_race.equivalent_load},
                   {"dynamic_rating_N", m.dynamic_rating},
                   {"static_rating_N", m.static_rating},
                   {"fatigue_load_limit_N", m.fatigue_load_limit},
                   {"equivalent_reference_load_N", m.equivalent_load},
                   {"operating_temperature_K", a.operating_temperature},
                   {"operating_viscosity_m2_s", m.operating_viscosity},
                   {"reference_viscosity_m2_s", m.reference_viscosity},
                   {"viscosity_ratio", m.viscosity_ratio},
                   {"contamination_factor", c.life.contamination_factor},
                   {"reliability_factor_a1", a.life.reliability_factor},
                   {"a_iso", m.life_modification},
                   {"Lnmr_Mrev", m.life},
                   {"note", a.modified_life_note}};
  j["power_loss_W"] = s.power_loss;
  j["power_loss_breakdown_W"] = {{"contacts", s.contact_power_loss},
                                 {"ball_drag_churning", s.drag_power_loss},
                                 {"cage", s.cage_power_loss}};
  j["torque_Nm"] = s.torque;
  j["load_slip_N_m_s"] = s.load_slip;
  j["fits"] = {{"inner_operating_m", a.mounting.inner_fit},
               {"outer_operating_m", a.mounting.outer_fit}};
  j["hoop_stress_Pa"] = {{"inner_ring", a.mounting.inner_ring_hoop_stress},
                         {"outer_ring", a.mounting.outer_ring_hoop_stress},
                         {"cage", a.mounting.cage_hoop_stress}};
  j["land_clearance_m"] = a.mounting.land_diametral_clearance;
  j["solver"] = {{"newton_iterations", s.total_iterations},
                 {"pseudo_transient_steps", s.pseudo_steps},
                 {"last_flag", s.newton.flag_name},
                 {"residual_norm", s.newton.residual_norm}};
  nlohmann::json balls = nlohmann::json::array();
  for (const QuasiStaticBall& b : s.balls) {
    balls.push_back(
        {{"azimuth_deg", AzimuthDeg(b.azimuth)},
         {"axial_position_m", b.axial_position},
         {"radial_position_m", b.radial_position},
         {"orbital_speed_rpm", Rpm(b.orbital_speed)},
         {"angular_velocity_rpm",
          {Rpm(b.angular_velocity(0)), Rpm(b.angular_velocity(1)), Rpm(b.angular_velocity(2))}},
         {"centrifugal_force_N", b.centrifugal_force},
         {"gyroscopic_moment_Nm", b.gyroscopic_moment},
         {"cage_force_N", b.cage_force},
         {"drag_force_N", b.drag_force},
         {"power_loss_W", b.power_loss},
         {"inner", ContactJson(b.inner)},
         {"outer", ContactJson(b.outer)}});
  }
  j["balls"] = balls;
  return j;
}

namespace {

constexpr const char* kStiffnessDofs[5] = {"axial", "y", "z", "tilt_y", "tilt_z"};

// Unit of K(i, j): force or moment over displacement or tilt.
std::string StiffnessUnit(int i, int j) {
  if (i < 3) return j < 3 ? "N/m" : "N/rad";
  return j < 3 ? "N" : "N m/rad";
}

}  // namespace

std::string StiffnessReport(const BearingCase& c, const std::vector<StiffnessAtSpeed>& points) {
  std::ostringstream out;
  out << "rebdyn stiffness: " << c.source_file << "\n"
      << "case: " << c.name << "\n"
      << "K = -d(ball loads on the inner ring)/d(inner-ring displacement), balls in equilibrium\n"
      << "rows F_x, F_y, F_z [N], M_y, M_z [N m]; columns x, y, z [m], tilt_y, tilt_z [rad]\n";
  for (const StiffnessAtSpeed& p : points) {
    out << "\ninner-ring speed " << Fixed(Rpm(p.inner_speed), 1) << " rpm, cage speed "
        << Fixed(Rpm(p.solution.cage_speed), 1) << " rpm, speed hypothesis "
        << SpeedHypothesisName(p.solution.speed_hypothesis) << "\n";
    TextTable t({"", "x", "y", "z", "tilt_y", "tilt_z"});
    for (int i = 0; i < 5; ++i) {
      std::vector<std::string> row{kStiffnessDofs[i]};
      for (int j = 0; j < 5; ++j) row.push_back(Sci(p.stiffness(i, j), 4));
      t.AddRow(row);
    }
    out << t.Render();
  }
  out << "\nROSS BearingElement coefficients (ROSS x, y, z = rebdyn y, z, x; no damping)\n";
  TextTable r(
      {"frequency [rad/s]", "kxx [N/m]", "kxy [N/m]", "kyx [N/m]", "kyy [N/m]", "kzz [N/m]"});
  for (const StiffnessAtSpeed& p : points) {
    const RingStiffnessMatrix& k = p.stiffness;
    r.AddRow({Sci(p.inner_speed, 5), Sci(k(1, 1), 4), Sci(k(1, 2), 4), Sci(k(2, 1), 4),
              Sci(k(2, 2), 4), Sci(k(0, 0), 4)});
  }
  out << r.Render();
  return out.str();
}

nlohmann::json StiffnessJson(const BearingCase& c, const std::vector<StiffnessAtSpeed>& points) {
  nlohmann::json j;
  j["case"] = c.name;
  j["speed_hypothesis"] =
      points.empty() ? "" : SpeedHypothesisName(points.front().solution.speed_hypothesis);
  j["frame"] =
      "bearing frame I: x the bearing axis, z the radial-load direction; inner ring relative to "
      "the outer ring; moments about the inner-ring centre";
  j["dofs"] = kStiffnessDofs;
  nlohmann::json units = nlohmann::json::array();
  for (int i = 0; i < 5; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < 5; ++k) row.push_back(StiffnessUnit(i, k));
    units.push_back(row);
  }
  j["units"] = units;
  nlohmann::json list = nlohmann::json::array();
  nlohmann::json ross = {{"frequency", nlohmann::json::array()}};
  for (const char* key : {"kxx", "kxy", "kyx", "kyy", "kzz", "cxx", "cxy", "cyx", "cyy", "czz"}) {
    ross[key] = nlohmann::json::array();
  }
  for (const StiffnessAtSpeed& p : points) {
    const RingStiffnessMatrix& k = p.stiffness;
    const auto& d = p.solution.ring_displacement;
    nlohmann::json matrix = nlohmann::json::array();
    for (int i = 0; i < 5; ++i) {
      matrix.push_back({k(i, 0), k(i, 1), k(i, 2), k(i, 3), k(i, 4)});
    }
    list.push_back({{"inner_speed_rpm", Rpm(p.inner_speed)},
                    {"speed_hypothesis", SpeedHypothesisName(p.solution.speed_hypothesis)},
                    {"cage_speed_rpm", Rpm(p.solution.cage_speed)},
                    {"inner_ring_displacement",
                     {{"axial", d(0)},
                      {"y", d(1)},
                      {"z", d(2)},
                      {"tilt_deg", {d(3) * kRadToDeg, d(4) * kRadToDeg}}}},
                    {"contact_diametral_play_m", p.contact_diametral_play},
                    {"matrix", matrix}});
    ross["frequency"].push_back(p.inner_speed);
    ross["kxx"].push_back(k(1, 1));
    ross["kxy"].push_back(k(1, 2));
    ross["kyx"].push_back(k(2, 1));
    ross["kyy"].push_back(k(2, 2));
    ross["kzz"].push_back(k(0, 0));
    for (const char* key : {"cxx", "cxy", "cyx", "cyy", "czz"}) ross[key].push_back(0.0);
  }
  j["stiffness"] = list;
  if (!points.empty()) {
    const StiffnessAtSpeed& p = points.front();
    const RingStiffnessMatrix& k = p.stiffness;
    j["inner_speed_rpm"] = Rpm(p.inner_speed);
    j["stiffness_axial_N_m"] = k(0, 0);
    j["stiffness_radial_yy_N_m"] = k(1, 1);
    j["stiffness_radial_zz_N_m"] = k(2, 2);
    j["stiffness_radial_yz_N_m"] = k(1, 2);
    j["stiffness_radial_zy_N_m"] = k(2, 1);
    j["stiffness_tilt_yy_Nm_rad"] = k(3, 3);
    j["stiffness_tilt_zz_Nm_rad"] = k(4, 4);
  }
  j["ross_bearing_element"] = ross;
  return j;
}

std::string StiffnessRossTableCsv(const std::vector<StiffnessAtSpeed>& points) {
  std::ostringstream out;
  out << "frequency,kxx,kxy,kyx,kyy,kzz,cxx,cxy,cyx,cyy,czz\n" << std::setprecision(17);
  for (const StiffnessAtSpeed& p : points) {
    const RingStiffnessMatrix& k = p.stiffness;
    out << p.inner_speed << "," << k(1, 1) << "," << k(1, 2) << "," << k(2, 1) << "," << k(2, 2)
        << "," << k(0, 0) << ",0,0,0,0,0\n";
  }
  return out.str();
}

namespace {

// "viscosity 78 %, temperature_coefficient 21 %": the parameters with a share ≥ 5 %, largest
// first (all when none reaches 5 %).
std::string DominantParameters(const UncertainQuantity& q, const std::vector<std::string>& keys) {
  std::vector<size_t> order(keys.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::fabs(q.variance_share[a]) > std::fabs(q.variance_share[b]);
  });
  std::ostringstream out;
  int listed = 0;
  for (const size_t i : order) {
    if (listed > 0 && std::fabs(q.variance_share[i]) < 0.05) break;
    out << (listed > 0 ? ", " : "") << keys[i] << " " << Fixed(100.0 * q.variance_share[i], 0)
        << " %";
    ++listed;
  }
  return q.standard_deviation > 0.0 ? out.str() : "-";
}

std::string PlusMinus(const UncertainQuantity& q) {
  std::ostringstream out;
  out << std::setprecision(6) << q.value << " ± " << std::setprecision(3) << q.standard_deviation;
  return out.str();
}

}  // namespace

std::string TractionUncertaintyReport(const TractionUncertainty& u) {
  std::ostringstream out;
  out << "\nTraction uncertainty (covariance of " << u.lubricant_file << ": " << u.covariance_source
      << "; linearised with the exact dx/dθ = −F_x⁻¹ F_θ of the traction balance)\n";
  const Eigen::Index k = u.values.size();
  TextTable pt({"parameter", "value", "1σ", "unit", "correlation"});
  const Eigen::VectorXd sd = u.covariance.diagonal().cwiseSqrt();
  for (Eigen::Index i = 0; i < k; ++i) {
    std::ostringstream corr;
    for (Eigen::Index j = 0; j < k; ++j) {
      const double r = sd(i) > 0.0 && sd(j) > 0.0 ? u.covariance(i, j) / (sd(i) * sd(j)) : 0.0;
      corr << (j > 0 ? " " : "") << Fixed(r, 3);
    }
    pt.AddRow({u.parameters[i], Sci(u.values(i), 5), Sci(sd(i), 3), u.units[i], corr.str()});
  }
  out << pt.Render();
  TextTable bt({"quantity", "value ± 1σ", "unit", "dominant parameters (share of variance)"});
  for (const UncertainQuantity& q : u.bearing) {
    bt.AddRow({q.label, PlusMinus(q), q.unit, DominantParameters(q, u.parameters)});
  }
  out << bt.Render();
  TextTable ball({"ball", "spin o [rad/s]", "roll o [rad/s]", "spin/roll o", "spin i [rad/s]",
                  "roll i [rad/s]", "spin/roll i"});
  for (size_t j = 0; j < u.balls.size(); ++j) {
    const BallUncertainty& b = u.balls[j];
    ball.AddRow({std::to_string(j + 1), PlusMinus(b.outer_spin), PlusMinus(b.outer_roll),
                 PlusMinus(b.outer_spin_to_roll), PlusMinus(b.inner_spin), PlusMinus(b.inner_roll),
                 PlusMinus(b.inner_spin_to_roll)});
  }
  out << "Ball spin and roll ± 1σ\n" << ball.Render();
  return out.str();
}

nlohmann::json TractionUncertaintyJson(const TractionUncertainty& u) {
  const Eigen::Index k = u.values.size();
  nlohmann::json parameters = nlohmann::json::array();
  nlohmann::json covariance = nlohmann::json::array();
  nlohmann::json correlation = nlohmann::json::array();
  const Eigen::VectorXd sd = u.covariance.diagonal().cwiseSqrt();
  for (Eigen::Index i = 0; i < k; ++i) {
    parameters.push_back({{"key", u.parameters[i]},
                          {"unit", u.units[i]},
                          {"value", u.values(i)},
                          {"standard_error", sd(i)}});
    nlohmann::json row = nlohmann::json::array(), corr = nlohmann::json::array();
    for (Eigen::Index j = 0; j < k; ++j) {
      row.push_back(u.covariance(i, j));
      corr.push_back(sd(i) > 0.0 && sd(j) > 0.0 ? u.covariance(i, j) / (sd(i) * sd(j)) : 0.0);
    }
    covariance.push_back(row);
    correlation.push_back(corr);
  }
  auto quantity = [&](const UncertainQuantity& q, bool full) {
    nlohmann::json j = {{"value", q.value}, {"sigma", q.standard_deviation}};
    if (full) {
      j["unit"] = q.unit;
      nlohmann::json gradient, share;
      for (Eigen::Index i = 0; i < k; ++i) {
        gradient[u.parameters[i]] = q.gradient(i);
        share[u.parameters[i]] = q.variance_share[i];
      }
      j["gradient"] = gradient;
      j["variance_share"] = share;
    }
    return j;
  };
  nlohmann::json outputs;
  for (const UncertainQuantity& q : u.bearing) outputs[q.key] = quantity(q, true);
  nlohmann::json balls = nlohmann::json::array();
  for (const BallUncertainty& b : u.balls) {
    balls.push_back({{"inner",
                      {{b.inner_spin.key, quantity(b.inner_spin, false)},
                       {b.inner_roll.key, quantity(b.inner_roll, false)},
                       {b.inner_spin_to_roll.key, quantity(b.inner_spin_to_roll, false)}}},
                     {"outer",
                      {{b.outer_spin.key, quantity(b.outer_spin, false)},
                       {b.outer_roll.key, quantity(b.outer_roll, false)},
                       {b.outer_spin_to_roll.key, quantity(b.outer_spin_to_roll, false)}}}});
  }
  return {{"lubricant_file", u.lubricant_file},
          {"covariance_source", u.covariance_source},
          {"method", "linearised: exact dx/dtheta = -F_x^-1 F_theta (implicit-function theorem)"},
          {"parameters", parameters},
          {"covariance", covariance},
          {"correlation", correlation},
          {"outputs", outputs},
          {"balls", balls}};
}

}  // namespace rebdyn
