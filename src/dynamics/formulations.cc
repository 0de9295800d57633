#include "src/dynamics/formulations.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "src/numerics/ida_integrator.h"

namespace rebdyn {
namespace {

void RequireIntegrator(const char* formulation, const std::string& integrator) {
  if (const std::string p = IntegratorProblem(formulation, integrator); !p.empty()) {
    throw std::invalid_argument(p);
  }
}

}  // namespace

std::string IntegratorProblem(const std::string& formulation, const std::string& integrator) {
  const std::vector<std::string> allowed =
      formulation == "full"          ? std::vector<std::string>{"erk", "bdf"}
      : formulation == "constrained" ? std::vector<std::string>{"erk"}
      : formulation == "dae"         ? std::vector<std::string>{"ida"}
                                     : std::vector<std::string>{};
  if (allowed.empty()) {
    return "--formulation " + formulation + " is not one of auto|full|constrained|dae";
  }
  for (const std::string& a : allowed) {
    if (integrator == a) return {};
  }
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : " or ") + a;
  return "--formulation " + formulation + " integrates with --integrator " + list + ", not " +
         integrator;
}

BearingObservables Formulation::Observe(const IntegratorState& state) const {
  BallPositions scratch;
  return ObserveBearing(system_, state.t, state.y.data(), PositionsFor(state, &scratch));
}

void Formulation::ContactForces(double tau, const double* y, std::vector<double>* pockets,
                                std::vector<double>* lands) const {
  const IntegratorState state{tau, Eigen::Map<const Eigen::VectorXd>(y, layout().size()), {}};
  BallPositions scratch;
  const BallPositions* positions = PositionsFor(state, &scratch);
  pockets->resize(layout().balls());
  for (int j = 0; j < layout().balls(); ++j) {
    (*pockets)[j] = system_.PocketDiagnostics(j, tau, y, positions).normal_load;
  }
  lands->clear();
  for (const auto& land : system_.LandDiagnostics(tau, y)) lands->push_back(land.normal_force);
}

void Formulation::RestoreWorkspace(const std::vector<double>& w) {
  if (!w.empty()) {
    throw std::invalid_argument(std::string("the ") + name() +
                                " formulation has no workspace, got " + std::to_string(w.size()) +
                                " values");
  }
}

const BallPositions* Formulation::PositionsFor(const IntegratorState&, BallPositions*) const {
  return nullptr;
}

std::unique_ptr<Formulation> MakeFormulation(const std::string& name, const BearingModel& model,
                                             const DynamicsOptions& options,
                                             const QuasiStaticSolution& start) {
  if (name == "full") return std::make_unique<FullFormulation>(model, options, start);
  if (name == "constrained") return std::make_unique<ConstrainedFormulation>(model, options, start);
  if (name == "dae") return std::make_unique<DaeFormulation>(model, options, start);
  throw std::invalid_argument("--formulation " + name + " is not one of full|constrained|dae");
}

// ---------------------------------------------------------------------------------------------
// full

std::unique_ptr<TimeIntegrator> FullFormulation::Start(const std::string& integrator,
                                                       const IntegratorOptions& options, double,
                                                       const QuasiStaticSolution& qs,
                                                       IntegratorState* state, StartReport*) {
  RequireIntegrator(name(), integrator);
  *state = {0.0, system_.InitialState(qs), Eigen::VectorXd::Zero(size())};
  return integrator == "erk" ? MakeErkIntegrator(*this, *state, options)
                             : MakeBdfIntegrator(*this, *state, options);
}

// ---------------------------------------------------------------------------------------------
// constrained

ConstrainedFormulation::ConstrainedFormulation(const BearingModel& model,
                                               const DynamicsOptions& options,
                                               const QuasiStaticSolution& start)
    : Formulation(model, FormulationKind::kConstrained, options, start),
      warm_start_(system_.QuasiStaticBallPositions(start)) {}

