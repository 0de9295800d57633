// Quasi-static (Jones–Harris) solution of a high-speed angular-contact ball bearing
// (Jones 1960; Harris 2001 ch. 25; docs/physics.md §12), solved with KINSOL (Newton + line search)
// and an exact Jacobian assembled from per-ball AutoDiff (ceres::Jet) blocks.
//
// Unknowns: the inner-ring displacement (δ_a, δ_y, δ_z; tilts β_y, β_z when a moment is given,
// otherwise β_y = misalignment, β_z = 0 and the moment is a reaction), and per ball j at pocket
// azimuth ψ_j its centre (x_j, r_j) in the azimuth plane. The contact geometry is the exact
// groove-centre geometry of the dynamics (interactions/ball_race.h), so the quasi-static and
// dynamic models share one contact law.
//
// Per ball (forces in the azimuth plane e_1 = e_x, e_2 = e_r):
//   Σ_k Q_k u_k + F_gyro/traction + m_b r_j θ̇_j² e_r = 0.
// Speed hypotheses:
//  * race control (outer or inner; Jones 1960): the ball rolls without slip at both contact
//    centres in the rolling direction and without spin or transverse slip on the controlling
//    race (a 4×4 linear system per ball gives ω_b and θ̇_j). The gyroscopic moment
//    M_g = J θ̇ (ω_b·e_r) is carried by friction at the controlling race:
//    F_g,k = −(λ_k M_g/D) e_θ × u_k, λ_control = 2 (docs/physics.md §12).
//  * traction (default): every ball orbits with the cage, θ̇_j = ω_c; unknowns per ball add
//    ω_b (3 components in A_j) and the cage pocket force Q_cj (on the ball along e_θ), with
//    the ball force balance along e_θ and its moment balance
//    M_traction + M_churning = J θ̇ e_1 × ω_b (steady motion in the orbital frame, §10.2);
//    one more unknown ω_c with the cage moment balance Σ_j (−r_j Q_cj) + T_lands + T_churn = 0.
//    Traction is integrated over each contact ellipse with spin (interactions/ball_race.h).
//    Spinning contacts work beyond the traction maximum, where the local stiffness is small or
//    negative, so Newton from the race-control start is not robust; the traction solution is
//    reached by pseudo-transient continuation (implicit Euler on the ball and cage spin-up with
//    growing pseudo-time steps, each solved by KINSOL), then solved exactly.
// The solution is continued from zero speed in steps under outer-race control, then, for the
// traction hypothesis, from the race-control kinematics.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "src/interactions/ball_race.h"
#include "src/lubrication/traction_parameters.h"
#include "src/model/bearing_model.h"
#include "src/numerics/newton_solver.h"

namespace rebdyn {

enum class SpeedHypothesis { kOuterRaceControl, kInnerRaceControl, kTraction };

struct QuasiStaticOptions {
  SpeedHypothesis speed_hypothesis{SpeedHypothesis::kTraction};
  int speed_steps{4};    // continuation steps from rest to the operating speed [-]
  bool ball_drag{true};  // ball drag and churning (traction hypothesis)
  bool cage_drag{true};  // land drag and cage churning (traction hypothesis)
  // Pseudo-transient continuation of the traction hypothesis: first pseudo-time step and the
  // step at which the steady problem takes over [s].
  double pseudo_time_step{1e-6};        // first step of the converged-steps path [s]
  double short_pseudo_time_step{1e-5};  // first step of the short-steps path [s]
  double pseudo_switch_residual{1e-6};  // scaled ‖F‖∞ below which plain Newton takes over [-]
  int pseudo_max_steps{400};
  // Newton iterations per pseudo-transient step (> 0: short steps from short_pseudo_time_step,
  // with the converged path as the fallback); 0, the default: each step solved to convergence.
  // Short steps take the engine case's start from 152 to 47 iterations but some of the test
  // cases to 3-4 times their converged-path cost (2026-12-21, issue 11), so they are an option.
  int pseudo_newton_iterations{0};
  int pseudo_max_failures{20};
  NewtonOptions newton;

