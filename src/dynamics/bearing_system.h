// The bearing as a first-order system in scaled variables (src/dynamics/state_layout.h): the
// map from the flat state y(τ) to the bodies' physical states, the terms of the equations of
// motion (src/model/bearing_dynamics.h) with their couplings, and their exact Jacobian assembled
// from per-term ceres::Jet blocks straight into a fixed CSC pattern. Stateless: every method is
// const and depends only on its arguments, so one system serves any number of threads and
// formulations (MuJoCo's mjModel; the constrained formulation's Newton warm start lives in that
// formulation's own workspace, never here).
//
// Terms and the variables each depends on (the source of the Jacobian's sparsity):
//   ball j   : ball j, rings, cage            → rows of ball j, ring accelerations, cage rates
//   lands    : cage, guiding ring             → cage and ring rows
//   cage body: cage (Euler, quaternion kinematics, gravity)
//   ring body: ring (kinematics, applied load, gravity, tilt gyroscopics; for a free outer ring
//              the housing support)
// The cage and the rings form the border [cage | inner ring | outer ring] of the state.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "src/dynamics/state_layout.h"
#include "src/model/bearing_dynamics.h"
#include "src/numerics/sparse_pattern.h"
#include "src/quasistatic/quasistatic.h"

namespace rebdyn {

// Every ball's (x, r) [m]: the positions the constrained formulation solves for (its layout has
// no slots for them).
using BallPositions = std::vector<Eigen::Vector2d>;

class BearingSystem {
 public:
  // start: the quasi-static solution the run starts from. Its cage speed is ω_ref [rad/s] of the
  // rotating reference. A prescribed inner ring (operating.inner_ring_motion) is held where it
  // carries the applied load at the start: the quasi-static displacement for full dynamics; for
  // the constrained and dae formulations the displacement at which the balls' traction-free
  // equilibrium carries it (BalancePrescribedRing). A free ring has 3 DOF, 5 when a moment is
  // given (else its tilt is held at the misalignment). A free outer ring (5 DOF on its housing
  // support) starts where the support carries the applied loads and the weights, with every
  // other body translated with it (outer_ring_start()).
  BearingSystem(const BearingModel& model, FormulationKind kind, const DynamicsOptions& options,
                const QuasiStaticSolution& start);

  const BearingModel& model() const { return model_; }
  const StateLayout& layout() const { return layout_; }
  const Scales& scales() const { return scales_; }
  const DynamicsOptions& options() const { return options_; }
  double reference_orbit_speed() const { return reference_speed_; }
  // The operating point (inner-ring speed, its angle and acceleration, loads) at scaled time τ:
  // the case's schedule, or its constant values (docs/physics.md §10.7).
  OperatingPoint Operating(double tau) const {
    return model_.input().operating.At(tau * scales_.time);
  }

  // Scaled initial state from a quasi-static solution: balls where the solution puts them,
  // orbiting with the cage at ω_c, the cage centred and spinning at ω_c, the ring displaced.
  Eigen::VectorXd InitialState(const QuasiStaticSolution& qs) const;

  // Physical states at scaled time τ; `position` gives the ball's (x, r) [m] for the constrained
  // layout (which has no slots for them), else they are read from the slice.
  template <typename T>
  BallState<T> Ball(int j, const T* y_ball, double tau,
                    const Eigen::Vector2d* position = nullptr) const;
  template <typename T>
  CageState<T> Cage(const T* y_cage) const;
  template <typename T>
  RingState<T> Ring(const T* y_ring) const;
  // The outer ring's state (zero when it is fixed) and its race as the contact kernels see it.
  template <typename T>
  RingState<T> OuterRing(const T* y_outer) const;
  template <typename T>
  RaceKinematicState<T> OuterRace(const T* y_outer) const;
  // Where a free outer ring starts: K⁻¹ (applied loads + weights) [m] (zero when it is fixed).
  const Vec3<double>& outer_ring_start() const { return outer_start_; }

  // dy/dτ: every slice of the full formulation; the differential slices and the algebraic
  // residuals g/F* (in the x, r slots) of the dae formulation; the differential slices of the
  // constrained formulation at the given ball positions (required for that layout only).
  void Rhs(double tau, const double* y, const BallPositions* positions, double* ydot) const;

  // RAPIDREB: every ball's (x, r) [m] from a 2×2 Newton solve of its equilibrium g = 0
  // (BallEquilibriumResidual), starting from *positions (the caller's warm start), which receives
  // the solution. Throws SolverError if a ball's Newton iteration does not converge (an
  // integrator then retries with a smaller step).
  void SolveBallPositions(double tau, const double* y, BallPositions* positions) const;
  // The balls' (x, r) in a quasi-static solution (the warm start of the first solve).
  BallPositions QuasiStaticBallPositions(const QuasiStaticSolution& qs) const;
  // dae layout: writes `positions` into the balls' algebraic (x, r) slots of y (scaled); other
  // layouts: nothing.
  void StoreBallPositions(const BallPositions& positions, double* y) const;

