// The uncertainty of the quasi-static solution from the covariance of the lubricant's fitted
// traction parameters (Lubricant::traction_covariance, written by `rebdyn calibrate` and
// `rebdyn calibrate-bearing`), linearised with the exact sensitivity of
// QuasiStaticTractionSensitivity (implicit-function theorem, quasistatic.h):
//   Var g = ∇g C ∇gᵀ,  ∇g = dg/dθ [output unit per parameter unit],  σ_g = √Var g,
// and the share of parameter i in Var g, s_i = ∇g_i (C ∇gᵀ)_i / Var g (Σ s_i = 1; with
// correlated parameters a share can be negative or above 1: the parameters partly cancel).
// Outputs: cage speed [rpm], cage skid 1 − ω_c/ω_e (ω_e the epicyclic rate of outer-race
// control at the mean contact angles, analysis/spectrum.h, as `rebdyn run` reports it) [-],
// power loss [W], torque [N m], and per ball the spin and roll of each contact [rad/s] and
// their ratio spin/|roll| [-]. Valid while the outputs are close to linear over ±σ of θ
// (tests/quasistatic/traction_uncertainty_test.cc checks it against sampling).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "src/model/bearing_case.h"
#include "src/quasistatic/quasistatic.h"

namespace rebdyn {

struct UncertainQuantity {
  std::string key;    // JSON key, e.g. "cage_speed_rpm"
  std::string label;  // e.g. "cage speed"
  std::string unit;   // e.g. "rpm"
  double value{};     // [unit]
  double standard_deviation{};            // σ [unit]
  Eigen::RowVectorXd gradient;            // dg/dθ [unit per parameter unit]
  std::vector<double> variance_share;     // s_i [-], one per parameter
};

struct BallUncertainty {
  UncertainQuantity inner_spin, inner_roll, inner_spin_to_roll;
  UncertainQuantity outer_spin, outer_roll, outer_spin_to_roll;
};

struct TractionUncertainty {
  std::string lubricant_file;           // where the covariance was read
  std::string covariance_source;        // TractionCovariance::source
  std::vector<std::string> parameters;  // θ keys
  std::vector<std::string> units;       // their units
  Eigen::VectorXd values;               // θ [units]
  Eigen::MatrixXd covariance;           // C [unit_i unit_j]
  std::vector<UncertainQuantity> bearing;  // cage speed, skid, power loss, torque
  std::vector<BallUncertainty> balls;      // one per ball
};

// Propagates covariance (its parameters, in its order) through the solution of `model` (case
// `c`, traction hypothesis). `law` must have the covariance's parameters in the same order.
// Throws std::invalid_argument when they differ, or as QuasiStaticTractionSensitivity.
TractionUncertainty PropagateTractionUncertainty(const BearingModel& model,
                                                 const QuasiStaticOptions& options,
                                                 const QuasiStaticSolution& solution,
                                                 const TractionParameterLaw& law,
                                                 const TractionCovariance& covariance);

// One quantity from its value, gradient and the covariance C.
UncertainQuantity UncertainValue(std::string key, std::string label, std::string unit,
                                 double value, const Eigen::RowVectorXd& gradient,
                                 const Eigen::MatrixXd& covariance);

}  // namespace rebdyn
