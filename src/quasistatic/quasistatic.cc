#include "src/quasistatic/quasistatic.h"

#include <ceres/jet.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "src/interactions/drag.h"
#include "src/lubrication/traction_parameters.h"
#include "src/model/ball_balance.h"
#include "src/model/race_kinematics.h"
#include "src/numerics/sundials_support.h"

namespace rebdyn {
namespace {

constexpr int kJetSize = 12;  // ≤ 6 ball unknowns + 5 ring unknowns + cage speed
using Jet = ceres::Jet<double, kJetSize>;

// Which unknowns exist, and where they sit in the flat vector:
// [ring (3 or 5) | ball 0 (2 or 6) | ... | ball Z−1 | cage speed (traction only)].
struct Layout {
  int ring{3};
  int per_ball{2};
  int balls{0};
  bool cage{false};
  int size() const { return ring + per_ball * balls + (cage ? 1 : 0); }
  int Ball(int j) const { return ring + per_ball * j; }
  int Cage() const { return ring + per_ball * balls; }
};

// Operating state of one solve (the continuation scales the speeds).
struct Stage {
  SpeedHypothesis hypothesis{SpeedHypothesis::kOuterRaceControl};
  double speed_fraction{1.0};
};

template <typename T>
struct BallTerms {
  Eigen::Matrix<T, 6, 1> residual = Eigen::Matrix<T, 6, 1>::Zero();
  Vec3<T> force_on_inner = Vec3<T>::Zero();   // [N]
  Vec3<T> moment_on_inner = Vec3<T>::Zero();  // about the inner-ring centre [N m]
  T cage_moment{};                            // axial moment on the cage from the pocket [N m]
  BallRaceContact<T> inner;
  BallRaceContact<T> outer;
  T orbital_speed{};
  Vec3<T> omega = Vec3<T>::Zero();  // absolute, in I
  T gyroscopic_moment{};
  T centrifugal{};
  T drag{};
  T churning{};
};

class QuasiStaticProblem : public NonlinearSystem {
 public:
  QuasiStaticProblem(const BearingModel& model, const QuasiStaticOptions& options, Layout layout)
      : model_(model), options_(options), layout_(layout), ball_race_(&model.ball_race()) {
    const OperatingConditions& op = model.input().operating;
    fixed_tilt_ = {op.moment_given ? 0.0 : op.misalignment, 0.0};
  }
  QuasiStaticProblem(const QuasiStaticProblem&) = delete;
  QuasiStaticProblem& operator=(const QuasiStaticProblem&) = delete;
  // Differentiation in the traction parameters θ of `law` (BallRaceConstants::parameter_law):
  // Jets evaluated by Equations then carry ∂/∂θ_i in slot i as well. Not for solving.
  void SetParameterLaw(const TractionParameterLaw* law) {
    parameter_constants_ = model_.ball_race();
    parameter_constants_->parameter_law = law;
    ball_race_ = &*parameter_constants_;
  }
  void SetStage(Stage stage) { stage_ = stage; }
  // Pseudo-transient continuation (Kelley & Keyes 1998): adds the implicit-Euler inertia terms
  // −J_b (ω − ω_prev)/Δτ to each ball's moment rows and −I_eff (ω_c − ω_c,prev)/Δτ to the cage
  // row, I_eff = I_cage + Z m_b r² (the cage carries its balls). Each pseudo-step is a damped,
  // well-conditioned Newton problem that follows the physical spin-up toward the steady state;
  // Δτ → ∞ recovers F(x) = 0. Off when previous == nullptr.
  void SetPseudoTransient(const Eigen::VectorXd* previous, double time_step) {
    previous_ = previous;
    pseudo_time_step_ = time_step;
  }
  const Stage& stage() const { return stage_; }
  int size() const override { return layout_.size(); }
  // Arrow pattern: each ball's rows couple it with the ring and cage unknowns; the ring and
  // cage rows couple everything.
  SparsePattern JacobianPattern() const override {
    const Layout& l = layout_;
    std::vector<int> border(l.ring);
    for (int i = 0; i < l.ring; ++i) border[i] = i;
    if (l.cage) border.push_back(l.Cage());
    std::vector<std::pair<int, int>> entries;
    for (int j = 0; j < l.balls; ++j) {
      for (int r = l.Ball(j); r < l.Ball(j) + l.per_ball; ++r) {
        for (int c = l.Ball(j); c < l.Ball(j) + l.per_ball; ++c) entries.emplace_back(r, c);
        for (const int b : border) {
          entries.emplace_back(r, b);
          entries.emplace_back(b, r);
        }
      }
    }
    for (const int r : border) {
      for (const int c : border) entries.emplace_back(r, c);
    }
    return SparsePattern(l.size(), std::move(entries));
  }

  template <typename T>
  BallTerms<T> Ball(int j, const T* ring, const T* ball, const T& cage_speed) const;

  void Residual(const Eigen::VectorXd& x, Eigen::VectorXd* f) const override;
  void Jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd* jac) const override;
  // F(x) = 0 without the pseudo-transient terms, for any scalar (Residual is its double form).
  template <typename T>
  void Equations(const Eigen::Matrix<T, Eigen::Dynamic, 1>& x,
                 Eigen::Matrix<T, Eigen::Dynamic, 1>* f) const;
  // Σ over the balls of their force (x, y, z) and moment (y, z) on the inner ring.
  RingVector BallLoadOnRing(const Eigen::VectorXd& x) const {
    const Eigen::Matrix<double, 5, 1> ring = Ring(x);
    const double cage_speed = layout_.cage ? x(layout_.Cage()) : 0.0;
    RingVector load = RingVector::Zero();
    for (int j = 0; j < layout_.balls; ++j) {
      const BallTerms<double> t =
          Ball<double>(j, ring.data(), x.data() + layout_.Ball(j), cage_speed);
      load.head<3>() += t.force_on_inner;
      load.tail<2>() += t.moment_on_inner.tail<2>();
    }
    return load;
  }
  const Layout& layout() const { return layout_; }
  template <typename T>
  Eigen::Matrix<T, 5, 1> Ring(const Eigen::Matrix<T, Eigen::Dynamic, 1>& x) const {
    Eigen::Matrix<T, 5, 1> r;
    r << x(0), x(1), x(2), layout_.ring == 5 ? x(3) : T(fixed_tilt_[0]),
        layout_.ring == 5 ? x(4) : T(fixed_tilt_[1]);
    return r;
  }
  // Power of the ball's drag and churning [W]: D |r θ̇| + |M_churn| |ω_b|.
  template <typename T>
  static T DragPower(const BallTerms<T>& t, const T& radial_position) {
    using std::abs;
    return t.drag * abs(radial_position * t.orbital_speed) + t.churning * t.omega.norm();
  }
  // Power of the land drag and cage churning [W]: T_land (ω_guide − ω_c) − M_churn ω_c.
  template <typename T>
  T CagePower(const T& cage_speed) const {
    T land(0.0), churn(0.0);
    CageDragMoments(cage_speed, &land, &churn);
    return land * (T(guide_speed()) - cage_speed) - churn * cage_speed;
  }
  double inner_speed() const {
    return stage_.speed_fraction * model_.input().operating.inner_speed;
  }
  double outer_speed() const {
    return stage_.speed_fraction * model_.input().operating.outer_speed;
  }