std::unique_ptr<TimeIntegrator> ConstrainedFormulation::Start(const std::string& integrator,
                                                              const IntegratorOptions& options,
                                                              double, const QuasiStaticSolution& qs,
                                                              IntegratorState* state,
                                                              StartReport* report) {
  RequireIntegrator(name(), integrator);
  warm_start_ = system_.QuasiStaticBallPositions(qs);
  *state = {0.0, system_.InitialState(qs), Eigen::VectorXd::Zero(size())};
  // The stiffness the RAPIDREB constraint leaves (traction on ball spin and orbit), and the step
  // count per shaft revolution it forces on explicit RK (DP5: |λ h| ≤ 3.3).
  const BearingModel& m = system_.model();
  const double stiffness = std::abs(LargestConstrainedEigenvalue(m, qs));
  const OperatingConditions& op = m.input().operating;
  const double shaft_period =
      2.0 * std::numbers::pi / std::max(std::fabs(op.inner_speed - op.outer_speed), 1e-9);
  const double explicit_steps = shaft_period * stiffness / 3.3;
  std::ostringstream note;
  note << "constrained system: largest eigenvalue " << stiffness
       << " 1/s; explicit RK is stable for h <= " << 3.3 / stiffness << " s, at least "
       << std::lround(explicit_steps) << " steps per shaft revolution";
  report->notes.push_back(note.str());
  report->details.emplace_back("constrained_largest_eigenvalue_per_s", stiffness);
  report->details.emplace_back("explicit_stability_steps_per_rev", explicit_steps);
  return MakeErkIntegrator(*this, *state, options);
}

void ConstrainedFormulation::Rhs(double tau, const double* y, double* ydot) {
  system_.SolveBallPositions(tau, y, &warm_start_);
  system_.Rhs(tau, y, &warm_start_, ydot);
}

std::vector<double> ConstrainedFormulation::Workspace() const {
  std::vector<double> w;
  w.reserve(2 * warm_start_.size());
  for (const Eigen::Vector2d& z : warm_start_) {
    w.push_back(z(0));
    w.push_back(z(1));
  }
  return w;
}

void ConstrainedFormulation::RestoreWorkspace(const std::vector<double>& w) {
  const size_t n = 2 * static_cast<size_t>(layout().balls());
  if (w.size() != n) {
    throw std::invalid_argument("the constrained formulation's workspace has " + std::to_string(n) +
                                " values (x, r per ball), got " + std::to_string(w.size()));
  }
  for (size_t j = 0; j < warm_start_.size(); ++j) warm_start_[j] = {w[2 * j], w[2 * j + 1]};
}

const BallPositions* ConstrainedFormulation::PositionsFor(const IntegratorState& state,
                                                          BallPositions* scratch) const {
  *scratch = warm_start_;
  system_.SolveBallPositions(state.t, state.y.data(), scratch);
  return scratch;
}

// ---------------------------------------------------------------------------------------------
// dae

DaeFormulation::DaeFormulation(const BearingModel& model, const DynamicsOptions& options,
                               const QuasiStaticSolution& start)
    : Formulation(model, FormulationKind::kDae, options, start),
      ids_(system_.layout().DifferentialIds()) {}

std::unique_ptr<TimeIntegrator> DaeFormulation::Start(const std::string& integrator,
                                                      const IntegratorOptions& options,
                                                      double t_first_output,
                                                      const QuasiStaticSolution& qs,
                                                      IntegratorState* state, StartReport* report) {
  RequireIntegrator(name(), integrator);
  state->t = 0.0;
  state->y = system_.InitialState(qs);
  state->yp = DerivativeGuess(0.0, state->y);
  auto ida = std::make_unique<IdaIntegrator>(*this, *state, options);
  ida->CalcInitialConditions(t_first_output, state);
  const double residual = ConstraintResidual(0.0, state->y);
  std::ostringstream note;
  note << "IDACalcIC: max |g|/F* = " << std::fixed << residual;
  report->notes.push_back(note.str());
  report->details.emplace_back("initial_constraint_residual", residual);
  return ida;
}

void DaeFormulation::Residual(double tau, const double* y, const double* yp, double* f) {
  system_.Rhs(tau, y, nullptr, f);  // differential rows: f_d; algebraic rows: g
  for (int i = 0; i < size(); ++i) {
    if (ids_[i] == 1.0) f[i] = yp[i] - f[i];
  }
}

namespace {

// Ball j's algebraic rows g(z) = 0 (z: its scaled (x, r)) with every other entry of y held.
class BallRoot {
 public:
  BallRoot(const BearingSystem& system, int j, double tau, double* y)
      : system_(system), j_(j), tau_(tau), y_(y),
        x_(system.layout().Ball(j) + system.layout().Axial()),
        r_(system.layout().Ball(j) + system.layout().Radial()) {}
  Eigen::Vector2d z() const { return {y_[x_], y_[r_]}; }
  void set(const Eigen::Vector2d& z) {
    y_[x_] = z(0);
    y_[r_] = z(1);
  }
  // |g|∞ below which the balance counts as solved (g/F*; Newton ends near 1e-13).
  static constexpr double kTolerance = 1e-11;

