#include "src/dynamics/observables.h"

#include <algorithm>
#include <cmath>

#include "src/base/stored_rounding.h"
#include "src/interactions/drag.h"

namespace rebdyn {

BearingObservables ObserveBearing(const BearingSystem& system, double tau, const double* y,
                                  const BallPositions* positions) {
  const StateLayout& l = system.layout();
  const BearingModel& m = system.model();
  BearingObservables o;
  for (int j = 0; j < l.balls(); ++j) {
    const BallDynamics<double> d = system.BallDiagnostics(j, tau, y, positions);
    const BallState<double> b =
        system.Ball(j, y + l.Ball(j), tau, positions ? &(*positions)[j] : nullptr);
    // The drag force's power and the churning moment's: −C ω_b dissipates C |ω_b|² (ω_b absolute,
    // the mixture at rest; drag.h), counted with the drag as in the quasi-static drag_power_loss.
    const double churning =
        system.options().ball_drag
            ? BallChurningCoefficient(m.ball_diameter(), m.input().lubrication.drag.viscosity) *
                  BallKinematics(b).angular_velocity.squaredNorm()
            : 0.0;
    const double drag = d.drag * std::fabs(b.radial * b.orbit_rate) + churning;
    o.power_loss += d.inner.power_loss + d.outer.power_loss + d.pocket.power_loss + drag;
    o.power_by_interaction[0] += d.inner.power_loss + d.outer.power_loss;
    o.power_by_interaction[1] += d.pocket.power_loss;
    o.power_by_interaction[2] += drag;
    o.load_slip += d.inner.load_slip + d.outer.load_slip;
    o.inner_torque += d.moment_on_inner(0);
    o.inner_force += d.force_on_inner;
    o.outer_torque += d.outer.moment_on_race(0);
    o.outer_force += d.force_on_outer;
    o.balls.push_back(d);
    o.ball_states.push_back(b);
  }
  o.lands = system.LandDiagnostics(tau, y);
  for (const CageLandInteraction<double>& land : o.lands) {
    o.power_loss += land.power_loss;
    o.power_by_interaction[3] += land.power_loss;
    if (m.input().cage.guidance == CageGuidance::kInnerRace) {
      o.inner_torque += land.moment_on_race(0);
      o.inner_force += land.force_on_race;
    } else {
      o.outer_torque += land.moment_on_race(0);
      o.outer_force += land.force_on_race;
    }
  }
  o.cage = system.Cage(y + l.Cage());
  o.inner_ring = system.Ring(y + l.Ring());
  o.outer_ring = system.OuterRing(y + l.OuterRing());
  const CageState<double>& c = o.cage;
  o.cage_angular_velocity = c.Rotation() * c.body_rate;
  const double r2 = c.position(1) * c.position(1) + c.position(2) * c.position(2);
  o.cage_orbital_speed =
      r2 > 0.0 ? (c.position(1) * c.velocity(2) - c.position(2) * c.velocity(1)) / r2 : 0.0;
  const double w = o.cage_angular_velocity(0);
  o.cage_whirl_ratio = w != 0.0 ? o.cage_orbital_speed / w : 0.0;
  const OperatingPoint op = system.Operating(tau);
  o.inner_speed = op.inner_speed;
  o.inner_acceleration = op.inner_acceleration;
  const double shaft = op.inner_speed - m.input().operating.outer_speed;
  o.cage_skid_ratio = shaft != 0.0 ? w / shaft : 0.0;
  return o;
}

void RunStatistics::Add(const BearingObservables& o, double dt, int significand_bits) {
  for (const BallDynamics<double>& d : o.balls) {
    max_pocket_force =
        std::max(max_pocket_force, RoundToStored(std::fabs(d.pocket.normal_load), significand_bits));
  }
  for (const CageLandInteraction<double>& land : o.lands) {
    max_land_force = std::max(max_land_force, RoundToStored(land.normal_force, significand_bits));
  }
  if (has_previous) load_slip_integral += 0.5 * (o.load_slip + previous_load_slip) * dt;
  previous_load_slip = o.load_slip;
  has_previous = true;
  cage_speed_sum += RoundToStored(o.cage_angular_velocity(0), significand_bits);
  ++rows;
}

}  // namespace rebdyn