  // Speed of the race that guides the cage [rad/s] (0 for a ball-guided cage).
  double guide_speed() const {
    const CageGuidance g = model_.input().cage.guidance;
    return g == CageGuidance::kInnerRace   ? inner_speed()
           : g == CageGuidance::kOuterRace ? outer_speed()
                                           : 0.0;
  }
  // Land drag torque and churning moment on the cage about its axis [N m].
  template <typename T>
  void CageDragMoments(const T& cage_speed, T* land_torque, T* churning_moment) const;

 private:
  template <typename T>
  void CageTerms(const T& cage_speed, T* moment) const;

  const BearingModel& model_;
  const QuasiStaticOptions& options_;
  Layout layout_;
  const BallRaceConstants* ball_race_;                    // the model's, or parameter_constants_
  std::optional<BallRaceConstants> parameter_constants_;  // with a parameter law
  Stage stage_;
  std::array<double, 2> fixed_tilt_{};
  // Inertia of the pseudo-transient rows [kg m²]: ball, and cage with its balls.
  double BallInertia() const { return model_.ball_inertia(); }
  double CageInertia() const {
    const double r = model_.pitch_radius();
    return model_.input().cage_body.axial_inertia +
           model_.ball_count() * model_.ball_mass() * r * r;
  }
  const Eigen::VectorXd* previous_{nullptr};
  double pseudo_time_step_{0.0};  // Δτ [s]
};

// Race-control kinematics (Jones 1960): with the ball centre orbiting at θ̇, find ω_b and θ̇
// such that the controlling race c has no slip (rolling and transverse) and no spin at its
// contact centre, and the other race no rolling slip at its contact centre. Each condition
// t·(v_B(P) − v_R(P)) = 0 is linear: θ̇ t·(e_1 × b) + ω_b·((P − b) × t) = t·v_R(P).
template <typename T>
void RaceControlKinematics(const Vec3<T>& b, const BallRaceFrame<T>& control,
                           const RaceKinematicState<T>& control_race, const BallRaceFrame<T>& other,
                           const RaceKinematicState<T>& other_race, Vec3<T>* omega,
                           T* orbital_speed) {
  const Vec3<T> e1 = Vec3<T>::UnitX();
  const Vec3<T> orbit_velocity = e1.cross(b);
  Eigen::Matrix<T, 4, 4> a;
  Eigen::Matrix<T, 4, 1> rhs;
  auto slip_row = [&](int row, const Vec3<T>& p, const Vec3<T>& t,
                      const RaceKinematicState<T>& race) {
    const Vec3<T> lever = (p - b).cross(t);
    a(row, 0) = lever(0);
    a(row, 1) = lever(1);
    a(row, 2) = lever(2);
    a(row, 3) = t.dot(orbit_velocity);
    const Vec3<T> v_race = race.velocity + race.angular_velocity.cross(p - race.pose.position);
    rhs(row) = t.dot(v_race);
  };
  slip_row(0, control.contact_point, control.rolling, control_race);
  slip_row(1, control.contact_point, control.transverse, control_race);
  slip_row(2, other.contact_point, other.rolling, other_race);
  a(3, 0) = control.normal(0);
  a(3, 1) = control.normal(1);
  a(3, 2) = control.normal(2);
  a(3, 3) = T(0);
  rhs(3) = control.normal.dot(control_race.angular_velocity);
  const Eigen::Matrix<T, 4, 1> z = a.partialPivLu().solve(rhs);
  *omega = z.template head<3>();
  *orbital_speed = z(3);
}

template <typename T>
BallTerms<T> QuasiStaticProblem::Ball(int j, const T* ring, const T* ball,
                                      const T& cage_speed) const {
  const double d = model_.ball_diameter();
  const double m = model_.ball_mass();
  const double inertia = model_.ball_inertia();
  const double psi = model_.BallAzimuth(j);
  const Vec3<T> e1 = Vec3<T>::UnitX();
  const Vec3<T> e_r(T(0), T(std::cos(psi)), T(std::sin(psi)));
  const Vec3<T> e_t(T(0), T(-std::sin(psi)), T(std::cos(psi)));

  RingState<T> ring_state;
  ring_state.position << ring[0], ring[1], ring[2];
  ring_state.tilt << ring[3], ring[4];
  const RaceKinematicState<T> inner_race = RaceKinematics(ring_state, inner_speed());
  const RaceKinematicState<T> outer_race = OuterRaceKinematics<T>(outer_speed());

  BallKinematicState<T> state;
  state.position = ball[0] * e1 + ball[1] * e_r;
  const Vec3<T>& b = state.position;
  BallTerms<T> out;
  const BallRaceConstants& k = *ball_race_;
  if (stage_.hypothesis == SpeedHypothesis::kTraction) {
    state.orbital_rate = cage_speed;
    state.angular_velocity = ball[2] * e1 + ball[3] * e_r + ball[4] * e_t;
  } else {
    const auto fi = ComputeBallRaceFrame(d, model_.inner_contact(), b, inner_race.pose);
    const auto fo = ComputeBallRaceFrame(d, model_.outer_contact(), b, outer_race.pose);
    if (stage_.hypothesis == SpeedHypothesis::kOuterRaceControl) {
      RaceControlKinematics(b, fo, outer_race, fi, inner_race, &state.angular_velocity,
                            &state.orbital_rate);
    } else {
      RaceControlKinematics(b, fi, inner_race, fo, outer_race, &state.angular_velocity,
                            &state.orbital_rate);
    }
  }
  state.velocity = state.orbital_rate * e1.cross(b);
  const bool traction = stage_.hypothesis == SpeedHypothesis::kTraction;
  out.inner = EvaluateBallRace(k, model_.inner_contact(), state, inner_race, traction);
  out.outer = EvaluateBallRace(k, model_.outer_contact(), state, outer_race, traction);
  out.orbital_speed = state.orbital_rate;
  out.omega = state.angular_velocity;
  const T theta_dot = state.orbital_rate;
  out.centrifugal = m * ball[1] * theta_dot * theta_dot;
  // J dω/dt|_I = J θ̇ e_1 × ω in steady orbital motion: the moment the ball needs.
  const Vec3<T> gyro = inertia * theta_dot * e1.cross(state.angular_velocity);
  out.gyroscopic_moment = gyro.dot(e_t);

  Vec3<T> force = out.inner.force_on_ball + out.outer.force_on_ball + out.centrifugal * e_r;
  out.force_on_inner = out.inner.force_on_race;
  out.moment_on_inner = out.inner.moment_on_race;
  if (!traction) {
    const double lambda_inner = stage_.hypothesis == SpeedHypothesis::kInnerRaceControl ? 2.0 : 0.0;
    const double lambda[2] = {lambda_inner, 2.0 - lambda_inner};
    const BallRaceContact<T>* contacts[2] = {&out.inner, &out.outer};
    for (int c = 0; c < 2; ++c) {
      if (lambda[c] == 0.0) continue;
      const Vec3<T> friction =
          -(lambda[c] * out.gyroscopic_moment / d) * e_t.cross(contacts[c]->direction);
      force += friction;
      if (c == 0) {
        out.force_on_inner -= friction;
        out.moment_on_inner +=
            (contacts[c]->contact_point - inner_race.pose.position).cross(-friction);
      }
    }
    out.residual(0) = force.dot(e1);
    out.residual(1) = force.dot(e_r);
    return out;
  }
  // Traction hypothesis: drag, churning, the pocket force and the moment balance.
  Vec3<T> moment = out.inner.moment_on_ball + out.outer.moment_on_ball;
  if (options_.ball_drag) {
    const BallDragLoads<T> drag =
        BallDragAndChurning(model_, T(ball[1] * theta_dot), state.angular_velocity, e_t);
    out.drag = drag.drag;
    force += drag.force;
    out.churning = drag.moment.norm();
    moment += drag.moment;
  }
  force += ball[5] * e_t;
  const Vec3<T> imbalance = moment - gyro;
  out.residual << force.dot(e1), force.dot(e_r), force.dot(e_t), imbalance.dot(e1),
      imbalance.dot(e_r), imbalance.dot(e_t);
  out.cage_moment = -ball[1] * ball[5];  // pocket force −Q_c e_θ on the cage at radius r
  return out;
}

template <typename T>
void QuasiStaticProblem::CageTerms(const T& cage_speed, T* moment) const {
  if (!options_.cage_drag) return;
  T land(0.0), churn(0.0);
  CageDragMoments(cage_speed, &land, &churn);
  *moment += land + churn;
}

template <typename T>
void QuasiStaticProblem::CageDragMoments(const T& cage_speed, T* land_torque,
                                         T* churning_moment) const {
  const BearingCase& in = model_.input();
  for (const CageLand& land : in.cage.lands) {
    const double clearance = std::fabs(land.cage_radius - land.race_radius);
    *land_torque +=
        LandDragTorque(T(guide_speed()) - cage_speed, in.lubrication.cage_race.viscosity,
                       land.race_radius, land.width, clearance);
  }
  // Cage churning (docs/physics.md §9.3 [UNCERTAIN]): laminar Couette shear of the cage outer face
  // against the mixture across half the outer diameter clearance.
  if (in.cage.outer_diameter_clearance > 0.0) {
    const double r = 0.5 * in.cage.outer_diameter;
    *churning_moment -= 2.0 * std::numbers::pi * in.lubrication.drag.viscosity * r * r * r *
                        in.cage.width * cage_speed / (0.5 * in.cage.outer_diameter_clearance);
  }
}

template <typename T>
void QuasiStaticProblem::Equations(const Eigen::Matrix<T, Eigen::Dynamic, 1>& x,
                                   Eigen::Matrix<T, Eigen::Dynamic, 1>* f) const {
  const Layout& l = layout_;
  f->setZero(l.size());
  const Eigen::Matrix<T, 5, 1> ring = Ring(x);
  const T cage_speed = l.cage ? x(l.Cage()) : T(0.0);
  const OperatingConditions& op = model_.input().operating;
  Vec3<T> ring_force(T(op.axial_load), T(0.0), T(op.radial_load));
  Vec3<T> ring_moment(T(0.0), T(op.moment_given ? op.moment : 0.0), T(0.0));
  T cage_moment(0.0);
  for (int j = 0; j < l.balls; ++j) {
    const BallTerms<T> t = Ball<T>(j, ring.data(), x.data() + l.Ball(j), cage_speed);
    f->segment(l.Ball(j), l.per_ball) = t.residual.head(l.per_ball);
    ring_force += t.force_on_inner;
    ring_moment += t.moment_on_inner;
    cage_moment += t.cage_moment;
  }
  f->template head<3>() = ring_force;
  if (l.ring == 5) f->template segment<2>(3) = ring_moment.template tail<2>();
  if (l.cage) {
    CageTerms(cage_speed, &cage_moment);
    (*f)(l.Cage()) = cage_moment;
  }
}

void QuasiStaticProblem::Residual(const Eigen::VectorXd& x, Eigen::VectorXd* f) const {
  const Layout& l = layout_;
  Equations<double>(x, f);
  if (previous_ != nullptr && l.cage) {
    const double cb = BallInertia() / pseudo_time_step_;
    for (int j = 0; j < l.balls; ++j) {
      f->segment<3>(l.Ball(j) + 3) -=
          cb * (x.segment<3>(l.Ball(j) + 2) - previous_->segment<3>(l.Ball(j) + 2));
    }
    (*f)(l.Cage()) -= CageInertia() / pseudo_time_step_ * (x(l.Cage()) - (*previous_)(l.Cage()));
  }
}

void QuasiStaticProblem::Jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd* jac) const {
  const Layout& l = layout_;
  jac->setZero(l.size(), l.size());
  const Eigen::Matrix<double, 5, 1> ring_value = Ring(x);
  // Local derivative slots: ball unknowns 0..per_ball−1, ring 6..10, cage 11.
  constexpr int kRingSlot = 6;
  constexpr int kCageSlot = 11;
  Jet ring[5];
  for (int i = 0; i < 5; ++i) {
    ring[i] = Jet(ring_value(i));
    if (i < l.ring) ring[i].v[kRingSlot + i] = 1.0;
  }
  Jet cage(l.cage ? x(l.Cage()) : 0.0);
  if (l.cage) cage.v[kCageSlot] = 1.0;
  // Column of the global vector for each local slot (−1: not an unknown).
  auto column = [&](int j, int slot) {
    if (slot < l.per_ball) return l.Ball(j) + slot;
    if (slot >= kRingSlot && slot < kRingSlot + l.ring) return slot - kRingSlot;
    if (slot == kCageSlot && l.cage) return l.Cage();
    return -1;
  };
  auto add_row = [&](int row, int j, const Jet& value) {
    for (int s = 0; s < kJetSize; ++s) {
      const int c = column(j, s);
      if (c >= 0) (*jac)(row, c) += value.v[s];
    }
  };
  for (int j = 0; j < l.balls; ++j) {
    Jet ball[6];
    for (int i = 0; i < l.per_ball; ++i) ball[i] = Jet(x(l.Ball(j) + i), i);
    const BallTerms<Jet> t = Ball<Jet>(j, ring, ball, cage);
    for (int i = 0; i < l.per_ball; ++i) add_row(l.Ball(j) + i, j, t.residual(i));
    for (int i = 0; i < 3; ++i) add_row(i, j, t.force_on_inner(i));
    if (l.ring == 5) {
      add_row(3, j, t.moment_on_inner(1));
      add_row(4, j, t.moment_on_inner(2));
    }
    if (l.cage) add_row(l.Cage(), j, t.cage_moment);
  }
  if (l.cage) {
    Jet cage_moment(0.0);
    CageTerms(cage, &cage_moment);
    (*jac)(l.Cage(), l.Cage()) += cage_moment.v[kCageSlot];
  }
  if (previous_ != nullptr && l.cage) {
    const double cb = BallInertia() / pseudo_time_step_;
    for (int j = 0; j < l.balls; ++j) {
      for (int k = 0; k < 3; ++k) (*jac)(l.Ball(j) + 3 + k, l.Ball(j) + 2 + k) -= cb;
    }
    (*jac)(l.Cage(), l.Cage()) -= CageInertia() / pseudo_time_step_;
  }
}