  // Newton from the current z, at most 10 iterations: true if it converged (z then the root).
  bool Newton() {
    for (int it = 0; it < 10; ++it) {
      Evaluate();
      if (!g_.allFinite()) return false;
      if (g_.lpNorm<Eigen::Infinity>() < kTolerance) return true;
      set(z() - jac_.partialPivLu().solve(g_));
    }
    Evaluate();
    return g_.lpNorm<Eigen::Infinity>() < kTolerance;
  }

  // Pseudo-transient continuation from the current z: backward Euler steps of dz/ds = g(z),
  // (I/Δ − ∂g/∂z) δ = g, Δ × 1.5 after each step and ÷ 4 when the step would go against g (a
  // repelling direction); Newton once Δ is large. True if it reached a root.
  bool Relax() {
    Evaluate();
    double step = 1.0 / std::max(jac_.norm(), 1e-12);
    for (int it = 0; it < 500; ++it) {
      if (!g_.allFinite()) return false;
      if (g_.lpNorm<Eigen::Infinity>() < kTolerance) return true;
      const Eigen::Vector2d delta =
          (Eigen::Matrix2d::Identity() / step - jac_).partialPivLu().solve(g_);
      if (!(delta.dot(g_) > 0.0)) {
        step *= 0.25;
        continue;
      }
      set(z() + delta);
      step = std::min(1.5 * step, 1e12);
      Evaluate();
    }
    return false;
  }

 private:
  void Evaluate() { system_.BallAlgebraicBlock(j_, tau_, y_, &g_, &jac_); }

  const BearingSystem& system_;
  int j_;
  double tau_;
  double* y_;
  int x_, r_;
  Eigen::Vector2d g_;
  Eigen::Matrix2d jac_;
};

}  // namespace

bool DaeFormulation::RejoinAlgebraic(double* tau, double tau_max, double* y, double* yp,
                                     std::string* note) {
  const StateLayout& l = layout();
  const int n = size();
  // 1e-4 T* ahead, at most half-way to τ_max, so that IDA has an interval left to restart over.
  const double d = std::min(1e-4, 0.5 * (tau_max - *tau));
  if (!(d > 0.0)) return false;
  std::vector<double> trial(y, y + n);
  for (int i = 0; i < n; ++i) {
    if (ids_[i] == 1.0) trial[i] += d * yp[i];
  }
  std::ostringstream what;
  what << "t = " << (*tau + d) * system_.scales().time << " s: ";
  std::vector<int> lost;
  for (int j = 0; j < l.balls(); ++j) {
    BallRoot ball(system_, j, *tau + d, trial.data());
    if (!ball.Newton()) lost.push_back(j);
  }
  if (lost.empty()) {
    what << "IDA's corrector failed with every ball's equilibrium solvable; it restarts there";
  } else {
    what << "the equilibrium of ball";
  }
  const double um = system_.scales().length * 1e6;
  for (const int j : lost) {
    const int x = l.Ball(j) + l.Axial(), r = l.Ball(j) + l.Radial();
    BallRoot ball(system_, j, *tau + d, trial.data());
    ball.set(Eigen::Vector2d(y[x], y[r]));
    if (!ball.Relax()) return false;
    what << " " << j + 1 << " (dx " << (trial[x] - y[x]) * um << " um, dr "
         << (trial[r] - y[r]) * um << " um)";
  }
  if (!lost.empty()) {
    what << " ended at a fold of its balance; the DAE restarts on the branch it relaxes to";
  }
  for (int i = 0; i < n; ++i) {
    y[i] = trial[i];
    if (ids_[i] == 0.0) yp[i] = 0.0;
  }
  *tau += d;
  *note = what.str();
  return true;
}

Eigen::VectorXd DaeFormulation::DerivativeGuess(double tau, const Eigen::VectorXd& y) const {
  Eigen::VectorXd yp(size());
  system_.Rhs(tau, y.data(), nullptr, yp.data());
  for (int i = 0; i < size(); ++i) {
    if (ids_[i] == 0.0) yp(i) = 0.0;
  }
  return yp;
}

double DaeFormulation::ConstraintResidual(double tau, const Eigen::VectorXd& y) const {
  Eigen::VectorXd f(size());
  system_.Rhs(tau, y.data(), nullptr, f.data());
  double worst = 0.0;
  for (int i = 0; i < size(); ++i) {
    if (ids_[i] == 0.0) worst = std::max(worst, std::fabs(f(i)));
  }
  return worst;
}

