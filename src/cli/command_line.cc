// The `rebdyn` command line (DESIGN.md §6): CLI11 wiring only; every command is in src/app/.
// Exit codes: 0 ok, 1 bad input, 2 solver failure or a file not written, 130/143 a run
// interrupted by SIGINT/SIGTERM (checkpoint written).
#include "src/cli/command_line.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <map>
#include <sstream>

#include "src/app/calibrate_bearing_command.h"
#include "src/app/calibrate_command.h"
#include "src/app/check_command.h"
#include "src/app/compare_command.h"
#include "src/app/plot_command.h"
#include "src/app/quasistatic_command.h"
#include "src/app/run_command.h"
#include "src/app/spectrum_command.h"
#include "src/app/stiffness_command.h"
#include "src/app/sweep_command.h"
#include "src/base/errors.h"
#include "src/io/checkpoint.h"

namespace rebdyn {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitSolverFailure = 2;

// A number > 0, or >= 0 with `zero_allowed` (NaN and numbers out of range are refused with the
// value given; CLI's PositiveNumber prints the largest double instead, NonNegativeNumber lets
// NaN through).
CLI::Validator NumberFromZero(bool zero_allowed) {
  const std::string range = zero_allowed ? ">= 0" : "> 0";
  return CLI::Validator(
      [zero_allowed, range](std::string& text) -> std::string {
        try {
          size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && (v > 0.0 || (zero_allowed && v == 0.0))) return {};
        } catch (const std::exception&) {
        }
        return "must be a number " + range + ", got " + text;
      },
      range);
}
const CLI::Validator kPositive = NumberFromZero(false);
const CLI::Validator kNonNegative = NumberFromZero(true);

}  // namespace

void AddCalibrateOptions(CLI::App* sub, CalibrateCommandOptions* opts) {
  sub->add_option("DATA", opts->data_path,
                  "traction data CSV (header: srr|slip_m_s, traction, pressure_Pa|load_N, "
                  "speed_m_s, temp_K[, weight|sigma, film_m, condition])")
      ->required();
  std::vector<std::string> models = {kAutoModel};
  models.insert(models.end(), kCalibrationModels.begin(), kCalibrationModels.end());
  sub->add_option("--model", opts->model,
                  "model to fit (auto: every model, compared, the best held-out one written): " +
                      ChoiceList(models))
      ->required()
      ->check(CLI::IsMember(models));
  sub->add_option("--out", opts->out_path, "write the calibrated lubricant file (YAML)");
  sub->add_option("--plot", opts->plot_path,
                  "draw measured points, fitted curves and residuals to this PNG (python3, "
                  "matplotlib)");
  sub->add_option(
      "--fit-csv", opts->fit_csv,
      "write STEM_points.csv and STEM_curves.csv (default with --plot: beside the PNG)");
  sub->add_option("--loss", opts->loss, "robust loss: " + ChoiceList(kCalibrationLosses))
      ->capture_default_str()
      ->check(CLI::IsMember(kCalibrationLosses));
  sub->add_option("--loss-scale", opts->loss_scale,
                  "loss scale in traction-coefficient units; 0 = automatic (1.345 or 2.385 "
                  "times the MAD noise estimate)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--skip-bad", opts->skip_bad, "skip bad data rows (each is reported)");
  sub->add_option("--lubricant", opts->lubricant,
                  "base lubricant (viscosity law, K_f, fallback): NAME in data/lubricants or "
                  "FILE.yaml")
      ->capture_default_str();
  sub->add_option("--rx", opts->rx, "rig reduced radius in the rolling direction R_x [m]")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("--ry", opts->ry, "rig reduced radius across the rolling direction R_y [m]")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("--reduced-modulus", opts->reduced_modulus, "rig reduced modulus E' [Pa]")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("--film", opts->film,
                  "film model when the data have no film_m: " + ChoiceList(kCalibrationFilms))
      ->capture_default_str()
      ->check(CLI::IsMember(kCalibrationFilms));
  sub->add_option("--contact-average", opts->contact_average,
                  "where the local law is evaluated: hertz (average over the contact) | max | "
                  "mean pressure")
      ->capture_default_str()
      ->check(CLI::IsMember(kCalibrationAverages));
  sub->add_option("--averaging-nodes", opts->averaging_nodes,
                  "Gauss-Legendre nodes of the contact average")
      ->capture_default_str();
  sub->add_option("--reference-speed", opts->reference_speed,
                  "V_R [m/s] of the lubricant model (fixed); 0 = base lubricant's, else the "
                  "geometric mean of the test speeds")
      ->capture_default_str();
  sub->add_option("--condition", opts->condition,
                  "gupta: write this condition's curve (1-based); 0 = one curve fitted to all")
      ->capture_default_str();
  sub->add_option("--starts", opts->starts, "initial guesses tried")->capture_default_str();
  sub->add_flag("--no-validation", opts->no_validation,
                "skip the leave-one-condition-out / k-fold validation");
  sub->add_option("--folds", opts->folds, "k of the Gupta k-fold validation")
      ->capture_default_str();
}