// Loaded first guess for a given ring displacement: each ball on the line between its groove
// centres, the approach split as for equal loads, δ_o/δ_i = (K_i/K_o)^(2/3) (DESIGN.md §9:
// never start Newton from a just-touching, zero-stiffness state).
void PlaceBalls(const BearingModel& model, const Layout& l, const Eigen::Matrix<double, 5, 1>& ring,
                Eigen::VectorXd* x) {
  const auto pose = RacePose<double>::FromDisplacement(ring(0), ring(1), ring(2), ring(3), ring(4));
  const double d = model.ball_diameter();
  const double fi = model.inner_contact().curvature_factor - 0.5;
  const double fo = model.outer_contact().curvature_factor - 0.5;
  const double share_outer = 0.5;  // K_i ≈ 0.77 K_o for the seed: (K_i/K_o)^(2/3) ≈ 0.84 → ≈ 0.46
  for (int j = 0; j < l.balls; ++j) {
    const double psi = model.BallAzimuth(j);
    const Vec3<double> nominal(0.0, model.pitch_radius() * std::cos(psi),
                               model.pitch_radius() * std::sin(psi));
    const Vec3<double> ci = GrooveCentre(model.inner_contact().locus, pose, nominal);
    const Vec3<double> co = GrooveCentre(model.outer_contact().locus, RacePose<double>(), nominal);
    const double gap = (ci - co).norm() - (fi + fo) * d;  // total approach δ_i + δ_o
    const Vec3<double> dir = (ci - co).normalized();
    const Vec3<double> b = co + (fo * d + share_outer * gap) * dir;
    const Vec3<double> e_r(0.0, std::cos(psi), std::sin(psi));
    (*x)(l.Ball(j)) = b(0);
    (*x)(l.Ball(j) + 1) = b.dot(e_r);
  }
}

