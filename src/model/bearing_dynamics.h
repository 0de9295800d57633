// Equations of motion of the bearing's bodies (docs/physics.md §10), shared by every formulation
// (full, constrained, dae). Physical states in SI, vectors in the inertial frame I unless named
// otherwise; templated on the scalar T so that the formulations assemble exact Jacobians from
// ceres::Jet blocks of these functions.
//
// Ball j (docs/physics.md §10.1–10.2), cylindrical position (x, r, θ) about the bearing axis and the
// absolute angular velocity ω = (ω_1, ω_2, ω_3) in its orbital frame A_j = (e_1, e_r, e_θ):
//   m ẍ = F_1,   m (r̈ − r θ̇²) = F_2,   m (r θ̈ + 2 ṙ θ̇) = F_3,
//   J ω̇_1 = G_1,   J ω̇_2 − J ω_3 θ̇ = G_2,   J ω̇_3 + J ω_2 θ̇ = G_3,
// F, G: race contacts (normal, damping, traction), cage pocket, drag, churning, gravity.
// Cage (§10.3): m_c a = ΣF + m_c g + F_ext; Euler's equations in the body frame,
//   I_x ω̇_x − (I_y − I_z) ω_y ω_z = M_x (and cyclic), with a unit quaternion q (body → I),
//   q̇ = ½ q ⊗ (0, ω) − k (|q|² − 1) q (Baumgarte term keeps |q| = 1; R is built from q/|q|).
// Inner ring (§10.4): m a = F_applied + ΣF + m g, spin prescribed (ω_i about its axis); tilt
// β = (β_y, β_z) for a free tilt: I_t β̈_y + I_p ω_i β̇_z = M_y, I_t β̈_z − I_p ω_i β̇_y = M_z
// (small tilts; I_p, I_t polar and transverse inertias). The outer ring (§10.4) is fixed, or free
// in 5 DOF on a housing support: m a = ΣF − K p − C ṗ + m g, and the tilt equations above at the
// outer-ring speed with the support's moment −k_t β − c_t β̇.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "src/interactions/ball_cage.h"
#include "src/interactions/ball_race.h"
#include "src/interactions/cage_land.h"
#include "src/interactions/drag.h"
#include "src/model/ball_balance.h"
#include "src/model/bearing_model.h"
#include "src/model/race_kinematics.h"

namespace rebdyn {

template <typename T>
struct BallState {
  T axial{};                       // x [m]
  T radial{};                      // r [m]
  T orbit_angle{};                 // θ [rad]
  T axial_rate{};                  // ẋ [m/s]
  T radial_rate{};                 // ṙ [m/s]
  T orbit_rate{};                  // θ̇ [rad/s]
  Vec3<T> spin = Vec3<T>::Zero();  // ω in (e_1, e_r, e_θ) [rad/s], absolute
};

template <typename T>
struct CageState {
  Vec3<T> position = Vec3<T>::Zero();                         // p_c [m]
  Vec3<T> velocity = Vec3<T>::Zero();                         // [m/s]
  Eigen::Matrix<T, 4, 1> quaternion{T(1), T(0), T(0), T(0)};  // (w, x, y, z), body → I [-]
  Vec3<T> body_rate = Vec3<T>::Zero();                        // ω in the cage body frame [rad/s]

