// The races as the contact kernels see them (docs/physics.md §2.4, §10.4): a ring's pose
// from its displacement and tilt, spinning at the given speed about its own axis (the inner ring,
// a free outer ring); a fixed outer ring in place, spinning about the bearing axis. Written once
// for the quasi-static solution and every dynamic formulation.
#pragma once

#include <Eigen/Core>

#include "src/interactions/ball_race.h"

namespace rebdyn {

template <typename T>
struct RingState {
  Vec3<T> position = Vec3<T>::Zero();                                 // p_R [m]
  Vec3<T> velocity = Vec3<T>::Zero();                                 // [m/s]
  Eigen::Matrix<T, 2, 1> tilt = Eigen::Matrix<T, 2, 1>::Zero();       // (β_y, β_z) [rad]
  Eigen::Matrix<T, 2, 1> tilt_rate = Eigen::Matrix<T, 2, 1>::Zero();  // [rad/s]
};

// `ring` in another scalar type (a double state as constant Jets, say).
template <typename U, typename T>
RingState<U> CastRing(const RingState<T>& ring) {
  return RingState<U>{ring.position.template cast<U>(), ring.velocity.template cast<U>(),
                      ring.tilt.template cast<U>(), ring.tilt_rate.template cast<U>()};
}

// A ring at `ring`, spinning at `speed` [rad/s] about its own (tilted) axis:
//   ω_R = speed · R e_1 + (0, β̇_y, β̇_z).
template <typename T>
RaceKinematicState<T> RaceKinematics(const RingState<T>& ring, double speed) {
  RaceKinematicState<T> r;
  r.pose = RacePose<T>::FromDisplacement(ring.position(0), ring.position(1), ring.position(2),
                                         ring.tilt(0), ring.tilt(1));
  r.velocity = ring.velocity;
  r.angular_velocity =
      T(speed) * r.pose.rotation.col(0) + Vec3<T>(T(0), ring.tilt_rate(0), ring.tilt_rate(1));
  return r;
}

// A fixed outer ring at the origin, spinning at `speed` [rad/s] about the bearing axis e_1.
template <typename T>
RaceKinematicState<T> OuterRaceKinematics(double speed) {
  RaceKinematicState<T> r;
  r.angular_velocity = Vec3<T>(T(speed), T(0), T(0));
  return r;
}

}  // namespace rebdyn