  std::string IsValid() const;
};

struct QuasiStaticBall {
  double azimuth{};                                            // ψ_j [rad]
  double axial_position{};                                     // x_j [m]
  double radial_position{};                                    // r_j [m]
  double orbital_speed{};                                      // θ̇_j [rad/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // ω_b in (e_1, e_r, e_θ) [rad/s]
  BallRaceContact<double> inner;
  BallRaceContact<double> outer;
  double centrifugal_force{};  // m r θ̇² [N]
  double gyroscopic_moment{};  // J θ̇ (ω_b·e_r) [N m]
  double cage_force{};         // Q_c, pocket force on the ball along e_θ [N]
  double drag_force{};         // [N]
  double churning_moment{};    // |M_churn| [N m]
  double power_loss{};         // contacts + drag + churning [W]
};

struct QuasiStaticSolution {
  SpeedHypothesis speed_hypothesis{};
  // Inner ring relative to the outer ring: δ_a, δ_y, δ_z [m], β_y, β_z [rad].
  Eigen::Matrix<double, 5, 1> ring_displacement = Eigen::Matrix<double, 5, 1>::Zero();
  Eigen::Vector2d reaction_moment = Eigen::Vector2d::Zero();  // (M_y, M_z) holding the tilt [N m]
  double cage_speed{};  // ω_c [rad/s] (race control: mean orbital speed)
  std::vector<QuasiStaticBall> balls;
  double contact_power_loss{};  // Σ traction × slip [W]
  double drag_power_loss{};     // balls: drag + churning [W]
  double cage_power_loss{};     // lands + cage churning [W]
  double power_loss{};          // total [W]
  double torque{};              // power loss / |ω_i − ω_o| [N m]
  double load_slip{};           // Σ load × slip [N m/s]
  NewtonResult newton;          // last solve
  long total_iterations{};      // over all continuation steps
  int pseudo_steps{};           // pseudo-transient steps (traction hypothesis)
};

// Throws SolverError when Newton fails (message names the stage and KINSOL's flag).
QuasiStaticSolution SolveQuasiStatic(const BearingModel& model,
                                     const QuasiStaticOptions& options = {});

// The five inner-ring coordinates q = (δ_a, δ_y, δ_z, β_y, β_z) [m, m, m, rad, rad] of
// QuasiStaticSolution::ring_displacement, and the loads conjugate to them: the force (x, y, z)
// [N] and the moment (y, z) about the inner-ring centre [N m] of all balls on the inner ring.
using RingVector = Eigen::Matrix<double, 5, 1>;

// The exact Jacobian of the equilibrium at a solution, split into the ring coordinates q (all
// five, also when the case prescribes the tilt) and every other unknown b of the solution's
// speed hypothesis (per ball x_j, r_j; with traction also ω_b, Q_cj, and the cage speed), in
// the order of MakeQuasiStaticSystem's layout:
//   f(q, b) = ball loads on the inner ring (RingVector),  G(q, b) = 0 the ball (and cage) rows.
// The blocks are the solver's own AutoDiff blocks (QuasiStaticProblem::Jacobian).
struct EquilibriumJacobian {
  Eigen::Matrix<double, 5, 5> load_ring;  // ∂f/∂q
  Eigen::MatrixXd load_internal;          // ∂f/∂b [5 × n]
  Eigen::MatrixXd internal_ring;          // ∂G/∂q [n × 5]
  Eigen::MatrixXd internal_internal;      // ∂G/∂b [n × n]
};
EquilibriumJacobian QuasiStaticEquilibriumJacobian(const BearingModel& model,
                                                   const QuasiStaticOptions& options,
                                                   const QuasiStaticSolution& solution);

// The ball loads on the inner ring f (RingVector) with the ring held at `ring_displacement` and
// the balls (and cage) re-solved in equilibrium by KINSOL, starting from `solution` (same model,
// options and speed hypothesis). For finite-difference checks of the stiffness. Throws
// SolverError when Newton fails.
RingVector RingLoadAtDisplacement(const BearingModel& model, const QuasiStaticOptions& options,
                                  const QuasiStaticSolution& solution,
                                  const RingVector& ring_displacement);

// The nonlinear system F(x) = 0 of one stage (hypothesis, fraction of the operating speeds),
// for tests and diagnostics (Jacobian vs finite differences). *start receives the first guess
// the solver uses: the race-control solution continued to that speed (and, for the traction
// hypothesis, the race-control kinematics). `options` must outlive the returned system.
std::unique_ptr<NonlinearSystem> MakeQuasiStaticSystem(const BearingModel& model,
                                                       const QuasiStaticOptions& options,
                                                       SpeedHypothesis hypothesis,
                                                       double speed_fraction,
                                                       Eigen::VectorXd* start);

// Newton (KINSOL) from a solved equilibrium `start` (same hypothesis, ball count) on `model`,
// which may differ from start's in its lubricant or operating point: no continuation, so only
// for small changes (traction parameters, a neighbouring speed or load). Throws SolverError
// when Newton fails.
QuasiStaticSolution ResolveQuasiStatic(const BearingModel& model, const QuasiStaticOptions& options,
                                       const QuasiStaticSolution& start);

// dy/dp = −A⁻¹ B, the implicit-function theorem for A dy + B dp = 0 (A the Jacobian of the
// equilibrium in its unknowns y, B in the parameters p), by partial-pivot LU. Shared by the
// bearing stiffness (stiffness.h) and the traction-parameter sensitivity. Throws SolverError
// naming `what` when A is singular.
Eigen::MatrixXd ImplicitFunctionDerivative(const Eigen::MatrixXd& unknowns_jacobian,
                                           const Eigen::MatrixXd& parameter_jacobian,
                                           const std::string& what);

// Derivatives of a traction-hypothesis solution in the lubricant's traction parameters θ (the
// keys of law.parameters(), units of traction_parameters.h). The solve's equations F(x; θ) = 0
// (x: the ring coordinates the loads balance, per ball x_j, r_j, ω_b, Q_cj, and the cage speed)
// give, by the implicit-function theorem,
//   dx/dθ = −F_x⁻¹ F_θ,
// F_x the solver's own AutoDiff Jacobian and F_θ the traction integrals' exact derivative in θ
// (BallRaceConstants::parameter_law: Jets in θ through the kernel's quadrature,
// TractionParameterJacobian). An output g(x; θ) then has dg/dθ = g_x dx/dθ + g_θ, both from
// one Jet evaluation along (dx/dθ_i, e_i). Each gradient is a row of k entries,
// [output unit per parameter unit].
struct TractionSensitivity {
  std::vector<std::string> parameters;     // θ keys
  Eigen::MatrixXd unknowns;                // dx/dθ [n × k]
  Eigen::RowVectorXd cage_speed;           // dω_c/dθ [rad/s]
  Eigen::RowVectorXd power_loss;           // of QuasiStaticSolution::power_loss [W]
  Eigen::RowVectorXd torque;               // [N m]
  Eigen::RowVectorXd inner_contact_angle;  // of the mean over the balls [rad]
  Eigen::RowVectorXd outer_contact_angle;  // [rad]
  // Per ball [Z × k]: spin ω_s and roll ω_roll of each contact (BallRaceContact) [rad/s].
  Eigen::MatrixXd inner_spin, inner_roll, outer_spin, outer_roll;
};
// Throws std::invalid_argument unless the solution uses the traction hypothesis and 1..6
// parameters, SolverError when F_x is singular.
TractionSensitivity QuasiStaticTractionSensitivity(const BearingModel& model,
                                                   const QuasiStaticOptions& options,
                                                   const QuasiStaticSolution& solution,
                                                   const TractionParameterLaw& law);

}  // namespace rebdyn
