#include "src/app/check_command.h"

#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "src/analysis/spectrum.h"
#include "src/base/table.h"
#include "src/base/units.h"
#include "src/contact/hertz.h"
#include "src/io/case_reader.h"
#include "src/quasistatic/analysis.h"
#include "src/quasistatic/case_checks.h"

namespace rebdyn {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string Percent(double computed, double given) {
  return Fixed(100.0 * (computed - given) / given, 3) + " %";
}

}  // namespace

std::string CheckReport(const BearingCase& c) {
  const BearingGeometry& g = c.geometry;
  const DerivedGeometry d = DeriveGeometry(g);
  std::ostringstream out;
  out << "rebdyn check: " << c.source_file << "\n"
      << "case: " << c.name << "\n"
      << "The case file is valid.\n\n";

  out << "Derived geometry (Harris 2001 ch. 2; docs/physics.md §2)\n";
  TextTable geo({"quantity", "symbol", "value", "unit", "given", "difference"});
  geo.AddRow({"inner groove radius", "r_i = f_i D", Sci(d.inner_groove_radius), "m"});
  geo.AddRow({"outer groove radius", "r_o = f_o D", Sci(d.outer_groove_radius), "m"});
  geo.AddRow({"total curvature", "B = f_i + f_o − 1", Fixed(d.total_curvature, 5), "-"});
  geo.AddRow({"groove-centre distance", "A = B D", Sci(d.groove_centre_distance), "m"});
  geo.AddRow({"free contact angle", "α0, cos α0 = 1 − P_d/2A",
              Fixed(d.free_contact_angle * kRadToDeg, 5), "deg",
              Fixed(g.contact_angle * kRadToDeg, 5),
              Fixed((d.free_contact_angle - g.contact_angle) * kRadToDeg, 5) + " deg"});
  geo.AddRow({"end play", "P_e = 2 A sin α0", Sci(d.end_play, 6), "m"});
  geo.AddRow({"diametral play", "P_d", Sci(g.diametral_play, 6), "m"});
  const double play = QuasiStaticModelOptions(c).diametral_play;
  geo.AddRow({play < 0.0 ? "operating play (< 0: preload)" : "operating play",
              std::isnan(g.operating_diametral_play) ? "P_d,op (fits, speed)" : "P_d,op (given)",
              Sci(play, 6), "m"});
  geo.AddRow({"γ", "D cos α0 / d_m", Fixed(d.gamma, 6), "-"});
  geo.AddRow({"inner groove-bottom diameter", "d_i", Sci(d.inner_groove_diameter, 6), "m"});
  geo.AddRow({"outer groove-bottom diameter", "d_o", Sci(d.outer_groove_diameter, 6), "m"});
  geo.AddRow({"inner groove-centre locus", "(x_gi, R_gi)",
              Sci(d.inner_locus.axial_offset) + ", " + Sci(d.inner_locus.radius), "m"});
  geo.AddRow({"outer groove-centre locus", "(x_go, R_go)",
              Sci(d.outer_locus.axial_offset) + ", " + Sci(d.outer_locus.radius), "m"});
  const double mass = SphereMass(g.ball_diameter, c.materials.ball.density);
  const double inertia = SphereInertia(g.ball_diameter, c.materials.ball.density);
  geo.AddRow({"ball mass", "ρ π D³/6", Sci(mass, 6), "kg", Sci(c.ball.mass, 6),
              Percent(mass, c.ball.mass)});
  geo.AddRow({"ball inertia", "m D²/10", Sci(inertia, 6), "kg m²", Sci(c.ball.axial_inertia, 6),
              Percent(inertia, c.ball.axial_inertia)});
  const KinematicFrequencies kinematic = BearingKinematicFrequencies(
      {g.ball_diameter, g.pitch_diameter, g.ball_count, d.free_contact_angle, d.free_contact_angle,
       c.operating.inner_speed, c.operating.outer_speed});
  const double n_cage = kinematic.cage_signed * 60.0;
  geo.AddRow({"epicyclic cage speed at α0", "n_c", Fixed(n_cage, 2), "rpm"});
  out << geo.Render() << "\n";

  // The operating schedule (docs/contracts.md "Operating schedule"), its points as times.
  if (const OperatingSchedule& schedule = c.operating.schedule; !schedule.empty()) {
    TextTable sch(
        {"t [s]", "shaft rev [-]", "inner speed [rpm]", "axial load [N]", "radial load [N]"});
    for (const OperatingSchedule::Point& p : schedule.points()) {
      sch.AddRow({Sci(p.time, 6), Fixed(schedule.ShaftAngle(p.time) / (2.0 * std::numbers::pi), 3),
                  Fixed(Rpm(p.inner_speed), 1), Fixed(p.axial_load, 1), Fixed(p.radial_load, 1)});
    }
    out << "Operating schedule (piecewise linear in time, values held after the last point):\n"
        << sch.Render() << "\n";
  }

  // Hertz constants of both contacts at the nominal contact angle α (docs/physics.md §3): the
  // rolling-direction race radius is R_race = ρ/cos α with ρ the contact point's distance
  // from the axis (+ convex inner, − concave outer).
  const double alpha = g.contact_angle;
  const double e_prime = EffectiveModulus(c.materials.ball, c.materials.races);
  // A pure axial load meets the balls at the nominal angle, or, for a nominal 0° (deep-groove
  // bearings), at the free contact angle the play gives.
  const double alpha_axial = alpha > 0.0 ? alpha : d.free_contact_angle;
  const double q_axial = std::fabs(c.operating.axial_load) / (g.ball_count * std::sin(alpha_axial));
  out << "Hertz point contacts at the nominal contact angle " << Fixed(alpha * kRadToDeg, 3)
      << " deg (E' = " << Sci(e_prime) << " Pa; Hamrock & Brewe 1983; Harris 2001 ch. 6)\n";
  TextTable hz({"contact", "R_race [m]", "R_x [m]", "R_y [m]", "k = a/b", "𝒦", "ℰ",
                "K exact [N/m^1.5]", "K H-B [N/m^1.5]", "H-B error"});
  TextTable ld({"contact", "Q [N]", "δ [m]", "a [m]", "b [m]", "p_max [Pa]", "dQ/dδ [N/m]"});
  for (const bool inner : {true, false}) {
    const auto [r_race, radii] = BallRaceCurvatureAt(c, inner, alpha);
    const auto exact = BallRaceHertzConstants(c, inner, alpha, HertzMethod::kExact);
    const auto hb = BallRaceHertzConstants(c, inner, alpha, HertzMethod::kHamrockBrewe);
    const std::string name = inner ? "inner" : "outer";
    hz.AddRow({name, Sci(r_race), Sci(radii.x), Sci(radii.y), Fixed(exact.ellipticity, 5),
               Fixed(exact.elliptic_first_kind, 5), Fixed(exact.elliptic_second_kind, 5),
               Sci(exact.load_deflection_constant), Sci(hb.load_deflection_constant),
               Percent(hb.load_deflection_constant, exact.load_deflection_constant)});
    const auto contact = HertzContactFromLoad(exact, q_axial);
    ld.AddRow({name, Sci(q_axial), Sci(contact.approach), Sci(contact.semi_major_axis),
               Sci(contact.semi_minor_axis), Sci(contact.max_pressure), Sci(contact.stiffness)});
  }
  out << hz.Render() << "\n"
      << "At the static pure-axial ball load Q = F_a/(Z sin α), α = "
      << Fixed(alpha_axial * kRadToDeg, 3) << " deg (no speed effects):\n"
      << ld.Render() << "\n";

  out << "Scales (seed Appendix A; docs/physics.md §1.4)\n";
  TextTable sc({"quantity", "symbol", "value", "unit"});
  sc.AddRow({"length scale", "L*", Sci(c.solver.length_scale, 6), "m"});
  sc.AddRow({"load scale", "F*", Sci(c.solver.load_scale, 6), "N"});
  sc.AddRow({"time scale", "T* = sqrt(m_b L*/F*)", Sci(c.solver.time_scale, 6), "s"});
  sc.AddRow({"velocity scale", "L*/T*", Sci(c.solver.length_scale / c.solver.time_scale), "m/s"});
  sc.AddRow({"final time", "t_end", Sci(c.solver.final_time * c.solver.time_scale), "s"});
  out << sc.Render();
  return out.str();
}

int RunCheckCommand(const std::string& case_path) {
  std::cout << CheckReport(ReadCaseFile(case_path));
  return 0;
}

}  // namespace rebdyn