  Mat3<T> Rotation() const;
};

// What the dae formulation's algebraic rows balance (docs/physics.md §11.1, §11.4).
enum class BallConstraint {
  kComplete,  // every force of the full model in x and r; only m ẍ and m r̈ are dropped
  kRapidreb,  // the seed's: normal contact forces and the centrifugal force
};

// Switches of the dynamic model (the energy test turns every dissipative term off).
struct DynamicsOptions {
  bool ball_drag{true};          // orbital drag and churning of the balls
  bool cage_interactions{true};  // ball/cage pockets and cage/land guidance
  bool gravity{true};
  double quaternion_stabilization{10.0};  // k of the Baumgarte term [1/s]
  // Threads over which the balls' terms (right-hand side, Jacobian blocks, constrained
  // equilibrium solves) are evaluated; the reductions into the cage and ring run in ball order
  // afterwards, so results do not depend on it [-].
  int threads{1};
  BallConstraint dae_constraint{BallConstraint::kComplete};
};

// What ball j exchanges with the rings and the cage, and its own derivatives.
template <typename T>
struct BallDynamics {
  BallState<T> derivative;                    // d/dt of every ball state
  Vec3<T> force_on_inner = Vec3<T>::Zero();   // [N]
  Vec3<T> moment_on_inner = Vec3<T>::Zero();  // about the inner-ring centre [N m]
  Vec3<T> force_on_outer = Vec3<T>::Zero();   // [N]
  Vec3<T> moment_on_outer = Vec3<T>::Zero();  // about the outer-ring centre [N m]
  Vec3<T> force_on_cage = Vec3<T>::Zero();    // [N]
  Vec3<T> moment_on_cage = Vec3<T>::Zero();   // about the cage centre [N m]
  Vec3<T> force = Vec3<T>::Zero();            // total on the ball, (e_1, e_r, e_θ) [N]
  Vec3<T> moment = Vec3<T>::Zero();           // total on the ball, (e_1, e_r, e_θ) [N m]
  BallRaceContact<T> inner;
  BallRaceContact<T> outer;
  BallCageInteraction<T> pocket;  // zero when cage interactions are off
  // Residual g of the ball's axial/radial RAPIDREB equilibrium (constrained formulation, dae
  // with BallConstraint::kRapidreb): (Σ N·e_1, Σ N·e_r + m r θ̇²) [N].
  Eigen::Matrix<T, 2, 1> equilibrium = Eigen::Matrix<T, 2, 1>::Zero();
  // The complete balance (dae with BallConstraint::kComplete): (F_1, F_2 + m r θ̇²) [N], F the
  // total force on the ball; zero where m ẍ = 0 and m (r̈ − r θ̇²) = F_2 with r̈ = 0.
  Eigen::Matrix<T, 2, 1> complete_balance = Eigen::Matrix<T, 2, 1>::Zero();
  T drag{};  // [N]
};

// Fills out->derivative from out->force and out->moment (orbital-frame components).
template <typename T>
void SetBallDerivative(double m, double inertia, const BallState<T>& ball, BallDynamics<T>* out) {
  BallState<T>& d = out->derivative;
  const Vec3<T>& f = out->force;
  const Vec3<T>& g = out->moment;
  const T w = ball.orbit_rate;
  d.axial = ball.axial_rate;
  d.radial = ball.radial_rate;
  d.orbit_angle = w;
  d.axial_rate = f(0) / m;
  d.radial_rate = f(1) / m + ball.radial * w * w;
  d.orbit_rate = (f(2) / m - 2.0 * ball.radial_rate * w) / ball.radial;
  d.spin(0) = g(0) / inertia;
  d.spin(1) = g(1) / inertia + ball.spin(2) * w;
  d.spin(2) = g(2) / inertia - ball.spin(1) * w;
}

// The ball's centre and velocities in I from its state (orbit frame e1, e_r, e_t).
template <typename T>
BallKinematicState<T> BallKinematics(const BallState<T>& ball) {
  using std::cos;
  using std::sin;
  const T c = cos(ball.orbit_angle);
  const T s = sin(ball.orbit_angle);
  const Vec3<T> e1 = Vec3<T>::UnitX();
  const Vec3<T> e_r(T(0), c, s);
  const Vec3<T> e_t(T(0), -s, c);
  BallKinematicState<T> k;
  k.position = ball.axial * e1 + ball.radial * e_r;
  k.velocity = ball.axial_rate * e1 + ball.radial_rate * e_r + ball.radial * ball.orbit_rate * e_t;
  k.angular_velocity = ball.spin(0) * e1 + ball.spin(1) * e_r + ball.spin(2) * e_t;
  k.orbital_rate = ball.orbit_rate;
  return k;
}

// Ball j's equations of motion: race contacts, its cage pocket (at cage azimuth
// pocket_azimuth, when cage interactions are on), drag, churning and gravity.
template <typename T>
BallDynamics<T> EvaluateBall(const BearingModel& model, const DynamicsOptions& options,
                             const BallState<T>& ball, const RaceKinematicState<T>& inner,
                             const RaceKinematicState<T>& outer, const CageKinematicState<T>& cage,
                             double pocket_azimuth) {
  using std::cos;
  using std::sin;
  const BearingCase& in = model.input();
  const double m = model.ball_mass();
  const double inertia = model.ball_inertia();
  const T c = cos(ball.orbit_angle);
  const T s = sin(ball.orbit_angle);
  const Vec3<T> e1 = Vec3<T>::UnitX();
  const Vec3<T> e_r(T(0), c, s);
  const Vec3<T> e_t(T(0), -s, c);
  const BallKinematicState<T> k = BallKinematics(ball);
  BallDynamics<T> out;
  out.inner = EvaluateBallRaceOnBallDirections(model.ball_race(), model.inner_contact(), k, inner);
  out.outer = EvaluateBallRaceOnBallDirections(model.ball_race(), model.outer_contact(), k, outer);
  Vec3<T> force = out.inner.force_on_ball + out.outer.force_on_ball;
  Vec3<T> moment = out.inner.moment_on_ball + out.outer.moment_on_ball;
  out.force_on_inner = out.inner.force_on_race;
  out.moment_on_inner = out.inner.moment_on_race;
  out.force_on_outer = out.outer.force_on_race;
  out.moment_on_outer = out.outer.moment_on_race;
  if (options.cage_interactions) {
    out.pocket = EvaluateBallCage(model.ball_cage(), pocket_azimuth, k, cage);
    force += out.pocket.force_on_ball;
    moment += out.pocket.moment_on_ball;
    out.force_on_cage = out.pocket.force_on_cage;
    out.moment_on_cage = out.pocket.moment_on_cage;
  }
  if (options.gravity) {
    const auto& g = in.operating.gravity;
    force += m * Vec3<T>(T(g[0]), T(g[1]), T(g[2]));
  }
  if (options.ball_drag) {
    const BallDragLoads<T> drag =
        BallDragAndChurning(model, T(ball.radial * ball.orbit_rate), k.angular_velocity, e_t);
    out.drag = drag.drag;
    force += drag.force;
    moment += drag.moment;
  }
  out.force = Vec3<T>(force.dot(e1), force.dot(e_r), force.dot(e_t));
  out.moment = Vec3<T>(moment.dot(e1), moment.dot(e_r), moment.dot(e_t));
  // RAPIDREB equilibrium constraint (docs/physics.md §11.1), for the constrained and dae
  // formulations.
  const Vec3<T> normal = out.inner.normal_force + out.outer.normal_force;
  out.equilibrium = BallEquilibriumResidual(m, normal, e_r, ball.radial, ball.orbit_rate);
  out.complete_balance << out.force(0),
      out.force(1) + m * ball.radial * ball.orbit_rate * ball.orbit_rate;
  SetBallDerivative(m, inertia, ball, &out);
  return out;
}

// The cage as the interaction kernels see it (angular velocity in I).
template <typename T>
CageKinematicState<T> CageKinematics(const CageState<T>& cage) {
  CageKinematicState<T> k;
  k.position = cage.position;
  k.rotation = cage.Rotation();
  k.velocity = cage.velocity;
  k.angular_velocity = k.rotation * cage.body_rate;
  return k;
}

template <typename T>
Mat3<T> CageState<T>::Rotation() const {
  const Eigen::Quaternion<T> q(quaternion(0), quaternion(1), quaternion(2), quaternion(3));
  return q.normalized().toRotationMatrix();
}

// Cage derivatives from the total force [N] and moment about its centre [N m], both in I.
template <typename T>
CageState<T> CageDerivative(const BearingModel& model, const DynamicsOptions& options,
                            const CageState<T>& cage, const Vec3<T>& force, const Vec3<T>& moment) {
  const RigidBodyInertia& b = model.input().cage_body;
  CageState<T> d;
  d.position = cage.velocity;
  Vec3<T> f = force;
  if (options.gravity) {
    const auto& g = model.input().operating.gravity;
    f += b.mass * Vec3<T>(T(g[0]), T(g[1]), T(g[2]));
  }
  d.velocity = f / b.mass;
  const Vec3<T> m_body = cage.Rotation().transpose() * moment;
  const Vec3<T>& w = cage.body_rate;
  const Vec3<T> inertia(T(b.axial_inertia), T(b.transverse_inertia), T(b.transverse_inertia));
  d.body_rate = Vec3<T>((m_body(0) + (inertia(1) - inertia(2)) * w(1) * w(2)) / inertia(0),
                        (m_body(1) + (inertia(2) - inertia(0)) * w(2) * w(0)) / inertia(1),
                        (m_body(2) + (inertia(0) - inertia(1)) * w(0) * w(1)) / inertia(2));
  // q̇ = ½ q ⊗ (0, ω) − k (|q|² − 1) q
  const auto& q = cage.quaternion;
  const T norm_error = q.squaredNorm() - 1.0;
  d.quaternion << -0.5 * (q(1) * w(0) + q(2) * w(1) + q(3) * w(2)),
      0.5 * (q(0) * w(0) + q(2) * w(2) - q(3) * w(1)),
      0.5 * (q(0) * w(1) + q(3) * w(0) - q(1) * w(2)),
      0.5 * (q(0) * w(2) + q(1) * w(1) - q(2) * w(0));
  d.quaternion -= options.quaternion_stabilization * norm_error * q;
  return d;
}

// A ring's derivatives (the inner ring, a free outer ring: docs/physics.md §10.4) from the
// force [N] and moment about its centre [N m] on it besides those the balls and the cage exert
// (which the formulations add to the rates themselves), spinning at `speed` [rad/s] about its
// axis; `free_tilt` selects the 5-DOF ring (else the tilt is held).
template <typename T>
RingState<T> RingDerivative(const BearingModel& model, const DynamicsOptions& options,
                            const RigidBodyInertia& b, double speed, const RingState<T>& ring,
                            const Vec3<T>& force, const Vec3<T>& moment, bool free_tilt) {
  RingState<T> d;
  d.position = ring.velocity;
  Vec3<T> f = force;
  if (options.gravity) {
    const auto& g = model.input().operating.gravity;
    f += b.mass * Vec3<T>(T(g[0]), T(g[1]), T(g[2]));
  }
  d.velocity = f / b.mass;
  if (free_tilt) {
    d.tilt = ring.tilt_rate;
    d.tilt_rate(0) = (moment(1) - b.axial_inertia * speed * ring.tilt_rate(1)) / b.transverse_inertia;
    d.tilt_rate(1) = (moment(2) + b.axial_inertia * speed * ring.tilt_rate(0)) / b.transverse_inertia;
  }
  return d;
}

// The housing support's force [N] and moment [N m] on a free outer ring (docs/physics.md §10.4):
// −K p − C ṗ and −k_t β − c_t β̇, c = 2 ζ √(k m) per DOF.
template <typename T>
void OuterRingSupportLoad(const BearingCase& in, const RingState<T>& ring, Vec3<T>* force,
                          Vec3<T>* moment) {
  const RingSupport& s = in.operating.outer_ring_support;
  const RigidBodyInertia& b = in.outer_race;
  const double ca = 2.0 * s.damping_ratio * std::sqrt(s.axial_stiffness * b.mass);
  const double cr = 2.0 * s.damping_ratio * std::sqrt(s.radial_stiffness * b.mass);
  const double ct = 2.0 * s.damping_ratio * std::sqrt(s.tilt_stiffness * b.transverse_inertia);
  *force = Vec3<T>(-s.axial_stiffness * ring.position(0) - ca * ring.velocity(0),
                   -s.radial_stiffness * ring.position(1) - cr * ring.velocity(1),
                   -s.radial_stiffness * ring.position(2) - cr * ring.velocity(2));
  *moment = Vec3<T>(T(0), -s.tilt_stiffness * ring.tilt(0) - ct * ring.tilt_rate(0),
                    -s.tilt_stiffness * ring.tilt(1) - ct * ring.tilt_rate(1));
}

}  // namespace rebdyn
