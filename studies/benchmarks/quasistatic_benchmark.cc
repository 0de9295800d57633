// Quasi-static solve of the engine bearing (issue 3; goal ≤ 2 ms for the solve on one core).
// Reports wall time per solve and the KINSOL iterations as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "src/base/errors.h"
#include "src/io/case_reader.h"
#include "src/quasistatic/analysis.h"

namespace rebdyn {
namespace {

const std::string kCase = std::string(REBDYN_SOURCE_DIR) + "/data/cases/engine_100mm.yaml";

void BM_QuasiStatic(benchmark::State& state, SpeedHypothesis hypothesis, int strips, int points) {
  BearingCase c = ReadCaseFile(kCase);
  c.solver.traction_strips = strips;
  c.solver.traction_points = points;
  const BearingModel model(c, QuasiStaticModelOptions(c));
  QuasiStaticOptions options;
  options.speed_hypothesis = hypothesis;
  long iterations = 0;
  int pseudo = 0;
  for (auto _ : state) {
    const QuasiStaticSolution s = SolveQuasiStatic(model, options);
    iterations = s.total_iterations;
    pseudo = s.pseudo_steps;
    benchmark::DoNotOptimize(s.cage_speed);
  }
  state.counters["kinsol_iterations"] = static_cast<double>(iterations);
  state.counters["pseudo_steps"] = pseudo;
}

BENCHMARK_CAPTURE(BM_QuasiStatic, outer_race_control, SpeedHypothesis::kOuterRaceControl, 24, 4)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_QuasiStatic, traction_24x4, SpeedHypothesis::kTraction, 24, 4)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_QuasiStatic, traction_8x2, SpeedHypothesis::kTraction, 8, 2)
    ->Unit(benchmark::kMillisecond);

// Pseudo-transient settings of the traction solution (issue 11 target: ≤ 50 ms): Newton
// iterations per pseudo-step (0: each solved to convergence, the fallback path), the initial
// pseudo-time step Δτ_0 [s] of that path and the scaled residual at which plain Newton takes
// over; counters
// give the iterations and the largest change of a ball load and of the cage speed against the
// default settings' solution (relative), so that a faster setting shows what it costs.
void BM_PseudoTransient(benchmark::State& state, int iterations, double time_step,
                        double switch_residual) {
  const BearingCase c = ReadCaseFile(kCase);
  const BearingModel model(c, QuasiStaticModelOptions(c));
  const QuasiStaticSolution reference = SolveQuasiStatic(model, QuasiStaticOptions{});
  QuasiStaticOptions options;
  options.pseudo_newton_iterations = iterations;
  (iterations > 0 ? options.short_pseudo_time_step : options.pseudo_time_step) = time_step;
  options.pseudo_switch_residual = switch_residual;
  QuasiStaticSolution s;
  for (auto _ : state) {
    try {
      s = SolveQuasiStatic(model, options);
    } catch (const SolverError& e) {
      state.SkipWithError(e.what());  // the setting fails: say so and go on with the others
      return;
    }
    benchmark::ClobberMemory();
  }
  double load = 0.0;
  for (size_t j = 0; j < s.balls.size(); ++j) {
    load = std::max(load, std::fabs(s.balls[j].inner.load - reference.balls[j].inner.load) /
                              reference.balls[j].inner.load);
  }
  state.counters["kinsol_iterations"] = static_cast<double>(s.total_iterations);
  state.counters["pseudo_steps"] = s.pseudo_steps;
  state.counters["load_change"] = load;
  state.counters["cage_speed_change"] =
      std::fabs(s.cage_speed - reference.cage_speed) / reference.cage_speed;
}

BENCHMARK_CAPTURE(BM_PseudoTransient, default, 0, 1e-6, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PseudoTransient, short_steps, 1, 1e-5, 1e-6)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PseudoTransient, dt_1e-6, 1, 1e-6, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PseudoTransient, dt_1e-4, 1, 1e-4, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PseudoTransient, switch_1e-4, 1, 1e-5, 1e-4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PseudoTransient, two_iterations, 2, 1e-5, 1e-6)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PseudoTransient, converged_dt_1e-4, 0, 1e-4, 1e-6)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PseudoTransient, converged_dt_1e-3_switch_1e-2, 0, 1e-3, 1e-2)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rebdyn

BENCHMARK_MAIN();
