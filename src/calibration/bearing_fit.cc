#include "src/calibration/bearing_fit.h"

#include <ceres/ceres.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "src/base/errors.h"
#include "src/base/units.h"
#include "src/calibration/traction_fit.h"
#include "src/calibration/traction_parameter_law.h"
#include "src/lubrication/traction_parameters.h"
#include "src/quasistatic/analysis.h"

namespace rebdyn {
namespace {

// Parameters a lubricant file requires positive: kept above 1e-3 θ_start in the fit.
bool MustBePositive(TractionModel model, const std::string& key) {
  if (model == TractionModel::kGuptaCurve) return key == "c";
  return key != "speed_exponent" && key != "pressure_coefficient" && key != "pressure_slope" &&
         key != "roelands_temperature_index" &&
         !(model == TractionModel::kThermalEyring && key == "temperature_coefficient");
}

Lubricant WithParameters(const Lubricant& base, const std::vector<std::string>& keys,
                         const std::vector<double>& values) {
  Lubricant lub = base;
  for (size_t i = 0; i < keys.size(); ++i) SetTractionParameter(&lub, keys[i], values[i]);
  return lub;
}

}  // namespace

std::string BearingFitOptions::IsValid() const {
  std::ostringstream p;
  if (parameters.empty() || parameters.size() > static_cast<size_t>(kMaxTractionParameters)) {
    p << "--params: " << parameters.size() << " parameters given (allowed 1.."
      << kMaxTractionParameters << ")\n";
  }
  if (!start.empty() && start.size() != parameters.size()) {
    p << "--start: " << start.size() << " values for " << parameters.size()
      << " parameters (one per --params)\n";
  }
  if (max_iterations < 1) p << "max_iterations = " << max_iterations << " (allowed >= 1)\n";
  return p.str();
}

BearingCase CaseAtMeasurement(const BearingCase& c, const BearingMeasurement& point) {
  BearingCase at = c;
  at.operating.inner_speed = point.inner_speed;
  at.operating.outer_speed = point.outer_speed;
  at.operating.axial_load = point.axial_load;
  at.operating.radial_load = point.radial_load;
  return at;
}

BearingCalibration::BearingCalibration(const BearingCase& c, std::vector<BearingMeasurement> points,
                                       QuasiStaticOptions options)
    : case_(c), points_(std::move(points)), options_(options) {
  options_.speed_hypothesis = SpeedHypothesis::kTraction;
  for (const BearingMeasurement& p : points_) {
    const BearingCase at = CaseAtMeasurement(case_, p);
    const BearingModel model(at, QuasiStaticModelOptions(at));
    try {
      warm_.push_back(SolveQuasiStatic(model, options_));
    } catch (const SolverError& e) {
      std::ostringstream msg;
      msg << "measurement line " << p.line << " (" << Rpm(p.inner_speed) << " rpm, axial "
          << p.axial_load << " N, radial " << p.radial_load << " N): " << e.what();
      throw SolverError(msg.str());
    }
  }
}

void BearingCalibration::SolvePoint(size_t i, const Lubricant& lubricant) {
  BearingCase at = CaseAtMeasurement(case_, points_[i]);
  at.lubricant = lubricant;
  const BearingModel model(at, QuasiStaticModelOptions(at));
  try {
    warm_[i] = ResolveQuasiStatic(model, options_, warm_[i]);
  } catch (const SolverError&) {
    warm_[i] = SolveQuasiStatic(model, options_);  // from rest, when Newton is too far off
  }
}

std::vector<QuasiStaticSolution> BearingCalibration::Solve(const std::vector<std::string>& keys,
                                                           const std::vector<double>& values) {
  const Lubricant lub = WithParameters(case_.lubricant, keys, values);
  for (size_t i = 0; i < points_.size(); ++i) SolvePoint(i, lub);
  return warm_;
}

// r = (y(θ) − y_measured)/σ over every measured quantity of every point, θ = S x; the Jacobian
// from QuasiStaticTractionSensitivity.
class BearingResiduals : public ceres::CostFunction {
 public:
  BearingResiduals(BearingCalibration* calibration, const std::vector<BearingMeasurement>* measured,
                   const std::vector<std::string>* keys, Eigen::VectorXd scale)
      : calibration_(calibration), measured_(measured), keys_(keys), scale_(std::move(scale)) {
    int n = 0;
    for (const BearingMeasurement& m : *measured) {
      n += 1 + (m.torque ? 1 : 0) + (m.power_loss ? 1 : 0);
    }
    set_num_residuals(n);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(keys->size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int k = static_cast<int>(keys_->size());
    std::vector<double> theta(k);
    for (int i = 0; i < k; ++i) theta[i] = scale_(i) * parameters[0][i];
    BearingCalibration& cal = *calibration_;
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    // Ceres asks for the residuals of a step, then (accepted) for the Jacobian at the same θ:
    // the solutions (and sensitivities) at the last θ are kept and reused.
    if (theta != solved_theta_) {
      const Lubricant lub = WithParameters(cal.case_.lubricant, *keys_, theta);
      try {
        lub.Validate();
      } catch (const std::invalid_argument&) {
        return false;  // outside the law's domain: Ceres shortens the step
      }
      for (size_t i = 0; i < measured_->size(); ++i) {
        try {
          cal.SolvePoint(i, lub);
        } catch (const SolverError&) {
          solved_theta_.clear();
          return false;  // Ceres shortens the step
        }
      }
      solved_theta_ = theta;
      sensitivities_.clear();
    }
    if (want_jacobian && sensitivities_.empty()) {
      const Lubricant lub = WithParameters(cal.case_.lubricant, *keys_, theta);
      const std::unique_ptr<TractionParameterLaw> law = MakeTractionParameterLaw(lub, *keys_);
      for (size_t i = 0; i < measured_->size(); ++i) {
        BearingCase at = CaseAtMeasurement(cal.case_, cal.points_[i]);
        at.lubricant = lub;
        const BearingModel model(at, QuasiStaticModelOptions(at));
        sensitivities_.push_back(
            QuasiStaticTractionSensitivity(model, cal.options_, cal.warm_[i], *law));
      }
    }
    int row = 0;
    for (size_t i = 0; i < measured_->size(); ++i) {
      const BearingMeasurement& m = (*measured_)[i];
      const QuasiStaticSolution& s = cal.warm_[i];
      const TractionSensitivity* d = want_jacobian ? &sensitivities_[i] : nullptr;
      auto add = [&](double predicted, double observed, double sigma,
                     const Eigen::RowVectorXd* gradient) {
        residuals[row] = (predicted - observed) / sigma;
        if (d != nullptr) {
          for (int j = 0; j < k; ++j) {
            jacobians[0][row * k + j] = (*gradient)(j)*scale_(j) / sigma;
          }
        }
        ++row;
      };
      add(s.cage_speed, m.cage_speed, m.cage_speed_sigma, d ? &d->cage_speed : nullptr);
      if (m.torque) add(s.torque, *m.torque, *m.torque_sigma, d ? &d->torque : nullptr);
      if (m.power_loss) {
        add(s.power_loss, *m.power_loss, *m.power_loss_sigma, d ? &d->power_loss : nullptr);
      }
    }
    return true;
  }

 private:
  BearingCalibration* calibration_;
  const std::vector<BearingMeasurement>* measured_;
  const std::vector<std::string>* keys_;
  Eigen::VectorXd scale_;
  mutable std::vector<double> solved_theta_;                // θ of calibration_->warm_
  mutable std::vector<TractionSensitivity> sensitivities_;  // at solved_theta_, when asked
};

BearingFitResult BearingCalibration::Fit(const std::vector<BearingMeasurement>& measured,
                                         const BearingFitOptions& options) {
  if (const std::string p = options.IsValid(); !p.empty()) throw std::invalid_argument(p);
  if (measured.size() != points_.size()) {
    throw std::invalid_argument("BearingCalibration::Fit: " + std::to_string(measured.size()) +
                                " measurements for " + std::to_string(points_.size()) +
                                " operating points");
  }
  for (size_t i = 0; i < measured.size(); ++i) {
    const BearingMeasurement& a = measured[i];
    const BearingMeasurement& b = points_[i];
    if (a.inner_speed != b.inner_speed || a.outer_speed != b.outer_speed ||
        a.axial_load != b.axial_load || a.radial_load != b.radial_load) {
      throw std::invalid_argument("BearingCalibration::Fit: measurement " + std::to_string(i) +
                                  " is at another operating point than the one solved");
    }
  }
  const TractionModel model = case_.lubricant.traction_model;
  const std::vector<std::string>& keys = options.parameters;
  for (const std::string& key : keys) TractionParameter(model, key);  // throws naming the key
  const int k = static_cast<int>(keys.size());
  std::vector<double> start = options.start;
  if (start.empty()) {
    for (const std::string& key : keys)
      start.push_back(TractionParameterValue(case_.lubricant, key));
  }
  Eigen::VectorXd scale(k);
  std::vector<double> x(k, 1.0);
  for (int i = 0; i < k; ++i) {
    scale(i) = start[i] != 0.0 ? std::fabs(start[i]) : 1.0;
    x[i] = start[i] / scale(i);
  }

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  BearingResiduals residuals(this, &measured, &keys, scale);
  problem.AddResidualBlock(&residuals, nullptr, x.data());
  for (int i = 0; i < k; ++i) {
    if (MustBePositive(model, keys[i]) && start[i] > 0.0) {
      problem.SetParameterLowerBound(x.data(), i, 1e-3);
    }
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  // Stops when a step changes x = θ/θ_start by < 1e-7 (relative) or the cost by < 1e-10
  // (relative): far below any standard error the measurements can give (a 1 % standard error
  // is 1e5 times larger).
  solver.function_tolerance = 1e-10;
  solver.parameter_tolerance = 1e-7;
  solver.gradient_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    std::ostringstream msg;
    msg << "calibrate-bearing: the fit failed (Ceres: " << summary.message << ")";
    throw CalibrationFitError(msg.str());
  }

  BearingFitResult r;
  r.iterations = static_cast<int>(summary.iterations.size());
  r.termination = summary.message;
  r.residuals = residuals.num_residuals();
  r.degrees_of_freedom = r.residuals - k;
  std::vector<double> theta(k);
  for (int i = 0; i < k; ++i) theta[i] = scale(i) * x[i];
  // The warm starts at the solution, and the residuals there.
  std::vector<double> rvec(r.residuals);
  const double* block[] = {x.data()};
  if (!residuals.Evaluate(block, rvec.data(), nullptr)) {
    throw CalibrationFitError("calibrate-bearing: the solution does not solve again");
  }
  for (const double v : rvec) r.chi_square += v * v;

  // Full rank required (null_space_rank 0): a direction the data do not fix gives no
  // covariance, and NaN standard errors that say so.
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = 0;
  co.min_reciprocal_condition_number = 1e-14;
  const std::vector<std::pair<const double*, const double*>> blocks = {{x.data(), x.data()}};
  Eigen::MatrixXd cx = Eigen::MatrixXd::Constant(k, k, std::numeric_limits<double>::quiet_NaN());
  ceres::Covariance full_rank(co);
  r.covariance_available = full_rank.Compute(blocks, &problem);
  if (r.covariance_available) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(k, k);
    full_rank.GetCovarianceBlock(x.data(), x.data(), c.data());
    cx = c;
  }
  r.covariance = scale.asDiagonal() * cx * scale.asDiagonal();
  const Eigen::VectorXd sd = r.covariance.diagonal().cwiseSqrt();
  r.correlation = r.covariance.cwiseQuotient(sd * sd.transpose());
  for (int i = 0; i < k; ++i) {
    BearingFitParameter p;
    p.key = keys[i];
    p.unit = TractionParameter(model, keys[i]).unit;
    p.start = start[i];
    p.value = theta[i];
    p.standard_error = sd(i);
    r.parameters.push_back(p);
  }
  for (size_t i = 0; i < measured.size(); ++i) {
    const BearingMeasurement& m = measured[i];
    const QuasiStaticSolution& s = warm_[i];
    r.rows.push_back(
        {m.line, "cage_speed_rpm", Rpm(m.cage_speed), Rpm(s.cage_speed), Rpm(m.cage_speed_sigma)});
    if (m.torque) r.rows.push_back({m.line, "torque_Nm", *m.torque, s.torque, *m.torque_sigma});
    if (m.power_loss) {
      r.rows.push_back({m.line, "power_loss_W", *m.power_loss, s.power_loss, *m.power_loss_sigma});
    }
  }
  r.lubricant = WithParameters(case_.lubricant, keys, theta);
  r.lubricant.source_file.clear();
  r.lubricant.traction_covariance.reset();
  if (r.covariance_available) {
    TractionCovariance c;
    c.parameters = keys;
    c.matrix = 0.5 * (r.covariance + r.covariance.transpose());
    std::ostringstream source;
    source << "rebdyn calibrate-bearing: (J'J)^-1 with the measurements' sigma, " << r.residuals
           << " residuals, chi2/dof = " << r.chi_square / std::max(1, r.degrees_of_freedom);
    c.source = source.str();
    r.lubricant.traction_covariance = std::move(c);
  }
  return r;
}

}  // namespace rebdyn
