// Every input of one simulation case, as read and validated from a case file (src/io/).
// Plain data in SI units (angles in rad, speeds in rad/s); conversions happen at the I/O edge.
// BearingModel (immutable, with precomputed constants) is built from this.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "src/contact/material.h"
#include "src/geometry/bearing_geometry.h"
#include "src/geometry/cage_geometry.h"
#include "src/interactions/cage_land.h"
#include "src/lubrication/lubricant.h"
#include "src/model/operating_schedule.h"

namespace rebdyn {

// Mass and principal inertias of an axisymmetric body (x = its axis, y = z transverse).
struct RigidBodyInertia {
  double mass{};                // m [kg]
  double axial_inertia{};       // I_x [kg m²]
  double transverse_inertia{};  // I_y = I_z [kg m²]
};

struct BearingMaterials {
  Material ball;
  Material cage;
  Material races;
  Material shaft;
  Material housing;
};

// Ball/cage and cage/race lubricated interfaces (hydrodynamic + metal contact).
struct InterfaceLubrication {
  double viscosity{};      // lubricant viscosity in the gap [Pa s]
  double max_film{};       // largest gap with hydrodynamic force (ball/cage) [m]
  double critical_film{};  // below it: metal-contact traction [m]
  DryTractionCurve dry_traction;
};

// Ball/race settings beyond the lubricant itself (its critical film, `critical_film` in the
// case file, is stored as Lubricant::critical_film_thickness).
struct BallRaceLubrication {
  double starvation_parameter{};    // S_in of the starvation factor [-]
  double inner_race_temperature{};  // [K]
  double outer_race_temperature{};  // [K]
};

struct DragParameters {
  double viscosity{};  // effective air–oil mixture viscosity [Pa s]
  double density{};    // effective mixture density [kg/m³]
};

struct LubricationSettings {
  BallRaceLubrication ball_race;
  InterfaceLubrication ball_cage;
  InterfaceLubrication cage_race;
  LandSpeed land_speed{LandSpeed::kRelative};
  DragParameters drag;
};

// Motion of the inner ring in the dynamic formulations (docs/physics.md §10.4).
//   kFree: 3 translational DOF (5 with a free tilt) under the applied load;
//   kPrescribed: held at its quasi-static displacement and tilt, spinning at inner_speed (the
//     seed's dynamic mode: App. A "2. DYNAMIC SIMULATION", race mass-centre and angular
//     accelerations 0, loads blank); the contact forces on it are then reactions.
enum class RingMotion { kFree, kPrescribed };

// Motion of the outer ring (docs/physics.md §10.4): fixed in place (the seed's, and the default),
// or free in 5 DOF (translation and tilt; spinning at outer_speed about its own axis) on a housing
// support, a linear spring and damper on each DOF that carries the bearing's load to ground.
enum class OuterRingMotion { kFixed, kFree };

// The housing support of a free outer ring: force −K p − C ṗ with K = diag(k_a, k_r, k_r) and
// moment −k_t β − c_t β̇; each damping coefficient is c = 2 ζ √(k m) on the DOF's own mass or
// transverse inertia.
struct RingSupport {
  double axial_stiffness{};   // k_a [N/m]
  double radial_stiffness{};  // k_r [N/m]
  double tilt_stiffness{};    // k_t [N m/rad]
  double damping_ratio{};     // ζ [-]
};

struct OperatingConditions {
  RingMotion inner_ring_motion{RingMotion::kFree};
  OuterRingMotion outer_ring_motion{OuterRingMotion::kFixed};
  RingSupport outer_ring_support;  // read when outer_ring_motion is kFree
  double axial_load{};              // F_a on the inner ring, +x [N]
  double radial_load{};             // F_r on the inner ring, +z [N]
  double moment{};                  // tilting moment about y when the tilt is free [N m]
  bool moment_given{false};         // true: tilt free under `moment`; false: tilt = misalignment
  double misalignment{};            // prescribed relative ring tilt [rad]
  double inner_speed{};             // ω_IR about +x [rad/s]
  double outer_speed{};             // ω_OR about +x [rad/s]
  std::array<double, 3> gravity{};  // g in I [m/s²]
  std::array<double, 3> cage_external_force{};  // [N]
  std::array<double, 3> cage_force_position{};  // point of application in I [m]
  // A rotating (unbalance) radial load on a free inner ring: magnitude [N] and its azimuth at
  // t = 0 from +y toward +z [rad]; it turns with the inner ring, ψ(t) = ψ_0 + ∫_0^t ω_IR dt.
  double unbalance_force{};
  double unbalance_phase{};
  // The case's `schedule` of inner-ring speed and loads (docs/physics.md §10.7); its values at
  // t = 0 are inner_speed, axial_load and radial_load above. Empty: those hold for the run.
  OperatingSchedule schedule;

