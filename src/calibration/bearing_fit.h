// Fitting a lubricant's traction parameters to bearing measurements (`rebdyn calibrate-bearing`):
// the quasi-static traction-balance cage speed, and the torque or power loss where measured,
// against measurements at a set of operating points (io/bearing_measurements.h).
//
// Model and estimator. θ = the chosen traction parameters (lubrication/traction_parameters.h),
// fitted in the scaled coordinates x = θ/θ_start (θ_start ≠ 0; 1 otherwise) by weighted least
// squares with Ceres (Levenberg–Marquardt, DENSE_QR):
//   min Σ_i r_i²,  r_i = (y_i(θ) − y_i,measured)/σ_i,
// y_i the quasi-static solution at point i (QuasiStaticSolution::cage_speed, torque,
// power_loss), each re-solved by Newton from its last solution (ResolveQuasiStatic). The
// Jacobian dr/dθ is exact: dy/dθ by the implicit-function theorem on the traction balance
// (QuasiStaticTractionSensitivity, the same derivatives `quasistatic --traction-uncertainty`
// propagates). Covariance: with the measurement σ taken as known, C_x = (JᵀJ)⁻¹ at the solution
// (ceres::Covariance, DENSE_SVD), C_θ = S C_x S, S = diag(θ_start); χ²/dof = Σ r²/(n − k) says
// whether the σ fit the scatter (≈ 1), and is reported, not applied.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "src/io/bearing_measurements.h"
#include "src/model/bearing_case.h"
#include "src/quasistatic/quasistatic.h"

namespace rebdyn {

struct BearingFitOptions {
  std::vector<std::string> parameters;  // keys of θ (the case lubricant's model), 1..6
  std::vector<double> start;            // θ_start [units]; empty: the case lubricant's values
  int max_iterations{50};               // Ceres iterations [-]

  std::string IsValid() const;  // empty when valid
};

struct BearingFitParameter {
  std::string key;
  std::string unit;
  double start{};           // [unit]
  double value{};           // [unit]
  double standard_error{};  // [unit]; NaN when the covariance is rank-deficient
};

// One residual at the solution.
struct BearingFitRow {
  int line{};             // of the measurement file
  std::string quantity;   // "cage_speed_rpm", "torque_Nm" or "power_loss_W"
  double measured{};      // [the quantity's unit]
  double predicted{};     // [unit]
  double sigma{};         // [unit]
};

struct BearingFitResult {
  std::vector<BearingFitParameter> parameters;
  Eigen::MatrixXd covariance;   // C_θ [unit_i unit_j]
  Eigen::MatrixXd correlation;  // [-]
  bool covariance_available{};  // JᵀJ of full rank
  double chi_square{};          // Σ r² [-]
  int residuals{};              // n
  int degrees_of_freedom{};     // n − k
  int iterations{};
  std::string termination;      // Ceres' message
  std::vector<BearingFitRow> rows;
  Lubricant lubricant;          // the case's, with θ and traction_covariance
};

// The operating point of a measurement row applied to the case (speeds, loads).
BearingCase CaseAtMeasurement(const BearingCase& c, const BearingMeasurement& point);

// The case solved at fixed operating points (continuation from rest once, then Newton from
// the last solution of each point): predictions for any θ and the fit. Not thread-safe (the
// warm starts are state).
class BearingCalibration {
 public:
  // Throws InputError (a point's case is invalid) and SolverError (a point does not solve).
  BearingCalibration(const BearingCase& c, std::vector<BearingMeasurement> points,
                     QuasiStaticOptions options = {});

  // The solutions at θ = `values` of `keys` (the case lubricant's other parameters kept).
  std::vector<QuasiStaticSolution> Solve(const std::vector<std::string>& keys,
                                         const std::vector<double>& values);

  // Fits `options.parameters` to `measured` (the constructor's operating points, measured
  // values and σ). Throws std::invalid_argument (options, other operating points) and
  // CalibrationFitError (Ceres fails, or no point solves at the start).
  BearingFitResult Fit(const std::vector<BearingMeasurement>& measured,
                       const BearingFitOptions& options);

  const BearingCase& bearing_case() const { return case_; }
  const std::vector<BearingMeasurement>& points() const { return points_; }
  const QuasiStaticOptions& options() const { return options_; }

 private:
  friend class BearingResiduals;
  // warm_[i] re-solved with `lubricant` (Newton from warm_[i], else from rest). Throws
  // SolverError when both fail.
  void SolvePoint(size_t i, const Lubricant& lubricant);
  BearingCase case_;
  std::vector<BearingMeasurement> points_;
  QuasiStaticOptions options_;
  std::vector<QuasiStaticSolution> warm_;  // last solution per point
};

}  // namespace rebdyn