// Rigid-ring first guess of the axial displacement: equal ball loads Q = F_a/(Z sin α0) and
// δ_i + δ_o = (Q/K_i)^(2/3) + (Q/K_o)^(2/3) along the contact line.
double AxialGuess(const BearingModel& model) {
  const BearingGeometry& g = model.input().geometry;
  const double alpha = model.geometry().free_contact_angle;
  const double fa = std::fabs(model.input().operating.axial_load) +
                    0.5 * std::fabs(model.input().operating.radial_load);
  const double q = fa / (g.ball_count * std::max(std::sin(alpha), 0.2));
  double total = 0.0;
  for (const bool inner : {true, false}) {
    const double rho =
        model.pitch_radius() + (inner ? -0.5 : 0.5) * g.ball_diameter * std::cos(alpha);
    const auto radii =
        BallRaceEffectiveRadii(g.ball_diameter, inner ? g.inner_curvature : g.outer_curvature,
                               (inner ? 1.0 : -1.0) * rho / std::cos(alpha));
    const auto h = ComputeHertzConstants(radii, model.ball_race().effective_modulus,
                                         HertzMethod::kHamrockBrewe);
    total += std::pow(q / h.load_deflection_constant, 2.0 / 3.0);
  }
  return std::copysign(total / std::max(std::sin(alpha), 0.2), model.input().operating.axial_load);
}

const char* StageName(SpeedHypothesis h) {
  switch (h) {
    case SpeedHypothesis::kOuterRaceControl:
      return "outer-race control";
    case SpeedHypothesis::kInnerRaceControl:
      return "inner-race control";
    case SpeedHypothesis::kTraction:
      return "traction";
  }
  return "?";
}

