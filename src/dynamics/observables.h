// What a run reports at one state (the seed's Figs. 6–14 and the inner-ring force): every
// body's physical state and interaction, and the quantities derived from them — power loss,
// ring torques, the contact force on the inner ring, the cage's orbital (whirl) speed and its
// whirl and skid ratios — and the running statistics over a run's output rows. Physics only:
// the time-series channels and units are the run command's (src/app/run_command.cc).
#pragma once

#include <array>
#include <vector>

#include "src/dynamics/bearing_system.h"
#include "src/dynamics/run_statistics.h"

namespace rebdyn {

struct BearingObservables {
  std::vector<BallState<double>> ball_states;      // per ball
  std::vector<BallDynamics<double>> balls;         // per ball: contacts, pocket, drag
  std::vector<CageLandInteraction<double>> lands;  // per guiding land
  CageState<double> cage;
  Vec3<double> cage_angular_velocity = Vec3<double>::Zero();  // in I [rad/s]
  // Orbital (whirl) speed of the cage centre about the bearing axis,
  // (p_y v_z − p_z v_y)/(p_y² + p_z²) [rad/s] (0 at the centre).
  double cage_orbital_speed{0};
  double cage_whirl_ratio{0};  // orbital speed / cage spin ω_x [-] (0 if ω_x = 0)
  double cage_skid_ratio{0};  // cage spin / shaft speed (ω_i − ω_o) at the time [-] (0 at rest)
  double inner_speed{0};      // ω_i at the time (the schedule's) [rad/s]
  double inner_acceleration{0};  // α_i = dω_i/dt [rad/s²]
  // Power dissipated by the race contacts, pockets, ball drag and lands [W], and by each of
  // them in that order (power_by_interaction, kPowerLossInteractions of steady_state.h).
  double power_loss{0};
  std::array<double, 4> power_by_interaction{};
  double load_slip{0};     // Σ over the race contacts of load × slip [N m/s]
  double inner_torque{0};  // moment about the axis on the inner ring: balls (+ lands) [N m]
  double outer_torque{0};  // on the outer ring [N m]
  Vec3<double> inner_force = Vec3<double>::Zero();  // contact forces on the inner ring [N]
  Vec3<double> outer_force = Vec3<double>::Zero();  // contact forces on the outer ring [N]
  RingState<double> inner_ring;  // its displacement and tilt (held ones for a prescribed ring)
  RingState<double> outer_ring;  // zero for a fixed outer ring
};

// Observables at (τ, y); `positions` as for BearingSystem::BallDiagnostics.
BearingObservables ObserveBearing(const BearingSystem& system, double tau, const double* y,
                                  const BallPositions* positions);

}  // namespace rebdyn