  // dae layout: ball j's algebraic residual g/F* (its x and r rows of Rhs) and ∂g/∂(x, r) with
  // respect to its own scaled (x, r) slots, every other entry of y held: the 2×2 block that a
  // ball's equilibrium solve needs, at the cost of one ball term in Jet<2>.
  void BallAlgebraicBlock(int j, double tau, const double* y, Eigen::Vector2d* g,
                          Eigen::Matrix2d* jac) const;

  // Pattern of dF/dy (full and dae layouts; empty for the constrained one): every entry that can
  // ever be nonzero, built once with the offset map of the Jacobian blocks.
  const SparsePattern& jacobian_pattern() const { return pattern_; }
  // dF/dy at (τ, y), exact (AD blocks), written into `values` laid out as jacobian_pattern().
  void Jacobian(double tau, const double* y, double* values) const;

  // The prescribed inner ring's position [m] (its displacement from the concentric position).
  const Vec3<double>& prescribed_ring_position() const { return prescribed_ring_.position; }
  // Sum of the ball and land contact forces on the inner ring [N] at a state.
  Vec3<double> ForceOnInnerRing(double tau, const double* y,
                                const BallPositions* positions = nullptr) const;

  // Per-ball diagnostics at a state (contacts, forces) for outputs.
  BallDynamics<double> BallDiagnostics(int j, double tau, const double* y,
                                       const BallPositions* positions = nullptr) const;
  // Ball j's pocket interaction alone at a state (no race contacts: a fraction of
  // BallDiagnostics' cost), for the peaks between outputs; empty without cage interactions.
  BallCageInteraction<double> PocketDiagnostics(int j, double tau, const double* y,
                                                const BallPositions* positions = nullptr) const;
  // Cage/land interactions at a state (empty without lands or cage interactions).
  std::vector<CageLandInteraction<double>> LandDiagnostics(double tau, const double* y) const;

 private:
  // y_border, rate_border: the border slices [cage | inner ring | outer ring] of y and of its rates.
  template <typename T>
  void BallTerm(int j, double tau, const T* y_ball, const T* y_border,
                const Eigen::Vector2d* position, T* rate_ball, T* rate_border) const;
  template <typename T>
  void BodyTerms(double tau, const T* y_border, T* rate_border) const;
  // Adds a force and a moment about the body's centre (both in I) to the cage's rates, or to the
  // inner (outer) ring's rates within the border (nothing for a ring without DOF).
  template <typename T>
  void AddCageLoad(const Vec3<T>& force, const Vec3<T>& moment, const Mat3<T>& rotation,
                   T* rate_cage) const;
  template <typename T>
  void AddRingLoad(bool outer, const Vec3<T>& force, const Vec3<T>& moment, T* rate_border) const;
  // Adds a ring's derivatives (RingDerivative, physical) to its scaled rates.
  template <typename T>
  void AddRingRates(const RingState<T>& derivative, bool tilt, T* rate_ring) const;
  template <int N>
  void JacobianWithJets(double tau, const double* y, double* values) const;
  // body(j) for every ball on options().threads threads; an exception (the lowest ball's) is
  // rethrown after the loop.
  template <typename Body>
  void ForEachBall(const Body& body) const;
  void BuildJacobianPattern();
  // Moves the prescribed ring until the contact forces balance the applied load with the balls
  // in their constrained equilibrium (3×3 Newton, finite-difference Jacobian).
  void BalancePrescribedRing(const QuasiStaticSolution& start);

  const BearingModel& model_;
  StateLayout layout_;
  DynamicsOptions options_;
  Scales scales_;
  double reference_speed_;
  std::vector<double> azimuth_;        // ψ_j [rad]
  RingState<double> prescribed_ring_;  // the inner ring's state when it has no DOF
  Vec3<double> outer_start_ = Vec3<double>::Zero();
  SparsePattern pattern_;
  // Offsets into the pattern's value array of the Jacobian blocks:
  //   ball_block_[j][r (nb + border) + c]: rows of ball j, columns ball j then border;
  //   border_ball_[j][r nb + c]: border rows, columns of ball j;
  //   border_block_[r border + c]: border rows and columns.
  std::vector<std::vector<long>> ball_block_;
  std::vector<std::vector<long>> border_ball_;
  std::vector<long> border_block_;
};

}  // namespace rebdyn