// KINSOL's diagonal scalings: 1/typical size of each unknown (x) and residual (f).
void Scales(const QuasiStaticProblem& problem, const BearingModel& model, Eigen::VectorXd* x_scale,
            Eigen::VectorXd* f_scale) {
  const Layout& l = problem.layout();
  const double length = model.input().solver.length_scale;
  const double force = model.input().solver.load_scale;
  const double speed = std::max(1.0, std::fabs(model.input().operating.inner_speed));
  Eigen::VectorXd& xs = *x_scale;
  Eigen::VectorXd& fs = *f_scale;
  xs.resize(l.size());
  fs.resize(l.size());
  for (int i = 0; i < l.ring; ++i) xs(i) = 1.0 / (i < 3 ? 1e-2 * length : 1e-3);
  fs.head(l.ring).setConstant(1.0 / force);
  if (l.ring == 5) fs.segment<2>(3).setConstant(1.0 / (force * length));
  for (int j = 0; j < l.balls; ++j) {
    xs.segment<2>(l.Ball(j)).setConstant(1.0 / (1e-2 * length));
    fs.segment<2>(l.Ball(j)).setConstant(1.0 / force);
    if (l.per_ball == 6) {
      xs.segment<3>(l.Ball(j) + 2).setConstant(1.0 / (1e-2 * speed));
      xs(l.Ball(j) + 5) = 1.0 / (1e-3 * force);
      fs(l.Ball(j) + 2) = 1.0 / force;
      fs.segment<3>(l.Ball(j) + 3).setConstant(1.0 / (force * length));
    }
  }
  if (l.cage) {
    xs(l.Cage()) = 1.0 / (1e-2 * speed);
    fs(l.Cage()) = 1.0 / (force * length);
  }
}

Eigen::VectorXd ResidualScale(const QuasiStaticProblem& problem, const BearingModel& model) {
  Eigen::VectorXd xs, fs;
  Scales(problem, model, &xs, &fs);
  return fs;
}

std::string SolveFailure(Stage stage, const NewtonResult& r) {
  std::ostringstream msg;
  msg << "quasi-static solution failed (" << StageName(stage.hypothesis) << ", speed "
      << 100.0 * stage.speed_fraction << " % of operating): KINSol returned " << r.flag_name
      << " after " << r.iterations << " iterations, scaled residual " << r.residual_norm;
  if (!r.last_solver_message.empty()) msg << "; " << r.last_solver_message;
  if (!r.last_callback_error.empty()) msg << "; last model error: " << r.last_callback_error;
  return msg.str();
}

NewtonResult Solve(const QuasiStaticProblem& problem, const BearingModel& model,
                   const QuasiStaticOptions& options, Eigen::VectorXd* x, Stage stage) {
  Eigen::VectorXd xs, fs;
  Scales(problem, model, &xs, &fs);
  const NewtonResult r = SolveNonlinearSystem(problem, x, xs, fs, options.newton);
  if (!r.converged) throw SolverError(SolveFailure(stage, r));
  return r;
}

// One pseudo-transient step of `iterations` Newton iterations (Kelley & Keyes 1998 take one),
// or solved to convergence (iterations = 0). A short step counts as taken when KINSOL
// converged or ran out of iterations with its line search satisfied (KIN_MAXITER_REACHED).
// On failure *x is left where it was.
NewtonResult PseudoStep(const QuasiStaticProblem& problem, const BearingModel& model,
                        const QuasiStaticOptions& options, int iterations, Eigen::VectorXd* x) {
  Eigen::VectorXd xs, fs;
  Scales(problem, model, &xs, &fs);
  NewtonOptions newton = options.newton;
  if (iterations > 0) newton.max_iterations = iterations;
  const Eigen::VectorXd start = *x;
  NewtonResult r = SolveNonlinearSystem(problem, x, xs, fs, newton);
  if (iterations > 0 && r.iteration_limit) r.converged = x->allFinite();
  if (!r.converged) *x = start;
  return r;
}

// Pseudo-transient continuation of the traction problem from *x (Kelley & Keyes 1998): Δτ grows
// by switched evolution relaxation, Δτ_k+1 = Δτ_k ‖F_k−1‖/‖F_k‖ (between ×1.25 and ×4), the
// steady problem takes over once ‖F‖ is small. With `iterations` > 0 each pseudo-step takes that
// many Newton iterations, and the first step that fails returns false (the caller starts over
// with converged steps); with 0 each step is solved to convergence and a failed one is retried
// with Δτ/4, up to pseudo_max_failures times (then it throws). first_step: Δτ_0 [s].
bool PseudoTransient(QuasiStaticProblem& problem, const BearingModel& model,
                     const QuasiStaticOptions& options, int iterations, double first_step,
                     Eigen::VectorXd* x, QuasiStaticSolution* sol) {
  Eigen::VectorXd previous = *x;
  Eigen::VectorXd f;
  const Eigen::VectorXd f_scale = ResidualScale(problem, model);
  problem.Residual(*x, &f);
  double norm = f.cwiseProduct(f_scale).lpNorm<Eigen::Infinity>();
  double dt = first_step;
  int failures = 0;
  while (norm > options.pseudo_switch_residual && sol->pseudo_steps < options.pseudo_max_steps) {
    problem.SetPseudoTransient(&previous, dt);
    const NewtonResult step = PseudoStep(problem, model, options, iterations, x);
    sol->total_iterations += step.iterations;
    if (!step.converged) {
      if (iterations > 0 || ++failures > options.pseudo_max_failures) {
        problem.SetPseudoTransient(nullptr, 0.0);  // it points to `previous`
        if (iterations > 0) return false;
        throw SolverError(SolveFailure(problem.stage(), step));
      }
      dt *= 0.25;
      continue;
    }
    ++sol->pseudo_steps;
    previous = *x;
    problem.SetPseudoTransient(nullptr, 0.0);
    problem.Residual(*x, &f);
    const double new_norm = f.cwiseProduct(f_scale).lpNorm<Eigen::Infinity>();
    dt *= std::clamp(norm / new_norm, 1.25, 4.0);
    norm = new_norm;
  }
  problem.SetPseudoTransient(nullptr, 0.0);
  return true;
}

}  // namespace

std::string QuasiStaticOptions::IsValid() const {
  if (speed_steps < 1) return "speed_steps must be >= 1";
  if (pseudo_newton_iterations < 0) return "pseudo_newton_iterations must be >= 0";
  return newton.IsValid();
}