int RunCommandLine(int argc, char** argv) {
  CLI::App app{"rebdyn — dynamics of high-speed rolling-element (ball) bearings"};
  app.set_version_flag("--version", std::string("rebdyn ") + RebdynVersion() + " (git commit " +
                                        RebdynGitCommit() + ")");
  app.require_subcommand(1);
  std::string case_path;
  CLI::App* check = app.add_subcommand("check", "validate a case file, print derived geometry");
  check->add_option("CASE", case_path, "case file (YAML)")->required();

  QuasiStaticCommandOptions qs;
  CLI::App* quasistatic = app.add_subcommand(
      "quasistatic", "quasi-static (Jones–Harris) solution: loads, films, losses, life, fits");
  quasistatic->add_option("CASE", qs.case_path, "case file (YAML)")->required();
  quasistatic->add_option("--json", qs.json_path, "write the solution as JSON to this file");
  const std::map<std::string, SpeedHypothesis> hypotheses{
      {"traction", SpeedHypothesis::kTraction},
      {"outer", SpeedHypothesis::kOuterRaceControl},
      {"inner", SpeedHypothesis::kInnerRaceControl}};
  quasistatic
      ->add_option("--speeds", qs.hypothesis,
                   "ball and cage speeds: traction balance (default) or outer/inner race control")
      ->transform(CLI::CheckedTransformer(hypotheses, CLI::ignore_case));
  quasistatic->add_flag("--traction-uncertainty", qs.traction_uncertainty,
                        "propagate the lubricant file's traction.covariance to cage speed, skid, "
                        "power loss and ball spin/roll (value ± 1 sigma, linearised exactly)");

  StiffnessCommandOptions stiff;
  CLI::App* stiffness = app.add_subcommand(
      "stiffness", "5x5 inner-ring stiffness at the quasi-static equilibrium, over speeds");
  stiffness->add_option("CASE", stiff.case_path, "case file (YAML)")->required();
  stiffness->add_option("--json", stiff.json_path,
                        "write the matrices and a ROSS BearingElement table as JSON to this file");
  stiffness->add_option("--ross-table", stiff.ross_table_path,
                        "write ROSS BearingElement coefficients per speed as CSV to this file");
  stiffness
      ->add_option("--speeds", stiff.speeds_rpm,
                   "inner-ring speeds [rpm], comma-separated (default: the case's)")
      ->delimiter(',');
  stiffness
      ->add_option("--hypothesis", stiff.hypothesis,
                   "ball and cage speeds: traction balance (default) or outer/inner race control")
      ->transform(CLI::CheckedTransformer(hypotheses, CLI::ignore_case));

  std::string run_case;
  RunOptions run;
  // The command as given (arguments with spaces or quotes in single quotes): run provenance.
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a.find_first_of(" '\"\t\\$") != std::string::npos) {
      std::string q = "'";
      for (const char ch : a) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
      a = q + "'";
    }
    run.command_line += (i > 0 ? " " : "") + a;
  }
  run.formulation.clear();  // the case's
  run.integrator.clear();   // the formulation's
  CLI::App* run_cmd = app.add_subcommand("run", "dynamic simulation from the quasi-static start");
  run_cmd->add_option("CASE", run_case, "case file (YAML)")->required();
  run_cmd
      ->add_option("--formulation", run.formulation,
                   "auto | dae | constrained | full (default: the case's solver.formulation; auto "
                   "chooses from the start's stiffness and load zone and says why in run.log)")
      ->check(CLI::IsMember({"auto", "dae", "constrained", "full"}));
  run_cmd
      ->add_option("--integrator", run.integrator,
                   "erk (ARKODE) | bdf (CVODE + KLU) for full; ida (IDA + KLU) for dae "
                   "(default: ida for dae, bdf for full)")
      ->check(CLI::IsMember({"erk", "bdf", "ida"}));
  // Given numbers must be positive (0 and nan would silently mean "the case's value").
  auto* revs = run_cmd->add_option("--revs", run.revolutions, "shaft revolutions to simulate")
                   ->check(kPositive);
  run_cmd->add_option("--t-end", run.end_time, "simulated time [s]")
      ->excludes(revs)
      ->check(kPositive);
  run_cmd
      ->add_option("--output-interval", run.output_interval,
                   "time between output rows [s] (default: the case's solver.output_interval "
                   "× T*)")
      ->check(kPositive);
  run_cmd
      ->add_option("--output-digits", run.output_digits,
                   "significant digits kept per value of timeseries.h5: 2..7 float32, 8..16 "
                   "float64, 16 every double (default 4)")
      ->check(CLI::Range(2, 16));
  run_cmd
      ->add_option("--settle", run.settle_revolutions,
                   "steady-state statistics from this shaft revolution on (default: after the "
                   "transient, detected from the cage speed)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_option("--rtol", run.rtol, "relative tolerance (default: the case's solver.rtol)")
      ->check(kPositive);
  run_cmd
      ->add_option("--threads", run.threads,
                   "threads over the balls (default: the case's solver.threads, 1 unless given; "
                   "0 there: every core); results do not depend on it")
      ->check(CLI::Range(1, 1024));
  run_cmd->add_option("--out", run.output_dir, "output directory (default out/<case name>)");
  run_cmd->add_flag("--csv", run.csv, "also write timeseries.csv");
  run_cmd
      ->add_option("--checkpoint-every", run.checkpoint_every,
                   "write DIR/checkpoint.json every N shaft revolutions (segment boundaries)")
      ->check(CLI::NonNegativeNumber);
  std::string resume_dir;
  auto* resume = run_cmd->add_option(
      "--resume", resume_dir, "continue the run in DIR from its checkpoint (bit-identical output)");
  run_cmd
      ->add_flag("--overwrite", run.overwrite,
                 "replace the run output already in --out (without it such a folder is refused)")
      ->excludes(resume);
  run_cmd->add_flag("!--no-progress", run.progress, "no progress bar");

  CalibrateCommandOptions cal;
  CLI::App* calibrate =
      app.add_subcommand("calibrate", "fit traction models to measured traction curves");
  AddCalibrateOptions(calibrate, &cal);

  CalibrateBearingOptions bearing;
  CLI::App* calibrate_bearing = app.add_subcommand(
      "calibrate-bearing",
      "fit lubricant traction parameters to bearing measurements (cage speed, torque or power "
      "loss over speeds and loads) by the quasi-static traction balance");
  calibrate_bearing
      ->add_option("MEAS", bearing.measurements_path,
                   "measurement CSV (header: inner_speed_rpm, axial_load_N, radial_load_N, "
                   "cage_speed_rpm, cage_speed_sigma_rpm[, outer_speed_rpm, torque_Nm, "
                   "torque_sigma_Nm, power_loss_W, power_loss_sigma_W]); with --synthetic the "
                   "file written")
      ->required();
  calibrate_bearing->add_option("--case", bearing.case_path, "case file (YAML)")->required();
  calibrate_bearing->add_option("--params", bearing.parameters,
                                "traction parameters to fit: keys of the lubricant's traction "
                                "section (e.g. viscosity temperature_coefficient)");
  calibrate_bearing->add_option("--start", bearing.start,
                                "start values, one per --params, in their units (default: the "
                                "case lubricant's)");
  calibrate_bearing->add_option("--out", bearing.out_path,
                                "write the fitted lubricant file (with traction.covariance)");
  calibrate_bearing->add_option("--json", bearing.json_path, "write the fit as JSON");
  calibrate_bearing->add_option("--max-iterations", bearing.max_iterations, "Ceres iterations")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  calibrate_bearing->add_flag("--synthetic", bearing.synthetic,
                              "write SYNTHETIC measurements of the case's own lubricant to MEAS "
                              "(labelled so) instead of fitting");
  calibrate_bearing->add_option("--speeds", bearing.speeds_rpm, "--synthetic: inner-ring speeds [rpm]")
      ->delimiter(',');
  calibrate_bearing->add_option("--axial-loads", bearing.axial_loads, "--synthetic: axial loads [N]")
      ->delimiter(',');
  calibrate_bearing->add_option("--radial-loads", bearing.radial_loads,
                                "--synthetic: radial loads [N]")
      ->delimiter(',');
  calibrate_bearing->add_option("--sigma-cage-rpm", bearing.sigma_cage_rpm,
                                "--synthetic: noise sigma of the cage speed [rpm]");
  calibrate_bearing->add_option("--sigma-power-w", bearing.sigma_power_w,
                                "--synthetic: noise sigma of the power loss [W] (0: no column)");
  calibrate_bearing->add_option("--sigma-torque-nm", bearing.sigma_torque_nm,
                                "--synthetic: noise sigma of the torque [N m] (0: no column)");
  calibrate_bearing->add_option("--seed", bearing.seed, "--synthetic: seed of the noise")
      ->capture_default_str();

  std::string plot_dir;
  CLI::App* plot = app.add_subcommand(
      "plot", "PNG figures (seed Figs. 6–14) from a run, or maps of a sweep's table");
  plot->add_option("DIR", plot_dir, "output directory of a run or a sweep")->required();
  int plot_ball = 1;
  plot->add_option("--ball", plot_ball, "ball (and pocket) of the per-ball figures 6-8")
      ->check(CLI::PositiveNumber);

  CompareCommandOptions cmp;
  CLI::App* compare = app.add_subcommand(
      "compare", "steady-state statistics of runs side by side (relative to the first), plots");
  compare->add_option("DIRS", cmp.dirs, "run output folders (the first is the reference)")
      ->required()
      ->expected(2, 1000);
  compare->add_option("--out", cmp.out, "folder of compare.json, compare.csv, plots/")
      ->capture_default_str();
  compare
      ->add_option("--settle", cmp.settle_revolutions,
                   "statistics from this shaft revolution on (default: the latest transient "
                   "detected in any run)")
      ->check(CLI::NonNegativeNumber);
  compare->add_option("--case", cmp.case_path, "case of runs without provenance in summary.json");
  compare->add_flag("!--no-plot", cmp.plot, "no PNG");

  SpectrumCommandOptions spec;
  CLI::App* spectrum =
      app.add_subcommand("spectrum",
                         "Welch spectra of a run's cage motion and forces, peaks labelled with the "
                         "bearing's kinematic frequencies");
  spectrum->add_option("DIR", spec.dir, "output directory of a run")->required();
  spectrum
      ->add_option("--segment", spec.segment_length,
                   "samples per Welch segment (even, >= 8; default: the largest power of two "
                   "<= half the rows analysed)")
      ->check(CLI::Range(8, 1 << 30));
  spectrum
      ->add_option("--from-rev", spec.from_revolution,
                   "analyse the rows after this many shaft revolutions (default: the summary's "
                   "settle_time_s, else skip the first 20 % of the run)")
      ->check(kNonNegative);
  spectrum->add_option("--case", spec.case_path,
                       "case file of the run (default: the one named in timeseries.h5)");
  spectrum->add_option("--peaks", spec.max_peaks, "peaks listed per signal")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  spectrum->add_flag("!--no-plot", spec.plot, "no PNGs (DIR/plots/spectrum.png)");

  SweepOptions sweep_opts;
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "run a case over a grid, lists or random samples of its keys (all cores, or the ranks of "
      "mpirun -n N) into one table");
  sweep->add_option("SWEEP", sweep_opts.sweep_file, "sweep file (YAML)")->required();
  sweep->add_option("--out", sweep_opts.out_dir,
                    "sweep folder (default out/<sweep file name>): points/NNNN/, sweep.csv, "
                    "sweep.h5, sweep.json");
  sweep
      ->add_option("--jobs", sweep_opts.jobs,
                   "points run at once without MPI (default: every core)")
      ->check(CLI::Range(1, 4096));
  sweep->add_flag("--overwrite", sweep_opts.overwrite,
                  "start over: delete the points and table already in the sweep folder");
  sweep->add_flag("--retry-failed", sweep_opts.retry_failed,
                  "run the points that failed before again (finished ones are skipped)");
  sweep->add_flag("!--no-progress", sweep_opts.progress, "no progress line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (*check) return RunCheckCommand(case_path);
    if (*quasistatic) return RunQuasiStaticCommand(qs);
    if (*stiffness) return RunStiffnessCommand(stiff);
    if (*run_cmd) {
      if (!resume_dir.empty()) {
        run.resume = true;
        run.output_dir = resume_dir;
      }
      return RunRunCommand(run_case, run);
    }
    if (*plot) return RunPlotCommand(plot_dir, plot_ball);
    if (*spectrum) return RunSpectrumCommand(spec, std::cout, std::cerr);
    if (*compare) return RunCompareCommand(cmp, std::cout, std::cerr);
    if (*calibrate) return RunCalibrateCommand(cal);
    if (*calibrate_bearing) {
      std::ostringstream command;
      for (int i = 0; i < argc; ++i) command << (i > 0 ? " " : "") << argv[i];
      bearing.command_line = command.str();
      return RunCalibrateBearingCommand(bearing, std::cout, std::cerr);
    }
    if (*sweep) return RunSweepCommand(sweep_opts);
  } catch (const InputError& e) {
    for (const auto& p : e.problems()) std::cerr << "error: " << p << "\n";
    std::cerr << e.problems().size() << " problem(s) found; nothing was run.\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const SolverError& e) {
    std::cerr << "solver failure: " << e.what() << "\n";
    return kExitSolverFailure;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitSolverFailure;
  }
  return kExitOk;
}

}  // namespace rebdyn
