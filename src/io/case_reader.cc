#include "src/io/case_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <tuple>
#include <vector>

#include "src/base/errors.h"
#include "src/base/units.h"
#include "src/io/yaml_fields.h"
#include "src/lubrication/traction_parameters.h"
#include "src/quasistatic/case_checks.h"

namespace rebdyn {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Ranges wide enough for any real ball bearing, narrow enough to catch unit slips
// (millimetres typed as metres, degrees as radians).
const Range kLength = Range::OpenClosed(0.0, 10.0);      // (0, 10] m
const Range kSmallLength = Range::NonNegative(0.1);      // [0, 0.1] m
const Range kModulus = Range::Closed(1e8, 2e12);         // Pa: polymers to carbides
const Range kPoisson = Range::Closed(0.0, 0.5);          // -
const Range kDensity = Range::Closed(100.0, 25000.0);    // kg/m³
const Range kTemperature = Range::Closed(150.0, 800.0);  // K
const Range kSpeedRpm = Range::Closed(-1e6, 1e6);        // rpm
const Range kLoad = Range::Closed(-1e8, 1e8);            // N
const Range kViscosity = Range::Closed(1e-6, 1e3);       // Pa s
const Range kFilm = Range::OpenClosed(0.0, 1e-2);        // m

Material ReadMaterial(MapReader r) {
  Material m;
  m.elastic_modulus = r.Number("elastic_modulus", "Pa", kModulus);
  m.poisson_ratio = r.Number("poisson_ratio", "-", kPoisson);
  m.density = r.Number("density", "kg/m^3", kDensity);
  return m;
}

RigidBodyInertia ReadInertia(MapReader r) {
  RigidBodyInertia b;
  b.mass = r.Number("mass", "kg", Range::OpenClosed(0.0, 1e4));
  b.axial_inertia = r.Number("axial_inertia", "kg m^2", Range::OpenClosed(0.0, 1e4));
  b.transverse_inertia = r.Number("transverse_inertia", "kg m^2", Range::OpenClosed(0.0, 1e4));
  return b;
}

DryTractionCurve ReadDryTraction(MapReader r) {
  DryTractionCurve c;
  c.zero_slip_coefficient = r.Number("zero_slip", "-", Range::Closed(0.0, 1.0));
  c.infinite_slip_coefficient = r.Number("infinite_slip", "-", Range::Closed(0.0, 1.0));
  c.max_coefficient = r.Number("maximum", "-", Range::OpenClosed(0.0, 1.0));
  c.slip_at_max = r.Number("slip_at_maximum", "m/s", Range::OpenClosed(0.0, 1e3));
  if (!(c.max_coefficient > c.zero_slip_coefficient &&
        c.max_coefficient > c.infinite_slip_coefficient)) {
    r.problems()->Add(
        r.mark(),
        FieldProblem(r.path() + ".maximum", c.max_coefficient, "-",
                     "> zero_slip = " + FormatValue(c.zero_slip_coefficient) +
                         " and > infinite_slip = " + FormatValue(c.infinite_slip_coefficient) +
                         " (a curve with a maximum)"));
  }
  return c;
}

void ReadGeometry(MapReader r, BearingGeometry* g) {
  g->ball_diameter = r.Number("ball_diameter", "m", Range::OpenClosed(0.0, 1.0));
  g->ball_count = r.Integer("ball_count", Range::Closed(3, 1000));
  g->pitch_diameter = r.Number("pitch_diameter", "m", kLength);
  g->inner_curvature = r.Number("inner_curvature", "-", Range::OpenClosed(0.5, 1.0));
  g->outer_curvature = r.Number("outer_curvature", "-", Range::OpenClosed(0.5, 1.0));
  g->contact_angle = r.Number("contact_angle_deg", "deg", Range::Closed(0.0, 60.0), {}, kDegToRad);
  g->diametral_play = r.Number("diametral_play", "m", kSmallLength);
  g->bore = r.Number("bore", "m", kLength);
  g->outer_diameter = r.Number("outer_diameter", "m", kLength);
  g->shaft_inner_diameter = r.Number("shaft_inner_diameter", "m", Range::NonNegative(10.0), 0.0);
  g->housing_outer_diameter =
      r.Number("housing_outer_diameter", "m", kLength, 2.0 * g->outer_diameter);
  g->inner_fit = r.Number("inner_fit", "m", Range::Closed(-1e-3, 1e-3), 0.0);
  g->outer_fit = r.Number("outer_fit", "m", Range::Closed(-1e-3, 1e-3), 0.0);
  if (r.Has("operating_diametral_play")) {
    g->operating_diametral_play =
        r.Number("operating_diametral_play", "m", Range::Closed(-1e-3, 1e-2));
  } else {
    r.Accept("operating_diametral_play");
  }
  // Given end play: checked against the one implied by the diametral play.
  const double end_play = r.Number("end_play", "m", kSmallLength, kInf);
  if (std::isfinite(end_play) && std::isfinite(g->diametral_play) &&
      std::isfinite(g->ball_diameter) && g->inner_curvature + g->outer_curvature > 1.0) {
    const double a = (g->inner_curvature + g->outer_curvature - 1.0) * g->ball_diameter;
    const double implied = EndPlayFromDiametralPlay(g->diametral_play, a);
    if (std::fabs(implied - end_play) > 1e-3 * implied + 1e-9) {
      r.problems()->Add(r.mark(),
                        FieldProblem(r.path() + ".end_play", end_play, "m",
                                     "P_e = sqrt(4 A P_d − P_d²) = " + FormatValue(implied) +
                                         " m of the diametral play, to 0.1 %"));
    }
  }
}

void ReadCage(MapReader r, CageGeometry* c) {
  const std::string guidance = r.Choice("guidance", {"inner_race", "outer_race", "ball"});
  c->guidance = guidance == "inner_race"   ? CageGuidance::kInnerRace
                : guidance == "outer_race" ? CageGuidance::kOuterRace
                                           : CageGuidance::kBall;
  c->outer_diameter = r.Number("outer_diameter", "m", kLength);
  c->inner_diameter = r.Number("inner_diameter", "m", kLength);
  c->outer_diameter_clearance = r.Number("outer_diameter_clearance", "m", kSmallLength, 0.0);
  c->inner_diameter_clearance = r.Number("inner_diameter_clearance", "m", kSmallLength, 0.0);
  c->width = r.Number("width", "m", Range::OpenClosed(0.0, 1.0));
  c->pocket_clearance = r.Number("pocket_clearance", "m", Range::OpenClosed(0.0, 0.01));
  const size_t min_lands = c->guidance == CageGuidance::kBall ? 0 : 1;
  for (auto& land : r.SectionList("lands", min_lands)) {
    CageLand l;
    l.race_radius = land.Number("race_radius", "m", kLength);
    l.cage_radius = land.Number("cage_radius", "m", kLength);
    l.width = land.Number("width", "m", Range::OpenClosed(0.0, 1.0));
    l.axial_position = land.Number("axial_position", "m", Range::Closed(-1.0, 1.0));
    const bool inner = c->guidance == CageGuidance::kInnerRace;
    if (std::isfinite(l.race_radius) && std::isfinite(l.cage_radius) &&
        (inner ? l.cage_radius <= l.race_radius : l.cage_radius >= l.race_radius)) {
      std::ostringstream s;
      s << land.path() << ": cage_radius = " << l.cage_radius
        << " m and race_radius = " << l.race_radius << " m leave no clearance ("
        << (inner ? "inner" : "outer") << "-race guidance needs cage_radius " << (inner ? ">" : "<")
        << " race_radius)";
      land.problems()->Add(land.mark(), s.str());
    }
    c->lands.push_back(l);
  }
  // Archard's law (Archard 1953, J. Appl. Phys. 24:981). k = 1e-6: the order of mild wear of
  // lubricated metals (k runs from about 1e-2 for severe unlubricated wear down to 1e-6 and
  // below for mild lubricated wear; Hutchings & Shipway, Tribology, 2nd ed. 2017, ch. 5); a
  // placeholder for the user's own wear tests: the predicted wear scales with k/H. H = 2.94 GPa:
  // 300 HV (×9.807 MPa), a through-hardened AISI 4340 cage steel near 30 HRC.
  MapReader w = r.Section("wear", false);
  c->wear_coefficient = w.Number("coefficient", "-", Range::OpenClosed(0.0, 1.0), 1e-6);
  c->hardness = w.Number("hardness", "Pa", Range::Closed(1e7, 1e11), 2.94e9);
}

void ReadLubrication(MapReader r, LubricationSettings* l, Lubricant* lub) {
  {
    MapReader br = r.Section("ball_race");
    lub->critical_film_thickness = br.Number("critical_film", "m", kFilm);
    l->ball_race.starvation_parameter =
        br.Number("starvation_parameter", "-", Range::OpenClosed(0.0, 1e6));
    l->ball_race.inner_race_temperature = br.Number("inner_race_temperature", "K", kTemperature);
    l->ball_race.outer_race_temperature = br.Number("outer_race_temperature", "K", kTemperature);
  }
  {
    MapReader bc = r.Section("ball_cage");
    l->ball_cage.viscosity = bc.Number("viscosity", "Pa s", kViscosity);
    l->ball_cage.max_film = bc.Number("max_film", "m", kFilm);
    l->ball_cage.critical_film = bc.Number("critical_film", "m", kFilm);
    l->ball_cage.dry_traction = ReadDryTraction(bc.Section("dry_traction"));
  }
  {
    MapReader cr = r.Section("cage_race");
    l->cage_race.viscosity = cr.Number("viscosity", "Pa s", kViscosity);
    l->cage_race.critical_film = cr.Number("critical_film", "m", kFilm);
    l->cage_race.dry_traction = ReadDryTraction(cr.Section("dry_traction"));
    l->land_speed = cr.Choice("land_speed", {"relative", "sum"}, "relative") == "sum"
                        ? LandSpeed::kSum
                        : LandSpeed::kRelative;
  }
  MapReader d = r.Section("drag");
  l->drag.viscosity = d.Number("viscosity", "Pa s", kViscosity);
  l->drag.density = d.Number("density", "kg/m^3", Range::Closed(0.0, 2000.0));
}

void ReadOperating(MapReader r, OperatingConditions* o) {
  o->axial_load = r.Number("axial_load", "N", kLoad);
  o->radial_load = r.Number("radial_load", "N", kLoad);
  o->moment_given = r.Has("moment");
  o->moment = r.Number("moment", "N m", Range::Closed(-1e7, 1e7), 0.0);
  if (o->moment_given && r.Has("misalignment_deg")) {
    r.problems()->Add(r.mark(), r.path() +
                                    ": give either misalignment_deg (tilt prescribed) or "
                                    "moment (tilt free), not both");
  }
  o->misalignment = r.Number("misalignment_deg", "deg", Range::Closed(-5.0, 5.0), 0.0, kDegToRad);
  o->inner_ring_motion =
      r.Choice("inner_ring_motion", {"free", "prescribed"}, "free") == "prescribed"
          ? RingMotion::kPrescribed
          : RingMotion::kFree;
  o->outer_ring_motion = r.Choice("outer_ring_motion", {"fixed", "free"}, "fixed") == "free"
                             ? OuterRingMotion::kFree
                             : OuterRingMotion::kFixed;
  if (o->outer_ring_motion == OuterRingMotion::kFree && !r.Has("outer_ring_support")) {
    // The housing support (docs/physics.md §10.4): with a free outer ring nothing else carries
    // the load to ground, so it has no default.
    r.problems()->Add(r.KeyMark("outer_ring_motion"),
                      r.path() +
                          ".outer_ring_support is required with outer_ring_motion: free: "
                          "{axial_stiffness [N/m], radial_stiffness [N/m], tilt_stiffness "
                          "[N m/rad], damping_ratio [-]} of the housing that carries the load");
  } else if (o->outer_ring_motion == OuterRingMotion::kFree) {
    MapReader h = r.Section("outer_ring_support");
    RingSupport& s = o->outer_ring_support;
    s.axial_stiffness = h.Number("axial_stiffness", "N/m", Range::Closed(1e5, 1e13));
    s.radial_stiffness = h.Number("radial_stiffness", "N/m", Range::Closed(1e5, 1e13));
    s.tilt_stiffness = h.Number("tilt_stiffness", "N m/rad", Range::Closed(1e2, 1e11));
    s.damping_ratio = h.Number("damping_ratio", "-", Range::Closed(0.0, 2.0));
  } else if (r.Has("outer_ring_support")) {
    r.Accept("outer_ring_support");
    r.problems()->Add(r.KeyMark("outer_ring_support"),
                      r.path() +
                          ".outer_ring_support is read only with outer_ring_motion: free (a "
                          "fixed outer ring has no support to give)");
  }
  o->inner_speed = r.Number("inner_speed_rpm", "rpm", kSpeedRpm, {}, kRadPerSPerRpm);
  o->outer_speed = r.Number("outer_speed_rpm", "rpm", kSpeedRpm, 0.0, kRadPerSPerRpm);
  // operating.temperature (DESIGN.md §6's case format) is range-checked and kept for that
  // format, but the model reads the lubricant's temperature per contact
  // (lubrication.ball_race.*_race_temperature); README says so.
  if (r.Has("temperature")) r.Number("temperature", "K", kTemperature);
  // gravity: a magnitude along +z (the radial-load direction) or a 3-vector in I.
  const YAML::Node g = r.Raw("gravity");
  if (g.IsDefined() && g.IsScalar()) {
    o->gravity = {0.0, 0.0, r.Number("gravity", "m/s^2", Range::Closed(-1e4, 1e4))};
  } else {
    const auto v = r.Vector("gravity", 3, "m/s^2", std::vector<double>{0.0, 0.0, 9.81});
    o->gravity = {v[0], v[1], v[2]};
  }
  o->unbalance_force = r.Number("unbalance_force", "N", Range::Closed(0.0, 1e8), 0.0);
  o->unbalance_phase =
      r.Number("unbalance_phase_deg", "deg", Range::Closed(-360.0, 360.0), 0.0, kDegToRad);
  if (o->unbalance_force > 0.0 && o->inner_ring_motion == RingMotion::kPrescribed) {
    r.problems()->Add(r.mark(), r.path() + ".unbalance_force = " + FormatValue(o->unbalance_force) +
                                    " N needs inner_ring_motion: free (a prescribed ring does "
                                    "not move under a load)");
  }
  const auto f = r.Vector("cage_external_force", 3, "N", std::vector<double>{0.0, 0.0, 0.0});
  o->cage_external_force = {f[0], f[1], f[2]};
  const auto p = r.Vector("cage_force_position", 3, "m", std::vector<double>{0.0, 0.0, 0.0});
  o->cage_force_position = {p[0], p[1], p[2]};
  if (o->axial_load == 0.0 && o->radial_load == 0.0 && o->moment == 0.0) {
    r.problems()->Add(r.mark(), r.path() +
                                    ": axial_load and radial_load are both 0 N and there is no "
                                    "moment; an unloaded bearing has no defined equilibrium");
  }
}

// schedule: {by: revolutions | time_s, points: [{at, inner_speed_rpm, axial_load, radial_load}]}
// (docs/contracts.md "Operating schedule"). A value a point leaves out holds the previous
// point's; the first point is the start (at 0, its values those of `operating`). Points in
// revolutions are converted to times piece by piece (OperatingSchedule::RampDuration).
void ReadSchedule(MapReader r, OperatingConditions* o) {
  const bool by_revolutions = r.Choice("by", {"revolutions", "time_s"}) == "revolutions";
  const char* at_unit = by_revolutions ? "rev" : "s";
  std::vector<MapReader> points = r.SectionList("points", 1);
  std::vector<OperatingSchedule::Point> schedule;
  const bool prescribed = o->inner_ring_motion == RingMotion::kPrescribed;
  OperatingSchedule::Point previous{0.0, o->inner_speed, o->axial_load, o->radial_load};
  double previous_at = 0.0;
  bool ok = true;
  for (size_t k = 0; k < points.size(); ++k) {
    MapReader& p = points[k];
    const std::string key = p.path() + ".";
    const Range at_range = k == 0               ? Range::Closed(0.0, 0.0)
                           : previous_at == 0.0 ? Range::OpenClosed(0.0, 1e9)
                                                : Range::Closed(previous_at, 1e9);
    const double at = p.Number("at", at_unit, at_range);
    OperatingSchedule::Point q = previous;
    if (p.Has("inner_speed_rpm")) {
      q.inner_speed = p.Number("inner_speed_rpm", "rpm", kSpeedRpm, {}, kRadPerSPerRpm);
    }
    if (p.Has("axial_load")) q.axial_load = p.Number("axial_load", "N", kLoad);
    if (p.Has("radial_load")) q.radial_load = p.Number("radial_load", "N", kLoad);
    for (const auto& [load, value, start] :
         {std::tuple{"axial_load", q.axial_load, o->axial_load},
          std::tuple{"radial_load", q.radial_load, o->radial_load}}) {
      if (prescribed && p.Has(load) && value != start) {
        p.problems()->Add(p.KeyMark(load), key + load +
                                               " needs operating.inner_ring_motion: free (a "
                                               "prescribed ring does not move under a load)");
      }
    }
    if (k == 0) {
      // The start is the quasi-static solution of `operating`: the first point must agree.
      struct Start {
        const char* name;
        const char* unit;
        double value, start, scale;  // SI, and SI per unit
      };
      for (const Start& v :
           {Start{"inner_speed_rpm", "rpm", q.inner_speed, o->inner_speed, kRadPerSPerRpm},
            Start{"axial_load", "N", q.axial_load, o->axial_load, 1.0},
            Start{"radial_load", "N", q.radial_load, o->radial_load, 1.0}}) {
        if (p.Has(v.name) && std::isfinite(v.value) && v.value != v.start) {
          const std::string start = FormatValue(v.start / v.scale);
          p.problems()->Add(p.KeyMark(v.name),
                            FieldProblem(key + v.name, v.value / v.scale, v.unit,
                                         "[" + start + ", " + start + "]: operating." + v.name +
                                             ", the start's (the quasi-static solution's); give "
                                             "the change in a later point"));
        }
      }
    }
    if (!at_range.Contains(at) || !std::isfinite(q.inner_speed) || !std::isfinite(q.axial_load) ||
        !std::isfinite(q.radial_load)) {
      ok = false;
      continue;
    }
    if (k == 0) {
      q.time = 0.0;
    } else if (by_revolutions) {
      const double dt = OperatingSchedule::RampDuration(
          at - previous_at, previous.inner_speed - o->outer_speed, q.inner_speed - o->outer_speed);
      if (!std::isfinite(dt)) {
        p.problems()->Add(
            p.KeyMark("at"),
            FieldProblem(key + "at", at, "rev",
                         "[" + FormatValue(previous_at) + ", " + FormatValue(previous_at) +
                             "]: the shaft does not turn from the previous point to this one "
                             "(inner_speed_rpm = operating.outer_speed_rpm at both)"));
        ok = false;
        continue;
      }
      q.time = previous.time + dt;
    } else {
      q.time = at;
    }
    schedule.push_back(q);
    previous = q;
    previous_at = at;
  }
  if (!ok || schedule.size() != points.size()) return;
  try {
    o->schedule = OperatingSchedule(std::move(schedule), o->outer_speed);
  } catch (const std::invalid_argument& e) {
    r.problems()->Add(r.mark(), r.path() + ": " + e.what());
  }
}

void ReadSolver(MapReader r, const BearingCase& c, SolverSettings* s) {
  s->formulation = r.Choice("formulation", {"auto", "dae", "constrained", "full"}, "dae");
  s->integrator = r.Choice("integrator", {"bdf", "erk"}, "bdf");
  s->dae_constraint = r.Choice("dae_constraint", {"complete", "rapidreb"}, "complete");
  // A pure moment M (no force) sets the load scale by the ball-circle force 2 M/d_m.
  const double default_load =
      std::max({std::fabs(c.operating.axial_load), std::fabs(c.operating.radial_load),
                2.0 * std::fabs(c.operating.moment) / c.geometry.pitch_diameter});
  s->length_scale =
      r.Number("length_scale", "m", Range::OpenClosed(0.0, 1.0), 0.5 * c.geometry.ball_diameter);
  s->load_scale = r.Number("load_scale", "N", Range::OpenClosed(0.0, 1e8), default_load);
  const double derived = std::sqrt(c.ball.mass * s->length_scale / s->load_scale);
  s->time_scale = derived;
  const double given = r.Number("time_scale", "s", Range::OpenClosed(0.0, 1.0), kInf);
  if (std::isfinite(given) && std::isfinite(derived) &&
      std::fabs(given - derived) > 1e-4 * derived) {
    r.problems()->Add(r.mark(), FieldProblem(r.path() + ".time_scale", given, "s",
                                             "sqrt(m_b L*/F*) = " + FormatValue(derived) +
                                                 " s, to 0.01 % (the time scale is derived: omit "
                                                 "the key or fix it)"));
  }
  s->min_step = r.Number("min_step", "-", Range::OpenClosed(0.0, 1e6), 1e-6);
  s->initial_step = r.Number("initial_step", "-", Range::OpenClosed(0.0, 1e6), 0.1);
  s->max_step = r.Number("max_step", "-", Range::OpenClosed(0.0, 1e9), 10.0);
  s->final_time = r.Number("final_time", "-", Range::OpenClosed(0.0, 1e12), 400.0);
  s->rtol = r.Number("rtol", "-", Range::Closed(1e-14, 0.1), 1e-6);
  s->output_interval = r.Number("output_interval", "-", Range::OpenClosed(0.0, 1e9), 1.0);
  s->traction_strips = r.Integer("traction_strips", Range::Closed(1, 256), 24);
  s->traction_points = r.Integer("traction_points", Range::Closed(1, 256), 4);
  s->threads = r.Integer("threads", Range::Closed(0, 1024), 1);
  if (s->min_step > s->max_step) {
    r.problems()->Add(r.mark(), r.path() + ": min_step exceeds max_step");
  }
  MapReader d = r.Section("damping_ratio", false);
  s->damping.ball_race = d.Number("ball_race", "-", Range::Closed(0.0, 10.0), 0.0);
  s->damping.ball_cage = d.Number("ball_cage", "-", Range::Closed(0.0, 10.0), 0.0);
  s->damping.cage_race = d.Number("cage_race", "-", Range::Closed(0.0, 10.0), 0.0);
}

// traction.covariance (lubricant_writer.h): parameters (keys of the model's section), units
// (checked against the model's), matrix (k rows of k numbers, symmetric), source (text).
void ReadTractionCovariance(MapReader c, Lubricant* lub) {
  TractionCovariance cov;
  cov.source = c.Text("source", "");
  ProblemList& problems = *c.problems();
  const std::string where = c.path();
  const YAML::Node names = c.Raw("parameters");
  const YAML::Node units = c.Raw("units");
  const YAML::Node matrix = c.Raw("matrix");
  if (!names.IsDefined() || !names.IsSequence() || names.size() == 0) {
    problems.Add(c.mark(), where + ".parameters: missing or not a list of parameter keys");
    return;
  }
  const std::vector<TractionParameterInfo>& table = TractionParameterTable(lub->traction_model);
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string key = names[i].IsScalar() ? names[i].as<std::string>() : "";
    const int index = TractionParameterIndex(lub->traction_model, key);
    if (index < 0) {
      std::ostringstream msg;
      msg << where << ".parameters[" << i << "] = '" << key << "' is not a parameter of the "
          << TractionModelKey(lub->traction_model) << " model (allowed:";
      for (const TractionParameterInfo& p : table) msg << " " << p.key;
      msg << ")";
      problems.Add(names[i].Mark(), msg.str());
      continue;
    }
    if (units.IsDefined() && units.IsSequence() && i < units.size() && units[i].IsScalar() &&
        units[i].as<std::string>() != table[index].unit) {
      problems.Add(units[i].Mark(), where + ".units[" + std::to_string(i) + "] = '" +
                                        units[i].as<std::string>() + "' for " + key +
                                        " (must be '" + std::string(table[index].unit) + "')");
    }
    cov.parameters.push_back(key);
  }
  const size_t k = names.size();
  if (!matrix.IsDefined() || !matrix.IsSequence() || matrix.size() != k) {
    problems.Add(c.mark(), where + ".matrix: missing or not " + std::to_string(k) +
                               " rows (one per parameter)");
    return;
  }
  cov.matrix.resize(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
  for (size_t i = 0; i < k; ++i) {
    if (!matrix[i].IsSequence() || matrix[i].size() != k) {
      problems.Add(matrix[i].Mark(), where + ".matrix[" + std::to_string(i) + "]: not a row of " +
                                         std::to_string(k) + " numbers");
      return;
    }
    for (size_t j = 0; j < k; ++j) {
      try {
        cov.matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            matrix[i][j].as<double>();
      } catch (const YAML::Exception&) {
        problems.Add(matrix[i][j].Mark(), where + ".matrix[" + std::to_string(i) + "][" +
                                              std::to_string(j) + "]: not a number");
        return;
      }
    }
  }
  if (cov.parameters.size() != k) return;  // a bad key was reported
  try {
    cov.Validate(lub->traction_model, where);
  } catch (const std::invalid_argument& e) {
    problems.Add(c.mark(), e.what());
    return;
  }
  lub->traction_covariance = std::move(cov);
}

void ReadLubricantMap(MapReader r, Lubricant* lub) {
  lub->name = r.Text("name");
  ViscosityLaw& v = lub->viscosity;
  v.reference_temperature = r.Number("reference_temperature", "K", kTemperature);
  v.inlet_viscosity = r.Number("viscosity", "Pa s", kViscosity);
  v.pressure_viscosity = r.Number("pressure_viscosity", "m^2/N", Range::Closed(0.0, 1e-6));
  v.temperature_viscosity = r.Number("temperature_viscosity", "K", Range::Closed(0.0, 1e5));
  lub->thermal_conductivity =
      r.Number("thermal_conductivity", "W/(m K)", Range::OpenClosed(0.0, 100.0));
  if (r.Has("density")) lub->density = r.Number("density", "kg/m^3", kDensity);
  MapReader t = r.Section("traction");
  const std::string model = t.Choice(
      "model", {"gupta_curve", "code3_candidate", "eyring", "limiting_shear", "thermal_eyring"});
  if (model == "gupta_curve") {
    lub->traction_model = TractionModel::kGuptaCurve;
    MapReader g = t.Section("gupta_curve");
    lub->gupta_curve.a = g.Number("a", "-", Range::Closed(-1.0, 1.0));
    lub->gupta_curve.b = g.Number("b", "s/m", Range::Closed(-1e3, 1e3));
    lub->gupta_curve.c = g.Number("c", "s/m", Range::Closed(0.0, 1e3));
    lub->gupta_curve.d = g.Number("d", "-", Range::Closed(0.0, 1.0));
  } else if (model == "code3_candidate") {
    lub->traction_model = TractionModel::kCode3Candidate;
    MapReader c = t.Section("code3");
    Code3TractionParams& p = lub->code3;
    p.traction_viscosity = c.Number("viscosity", "Pa s", kViscosity);
    p.pressure_coefficient = c.Number("pressure_coefficient", "m^2/N", Range::Closed(0.0, 1e-6));
    p.temperature_coefficient =
        c.Number("temperature_coefficient", "1/K", Range::OpenClosed(0.0, 10.0));
    p.reference_speed = c.Number("reference_speed", "m/s", Range::OpenClosed(0.0, 1e3));
    p.speed_exponent = c.Number("speed_exponent", "-", Range::Closed(-5.0, 5.0));
    p.reference_temperature =
        c.Number("reference_temperature", "K", kTemperature, v.reference_temperature);
    p.minimum_rolling_speed =
        c.Number("minimum_rolling_speed", "m/s", Range::NonNegative(100.0), 0.0);
    p.pressure_mode = c.Choice("pressure", {"local", "mean"}, "local") == "mean"
                          ? Code3PressureMode::kMean
                          : Code3PressureMode::kLocal;
    p.rolling_speed_mode = c.Choice("rolling_speed", {"mean", "sum"}, "mean") == "sum"
                               ? RollingSpeedMode::kSum
                               : RollingSpeedMode::kMean;
  } else if (model == "thermal_eyring") {
    lub->traction_model = TractionModel::kThermalEyring;
    MapReader e = t.Section("thermal_eyring");
    ThermalEyringParams& p = lub->thermal_eyring;
    p.eyring_stress = e.Number("eyring_stress", "Pa", Range::OpenClosed(0.0, 1e10));
    p.limiting_shear_stress = e.Number("limiting_shear_stress", "Pa", Range::OpenClosed(0.0, 1e10));
    p.limiting_shear_pressure_slope = e.Number("pressure_slope", "-", Range::Closed(0.0, 1.0));
    p.temperature_coefficient = e.Number("temperature_coefficient", "1/K", Range::Closed(0.0, 1.0));
    p.pressure_index = e.Number("roelands_pressure_index", "-", Range::OpenClosed(0.0, 5.0));
    // Default: the viscosity law's own temperature slope at T0 (RoelandsTemperatureIndex).
    double default_index = 0.0;
    try {
      default_index = RoelandsTemperatureIndex(v);
    } catch (const std::invalid_argument&) {
      default_index = 0.0;  // the viscosity keys' own checks name the problem
    }
    p.temperature_index =
        e.Number("roelands_temperature_index", "-", Range::Closed(0.0, 10.0), default_index);
  } else {
    const bool eyring = model == "eyring";
    lub->traction_model = eyring ? TractionModel::kEyring : TractionModel::kLimitingShear;
    MapReader e = t.Section(model);
    if (eyring) {
      lub->eyring.eyring_stress = e.Number("eyring_stress", "Pa", Range::OpenClosed(0.0, 1e10));
    } else {
      lub->eyring.limiting_shear_stress =
          e.Number("limiting_shear_stress", "Pa", Range::OpenClosed(0.0, 1e10));
      lub->eyring.limiting_shear_pressure_slope =
          e.Number("pressure_slope", "-", Range::Closed(0.0, 1.0));
    }
    lub->eyring.max_coefficient = e.Number("max_coefficient", "-", Range::Closed(0.0, 1.0), 0.0);
  }
  lub->fallback_dry_curve = ReadDryTraction(t.Section("fallback"));
  if (t.Has("covariance")) ReadTractionCovariance(t.Section("covariance"), lub);
}

}  // namespace