namespace {

// Continues the race-control solution from rest to `speed_fraction` and, for the traction
// hypothesis, builds its start from the race-control kinematics. Returns the problem of the
// requested stage with *x its first guess; *iterations accumulates Newton iterations.
std::unique_ptr<QuasiStaticProblem> PrepareStage(const BearingModel& model,
                                                 const QuasiStaticOptions& options,
                                                 SpeedHypothesis hypothesis, double speed_fraction,
                                                 Eigen::VectorXd* x, long* iterations,
                                                 NewtonResult* last) {
  const OperatingConditions& op = model.input().operating;
  Layout race_layout;
  race_layout.ring = op.moment_given ? 5 : 3;
  race_layout.balls = model.ball_count();
  QuasiStaticProblem race_problem(model, options, race_layout);
  Eigen::VectorXd xr = Eigen::VectorXd::Zero(race_layout.size());
  xr(0) = AxialGuess(model);
  PlaceBalls(model, race_layout, race_problem.Ring(xr), &xr);
  const SpeedHypothesis control = hypothesis == SpeedHypothesis::kInnerRaceControl
                                      ? SpeedHypothesis::kInnerRaceControl
                                      : SpeedHypothesis::kOuterRaceControl;
  const int steps = speed_fraction > 0.0 ? options.speed_steps : 0;
  const bool traction = hypothesis == SpeedHypothesis::kTraction && speed_fraction > 0.0;
  // Race-control continuation; the last step is solved by the caller unless traction follows.
  const int solved_steps = traction ? steps : steps - 1;
  for (int s = 0; s <= solved_steps; ++s) {
    const Stage stage{control, steps == 0 ? 0.0 : speed_fraction * s / steps};
    race_problem.SetStage(stage);
    *last = Solve(race_problem, model, options, &xr, stage);
    *iterations += last->iterations;
  }
  if (!traction) {
    auto problem = std::make_unique<QuasiStaticProblem>(model, options, race_layout);
    problem->SetStage({control, speed_fraction});
    *x = xr;
    return problem;
  }
  Layout layout = race_layout;
  layout.per_ball = 6;
  layout.cage = true;
  *x = Eigen::VectorXd::Zero(layout.size());
  x->head(layout.ring) = xr.head(layout.ring);
  double mean_orbit = 0.0;
  const Eigen::Matrix<double, 5, 1> ring = race_problem.Ring(xr);
  for (int j = 0; j < layout.balls; ++j) {
    const BallTerms<double> t =
        race_problem.Ball<double>(j, ring.data(), xr.data() + race_layout.Ball(j), 0.0);
    const double psi = model.BallAzimuth(j);
    const Vec3<double> e_r(0.0, std::cos(psi), std::sin(psi));
    const Vec3<double> e_t(0.0, -std::sin(psi), std::cos(psi));
    x->segment<2>(layout.Ball(j)) = xr.segment<2>(race_layout.Ball(j));
    x->segment<3>(layout.Ball(j) + 2) << t.omega(0), t.omega.dot(e_r), t.omega.dot(e_t);
    mean_orbit += t.orbital_speed / layout.balls;
  }
  (*x)(layout.Cage()) = mean_orbit;
  auto problem = std::make_unique<QuasiStaticProblem>(model, options, layout);
  problem->SetStage({SpeedHypothesis::kTraction, speed_fraction});
  return problem;
}

// The solution's physical quantities at the unknowns xt of `problem`.
void CollectSolution(const QuasiStaticProblem& problem, const BearingModel& model,
                     const QuasiStaticOptions& options, const Eigen::VectorXd& xt,
                     QuasiStaticSolution* solution) {
  QuasiStaticSolution& sol = *solution;
  const Layout& layout = problem.layout();
  const OperatingConditions& op = model.input().operating;
  sol.balls.clear();
  sol.contact_power_loss = sol.drag_power_loss = sol.cage_power_loss = sol.load_slip = 0.0;
  sol.speed_hypothesis = problem.stage().hypothesis;
  sol.ring_displacement = problem.Ring(xt);
  const double cage_speed = layout.cage ? xt(layout.Cage()) : 0.0;
  Vec3<double> ring_moment = Vec3<double>::Zero();
  double orbit_sum = 0.0;
  for (int j = 0; j < layout.balls; ++j) {
    const BallTerms<double> t = problem.Ball<double>(j, sol.ring_displacement.data(),
                                                     xt.data() + layout.Ball(j), cage_speed);
    const double psi = model.BallAzimuth(j);
    const Vec3<double> e_r(0.0, std::cos(psi), std::sin(psi));
    const Vec3<double> e_t(0.0, -std::sin(psi), std::cos(psi));
    QuasiStaticBall b;
    b.azimuth = psi;
    b.axial_position = xt(layout.Ball(j));
    b.radial_position = xt(layout.Ball(j) + 1);
    b.orbital_speed = t.orbital_speed;
    b.angular_velocity << t.omega(0), t.omega.dot(e_r), t.omega.dot(e_t);
    b.inner = t.inner;
    b.outer = t.outer;
    b.centrifugal_force = t.centrifugal;
    b.gyroscopic_moment = t.gyroscopic_moment;
    b.cage_force = layout.per_ball == 6 ? xt(layout.Ball(j) + 5) : 0.0;
    b.drag_force = t.drag;
    b.churning_moment = t.churning;
    const double drag_loss = QuasiStaticProblem::DragPower(t, b.radial_position);
    b.power_loss = t.inner.power_loss + t.outer.power_loss + drag_loss;
    sol.contact_power_loss += t.inner.power_loss + t.outer.power_loss;
    sol.drag_power_loss += drag_loss;
    sol.load_slip += t.inner.load_slip + t.outer.load_slip;
    ring_moment += t.moment_on_inner;
    orbit_sum += t.orbital_speed;
    sol.balls.push_back(b);
  }
  sol.cage_speed = layout.cage ? cage_speed : orbit_sum / layout.balls;
  if (layout.cage && options.cage_drag) sol.cage_power_loss = problem.CagePower(cage_speed);
  if (!op.moment_given) sol.reaction_moment = -ring_moment.tail<2>();
  sol.power_loss = sol.contact_power_loss + sol.drag_power_loss + sol.cage_power_loss;
  const double relative_speed = std::fabs(op.inner_speed - op.outer_speed);
  sol.torque = relative_speed > 0.0 ? sol.power_loss / relative_speed : 0.0;
}

}  // namespace

std::unique_ptr<NonlinearSystem> MakeQuasiStaticSystem(const BearingModel& model,
                                                       const QuasiStaticOptions& options,
                                                       SpeedHypothesis hypothesis,
                                                       double speed_fraction,
                                                       Eigen::VectorXd* start) {
  long iterations = 0;
  NewtonResult last;
  return PrepareStage(model, options, hypothesis, speed_fraction, start, &iterations, &last);
}

