// IDA's options against what they cost and what they change (issue 11 item 3): the engine
// bearing (or CASE), `dae` with the complete balance over REVS shaft revolutions at the case's
// rtol, once per variant of the SUNDIALS settings (maximum BDF order, Newton iterations per step,
// the nonlinear convergence coefficient, the c_j change that triggers a new Jacobian). Per
// variant: steps, residuals, Jacobians, Newton iterations and failures per revolution; the cost
// in residual-equivalents, residuals + Jacobians × (the Jacobian's cost in residuals, timed in this
// run), which does not depend on what else the machine runs; and the change of the mean cage
// speed and of the RMS pocket force over the second half against the default variant.
// Usage: ida_options [CASE.yaml] [REVS] [FILTER] (FILTER: run the default and the variants whose
// name contains it)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "src/dynamics/formulations.h"
#include "src/io/case_reader.h"
#include "src/numerics/ida_integrator.h"
#include "src/quasistatic/analysis.h"

namespace {

using namespace rebdyn;

struct Variant {
  const char* name;
  int max_order{5};
  int max_nonlinear_iterations{4};
  double nonlinear_convergence_coefficient{0.33};
  double delta_cj_setup{0.9};
  // IDA root functions at the pockets' contact onset (every ball's gap h = 0): kNone, stop at
  // each root only (kStop), or stop and restart IDA there (kRestart, a fresh BDF history).
  enum class PocketRoots { kNone, kStop, kRestart } pocket_roots{PocketRoots::kNone};
};

struct Outcome {
  IntegratorStats stats;
  double wall{0};
  double cage_speed{0};  // mean over the second half [rad/s]
  double pocket_rms{0};  // RMS of every pocket's force over the second half [N]
};

Outcome Run(const BearingModel& model, const QuasiStaticSolution& qs, const Variant& v,
            double revs) {
  const BearingCase& c = model.input();
  DaeFormulation dae(model, DynamicsOptions{}, qs);
  const BearingSystem& system = dae.system();
  IntegratorOptions io;
  io.rtol = c.solver.rtol;
  io.atol = io.rtol * TypicalStateMagnitudes(system.layout());
  io.max_order = v.max_order;
  io.max_nonlinear_iterations = v.max_nonlinear_iterations;
  io.nonlinear_convergence_coefficient = v.nonlinear_convergence_coefficient;
  io.delta_cj_setup = v.delta_cj_setup;
  const double tau_rev = 2.0 * std::numbers::pi / c.operating.inner_speed / system.scales().time;
  const auto start = std::chrono::steady_clock::now();
  IntegratorState state;
  StartReport report;
  auto ida = dae.Start("ida", io, c.solver.output_interval, qs, &state, &report);
  if (v.pocket_roots != Variant::PocketRoots::kNone) {
    const int balls = system.layout().balls();
    const double length = system.scales().length;
    dynamic_cast<IdaIntegrator&>(*ida).SetRootFunctions(
        balls,
        [&system, balls, length](double t, const double* y, double* g) {
          for (int j = 0; j < balls; ++j)
            g[j] = system.PocketDiagnostics(j, t, y, nullptr).gap / length;
        },
        v.pocket_roots == Variant::PocketRoots::kRestart);
  }
  const long samples = static_cast<long>(revs * tau_rev / c.solver.output_interval);
  Outcome out;
  double speed_sum = 0.0, pocket_sum = 0.0;
  long counted = 0, pocket_count = 0;
  for (long k = 1; k <= samples; ++k) {
    ida->Advance(k * c.solver.output_interval, &state);
    if (2 * k < samples) continue;
    const BearingObservables o = dae.Observe(state);
    speed_sum += system.Cage(state.y.data() + system.layout().Cage()).body_rate(0);
    ++counted;
    for (const auto& ball : o.balls) {
      pocket_sum += ball.pocket.normal_force.squaredNorm();
      ++pocket_count;
    }
  }
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.stats = ida->Stats();
  out.cage_speed = speed_sum / counted;
  out.pocket_rms = std::sqrt(pocket_sum / pocket_count);
  return out;
}

// Seconds per call of f, over at least 0.3 s.
template <typename F>
double TimePerCall(F f) {
  long n = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0.0;
  while (elapsed < 0.3) {
    f();
    ++n;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return elapsed / n;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 && argv[1][0] != 0
                               ? argv[1]
                               : std::string(REBDYN_SOURCE_DIR) + "/data/cases/engine_100mm.yaml";
  const double revs = argc > 2 ? std::stod(argv[2]) : 7.0;
  const std::string filter = argc > 3 ? argv[3] : "";
  const BearingCase c = ReadCaseFile(path);
  const BearingModel model(c, QuasiStaticModelOptions(c));
  const QuasiStaticSolution qs = SolveQuasiStatic(model);
  // The Jacobian's cost in residuals, at the start.
  DaeFormulation dae(model, DynamicsOptions{}, qs);
  const Eigen::VectorXd y = dae.system().InitialState(qs);
  const Eigen::VectorXd yp = dae.DerivativeGuess(0.0, y);
  Eigen::VectorXd f(y.size());
  std::vector<double> jac(dae.JacobianPattern().nonzeros());
  const double t_residual = TimePerCall([&] { dae.Residual(0.0, y.data(), yp.data(), f.data()); });
  const double t_jacobian =
      TimePerCall([&] { dae.Jacobian(0.0, 1.0, y.data(), yp.data(), jac.data()); });
  const double jacobian_in_residuals = t_jacobian / t_residual;
  std::printf("%s, %g revolutions, rtol %g; one Jacobian = %.1f residuals\n", path.c_str(), revs,
              c.solver.rtol, jacobian_in_residuals);
  const std::vector<Variant> variants = {
      {"default (order 5, 4 iterations, 0.33, dcj 0.9)"},
      {"max order 2", 2},
      {"max order 3", 3},
      {"max order 4", 4},
      {"3 Newton iterations", 5, 3},
      {"6 Newton iterations", 5, 6},
      {"convergence coefficient 0.1", 5, 4, 0.1},
      {"convergence coefficient 1.0", 5, 4, 1.0},
      {"dcj 0.25 (SUNDIALS default)", 5, 4, 0.33, 0.25},
      {"dcj 0.5", 5, 4, 0.33, 0.5},
      {"dcj 0.99 (IDA takes [0, 1))", 5, 4, 0.33, 0.99},
      {"max order 3, coefficient 1.0", 3, 4, 1.0},
      {"roots at pocket onset, stop", 5, 4, 0.33, 0.9, Variant::PocketRoots::kStop},
      {"roots at pocket onset, restart", 5, 4, 0.33, 0.9, Variant::PocketRoots::kRestart},
  };
  std::printf(
      "| variant | steps/rev | residuals/rev | Jacobians/rev | Newton its/rev | conv. fails | "
      "err. fails | restarts | roots/rev | cost/rev [residuals] | cost vs default | wall [s] | "
      "cage speed "
      "change | pocket RMS change |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  Outcome reference;
  double reference_cost = 0.0;
  for (size_t i = 0; i < variants.size(); ++i) {
    if (i > 0 && std::string(variants[i].name).find(filter) == std::string::npos) continue;
    Outcome o;
    try {
      o = Run(model, qs, variants[i], revs);
    } catch (const std::exception& e) {
      std::printf("| %s | failed: %s |\n", variants[i].name, e.what());
      continue;
    }
    const IntegratorStats& s = o.stats;
    const double cost = (s.rhs_evaluations + jacobian_in_residuals * s.jacobian_evaluations) / revs;
    if (i == 0) {
      reference = o;
      reference_cost = cost;
    }
    std::printf(
        "| %s | %.0f | %.0f | %.1f | %.0f | %ld | %ld | %ld | %.1f | %.0f | %.2f | %.2f | %.1e | "
        "%.1e |\n",
        variants[i].name, s.steps / revs, s.rhs_evaluations / revs, s.jacobian_evaluations / revs,
        s.nonlinear_iterations / revs, s.nonlinear_failures, s.error_test_failures, s.restarts,
        s.roots / revs, cost, cost / reference_cost, o.wall,
        o.cage_speed / reference.cage_speed - 1.0, o.pocket_rms / reference.pocket_rms - 1.0);
    std::fflush(stdout);
  }
  return 0;
}
