// Template members of BearingSystem (src/dynamics/bearing_system.h) shared by its translation
// units: the state accessors and the terms of the equations of motion in any scalar type, and the
// Jacobian's assembly from Jet blocks of one size. bearing_system.cc instantiates them for double
// and the small Jets; bearing_system_jacobian_20.cc (Jet<20>, <22>), _32.cc and _42.cc (a free
// inner or outer ring) the Jacobians, so that the four compile in parallel. Include only there.
#pragma once

#include <ceres/jet.h>

#include <array>
#include <cmath>
#include <exception>
#include <vector>

#include "src/dynamics/bearing_system.h"

namespace rebdyn {

namespace bearing_system_internal {

// Entries of the border (cage + inner ring + outer ring) of the largest layout.
constexpr int kBorderMax = CageSlice::kSize + 2 * RingSlice::kMaxSize;

}  // namespace bearing_system_internal

template <typename Body>
void BearingSystem::ForEachBall(const Body& body) const {
  const int z = layout_.balls();
  std::vector<std::exception_ptr> errors(z);
#pragma omp parallel for num_threads(options_.threads) schedule(static) if (options_.threads > 1)
  for (int j = 0; j < z; ++j) {
    try {
      body(j);
    } catch (...) {
      errors[j] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

template <typename T>
BallState<T> BearingSystem::Ball(int j, const T* y, double tau,
                                 const Eigen::Vector2d* position) const {
  const StateLayout& l = layout_;
  const double t = tau * scales_.time;
  BallState<T> b;
  b.orbit_angle = y[l.OrbitAngle()] + (azimuth_[j] + reference_speed_ * t);
  b.orbit_rate = y[l.OrbitRate()] / scales_.time + reference_speed_;
  for (int k = 0; k < 3; ++k) b.spin(k) = y[l.Spin() + k] / scales_.time;
  if (l.Axial() >= 0) {
    b.axial = y[l.Axial()] * scales_.length;
    b.radial = y[l.Radial()] * scales_.length + model_.pitch_radius();
  } else if (position) {  // constrained: from the equilibrium solve
    b.axial = T((*position)(0));
    b.radial = T((*position)(1));
  }
  if (l.AxialRate() >= 0) {
    b.axial_rate = y[l.AxialRate()] * scales_.velocity;
    b.radial_rate = y[l.RadialRate()] * scales_.velocity;
  }
  return b;
}

template <typename T>
CageState<T> BearingSystem::Cage(const T* y) const {
  using S = CageSlice;
  CageState<T> c;
  for (int k = 0; k < 3; ++k) {
    c.position(k) = y[S::kPosition + k] * scales_.length;
    c.velocity(k) = y[S::kVelocity + k] * scales_.velocity;
    c.body_rate(k) = y[S::kBodyRate + k] / scales_.time;
  }
  for (int k = 0; k < 4; ++k) c.quaternion(k) = y[S::kQuaternion + k];
  return c;
}

template <typename T>
RingState<T> BearingSystem::Ring(const T* y) const {
  using S = RingSlice;
  RingState<T> r;
  if (!layout_.free_ring()) {
    return CastRing<T>(prescribed_ring_);
  }
  for (int k = 0; k < 3; ++k) {
    r.position(k) = y[S::kPosition + k] * scales_.length;
    r.velocity(k) = y[S::kVelocity + k] * scales_.velocity;
  }
  if (layout_.free_tilt()) {
    r.tilt << y[S::kTilt], y[S::kTilt + 1];
    r.tilt_rate << y[S::kTiltRate] / scales_.time, y[S::kTiltRate + 1] / scales_.time;
  } else {
    r.tilt << T(model_.input().operating.misalignment), T(0);
  }
  return r;
}

template <typename T>
RingState<T> BearingSystem::OuterRing(const T* y) const {
  using S = RingSlice;
  RingState<T> r;
  if (!layout_.free_outer_ring()) return r;
  for (int k = 0; k < 3; ++k) {
    r.position(k) = y[S::kPosition + k] * scales_.length;
    r.velocity(k) = y[S::kVelocity + k] * scales_.velocity;
  }
  r.tilt << y[S::kTilt], y[S::kTilt + 1];
  r.tilt_rate << y[S::kTiltRate] / scales_.time, y[S::kTiltRate + 1] / scales_.time;
  return r;
}

template <typename T>
RaceKinematicState<T> BearingSystem::OuterRace(const T* y) const {
  const double speed = model_.input().operating.outer_speed;
  if (!layout_.free_outer_ring()) return OuterRaceKinematics<T>(speed);
  return RaceKinematics(OuterRing(y), speed);
}

template <typename T>
void BearingSystem::AddCageLoad(const Vec3<T>& force, const Vec3<T>& moment,
                                const Mat3<T>& rotation, T* rate_cage) const {
  const double ts = scales_.time;
  const RigidBodyInertia& cb = model_.input().cage_body;
  const Vec3<T> moment_body = rotation.transpose() * moment;
  for (int k = 0; k < 3; ++k) {
    rate_cage[CageSlice::kVelocity + k] += ts * force(k) / (scales_.velocity * cb.mass);
  }
  rate_cage[CageSlice::kBodyRate] += ts * ts * moment_body(0) / cb.axial_inertia;
  rate_cage[CageSlice::kBodyRate + 1] += ts * ts * moment_body(1) / cb.transverse_inertia;
  rate_cage[CageSlice::kBodyRate + 2] += ts * ts * moment_body(2) / cb.transverse_inertia;
}

template <typename T>
void BearingSystem::AddRingLoad(bool outer, const Vec3<T>& force, const Vec3<T>& moment,
                                T* rate_border) const {
  if (outer ? !layout_.free_outer_ring() : !layout_.free_ring()) return;
  const double ts = scales_.time;
  const RigidBodyInertia& ring = outer ? model_.input().outer_race : model_.input().inner_race;
  T* rate_ring = rate_border + (outer ? layout_.OuterRing() : layout_.Ring()) - layout_.Cage();
  for (int k = 0; k < 3; ++k) {
    rate_ring[RingSlice::kVelocity + k] += ts * force(k) / (scales_.velocity * ring.mass);
  }
  if (outer || layout_.free_tilt()) {
    rate_ring[RingSlice::kTiltRate] += ts * ts * moment(1) / ring.transverse_inertia;
    rate_ring[RingSlice::kTiltRate + 1] += ts * ts * moment(2) / ring.transverse_inertia;
  }
}

template <typename T>
void BearingSystem::AddRingRates(const RingState<T>& d, bool tilt, T* rate_ring) const {
  const double ts = scales_.time;
  for (int k = 0; k < 3; ++k) {
    rate_ring[RingSlice::kPosition + k] += ts * d.position(k) / scales_.length;
    rate_ring[RingSlice::kVelocity + k] += ts * d.velocity(k) / scales_.velocity;
  }
  if (tilt) {
    for (int k = 0; k < 2; ++k) {
      rate_ring[RingSlice::kTilt + k] += ts * d.tilt(k);
      rate_ring[RingSlice::kTiltRate + k] += ts * ts * d.tilt_rate(k);
    }
  }
}

template <typename T>
void BearingSystem::BallTerm(int j, double tau, const T* y_ball, const T* y_border,
                             const Eigen::Vector2d* position, T* rate_ball, T* rate_border) const {
  const StateLayout& l = layout_;
  const double ts = scales_.time;
  const BallState<T> ball = Ball(j, y_ball, tau, position);
  const RingState<T> ring = Ring(y_border + (l.Ring() - l.Cage()));
  const CageState<T> cage = Cage(y_border);
  const BallDynamics<T> d =
      EvaluateBall(model_, options_, ball, RaceKinematics(ring, Operating(tau).inner_speed),
                   OuterRace(y_border + (l.OuterRing() - l.Cage())), CageKinematics(cage),
                   azimuth_[j]);
  // Ball rows.
  rate_ball[l.OrbitAngle()] = ts * (d.derivative.orbit_angle - reference_speed_);
  rate_ball[l.OrbitRate()] = ts * ts * d.derivative.orbit_rate;
  for (int k = 0; k < 3; ++k) rate_ball[l.Spin() + k] = ts * ts * d.derivative.spin(k);
  if (l.kind() == FormulationKind::kDae) {  // algebraic rows hold g/F*
    const Eigen::Matrix<T, 2, 1>& g =
        options_.dae_constraint == BallConstraint::kComplete ? d.complete_balance : d.equilibrium;
    rate_ball[l.Axial()] = g(0) / scales_.force;
    rate_ball[l.Radial()] = g(1) / scales_.force;
  }
  if (l.AxialRate() >= 0) {
    rate_ball[l.Axial()] = ts * d.derivative.axial / scales_.length;
    rate_ball[l.Radial()] = ts * d.derivative.radial / scales_.length;
    rate_ball[l.AxialRate()] = ts * d.derivative.axial_rate / scales_.velocity;
    rate_ball[l.RadialRate()] = ts * d.derivative.radial_rate / scales_.velocity;
  }
  // What the ball exerts on the rings and on the cage.
  AddRingLoad(false, d.force_on_inner, d.moment_on_inner, rate_border);
  AddRingLoad(true, d.force_on_outer, d.moment_on_outer, rate_border);
  AddCageLoad(d.force_on_cage, d.moment_on_cage, cage.Rotation(), rate_border);
}

template <typename T>
void BearingSystem::BodyTerms(double tau, const T* y_border, T* rate_border) const {
  const StateLayout& l = layout_;
  const double ts = scales_.time;
  const T* y_outer = y_border + (l.OuterRing() - l.Cage());
  T* rate_cage = rate_border;
  const CageState<T> cage = Cage(y_border);
  const CageState<T> dc =
      CageDerivative<T>(model_, options_, cage, Vec3<T>(Vec3<T>::Zero()), Vec3<T>(Vec3<T>::Zero()));
  for (int k = 0; k < 3; ++k) {
    rate_cage[CageSlice::kPosition + k] += ts * dc.position(k) / scales_.length;
    rate_cage[CageSlice::kVelocity + k] += ts * dc.velocity(k) / scales_.velocity;
    rate_cage[CageSlice::kBodyRate + k] += ts * ts * dc.body_rate(k);
  }
  for (int k = 0; k < 4; ++k) rate_cage[CageSlice::kQuaternion + k] += ts * dc.quaternion(k);
  // The external force on the cage (the seed's "externally applied force vector acting on
  // cage"), applied at a point fixed in I: moment (p − r_c) × F about the cage centre.
  const auto& f_ext = model_.input().operating.cage_external_force;
  if (f_ext[0] != 0.0 || f_ext[1] != 0.0 || f_ext[2] != 0.0) {
    const auto& p = model_.input().operating.cage_force_position;
    const Vec3<T> force{T(f_ext[0]), T(f_ext[1]), T(f_ext[2])};
    const Vec3<T> arm = Vec3<T>(T(p[0]), T(p[1]), T(p[2])) - cage.position;
    AddCageLoad(force, Vec3<T>(arm.cross(force)), cage.Rotation(), rate_cage);
  }
  const RingState<T> ring = Ring(y_border + (l.Ring() - l.Cage()));
  const OperatingPoint op = Operating(tau);
  const BearingCase& in = model_.input();
  if (options_.cage_interactions && !model_.lands().empty()) {
    const bool inner_guided = in.cage.guidance == CageGuidance::kInnerRace;
    const RaceKinematicState<T> race =
        inner_guided ? RaceKinematics(ring, op.inner_speed) : OuterRace(y_outer);
    const CageKinematicState<T> kin = CageKinematics(cage);
    Vec3<T> force = Vec3<T>::Zero(), moment = Vec3<T>::Zero();
    Vec3<T> ring_force = Vec3<T>::Zero(), ring_moment = Vec3<T>::Zero();
    for (const CageLandConstants& land : model_.lands()) {
      const CageLandInteraction<T> r = EvaluateCageLand(land, kin, race);
      force += r.force_on_cage;
      moment += r.moment_on_cage;
      ring_force += r.force_on_race;
      ring_moment += r.moment_on_race;
    }
    AddCageLoad(force, moment, kin.rotation, rate_cage);
    AddRingLoad(!inner_guided, ring_force, ring_moment, rate_border);
  }
  if (l.free_ring()) {
    // The applied loads and the rotating (unbalance) load, turning with the inner ring:
    // ψ = ψ_0 + φ_i(t) (docs/physics.md §10.4, §10.7).
    const OperatingConditions& o = in.operating;
    Vec3<T> unbalance = Vec3<T>::Zero();
    if (o.unbalance_force > 0.0) {
      const double psi = o.unbalance_phase + op.inner_angle;
      unbalance = Vec3<T>(T(0.0), T(o.unbalance_force * std::cos(psi)),
                          T(o.unbalance_force * std::sin(psi)));
    }
    const RingState<T> dr = RingDerivative<T>(
        model_, options_, in.inner_race, op.inner_speed, ring,
        Vec3<T>(unbalance + Vec3<T>(T(op.axial_load), T(0), T(op.radial_load))),
        Vec3<T>(T(0), T(o.moment), T(0)), l.free_tilt());
    AddRingRates(dr, l.free_tilt(), rate_border + (l.Ring() - l.Cage()));
  }
  if (l.free_outer_ring()) {
    const RingState<T> outer = OuterRing(y_outer);
    Vec3<T> force, moment;
    OuterRingSupportLoad(in, outer, &force, &moment);
    const RingState<T> dr =
        RingDerivative<T>(model_, options_, in.outer_race, in.operating.outer_speed, outer, force,
                          moment, true);
    AddRingRates(dr, true, rate_border + (l.OuterRing() - l.Cage()));
  }
}

template <int N>
void BearingSystem::JacobianWithJets(double tau, const double* y, double* values) const {
  using Jet = ceres::Jet<double, N>;
  const StateLayout& l = layout_;
  const int nb = l.per_ball();
  const int border = l.border_size();
  std::fill(values, values + pattern_.nonzeros(), 0.0);
  // Local Jets: ball slots [0, nb), cage/ring slots [nb, nb + border) for ball terms;
  // cage/ring slots [0, border) for the body terms. Border slots beyond the cage: the ring's,
  // or sinks for a prescribed ring's reactions. Each ball's border × border block goes to its
  // own slots, summed in ball order afterwards (independent of the thread count).
  std::vector<double> border_blocks(static_cast<size_t>(l.balls()) * border * border, 0.0);
  ForEachBall([&](int j) {
    std::array<Jet, bearing_system_internal::kBorderMax> border_jet, rate_border;
    std::array<Jet, 9> ball_jet, rate_ball;
    for (int k = 0; k < nb; ++k) ball_jet[k] = Jet(y[l.Ball(j) + k], k);
    for (int k = 0; k < border; ++k) border_jet[k] = Jet(y[l.Cage() + k], nb + k);
    rate_ball.fill(Jet(0.0));
    rate_border.fill(Jet(0.0));
    BallTerm(j, tau, ball_jet.data(), border_jet.data(),
             static_cast<const Eigen::Vector2d*>(nullptr), rate_ball.data(), rate_border.data());
    const long* ball_row = ball_block_[j].data();
    for (int r = 0; r < nb; ++r) {
      for (int c = 0; c < nb + border; ++c) {
        values[ball_row[r * (nb + border) + c]] = rate_ball[r].v[c];
      }
    }
    const long* border_ball = border_ball_[j].data();
    double* block = border_blocks.data() + static_cast<size_t>(j) * border * border;
    for (int r = 0; r < border; ++r) {
      for (int c = 0; c < nb; ++c) values[border_ball[r * nb + c]] = rate_border[r].v[c];
      for (int c = 0; c < border; ++c) block[r * border + c] = rate_border[r].v[nb + c];
    }
  });
  for (int j = 0; j < l.balls(); ++j) {
    const double* block = border_blocks.data() + static_cast<size_t>(j) * border * border;
    for (int i = 0; i < border * border; ++i) values[border_block_[i]] += block[i];
  }
  std::array<Jet, bearing_system_internal::kBorderMax> border_jet, rate_border;
  for (int k = 0; k < border; ++k) border_jet[k] = Jet(y[l.Cage() + k], k);
  rate_border.fill(Jet(0.0));
  BodyTerms(tau, border_jet.data(), rate_border.data());
  for (int r = 0; r < border; ++r) {
    for (int c = 0; c < border; ++c) values[border_block_[r * border + c]] += rate_border[r].v[c];
  }
}

}  // namespace rebdyn