QuasiStaticSolution SolveQuasiStatic(const BearingModel& model, const QuasiStaticOptions& options) {
  if (const std::string p = options.IsValid(); !p.empty()) {
    throw std::invalid_argument("QuasiStaticOptions: " + p);
  }
  const OperatingConditions& op = model.input().operating;
  const bool spinning = op.inner_speed != 0.0 || op.outer_speed != 0.0;
  QuasiStaticSolution sol;
  Eigen::VectorXd xt;
  const std::unique_ptr<QuasiStaticProblem> problem_ptr =
      PrepareStage(model, options, options.speed_hypothesis, spinning ? 1.0 : 0.0, &xt,
                   &sol.total_iterations, &sol.newton);
  const QuasiStaticProblem& problem = *problem_ptr;
  if (problem.stage().hypothesis == SpeedHypothesis::kTraction) {
    // Pseudo-transient continuation from the race-control start, with short steps first; if
    // one of them, or the steady solve after them, fails: again from the start with every
    // pseudo-step solved to convergence (the slower path, robust where the short one is not).
    const Eigen::VectorXd race_start = xt;
    bool solved = false;
    if (options.pseudo_newton_iterations > 0 &&
        PseudoTransient(*problem_ptr, model, options, options.pseudo_newton_iterations,
                        options.short_pseudo_time_step, &xt, &sol)) {
      try {
        sol.newton = Solve(problem, model, options, &xt, problem.stage());
        sol.total_iterations += sol.newton.iterations;
        solved = true;
      } catch (const SolverError&) {
        // the steady solve after the short steps failed: start over below
      }
    }
    if (!solved) {
      xt = race_start;
      sol.pseudo_steps = 0;
      PseudoTransient(*problem_ptr, model, options, 0, options.pseudo_time_step, &xt, &sol);
      sol.newton = Solve(problem, model, options, &xt, problem.stage());
      sol.total_iterations += sol.newton.iterations;
    }
  } else {
    sol.newton = Solve(problem, model, options, &xt, problem.stage());
    sol.total_iterations += sol.newton.iterations;
  }

  CollectSolution(problem, model, options, xt, &sol);
  return sol;
}

namespace {

// The problem of a solved equilibrium with all five ring coordinates as unknowns (or, with
// all_ring = false, those the solve has: three, five when a moment is given), and in *x the
// solution's unknowns in its layout [ring | balls | cage].
std::unique_ptr<QuasiStaticProblem> SolvedProblem(const BearingModel& model,
                                                  const QuasiStaticOptions& options,
                                                  const QuasiStaticSolution& solution,
                                                  Eigen::VectorXd* x, bool all_ring = true) {
  if (static_cast<int>(solution.balls.size()) != model.ball_count()) {
    throw std::invalid_argument("quasi-static solution of " +
                                std::to_string(solution.balls.size()) + " balls for a model of " +
                                std::to_string(model.ball_count()));
  }
  const bool traction = solution.speed_hypothesis == SpeedHypothesis::kTraction;
  Layout l;
  l.ring = all_ring || model.input().operating.moment_given ? 5 : 3;
  l.per_ball = traction ? 6 : 2;
  l.balls = model.ball_count();
  l.cage = traction;
  auto problem = std::make_unique<QuasiStaticProblem>(model, options, l);
  problem->SetStage({solution.speed_hypothesis, 1.0});
  x->resize(l.size());
  x->head(l.ring) = solution.ring_displacement.head(l.ring);
  for (int j = 0; j < l.balls; ++j) {
    const QuasiStaticBall& b = solution.balls[j];
    (*x)(l.Ball(j)) = b.axial_position;
    (*x)(l.Ball(j) + 1) = b.radial_position;
    if (traction) {
      x->segment<3>(l.Ball(j) + 2) = b.angular_velocity;
      (*x)(l.Ball(j) + 5) = b.cage_force;
    }
  }
  if (traction) (*x)(l.Cage()) = solution.cage_speed;
  return problem;
}

// The ball (and cage) rows of a problem with the ring held fixed: unknowns b, F(b) = G(q, b).
class FixedRingSystem : public NonlinearSystem {
 public:
  FixedRingSystem(const QuasiStaticProblem& problem, const RingVector& ring)
      : problem_(problem), ring_(ring) {}
  int size() const override { return problem_.size() - 5; }
  Eigen::VectorXd Full(const Eigen::VectorXd& internal) const {
    Eigen::VectorXd x(problem_.size());
    x << ring_, internal;
    return x;
  }
  void Residual(const Eigen::VectorXd& b, Eigen::VectorXd* f) const override {
    Eigen::VectorXd full;
    problem_.Residual(Full(b), &full);
    *f = full.tail(size());
  }
  void Jacobian(const Eigen::VectorXd& b, Eigen::MatrixXd* jac) const override {
    Eigen::MatrixXd full;
    problem_.Jacobian(Full(b), &full);
    *jac = full.bottomRightCorner(size(), size());
  }

 private:
  const QuasiStaticProblem& problem_;
  RingVector ring_;
};

}  // namespace

EquilibriumJacobian QuasiStaticEquilibriumJacobian(const BearingModel& model,
                                                   const QuasiStaticOptions& options,
                                                   const QuasiStaticSolution& solution) {
  Eigen::VectorXd x;
  const std::unique_ptr<QuasiStaticProblem> problem = SolvedProblem(model, options, solution, &x);
  Eigen::MatrixXd jac;
  problem->Jacobian(x, &jac);
  const Eigen::Index n = x.size() - 5;
  EquilibriumJacobian out;
  out.load_ring = jac.topLeftCorner<5, 5>();
  out.load_internal = jac.topRightCorner(5, n);
  out.internal_ring = jac.bottomLeftCorner(n, 5);
  out.internal_internal = jac.bottomRightCorner(n, n);
  return out;
}

RingVector RingLoadAtDisplacement(const BearingModel& model, const QuasiStaticOptions& options,
                                  const QuasiStaticSolution& solution,
                                  const RingVector& ring_displacement) {
  Eigen::VectorXd x;
  const std::unique_ptr<QuasiStaticProblem> problem = SolvedProblem(model, options, solution, &x);
  const FixedRingSystem fixed(*problem, ring_displacement);
  Eigen::VectorXd xs, fs;
  Scales(*problem, model, &xs, &fs);
  Eigen::VectorXd b = x.tail(fixed.size());
  const NewtonResult r =
      SolveNonlinearSystem(fixed, &b, xs.tail(fixed.size()), fs.tail(fixed.size()), options.newton);
  if (!r.converged) {
    std::ostringstream msg;
    msg << "ball equilibrium at a prescribed inner-ring displacement failed ("
        << StageName(solution.speed_hypothesis) << "): KINSol returned " << r.flag_name << " after "
        << r.iterations << " iterations, scaled residual " << r.residual_norm;
    if (!r.last_callback_error.empty()) msg << "; last model error: " << r.last_callback_error;
    throw SolverError(msg.str());
  }
  return problem->BallLoadOnRing(fixed.Full(b));
}