namespace {

BearingCase ReadCase(const std::optional<YAML::Node>& root, const std::string& path,
                     std::string text, ProblemList& problems);

}  // namespace

BearingCase ReadCaseFile(const std::string& path) {
  ProblemList problems(path);
  std::string text;
  const auto root = LoadYamlFile(path, &problems, &text);
  return ReadCase(root, path, std::move(text), problems);
}

BearingCase ReadCaseText(const std::string& text, const std::string& path) {
  ProblemList problems(path);
  return ReadCase(LoadYamlText(text, &problems), path, text, problems);
}

namespace {

BearingCase ReadCase(const std::optional<YAML::Node>& root, const std::string& path,
                     std::string text, ProblemList& problems) {
  BearingCase c;
  c.source_file = path;
  c.source_text = std::move(text);
  if (!root) throw InputError(problems.problems());
  {
    MapReader top(*root, "", &problems);
    c.name = top.Text("name");
    ReadGeometry(top.Section("bearing"), &c.geometry);
    ReadCage(top.Section("cage"), &c.cage);
    {
      MapReader m = top.Section("materials");
      c.materials.ball = ReadMaterial(m.Section("ball"));
      c.materials.cage = ReadMaterial(m.Section("cage"));
      c.materials.races = ReadMaterial(m.Section("races"));
      c.materials.shaft = ReadMaterial(m.Section("shaft"));
      c.materials.housing = ReadMaterial(m.Section("housing"));
    }
    {
      MapReader b = top.Section("bodies");
      c.ball = ReadInertia(b.Section("ball"));
      c.cage_body = ReadInertia(b.Section("cage"));
      c.inner_race = ReadInertia(b.Section("inner_race"));
      c.outer_race = ReadInertia(b.Section("outer_race"));
    }
    const YAML::Node lub = top.Raw("lubricant");
    if (lub.IsDefined() && lub.IsMap()) {
      ReadLubricantMap(top.Section("lubricant"), &c.lubricant);
    } else {
      const std::string name = top.Text("lubricant");
      if (!name.empty()) {
        try {
          c.lubricant = ReadLubricantFile(
              FindLubricantFile(name, std::filesystem::path(path).parent_path().string()));
        } catch (const InputError& e) {
          for (const auto& p : e.problems()) problems.AddFileLevel("lubricant: " + p);
        }
      }
    }
    ReadLubrication(top.Section("lubrication"), &c.lubrication, &c.lubricant);
    ReadOperating(top.Section("operating"), &c.operating);
    if (top.Has("schedule")) ReadSchedule(top.Section("schedule"), &c.operating);
    ReadSolver(top.Section("solver"), c, &c.solver);
    {
      MapReader l = top.Section("life", false);
      c.life.reliability = l.Number("reliability", "-", Range::Closed(0.9, 0.9995), 0.9);
      c.life.material_factor = l.Number("material_factor", "-", Range::OpenClosed(0.0, 100.0), 1.0);
      c.life.operating_factor =
          l.Number("operating_factor", "-", Range::OpenClosed(0.0, 100.0), 1.0);
      c.life.contamination_factor = l.Number("contamination_factor", "-", Range::Closed(0.0, 1.0),
                                             LifeSettings{}.contamination_factor);
    }
    // Cross-field checks, each run only when the fields it needs were read as numbers
    // (so that one bad field gives one message, not a cascade).
    const BearingGeometry& g = c.geometry;
    auto finite = [](std::initializer_list<double> v) {
      return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if (finite({g.ball_diameter, g.pitch_diameter, g.inner_curvature, g.outer_curvature,
                g.diametral_play, g.bore, g.outer_diameter, g.shaft_inner_diameter,
                g.housing_outer_diameter}) &&
        g.ball_count >= 3) {
      // Each message starts with the key it is about ("bearing.pitch_diameter = ...").
      for (const auto& p : GeometryConsistencyProblems(g))
        problems.AddAt(p.substr(0, p.find(' ')), p);
    }
    const double ball_mass = SphereMass(g.ball_diameter, c.materials.ball.density);
    if (finite({ball_mass, c.ball.mass}) && std::fabs(ball_mass - c.ball.mass) > 0.05 * ball_mass) {
      problems.AddAt("bodies.ball.mass", FieldProblem("bodies.ball.mass", c.ball.mass, "kg",
                                                      "ρ π D³/6 = " + FormatValue(ball_mass) +
                                                          " kg to 5 % (a solid sphere of "
                                                          "materials.ball.density)"));
    }
    const CageGeometry& cg = c.cage;
    if (finite({cg.inner_diameter, cg.outer_diameter}) && cg.inner_diameter >= cg.outer_diameter) {
      problems.AddAt("cage.inner_diameter",
                     "cage.inner_diameter must be smaller than cage.outer_diameter");
    }
    if (finite({cg.inner_diameter, cg.outer_diameter, g.pitch_diameter}) &&
        !(cg.inner_diameter < g.pitch_diameter && g.pitch_diameter < cg.outer_diameter)) {
      problems.AddAt("bearing.pitch_diameter",
                     "the pitch circle (bearing.pitch_diameter) must pass through the cage: "
                     "cage.inner_diameter < d_m < cage.outer_diameter");
    }
    if (finite({cg.pocket_clearance, g.ball_diameter}) && cg.pocket_clearance >= g.ball_diameter) {
      problems.AddAt("cage.pocket_clearance",
                     "cage.pocket_clearance must be smaller than bearing.ball_diameter");
    }
  }  // MapReaders report unknown keys here
  if (!problems.empty()) throw InputError(problems.problems());
  // What the quasi-static solution relies on, once every field is valid on its own.
  try {
    for (const CaseProblem& p : OperatingProblems(c)) problems.AddAt(p.key, p.message);
  } catch (const std::exception& e) {
    problems.AddFileLevel(e.what());
  }
  if (!problems.empty()) throw InputError(problems.problems());
  return c;
}

}  // namespace

namespace {

Lubricant ReadLubricant(const std::optional<YAML::Node>& root, ProblemList& problems,
                        const std::string& path) {
  Lubricant lub;
  if (!root) throw InputError(problems.problems());
  ReadLubricantMap(MapReader(*root, "", &problems), &lub);
  if (!problems.empty()) throw InputError(problems.problems());
  lub.source_file = path;
  return lub;
}

}  // namespace

Lubricant ReadLubricantFile(const std::string& path) {
  ProblemList problems(path);
  return ReadLubricant(LoadYamlFile(path, &problems), problems, path);
}

Lubricant ReadLubricantText(const std::string& text, const std::string& path) {
  ProblemList problems(path);
  return ReadLubricant(LoadYamlText(text, &problems), problems, path);
}

bool IsLubricantFilePath(const std::string& name) {
  return name.ends_with(".yaml") || name.ends_with(".yml");
}

std::string FindLubricantFile(const std::string& name, const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path base = folder.empty() ? fs::path(".") : fs::path(folder);
  if (IsLubricantFilePath(name)) {
    const fs::path p(name);
    return p.is_absolute() ? name : (base / p).string();
  }
  std::vector<fs::path> places{base, base / ".." / "lubricants"};
  if (const char* dir = std::getenv("REBDYN_LUBRICANT_DIR")) places.emplace_back(dir);
  if (const char* roots = std::getenv("REBDYN_DATA_PATH")) {
    std::string list = roots;
    for (size_t start = 0; start <= list.size();) {
      const size_t end = std::min(list.find(':', start), list.size());
      if (end > start) places.push_back(fs::path(list.substr(start, end - start)) / "lubricants");
      start = end + 1;
    }
  }
  places.push_back(fs::path(REBDYN_INSTALL_DATA_DIR) / "lubricants");
  places.push_back(fs::path(REBDYN_SOURCE_DATA_DIR) / "lubricants");
  std::string tried;
  for (const fs::path& place : places) {
    const fs::path file = place / (name + ".yaml");
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) return file.lexically_normal().string();
    tried += (tried.empty() ? "" : ", ") + file.lexically_normal().string();
  }
  throw InputError({"'" + name + "' not found: no " + name + ".yaml in any of: " + tried});
}

}  // namespace rebdyn