  // What the dynamic formulations read at time t [s]: the scheduled values, or the constant ones.
  OperatingPoint At(double t) const {
    if (!schedule.empty()) return schedule.At(t);
    return {inner_speed, 0.0, inner_speed * t, axial_load, radial_load};
  }
  // The shaft angle ∫_0^t |ω_IR − ω_OR| dt [rad] and its inverse in revolutions [s].
  double ShaftAngle(double t) const {
    return schedule.empty() ? t * std::fabs(inner_speed - outer_speed) : schedule.ShaftAngle(t);
  }
  double TimeAtRevolutions(double n) const {
    return schedule.empty() ? n * (2.0 * std::numbers::pi / std::fabs(inner_speed - outer_speed))
                            : schedule.TimeAtRevolutions(n);
  }
  // Where the scheduled values stop changing [s] (0 without a schedule).
  double ScheduleEnd() const { return schedule.end_time(); }
};

struct DampingRatios {
  double ball_race{};  // ζ [-]
  double ball_cage{};  // ζ [-]
  double cage_race{};  // ζ [-]
};

struct SolverSettings {
  std::string formulation{"dae"};  // auto | dae | constrained | full
  std::string integrator{"bdf"};   // bdf | erk
  // Algebraic rows of the dae formulation: the ball's complete quasi-static balance in x and r
  // ("complete": every force of the full model, only m ẍ and m r̈ dropped) or the seed's
  // RAPIDREB equilibrium ("rapidreb": normal contact forces and the centrifugal force).
  std::string dae_constraint{"complete"};
  double length_scale{};           // L* [m]
  double load_scale{};             // F* [N]
  double time_scale{};             // T* = sqrt(m_b L*/F*) [s] (derived)
  double min_step{};               // dimensionless (× T*) [-]
  double initial_step{};           // dimensionless [-]
  double max_step{};               // dimensionless [-]
  double final_time{};             // dimensionless [-]
  double rtol{};                   // relative tolerance ("truncation limit") [-]
  double output_interval{};        // dimensionless [-]
  int traction_strips{24};         // strips across each contact ellipse [-]
  int traction_points{4};          // points along each strip [-]
  // Threads evaluating the balls' terms in a dynamic run (0: every core); results are
  // bit-identical for every count (fixed reduction order). Default 1: on this 2-core machine
  // with the other core busy, 2 threads made a dae run 5x slower (a thread waits for a time
  // slice at every right-hand side) [-].
  int threads{1};
  DampingRatios damping;
};

// Life-adjustment factors (ISO 281 a1 from the reliability; a2, a3 as given).
struct LifeSettings {
  double reliability{0.90};      // S [-]
  double material_factor{1.0};   // a2 [-]
  double operating_factor{1.0};  // a3 [-]
  // e_C of ISO 281:2007 (its Table 13) [-], in [0, 1]; default 0.6, "normal cleanliness" (0.6–0.5
  // for D_pw < 100 mm, 0.8–0.6 for D_pw ≥ 100 mm: 0.6 is in both ranges).
  double contamination_factor{0.6};
};

struct BearingCase {
  std::string name;
  std::string source_file;  // path the case was read from (a text's name: its folder finds the lubricant)
  std::string source_text;  // the case file's full text, as read (provenance, CaseTextHash)
  BearingGeometry geometry;
  CageGeometry cage;
  BearingMaterials materials;
  RigidBodyInertia ball;
  RigidBodyInertia cage_body;
  RigidBodyInertia inner_race;
  RigidBodyInertia outer_race;
  Lubricant lubricant;
  LubricationSettings lubrication;
  OperatingConditions operating;
  SolverSettings solver;
  LifeSettings life;
};

}  // namespace rebdyn
