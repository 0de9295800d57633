#include "src/interactions/ball_race.h"

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <numbers>
#include <stdexcept>

namespace rebdyn {

EllipseQuadrature EllipseQuadrature::Make(int strips, int points_per_strip) {
  if (strips < 1 || strips > 256 || points_per_strip < 1 || points_per_strip > 256) {
    throw std::invalid_argument(
        "traction quadrature: strips and points_per_strip must be in [1, 256]");
  }
  EllipseQuadrature q;
  // Gauss–Legendre by the Golub–Welsch eigenvalue method (Jacobi matrix of P_n).
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(strips, strips);
  for (int i = 1; i < strips; ++i) {
    const double beta = i / std::sqrt(4.0 * i * i - 1.0);
    jacobi(i, i - 1) = jacobi(i - 1, i) = beta;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jacobi);
  for (int i = 0; i < strips; ++i) {
    q.strip_abscissa.push_back(eig.eigenvalues()(i));
    const double v0 = eig.eigenvectors()(0, i);
    q.strip_weight.push_back(2.0 * v0 * v0);
  }
  // Gauss–Chebyshev of the second kind: ∫ √(1−t²) g(t) dt ≈ Σ W_m g(t_m).
  const int m = points_per_strip;
  for (int j = 1; j <= m; ++j) {
    const double angle = j * std::numbers::pi / (m + 1);
    q.point_abscissa.push_back(std::cos(angle));
    q.point_weight.push_back(std::numbers::pi / (m + 1) * std::sin(angle) * std::sin(angle));
  }
  for (int i = 0; i < strips; ++i) {
    const double xi = q.strip_abscissa[i];
    const double strip_shape = std::sqrt(1.0 - xi * xi);
    for (int j = 0; j < m; ++j) {
      const double t = q.point_abscissa[j];
      q.load_weight.push_back((strip_shape * strip_shape) * q.strip_weight[i] * q.point_weight[j]);
      q.pressure_shape.push_back(strip_shape * std::sqrt(1.0 - t * t));
      q.rolling_shape.push_back(strip_shape * t);
    }
  }
  return q;
}

namespace {

// Strip k of the contact (abscissa ξ): its centre relative to P0 and the surface normal there,
// on the transverse arc of radius R_d = 2fD/(2f + 1) (conformal) or in the tangent plane, with
// their derivatives in the semi-major axis a.
struct StripSurface {
  Eigen::Vector3d centre, normal, centre_da, normal_da;
};
StripSurface StripAt(const BallRaceConstants& k, const RaceContactConstants& race, double a,
                     double xi) {
  using Vec = Eigen::Vector3d;
  StripSurface s{Vec(0.0, a * xi, 0.0), Vec(0.0, 0.0, 1.0), Vec(0.0, xi, 0.0), Vec::Zero()};
  if (k.options.conformal_surface) {
    const double f = race.curvature_factor;
    const double r_d = 2.0 * f * k.ball_diameter / (2.0 * f + 1.0);
    const double phi = a * xi / r_d;
    const double c = std::cos(phi), sn = std::sin(phi);
    s.centre = Vec(0.0, r_d * sn, r_d * (c - 1.0));
    s.normal = Vec(0.0, sn, c);
    s.centre_da = Vec(0.0, xi * c, -xi * sn);
    s.normal_da = (xi / r_d) * Vec(0.0, c, -sn);
  }
  return s;
}

// p at a point per p_max: the code-3 candidate in its mean mode is evaluated at 2 p_max/3.
bool MeanPressure(const Lubricant& lub) {
  return lub.traction_model == TractionModel::kCode3Candidate &&
         lub.code3.pressure_mode == Code3PressureMode::kMean;
}

// EvaluateTraction's value on whole arrays of the N·M points, so that the compiler vectorises
// the arithmetic and the law runs on packets (ContactTractionLaw::CoefficientsPerSlip).
void TractionValue(const BallRaceConstants& k, const RaceContactConstants& race,
                   const std::array<double, kTractionInputs>& x,
                   std::array<double, kTractionOutputs>& value) {
  using Array = Eigen::ArrayXd;
  using Map = Eigen::Map<const Array>;
  const double a = x[6], b = x[7], p_max = x[8];
  const Lubricant& lub = *k.lubricant;
  const ContactTractionLaw<double> law(lub, k.dry_curve, race.temperature, x[9], x[10]);
  const EllipseQuadrature& quad = k.quadrature;
  const Eigen::Index strips = static_cast<Eigen::Index>(quad.strip_abscissa.size());
  const Eigen::Index points = static_cast<Eigen::Index>(quad.point_abscissa.size());
  const Eigen::Index n = strips * points;
  // Offsets o = P − P0 and normals ν (ν_x = 0) of the points, and the per-point terms below:
  // per-thread buffers, so that a call allocates nothing once they have the quadrature's size.
  thread_local Array oy, oz, ny, nz, ox, rx, ry, rz, normal_raw, sy, sz, slip2, slip_speed,
      pressure, kappa_per_slip, d_load, f;
  oy.resize(n), oz.resize(n), ny.resize(n), nz.resize(n);
  for (Eigen::Index i = 0; i < strips; ++i) {
    const StripSurface strip = StripAt(k, race, a, quad.strip_abscissa[i]);
    oy.segment(i * points, points).setConstant(strip.centre(1));
    oz.segment(i * points, points).setConstant(strip.centre(2));
    ny.segment(i * points, points).setConstant(strip.normal(1));
    nz.segment(i * points, points).setConstant(strip.normal(2));
  }
  ox = b * Map(quad.rolling_shape.data(), n);
  // Δv = Π (Δv0 + Δω × o).
  const double wx = x[3], wy = x[4], wz = x[5];
  rx = x[0] + wy * oz - wz * oy;
  ry = x[1] + wz * ox - wx * oz;
  rz = x[2] + wx * oy - wy * ox;
  normal_raw = ny * ry + nz * rz;
  sy = ry - ny * normal_raw;
  sz = rz - nz * normal_raw;
  slip2 = rx.square() + sy.square() + sz.square();
  const double eps = k.options.slip_regularization;
  slip_speed = (slip2 + eps * eps).sqrt();
  if (MeanPressure(lub)) {
    pressure.setConstant(n, p_max * 2.0 / 3.0);
  } else {
    pressure = p_max * Map(quad.pressure_shape.data(), n);
  }
  law.CoefficientsPerSlip(slip_speed, pressure, &kappa_per_slip);
  d_load = (p_max * a * b) * Map(quad.load_weight.data(), n);
  f = kappa_per_slip * d_load;  // dF = −f Δv, f = κ dQ/u_s
  value[0] = -(f * rx).sum();
  value[1] = -(f * sy).sum();
  value[2] = -(f * sz).sum();
  value[3] = -(f * (oy * sz - oz * sy)).sum();
  value[4] = -(f * (oz * rx - ox * sz)).sum();
  value[5] = -(f * (ox * sy - oy * rx)).sum();
  value[6] = (f.abs() * slip2).sum();
  value[7] = (d_load * slip_speed).sum();
}

}  // namespace

void EvaluateTraction(const BallRaceConstants& k, const RaceContactConstants& race,
                      const std::array<double, kTractionInputs>& x,
                      std::array<double, kTractionOutputs>& value, double* jacobian) {
  if (jacobian == nullptr) {
    TractionValue(k, race, x, value);
    return;
  }
  using Vec = Eigen::Vector3d;
  const Vec slip_p0(x[0], x[1], x[2]);
  const Vec rel_omega(x[3], x[4], x[5]);
  const double a = x[6], b = x[7], p_max = x[8], abs_ur = x[9], film = x[10];
  const Lubricant& lub = *k.lubricant;
  const ContactTractionLaw<double> law(lub, k.dry_curve, race.temperature, abs_ur, film);
  const EllipseQuadrature& quad = k.quadrature;
  const double eps2 = k.options.slip_regularization * k.options.slip_regularization;
  const bool mean_pressure = MeanPressure(lub);
  const int points = static_cast<int>(quad.point_abscissa.size());
  value.fill(0.0);
  Eigen::Matrix<double, kTractionOutputs, kTractionInputs> jac =
      Eigen::Matrix<double, kTractionOutputs, kTractionInputs>::Zero();
  for (size_t i = 0; i < quad.strip_abscissa.size(); ++i) {
    const StripSurface strip = StripAt(k, race, a, quad.strip_abscissa[i]);
    const Vec& centre = strip.centre;
    const Vec& normal = strip.normal;
    const Vec& centre_da = strip.centre_da;
    const Vec& normal_da = strip.normal_da;
    const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - normal * normal.transpose();
    for (int m = 0; m < points; ++m) {
      const int km = static_cast<int>(i) * points + m;
      const double rolling = quad.rolling_shape[km];
      const Vec offset(b * rolling, centre(1), centre(2));  // o = P − P0
      const double load_per_scale = quad.load_weight[km];
      const double d_load = p_max * a * b * load_per_scale;
      const double pressure_per_max = mean_pressure ? 2.0 / 3.0 : quad.pressure_shape[km];
      const double pressure = p_max * pressure_per_max;
      const Vec raw = slip_p0 + rel_omega.cross(offset);
      const double normal_raw = normal.dot(raw);
      const Vec slip = raw - normal * normal_raw;
      const double slip2 = slip.squaredNorm();
      const double slip_speed = std::sqrt(slip2 + eps2);
      const TractionPartials kp = law.Partials(slip_speed, pressure);
      const double f = kp.value * d_load / slip_speed;
      const Vec d_force = -f * slip;
      const Vec d_moment = offset.cross(d_force);
      // ∂Δv/∂x of the geometric inputs 0–7 (the law inputs 8–10 do not move Δv).
      Eigen::Matrix<double, 3, 8> d_slip;
      d_slip.leftCols<3>() = projector;
      d_slip.col(3) = projector * Vec(0.0, -offset(2), offset(1));  // Π (e_x × o)
      d_slip.col(4) = projector * Vec(offset(2), 0.0, -offset(0));  // Π (e_y × o)
      d_slip.col(5) = projector * Vec(-offset(1), offset(0), 0.0);  // Π (e_z × o)
      d_slip.col(6) = projector * rel_omega.cross(centre_da) - normal_da * normal_raw -
                      normal * normal_da.dot(raw);
      const Vec offset_db(rolling, 0.0, 0.0);
      d_slip.col(7) = projector * rel_omega.cross(offset_db);
      // ∂u_s/∂x and ∂f/∂x, f = κ dQ/u_s.
      const Eigen::Matrix<double, 1, 8> d_speed = (slip.transpose() * d_slip) / slip_speed;
      const double load_per_speed = d_load / slip_speed;
      const double kappa_per_speed = kp.value / slip_speed;
      Eigen::Matrix<double, 1, kTractionInputs> d_f;
      d_f.head<8>() = (load_per_speed * kp.slip_speed - f / slip_speed) * d_speed;
      d_f(6) += kappa_per_speed * p_max * b * load_per_scale;
      d_f(7) += kappa_per_speed * p_max * a * load_per_scale;
      d_f(8) = load_per_speed * kp.pressure * pressure_per_max +
               kappa_per_speed * a * b * load_per_scale;
      d_f(9) = load_per_speed * kp.rolling_speed;
      d_f(10) = load_per_speed * kp.film;
      // dF = −f Δv and dM = o × dF.
      jac.topRows<3>().noalias() -= slip * d_f;
      jac.topLeftCorner<3, 8>().noalias() -= f * d_slip;
      jac.middleRows<3>(3).noalias() -= offset.cross(slip) * d_f;
      for (int c = 0; c < 8; ++c) jac.block<3, 1>(3, c) -= f * offset.cross(d_slip.col(c));
      jac.block<3, 1>(3, 6) += centre_da.cross(d_force);
      jac.block<3, 1>(3, 7) += offset_db.cross(d_force);
      // Σ |f| |Δv|² and Σ dQ u_s.
      const double sign = f >= 0.0 ? 1.0 : -1.0;
      jac.row(6).noalias() += (sign * slip2) * d_f;
      jac.block<1, 8>(6, 0).noalias() += (sign * 2.0 * f * slip_speed) * d_speed;
      jac.block<1, 8>(7, 0).noalias() += d_load * d_speed;
      jac(7, 6) += p_max * b * load_per_scale * slip_speed;
      jac(7, 7) += p_max * a * load_per_scale * slip_speed;
      jac(7, 8) += a * b * load_per_scale * slip_speed;
      for (int c = 0; c < 3; ++c) {
        value[c] += d_force(c);
        value[3 + c] += d_moment(c);
      }
      value[6] += std::abs(f) * slip2;
      value[7] += d_load * slip_speed;
    }
  }
  using RowMajor = Eigen::Matrix<double, kTractionOutputs, kTractionInputs, Eigen::RowMajor>;
  Eigen::Map<RowMajor> out(jacobian);
  out = jac;
}

void TractionParameterJacobian(const BallRaceConstants& k, const RaceContactConstants& race,
                               const std::array<double, kTractionInputs>& x, double* jacobian) {
  using Jet = ceres::Jet<double, kMaxTractionParameters>;
  const TractionParameterLaw& law = *k.parameter_law;
  const int n = static_cast<int>(law.parameters().size());
  std::array<Jet, kTractionInputs> xj;
  for (int i = 0; i < kTractionInputs; ++i) xj[i] = Jet(x[i]);
  const double film = x[10];
  const double weight = RegimeWeight(film, k.lubricant->critical_film_thickness);
  auto kappa = [&](const Jet& slip_speed, const Jet& pressure) {
    const double dry = GuptaTractionCoefficient(k.dry_curve, slip_speed.a);
    if (weight <= 0.0) return Jet(dry);
    double gradient[kMaxTractionParameters] = {};
    Jet lubricated(law.Lubricated(slip_speed.a, pressure.a, race.temperature, x[9], film,
                                  gradient));
    for (int i = 0; i < n; ++i) lubricated.v[i] = gradient[i];
    return BlendTractionCoefficients(lubricated, Jet(dry), Jet(film),
                                     k.lubricant->critical_film_thickness);
  };
  const std::array<Jet, kTractionOutputs> y = IntegrateTractionWith(k, race, xj, kappa);
  for (int o = 0; o < kTractionOutputs; ++o) {
    for (int i = 0; i < kMaxTractionParameters; ++i) {
      jacobian[o * kMaxTractionParameters + i] = i < n ? y[o].v[i] : 0.0;
    }
  }
}

}  // namespace rebdyn