Eigen::MatrixXd ImplicitFunctionDerivative(const Eigen::MatrixXd& unknowns_jacobian,
                                           const Eigen::MatrixXd& parameter_jacobian,
                                           const std::string& what) {
  // Partial pivoting (3-4 times faster than full pivoting at these sizes), singular when
  // LAPACK's reciprocal condition estimate is below 1e-14 (Eigen's rcond()).
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(unknowns_jacobian);
  const double rcond = lu.rcond();
  if (!(rcond > 1e-14)) {
    std::ostringstream msg;
    msg << what << ": the Jacobian of the equilibrium in its unknowns (" << lu.rows() << " x "
        << lu.cols() << ") is singular (reciprocal condition " << rcond
        << "); a ball is free of both races or the cage speed is undetermined";
    throw SolverError(msg.str());
  }
  return -lu.solve(parameter_jacobian);
}

QuasiStaticSolution ResolveQuasiStatic(const BearingModel& model, const QuasiStaticOptions& options,
                                       const QuasiStaticSolution& start) {
  Eigen::VectorXd x;
  const std::unique_ptr<QuasiStaticProblem> problem =
      SolvedProblem(model, options, start, &x, /*all_ring=*/false);
  QuasiStaticSolution sol;
  sol.newton = Solve(*problem, model, options, &x, problem->stage());
  sol.total_iterations = sol.newton.iterations;
  CollectSolution(*problem, model, options, x, &sol);
  return sol;
}

TractionSensitivity QuasiStaticTractionSensitivity(const BearingModel& model,
                                                   const QuasiStaticOptions& options,
                                                   const QuasiStaticSolution& solution,
                                                   const TractionParameterLaw& law) {
  using ParameterJet = ceres::Jet<double, kMaxTractionParameters>;
  using JetVector = Eigen::Matrix<ParameterJet, Eigen::Dynamic, 1>;
  if (solution.speed_hypothesis != SpeedHypothesis::kTraction) {
    throw std::invalid_argument(
        "traction-parameter sensitivity: the solution must use the traction hypothesis (race "
        "control does not depend on the traction law)");
  }
  const int k = static_cast<int>(law.parameters().size());
  if (k < 1 || k > kMaxTractionParameters) {
    throw std::invalid_argument("traction-parameter sensitivity: " + std::to_string(k) +
                                " parameters (allowed 1.." +
                                std::to_string(kMaxTractionParameters) + ")");
  }
  // F(x; θ) = 0 in the solve's own unknowns x (ring coordinates the loads balance, balls, cage).
  Eigen::VectorXd x;
  const std::unique_ptr<QuasiStaticProblem> problem =
      SolvedProblem(model, options, solution, &x, /*all_ring=*/false);
  Eigen::MatrixXd f_x;
  problem->Jacobian(x, &f_x);
  const std::unique_ptr<QuasiStaticProblem> by_parameter =
      SolvedProblem(model, options, solution, &x, /*all_ring=*/false);
  by_parameter->SetParameterLaw(&law);
  JetVector xj(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) xj(i) = ParameterJet(x(i));
  JetVector fj;
  by_parameter->Equations(xj, &fj);
  Eigen::MatrixXd f_theta(x.size(), k);
  for (Eigen::Index r = 0; r < x.size(); ++r) {
    for (int i = 0; i < k; ++i) f_theta(r, i) = fj(r).v[i];
  }
  TractionSensitivity out;
  out.parameters = law.parameters();
  out.unknowns = ImplicitFunctionDerivative(f_x, f_theta, "traction-parameter sensitivity");

  // The outputs along x + Σ_i (dx/dθ_i) ε_i with θ_i + ε_i: slot i is d/dθ_i in total.
  for (Eigen::Index r = 0; r < x.size(); ++r) {
    for (int i = 0; i < k; ++i) xj(r).v[i] = out.unknowns(r, i);
  }
  auto gradient = [k](const ParameterJet& v) {
    Eigen::RowVectorXd g(k);
    for (int i = 0; i < k; ++i) g(i) = v.v[i];
    return g;
  };
  const Layout& l = by_parameter->layout();
  const Eigen::Matrix<ParameterJet, 5, 1> ring = by_parameter->Ring(xj);
  const ParameterJet cage_speed = xj(l.Cage());
  const int balls = l.balls;
  out.inner_spin.resize(balls, k);
  out.inner_roll.resize(balls, k);
  out.outer_spin.resize(balls, k);
  out.outer_roll.resize(balls, k);
  ParameterJet power(0.0), inner_angle(0.0), outer_angle(0.0);
  for (int j = 0; j < balls; ++j) {
    const BallTerms<ParameterJet> t =
        by_parameter->Ball<ParameterJet>(j, ring.data(), xj.data() + l.Ball(j), cage_speed);
    power += t.inner.power_loss + t.outer.power_loss +
             QuasiStaticProblem::DragPower(t, xj(l.Ball(j) + 1));
    inner_angle += t.inner.contact_angle / static_cast<double>(balls);
    outer_angle += t.outer.contact_angle / static_cast<double>(balls);
    out.inner_spin.row(j) = gradient(t.inner.spin);
    out.inner_roll.row(j) = gradient(t.inner.roll);
    out.outer_spin.row(j) = gradient(t.outer.spin);
    out.outer_roll.row(j) = gradient(t.outer.roll);
  }
  if (options.cage_drag) power += by_parameter->CagePower(cage_speed);
  const OperatingConditions& op = model.input().operating;
  const double relative_speed = std::fabs(op.inner_speed - op.outer_speed);
  out.cage_speed = gradient(cage_speed);
  out.power_loss = gradient(power);
  out.torque = relative_speed > 0.0 ? Eigen::RowVectorXd(out.power_loss / relative_speed)
                                    : Eigen::RowVectorXd::Zero(k);
  out.inner_contact_angle = gradient(inner_angle);
  out.outer_contact_angle = gradient(outer_angle);
  return out;
}

}  // namespace rebdyn