Eigen::VectorXd DaeFormulation::EquilibriumState(double tau, const Eigen::VectorXd& y,
                                                 const QuasiStaticSolution& qs) const {
  Eigen::VectorXd out = y;
  BallPositions z = system_.QuasiStaticBallPositions(qs);
  system_.SolveBallPositions(tau, out.data(), &z);
  system_.StoreBallPositions(z, out.data());
  return out;
}

Eigen::MatrixXd DaeFormulation::ReducedJacobian(double tau, const Eigen::VectorXd& y,
                                                std::vector<int>* rows) const {
  std::vector<double> values(system_.jacobian_pattern().nonzeros());
  system_.Jacobian(tau, y.data(), values.data());
  const Eigen::MatrixXd j(system_.jacobian_pattern().ToMatrix(values.data()));
  std::vector<int> d, a;
  for (int i = 0; i < size(); ++i) (ids_[i] == 1.0 ? d : a).push_back(i);
  auto block = [&j](const std::vector<int>& r, const std::vector<int>& c) {
    Eigen::MatrixXd m(r.size(), c.size());
    for (size_t p = 0; p < r.size(); ++p) {
      for (size_t q = 0; q < c.size(); ++q) m(p, q) = j(r[p], c[q]);
    }
    return m;
  };
  if (rows) *rows = d;
  return block(d, d) - block(d, a) * block(a, a).partialPivLu().solve(block(a, d));
}

void DaeFormulation::Jacobian(double tau, double cj, const double* y, const double*,
                              double* values) {
  system_.Jacobian(tau, y, values);  // ∂f_d/∂y and ∂g/∂y
  const SparsePattern& p = system_.jacobian_pattern();
  for (int col = 0; col < p.size(); ++col) {
    for (long k = p.column_starts()[col]; k < p.column_starts()[col + 1]; ++k) {
      const int row = p.rows()[k];
      if (ids_[row] == 1.0) values[k] = -values[k] + (row == col ? cj : 0.0);
    }
  }
}

std::complex<double> LargestConstrainedEigenvalue(const BearingModel& model,
                                                  const QuasiStaticSolution& start) {
  DynamicsOptions rapidreb;
  rapidreb.dae_constraint = BallConstraint::kRapidreb;
  const DaeFormulation dae(model, rapidreb, start);
  const Eigen::VectorXd y = dae.EquilibriumState(0.0, dae.system().InitialState(start), start);
  const Eigen::VectorXcd l_eig =
      Eigen::EigenSolver<Eigen::MatrixXd>(dae.ReducedJacobian(0.0, y)).eigenvalues();
  int k = 0;
  l_eig.cwiseAbs().maxCoeff(&k);
  return l_eig(k) / dae.system().scales().time;
}

Eigen::VectorXd TypicalStateMagnitudes(const StateLayout& l) {
  Eigen::VectorXd t(l.size());
  for (int j = 0; j < l.balls(); ++j) {
    double* b = t.data() + l.Ball(j);
    b[l.OrbitAngle()] = 1e-2;                                             // rad
    b[l.OrbitRate()] = 1e-3;                                              // × 1/T* ≈ 8 rad/s
    for (int k = 0; k < 3; ++k) b[l.Spin() + k] = 1.0;                    // × 1/T* ≈ 8e3 rad/s
    if (l.Axial() >= 0) b[l.Axial()] = b[l.Radial()] = 1e-3;              // × L* ≈ 10 µm
    if (l.AxialRate() >= 0) b[l.AxialRate()] = b[l.RadialRate()] = 1e-3;  // × V* ≈ 0.08 m/s
  }
  double* c = t.data() + l.Cage();
  for (int k = 0; k < 3; ++k) c[CageSlice::kPosition + k] = c[CageSlice::kVelocity + k] = 1e-2;
  for (int k = 0; k < 4; ++k) c[CageSlice::kQuaternion + k] = 1.0;
  for (int k = 0; k < 3; ++k) c[CageSlice::kBodyRate + k] = 1e-1;
  auto ring = [&](int offset, bool tilt) {
    double* r = t.data() + offset;
    for (int k = 0; k < 3; ++k) r[RingSlice::kPosition + k] = r[RingSlice::kVelocity + k] = 1e-3;
    if (tilt) {
      r[RingSlice::kTilt] = r[RingSlice::kTilt + 1] = 1e-4;
      r[RingSlice::kTiltRate] = r[RingSlice::kTiltRate + 1] = 1e-3;
    }
  };
  if (l.free_ring()) ring(l.Ring(), l.free_tilt());
  if (l.free_outer_ring()) ring(l.OuterRing(), true);
  return t;
}

}  // namespace rebdyn
