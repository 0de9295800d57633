#include "src/dynamics/bearing_system.h"

#include <ceres/jet.h>

#include <array>
#include <cmath>
#include <exception>
#include <numbers>
#include <stdexcept>
#include <string>

#include "src/dynamics/bearing_system_terms.h"
#include "src/numerics/sundials_support.h"

namespace rebdyn {

namespace {

using bearing_system_internal::kBorderMax;

// A ball's start at azimuth ψ: position (x, r), orbit angle offset from ψ, orbital and radial
// rates, and spin in its orbital frame.
struct BallStart {
  double x, r, angle, rate, radial_rate;
  Vec3<double> w;
};

// The ball of `b` translated with every body by p: its centre to x + p_1 and the cylindrical
// (r', ψ') of r e_r(ψ) + p, with its velocity and spin vectors unchanged, seen in the orbital
// frame at ψ' (docs/physics.md §10.4, the free outer ring's start).
BallStart TranslatedBall(const BallStart& b, double psi, const Vec3<double>& p) {
  const Vec3<double> e_r(0.0, std::cos(psi), std::sin(psi));
  const Vec3<double> e_t(0.0, -std::sin(psi), std::cos(psi));
  const double cy = b.r * e_r(1) + p(1), cz = b.r * e_r(2) + p(2);
  const double moved = std::atan2(cz, cy);
  const Vec3<double> e_r2(0.0, std::cos(moved), std::sin(moved));
  const Vec3<double> e_t2(0.0, -std::sin(moved), std::cos(moved));
  const Vec3<double> v = b.r * b.rate * e_t;
  const Vec3<double> spin = b.w(0) * Vec3<double>::UnitX() + b.w(1) * e_r + b.w(2) * e_t;
  BallStart out;
  out.x = b.x + p(0);
  out.r = std::hypot(cy, cz);
  out.angle = std::remainder(moved - psi, 2.0 * std::numbers::pi);
  out.rate = v.dot(e_t2) / out.r;
  out.radial_rate = v.dot(e_r2);
  out.w = Vec3<double>(spin(0), spin.dot(e_r2), spin.dot(e_t2));
  return out;
}

}  // namespace

BearingSystem::BearingSystem(const BearingModel& model, FormulationKind kind,
                             const DynamicsOptions& options, const QuasiStaticSolution& start)
    : model_(model),
      layout_(kind, model.ball_count(),
              model.input().operating.inner_ring_motion == RingMotion::kPrescribed ? 0
              : model.input().operating.moment_given                               ? 5
                                                                                   : 3,
              model.input().operating.outer_ring_motion == OuterRingMotion::kFree ? 5 : 0),
      options_(options),
      reference_speed_(start.cage_speed) {
  const SolverSettings& s = model.input().solver;
  scales_.length = s.length_scale;
  scales_.force = s.load_scale;
  scales_.time = s.time_scale;
  scales_.velocity = s.length_scale / s.time_scale;
  for (int j = 0; j < model.ball_count(); ++j) azimuth_.push_back(model.BallAzimuth(j));
  if (layout_.free_outer_ring()) {
    // The housing support carries the applied loads and every body's weight.
    const BearingCase& in = model.input();
    const OperatingPoint op = Operating(0.0);
    Vec3<double> f(op.axial_load, 0.0, op.radial_load);
    if (options.gravity) {
      const double mass = in.inner_race.mass + in.cage_body.mass + in.outer_race.mass +
                          model.ball_count() * model.ball_mass();
      f += mass * Vec3<double>(in.operating.gravity[0], in.operating.gravity[1],
                               in.operating.gravity[2]);
    }
    const RingSupport& k = in.operating.outer_ring_support;
    outer_start_ = Vec3<double>(f(0) / k.axial_stiffness, f(1) / k.radial_stiffness,
                                f(2) / k.radial_stiffness);
  }
  prescribed_ring_.position = start.ring_displacement.head<3>();
  if (layout_.free_outer_ring()) prescribed_ring_.position += outer_start_;
  if (model.input().operating.moment_given) {
    prescribed_ring_.tilt = start.ring_displacement.tail<2>();
  } else {
    prescribed_ring_.tilt << model.input().operating.misalignment, 0.0;
  }
  // The quasi-static solution balances every force, as full dynamics and the complete dae
  // constraint do; the RAPIDREB equilibrium drops traction, so its balls carry the load elsewhere.
  const bool rapidreb = kind == FormulationKind::kConstrained ||
                        (kind == FormulationKind::kDae &&
                         options.dae_constraint == BallConstraint::kRapidreb);
  if (!layout_.free_ring() && rapidreb) BalancePrescribedRing(start);
  if (kind != FormulationKind::kConstrained) BuildJacobianPattern();
}

Vec3<double> BearingSystem::ForceOnInnerRing(double tau, const double* y,
                                             const BallPositions* positions) const {
  Vec3<double> f = Vec3<double>::Zero();
  for (int j = 0; j < layout_.balls(); ++j) {
    f += BallDiagnostics(j, tau, y, positions).force_on_inner;
  }
  if (model_.input().cage.guidance == CageGuidance::kInnerRace) {
    for (const auto& land : LandDiagnostics(tau, y)) f += land.force_on_race;
  }
  return f;
}

void BearingSystem::BalancePrescribedRing(const QuasiStaticSolution& start) {
  const OperatingPoint op = Operating(0.0);
  const Vec3<double> applied(op.axial_load, 0.0, op.radial_load);
  // The constrained layout evaluates every ball at its solved (x, r); the dae layout reads them
  // from its algebraic slots, which are filled from the same solve. The solves are warm-started
  // from each other, beginning at the quasi-static positions.
  Eigen::VectorXd y = InitialState(start);
  BallPositions z = QuasiStaticBallPositions(start);
  const BallPositions* given = layout_.kind() == FormulationKind::kConstrained ? &z : nullptr;
  auto residual = [&](const Vec3<double>& position) {
    prescribed_ring_.position = position;
    SolveBallPositions(0.0, y.data(), &z);
    StoreBallPositions(z, y.data());
    return Vec3<double>(applied + ForceOnInnerRing(0.0, y.data(), given));
  };
  Vec3<double> p = prescribed_ring_.position;
  const double tolerance = 1e-8 * std::max(applied.norm(), scales_.force);
  Vec3<double> r = residual(p);
  for (int it = 0; it < 20 && r.norm() > tolerance; ++it) {
    Eigen::Matrix3d jac;
    const double h = 1e-9;  // [m], ≈ 5e-5 of the contact approach
    for (int k = 0; k < 3; ++k) {
      Vec3<double> q = p;
      q(k) += h;
      jac.col(k) = (residual(q) - r) / h;
    }
    p -= jac.partialPivLu().solve(r);
    r = residual(p);
  }
  if (!(r.norm() <= tolerance) || !p.allFinite()) {
    throw SolverError(
        "prescribed inner ring: no position found where the constrained balls carry "
        "the applied load (|residual| = " +
        std::to_string(r.norm()) + " N)");
  }
  prescribed_ring_.position = p;
}

Eigen::VectorXd BearingSystem::InitialState(const QuasiStaticSolution& qs) const {
  const StateLayout& l = layout_;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(l.size());
  const Vec3<double>& p = outer_start_;
  const bool translated = l.free_outer_ring();
  for (int j = 0; j < l.balls(); ++j) {
    double* yb = y.data() + l.Ball(j);
    const QuasiStaticBall& b = qs.balls[j];
    BallStart start{b.axial_position, b.radial_position, 0.0, b.orbital_speed, 0.0,
                    b.angular_velocity};
    if (translated) start = TranslatedBall(start, azimuth_[j], p);
    const auto& [x, r, angle, rate, radial_rate, w] = start;
    yb[l.OrbitAngle()] = angle;
    yb[l.OrbitRate()] = (rate - reference_speed_) * scales_.time;
    for (int k = 0; k < 3; ++k) yb[l.Spin() + k] = w(k) * scales_.time;
    if (l.Axial() >= 0) {
      yb[l.Axial()] = x / scales_.length;
      yb[l.Radial()] = (r - model_.pitch_radius()) / scales_.length;
    }
    if (l.RadialRate() >= 0) yb[l.RadialRate()] = radial_rate / scales_.velocity;
  }
  double* yc = y.data() + l.Cage();
  yc[CageSlice::kQuaternion] = 1.0;  // identity orientation
  yc[CageSlice::kBodyRate] = qs.cage_speed * scales_.time;
  if (translated) {
    for (int k = 0; k < 3; ++k) yc[CageSlice::kPosition + k] = p(k) / scales_.length;
    double* yo = y.data() + l.OuterRing();
    for (int k = 0; k < 3; ++k) yo[RingSlice::kPosition + k] = p(k) / scales_.length;
  }
  if (!l.free_ring()) return y;
  double* yr = y.data() + l.Ring();
  for (int k = 0; k < 3; ++k) {
    const double d = qs.ring_displacement(k);
    yr[RingSlice::kPosition + k] = (translated ? d + p(k) : d) / scales_.length;
  }
  if (l.free_tilt()) {
    yr[RingSlice::kTilt] = qs.ring_displacement(3);
    yr[RingSlice::kTilt + 1] = qs.ring_displacement(4);
  }
  return y;
}

void BearingSystem::StoreBallPositions(const BallPositions& positions, double* y) const {
  const StateLayout& l = layout_;
  if (l.kind() != FormulationKind::kDae) return;
  for (int j = 0; j < l.balls(); ++j) {
    y[l.Ball(j) + l.Axial()] = positions[j](0) / scales_.length;
    y[l.Ball(j) + l.Radial()] = (positions[j](1) - model_.pitch_radius()) / scales_.length;
  }
}

BallPositions BearingSystem::QuasiStaticBallPositions(const QuasiStaticSolution& qs) const {
  BallPositions p(layout_.balls());
  for (int j = 0; j < layout_.balls(); ++j) {
    p[j] = Eigen::Vector2d(qs.balls[j].axial_position, qs.balls[j].radial_position);
  }
  return p;
}

void BearingSystem::SolveBallPositions(double tau, const double* y,
                                       BallPositions* positions) const {
  using Jet2 = ceres::Jet<double, 2>;
  const StateLayout& l = layout_;
  if (static_cast<int>(positions->size()) != l.balls()) {
    positions->assign(l.balls(), Eigen::Vector2d(0.0, model_.pitch_radius()));
  }
  const RaceKinematicState<Jet2> inner =
      RaceKinematics(CastRing<Jet2>(Ring(y + l.Ring())), Operating(tau).inner_speed);
  const double outer_speed = model_.input().operating.outer_speed;
  const RaceKinematicState<Jet2> outer =
      l.free_outer_ring() ? RaceKinematics(CastRing<Jet2>(OuterRing(y + l.OuterRing())), outer_speed)
                          : OuterRaceKinematics<Jet2>(outer_speed);
  const double m = model_.ball_mass();
  const double tolerance = 1e-10 * scales_.force;
  constexpr int kMaxIterations = 100;
  ForEachBall([&](int j) {
    const BallState<double> b = Ball(j, y + l.Ball(j), tau);
    const double c = std::cos(b.orbit_angle), s = std::sin(b.orbit_angle);
    // g(z) and ∂g/∂z at z = (x, r).
    auto equilibrium = [&](const Eigen::Vector2d& z, Eigen::Matrix2d* jac) {
      BallKinematicState<Jet2> k;
      const Jet2 x(z(0), 0), r(z(1), 1);
      const Vec3<Jet2> e_r(Jet2(0), Jet2(c), Jet2(s));
      k.position = Vec3<Jet2>(x, r * c, r * s);
      k.orbital_rate = Jet2(b.orbit_rate);
      k.velocity = k.orbital_rate * Vec3<Jet2>::UnitX().cross(k.position);
      const auto ci = EvaluateBallRace(model_.ball_race(), model_.inner_contact(), k, inner, false);
      const auto co = EvaluateBallRace(model_.ball_race(), model_.outer_contact(), k, outer, false);
      const Vec3<Jet2> normal = ci.normal_force + co.normal_force;
      const Eigen::Matrix<Jet2, 2, 1> g =
          BallEquilibriumResidual(m, normal, e_r, r, k.orbital_rate);
      *jac << g(0).v[0], g(0).v[1], g(1).v[0], g(1).v[1];
      return Eigen::Vector2d(g(0).a, g(1).a);
    };
    // Newton with a step limit and backtracking on |g| (a full step that does not reduce |g|
    // is halved, up to 10 times), warm-started from the caller's positions.
    Eigen::Vector2d z = (*positions)[j];
    Eigen::Matrix2d jac;
    Eigen::Vector2d g = equilibrium(z, &jac);
    bool converged = g.lpNorm<Eigen::Infinity>() < tolerance;
    for (int it = 0; it < kMaxIterations && !converged && z.allFinite(); ++it) {
      Eigen::Vector2d step = -jac.partialPivLu().solve(g);
      // At most 10 µm per iteration (half the seed's approach): Newton from a poor guess must
      // not jump through the contact; backtracking keeps it descending. A wild trial stage of
      // an explicit step may need hundreds of µm (e.g. 140 kN of centrifugal force).
      const double limit = 1e-5;
      if (step.norm() > limit) step *= limit / step.norm();
      Eigen::Matrix2d jac_trial;
      Eigen::Vector2d g_trial = equilibrium(z + step, &jac_trial);
      for (int halving = 0; halving < 10 && !(g_trial.norm() < g.norm()); ++halving) {
        step *= 0.5;
        g_trial = equilibrium(z + step, &jac_trial);
      }
      z += step;
      g = g_trial;
      jac = jac_trial;
      converged = g.lpNorm<Eigen::Infinity>() < tolerance || step.norm() < 1e-15;
    }
    if (!converged || !z.allFinite()) {
      throw SolverError("constrained formulation: equilibrium of ball " + std::to_string(j + 1) +
                        " did not converge in " + std::to_string(kMaxIterations) +
                        " Newton iterations at t = " + std::to_string(tau * scales_.time) +
                        " s (max |g| = " + std::to_string(g.lpNorm<Eigen::Infinity>()) + " N)");
    }
    (*positions)[j] = z;
  });
}

void BearingSystem::Rhs(double tau, const double* y, const BallPositions* positions,
                        double* ydot) const {
  const StateLayout& l = layout_;
  if (l.kind() == FormulationKind::kConstrained && !positions) {
    throw std::invalid_argument("BearingSystem::Rhs: the constrained layout needs ball positions");
  }
  std::fill(ydot, ydot + l.size(), 0.0);
  const double* y_border = y + l.Cage();
  // Each ball's contributions to the cage and ring rates go to its own slots, summed in ball
  // order afterwards: the result does not depend on the thread count.
  std::vector<double> border(static_cast<size_t>(l.balls()) * kBorderMax, 0.0);
  ForEachBall([&](int j) {
    const Eigen::Vector2d* position = positions ? &(*positions)[j] : nullptr;
    BallTerm(j, tau, y + l.Ball(j), y_border, position, ydot + l.Ball(j),
             border.data() + j * kBorderMax);
  });
  for (int j = 0; j < l.balls(); ++j) {
    const double* b = border.data() + j * kBorderMax;
    for (int k = 0; k < l.border_size(); ++k) ydot[l.Cage() + k] += b[k];
  }
  BodyTerms(tau, y_border, ydot + l.Cage());
}

void BearingSystem::BallAlgebraicBlock(int j, double tau, const double* y, Eigen::Vector2d* g,
                                       Eigen::Matrix2d* jac) const {
  using Jet2 = ceres::Jet<double, 2>;
  const StateLayout& l = layout_;
  if (l.kind() != FormulationKind::kDae) {
    throw std::invalid_argument("BearingSystem::BallAlgebraicBlock: dae layout only");
  }
  std::vector<Jet2> ball(y + l.Ball(j), y + l.Ball(j) + l.per_ball());
  ball[l.Axial()].v[0] = 1.0;
  ball[l.Radial()].v[1] = 1.0;
  const std::vector<Jet2> y_border(y + l.Cage(), y + l.size());
  std::vector<Jet2> rate_ball(l.per_ball()), border(kBorderMax);
  BallTerm(j, tau, ball.data(), y_border.data(), nullptr, rate_ball.data(), border.data());
  const Jet2& gx = rate_ball[l.Axial()];
  const Jet2& gr = rate_ball[l.Radial()];
  *g << gx.a, gr.a;
  *jac << gx.v[0], gx.v[1], gr.v[0], gr.v[1];
}

void BearingSystem::BuildJacobianPattern() {
  const StateLayout& l = layout_;
  const int nb = l.per_ball();
  const int border = l.border_size();
  std::vector<std::pair<int, int>> entries;
  for (int j = 0; j < l.balls(); ++j) {
    for (int r = 0; r < nb; ++r) {
      for (int c = 0; c < nb; ++c) entries.emplace_back(l.Ball(j) + r, l.Ball(j) + c);
      for (int c = 0; c < border; ++c) entries.emplace_back(l.Ball(j) + r, l.Cage() + c);
    }
    for (int r = 0; r < border; ++r) {
      for (int c = 0; c < nb; ++c) entries.emplace_back(l.Cage() + r, l.Ball(j) + c);
    }
  }
  for (int r = 0; r < border; ++r) {
    for (int c = 0; c < border; ++c) entries.emplace_back(l.Cage() + r, l.Cage() + c);
  }
  pattern_ = SparsePattern(l.size(), std::move(entries));
  ball_block_.assign(l.balls(), std::vector<long>(nb * (nb + border)));
  border_ball_.assign(l.balls(), std::vector<long>(border * nb));
  border_block_.resize(border * border);
  for (int j = 0; j < l.balls(); ++j) {
    for (int r = 0; r < nb; ++r) {
      for (int c = 0; c < nb; ++c) {
        ball_block_[j][r * (nb + border) + c] = pattern_.Offset(l.Ball(j) + r, l.Ball(j) + c);
      }
      for (int c = 0; c < border; ++c) {
        ball_block_[j][r * (nb + border) + nb + c] = pattern_.Offset(l.Ball(j) + r, l.Cage() + c);
      }
    }
    for (int r = 0; r < border; ++r) {
      for (int c = 0; c < nb; ++c) {
        border_ball_[j][r * nb + c] = pattern_.Offset(l.Cage() + r, l.Ball(j) + c);
      }
    }
  }
  for (int r = 0; r < border; ++r) {
    for (int c = 0; c < border; ++c) {
      border_block_[r * border + c] = pattern_.Offset(l.Cage() + r, l.Cage() + c);
    }
  }
}

// The Jet size is the number of local variables of a ball term, per_ball + border: 20 for the
// dae layout and 22 for the full one with fixed outer and prescribed inner rings; a free inner
// ring takes up to 32 (9 + 13 + 10), a free outer ring up to 42 (9 + 13 + 10 + 10).
// The Jacobians are instantiated in their own translation units (bearing_system_terms.h).
extern template void BearingSystem::JacobianWithJets<20>(double, const double*, double*) const;
extern template void BearingSystem::JacobianWithJets<22>(double, const double*, double*) const;
extern template void BearingSystem::JacobianWithJets<32>(double, const double*, double*) const;
extern template void BearingSystem::JacobianWithJets<42>(double, const double*, double*) const;

void BearingSystem::Jacobian(double tau, const double* y, double* values) const {
  if (pattern_.empty()) {
    throw std::logic_error("BearingSystem::Jacobian: the constrained layout has no Jacobian");
  }
  const int size = layout_.per_ball() + layout_.border_size();
  switch (size) {
    case 20:
      return JacobianWithJets<20>(tau, y, values);
    case 22:
      return JacobianWithJets<22>(tau, y, values);
    default:
      return size <= 32 ? JacobianWithJets<32>(tau, y, values)
                        : JacobianWithJets<42>(tau, y, values);
  }
}

BallDynamics<double> BearingSystem::BallDiagnostics(int j, double tau, const double* y,
                                                    const BallPositions* positions) const {
  const StateLayout& l = layout_;
  const BallState<double> ball =
      Ball(j, y + l.Ball(j), tau, positions ? &(*positions)[j] : nullptr);
  const RingState<double> ring = Ring(y + l.Ring());
  return EvaluateBall(model_, options_, ball, RaceKinematics(ring, Operating(tau).inner_speed),
                      OuterRace(y + l.OuterRing()), CageKinematics(Cage(y + l.Cage())),
                      azimuth_[j]);
}

BallCageInteraction<double> BearingSystem::PocketDiagnostics(
    int j, double tau, const double* y, const BallPositions* positions) const {
  if (!options_.cage_interactions) return {};
  const Eigen::Vector2d* position = positions ? &(*positions)[j] : nullptr;
  const BallState<double> ball = Ball(j, y + layout_.Ball(j), tau, position);
  return EvaluateBallCage(model_.ball_cage(), azimuth_[j], BallKinematics(ball),
                          CageKinematics(Cage(y + layout_.Cage())));
}

std::vector<CageLandInteraction<double>> BearingSystem::LandDiagnostics(double tau,
                                                                        const double* y) const {
  std::vector<CageLandInteraction<double>> out;
  if (!options_.cage_interactions) return out;
  const RingState<double> ring = Ring(y + layout_.Ring());
  const bool inner_guided = model_.input().cage.guidance == CageGuidance::kInnerRace;
  const RaceKinematicState<double> race =
      inner_guided ? RaceKinematics(ring, Operating(tau).inner_speed)
                   : OuterRace(y + layout_.OuterRing());
  const CageKinematicState<double> kin = CageKinematics(Cage(y + layout_.Cage()));
  for (const CageLandConstants& land : model_.lands()) {
    out.push_back(EvaluateCageLand(land, kin, race));
  }
  return out;
}

template BallState<double> BearingSystem::Ball(int, const double*, double,
                                               const Eigen::Vector2d*) const;
template CageState<double> BearingSystem::Cage(const double*) const;
template RingState<double> BearingSystem::Ring(const double*) const;
template RingState<double> BearingSystem::OuterRing(const double*) const;

}  // namespace rebdyn
