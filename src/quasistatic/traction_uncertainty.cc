#include "src/quasistatic/traction_uncertainty.h"

#include <ceres/jet.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "src/analysis/spectrum.h"
#include "src/base/units.h"

namespace rebdyn {
namespace {

// spin/|roll| and its gradient from those of spin and roll.
UncertainQuantity SpinToRoll(const std::string& key, const std::string& label, double spin,
                             double roll, const Eigen::RowVectorXd& d_spin,
                             const Eigen::RowVectorXd& d_roll, const Eigen::MatrixXd& c) {
  if (roll == 0.0) {
    return UncertainValue(key, label, "-", 0.0, Eigen::RowVectorXd::Zero(d_spin.size()), c);
  }
  const double abs_roll = std::fabs(roll);
  const double sign = roll > 0.0 ? 1.0 : -1.0;
  const Eigen::RowVectorXd g = d_spin / abs_roll - (spin / (abs_roll * abs_roll)) * sign * d_roll;
  return UncertainValue(key, label, "-", spin / abs_roll, g, c);
}

}  // namespace

UncertainQuantity UncertainValue(std::string key, std::string label, std::string unit, double value,
                                 const Eigen::RowVectorXd& gradient,
                                 const Eigen::MatrixXd& covariance) {
  UncertainQuantity q;
  q.key = std::move(key);
  q.label = std::move(label);
  q.unit = std::move(unit);
  q.value = value;
  q.gradient = gradient;
  const Eigen::VectorXd cg = covariance * gradient.transpose();
  const double variance = std::max(0.0, gradient.dot(cg));
  q.standard_deviation = std::sqrt(variance);
  for (Eigen::Index i = 0; i < gradient.size(); ++i) {
    q.variance_share.push_back(variance > 0.0 ? gradient(i) * cg(i) / variance : 0.0);
  }
  return q;
}

TractionUncertainty PropagateTractionUncertainty(const BearingModel& model,
                                                 const QuasiStaticOptions& options,
                                                 const QuasiStaticSolution& solution,
                                                 const TractionParameterLaw& law,
                                                 const TractionCovariance& covariance) {
  if (law.parameters() != covariance.parameters) {
    throw std::invalid_argument(
        "PropagateTractionUncertainty: the law's parameters differ from the covariance's");
  }
  const Lubricant& lub = model.input().lubricant;
  const TractionSensitivity s = QuasiStaticTractionSensitivity(model, options, solution, law);
  const Eigen::MatrixXd& c = covariance.matrix;
  TractionUncertainty u;
  u.lubricant_file = lub.source_file;
  u.covariance_source = covariance.source;
  u.parameters = covariance.parameters;
  u.covariance = c;
  u.values.resize(static_cast<Eigen::Index>(u.parameters.size()));
  for (size_t i = 0; i < u.parameters.size(); ++i) {
    u.units.emplace_back(TractionParameter(lub.traction_model, u.parameters[i]).unit);
    u.values(static_cast<Eigen::Index>(i)) = TractionParameterValue(lub, u.parameters[i]);
  }
  const int k = static_cast<int>(u.parameters.size());

  // Skid 1 − ω_c/ω_e(ᾱ_i, ᾱ_o): ω_e differentiated in the mean contact angles by a Jet.
  const OperatingConditions& op = model.input().operating;
  const BearingGeometry& g = model.input().geometry;
  double inner_angle = 0.0, outer_angle = 0.0;
  for (const QuasiStaticBall& b : solution.balls) {
    inner_angle += b.inner.contact_angle / solution.balls.size();
    outer_angle += b.outer.contact_angle / solution.balls.size();
  }
  using AngleJet = ceres::Jet<double, 2>;
  const AngleJet epicyclic =
      EpicyclicCageRate(g.ball_diameter / g.pitch_diameter, AngleJet(inner_angle, 0),
                        AngleJet(outer_angle, 1), op.inner_speed, op.outer_speed);
  const Eigen::RowVectorXd d_epicyclic =
      epicyclic.v[0] * s.inner_contact_angle + epicyclic.v[1] * s.outer_contact_angle;
  const double wc = solution.cage_speed;
  const double we = epicyclic.a;
  const double skid = we != 0.0 ? 1.0 - wc / we : 0.0;
  const Eigen::RowVectorXd d_skid =
      we != 0.0 ? Eigen::RowVectorXd(-s.cage_speed / we + (wc / (we * we)) * d_epicyclic)
                : Eigen::RowVectorXd::Zero(k);
  u.bearing.push_back(
      UncertainValue("cage_speed_rpm", "cage speed", "rpm", Rpm(wc), Rpm(1.0) * s.cage_speed, c));
  u.bearing.push_back(
      UncertainValue("cage_skid", "cage skid 1 - w_c/w_epicyclic", "-", skid, d_skid, c));
  u.bearing.push_back(UncertainValue("power_loss_W", "net bearing loss", "W", solution.power_loss,
                                     s.power_loss, c));
  u.bearing.push_back(
      UncertainValue("torque_Nm", "bearing torque", "N m", solution.torque, s.torque, c));
  for (size_t j = 0; j < solution.balls.size(); ++j) {
    const QuasiStaticBall& b = solution.balls[j];
    const auto r = static_cast<Eigen::Index>(j);
    BallUncertainty bu;
    bu.inner_spin =
        UncertainValue("spin_rad_s", "inner spin", "rad/s", b.inner.spin, s.inner_spin.row(r), c);
    bu.inner_roll =
        UncertainValue("roll_rad_s", "inner roll", "rad/s", b.inner.roll, s.inner_roll.row(r), c);
    bu.inner_spin_to_roll = SpinToRoll("spin_to_roll", "inner spin/roll", b.inner.spin,
                                       b.inner.roll, s.inner_spin.row(r), s.inner_roll.row(r), c);
    bu.outer_spin =
        UncertainValue("spin_rad_s", "outer spin", "rad/s", b.outer.spin, s.outer_spin.row(r), c);
    bu.outer_roll =
        UncertainValue("roll_rad_s", "outer roll", "rad/s", b.outer.roll, s.outer_roll.row(r), c);
    bu.outer_spin_to_roll = SpinToRoll("spin_to_roll", "outer spin/roll", b.outer.spin,
                                       b.outer.roll, s.outer_spin.row(r), s.outer_roll.row(r), c);
    u.balls.push_back(std::move(bu));
  }
  return u;
}

}  // namespace rebdyn
