#include "src/app/run_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <thread>
#include <tuple>
#include <utility>

#include "src/analysis/steady_state.h"
#include "src/app/progress.h"
#include "src/app/steady_reference.h"
#include "src/base/errors.h"
#include "src/base/units.h"
#include "src/dynamics/formulation_choice.h"
#include "src/io/atomic_write.h"
#include "src/io/case_reader.h"
#include "src/io/checkpoint.h"
#include "src/io/run_folder.h"
#include "src/io/run_summary.h"
#include "src/io/time_series.h"
#include "src/numerics/sundials_support.h"
#include "src/quasistatic/analysis.h"

namespace rebdyn {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double SpinToRoll(const BallRaceContact<double>& c) {
  return std::fabs(c.roll) > 0.0 ? c.spin / std::fabs(c.roll) : 0.0;
}

// One output row: the observables in the channels' units.
void FillRow(const BearingObservables& o, const RunStatistics& statistics, const BearingCase& c,
             const RunChannels& ids, TimeSeriesRow* row) {
  auto slot = [row](ChannelId id) { return row->Slot(id); };
  for (size_t j = 0; j < o.balls.size(); ++j) {
    const BallDynamics<double>& d = o.balls[j];
    const BallState<double>& b = o.ball_states[j];
    slot(ids.inner_load)[j] = d.inner.load;
    slot(ids.outer_load)[j] = d.outer.load;
    slot(ids.inner_contact_angle)[j] = d.inner.contact_angle * kRadToDeg;
    slot(ids.outer_contact_angle)[j] = d.outer.contact_angle * kRadToDeg;
    slot(ids.inner_spin_to_roll)[j] = SpinToRoll(d.inner);
    slot(ids.outer_spin_to_roll)[j] = SpinToRoll(d.outer);
    slot(ids.ball_angular_velocity_x)[j] = b.spin(0);
    slot(ids.ball_angular_velocity_y)[j] = b.spin(1);
    slot(ids.ball_angular_velocity_z)[j] = b.spin(2);
    slot(ids.ball_cage_force)[j] = d.pocket.normal_load;
    slot(ids.ball_cage_contact_angle)[j] = d.pocket.contact_angle * kRadToDeg;
    slot(ids.ball_cage_approach)[j] = 1.0 - d.pocket.gap / (0.5 * c.cage.pocket_clearance);
    slot(ids.ball_cage_wear_power)[j] = d.pocket.metal_load * d.pocket.slip_speed;
  }
  // A case without a second land gives that land no force and an infinite film.
  std::vector<double> normal(2, 0.0), traction(2, 0.0),
      film(2, std::numeric_limits<double>::infinity()), wear(2, 0.0), pv(2, 0.0);
  for (size_t k = 0; k < o.lands.size() && k < 2; ++k) {
    const CageLandInteraction<double>& l = o.lands[k];
    normal[k] = l.normal_force;
    traction[k] = l.traction_force;
    film[k] = l.min_clearance;
    wear[k] = l.metal_load * l.slip_speed;
    pv[k] =
        l.normal_force / (2.0 * c.cage.lands[k].cage_radius * c.cage.lands[k].width) * l.slip_speed;
  }
  row->Set(ids.cage_land_wear_power, wear);
  row->Set(ids.cage_land_pv, pv);
  row->Set(ids.cage_land_normal_force, normal);
  row->Set(ids.cage_land_traction_force, traction);
  row->Set(ids.cage_land_min_film, film);
  const CageState<double>& cage = o.cage;
  const Vec3<double>& w = o.cage_angular_velocity;
  row->Set(ids.cage_position_x, cage.position(0));
  row->Set(ids.cage_position_y, cage.position(1));
  row->Set(ids.cage_position_z, cage.position(2));
  row->Set(ids.cage_velocity_x, cage.velocity(0));
  row->Set(ids.cage_velocity_y, cage.velocity(1));
  row->Set(ids.cage_velocity_z, cage.velocity(2));
  row->Set(ids.cage_orbital_speed, o.cage_orbital_speed);
  row->Set(ids.cage_angular_velocity_x, w(0));
  row->Set(ids.cage_angular_velocity_y, w(1));
  row->Set(ids.cage_angular_velocity_z, w(2));
  row->Set(ids.cage_whirl_ratio, o.cage_whirl_ratio);
  row->Set(ids.cage_skid_ratio, o.cage_skid_ratio);
  row->Set(ids.ring_torque, std::vector<double>{o.inner_torque, o.outer_torque});
  row->Set(ids.inner_ring_force,
           std::vector<double>{o.inner_force(0), o.inner_force(1), o.inner_force(2)});
  row->Set(ids.outer_ring_force,
           std::vector<double>{o.outer_force(0), o.outer_force(1), o.outer_force(2)});
  for (const auto& [ring, position, tilt] :
       {std::tuple{&o.inner_ring, ids.inner_ring_position, ids.inner_ring_tilt},
        std::tuple{&o.outer_ring, ids.outer_ring_position, ids.outer_ring_tilt}}) {
    row->Set(position,
             std::vector<double>{ring->position(0), ring->position(1), ring->position(2)});
    row->Set(tilt, std::vector<double>{ring->tilt(0), ring->tilt(1)});
  }
  row->Set(ids.power_loss, o.power_loss);
  row->Set(ids.power_loss_by_interaction, o.power_by_interaction);
  row->Set(ids.load_slip_integral, statistics.load_slip_integral);
  row->Set(ids.inner_speed, o.inner_speed);
  row->Set(ids.inner_acceleration, o.inner_acceleration);
}

// run.log lines on where the rings start: a prescribed inner ring's position against the
// quasi-static one, a free outer ring's start on its support.
std::vector<std::string> RingStartLines(const BearingSystem& system,
                                        const QuasiStaticSolution& qs) {
  std::vector<std::string> lines;
  auto micrometres = [](const Vec3<double>& v) {
    std::ostringstream s;
    s << "(" << v(0) * 1e6 << ", " << v(1) * 1e6 << ", " << v(2) * 1e6 << ") µm";
    return s.str();
  };
  if (!system.layout().free_ring()) {
    lines.push_back("inner ring prescribed at " + micrometres(system.prescribed_ring_position()) +
                    ", where it carries the applied load (quasi-static: " +
                    micrometres(qs.ring_displacement.head<3>()) + ")");
  }
  if (system.layout().free_outer_ring()) {
    lines.push_back("outer ring free on its housing support, starting at " +
                    micrometres(system.outer_ring_start()) +
                    ", where the support carries the applied loads and the weights; every body "
                    "starts translated with it");
  }
  return lines;
}

std::filesystem::path OutputDir(const BearingCase& c, const RunOptions& options) {
  if (!options.output_dir.empty()) return options.output_dir;
  return std::filesystem::path("out") / std::filesystem::path(c.source_file).stem();
}

RunFolderUse FolderUse(const RunOptions& options) {
  return options.resume      ? RunFolderUse::kResume
         : options.overwrite ? RunFolderUse::kOverwrite
                             : RunFolderUse::kNew;
}

// SIGINT and SIGTERM while a run integrates: the handler only records the signal (and gives the
// next one its default action, so a second Ctrl-C ends the process at once); the run loop ends
// after the current output row, writes a checkpoint and the summary, and exits with 128 + signal.
volatile std::sig_atomic_t g_interrupt = 0;

extern "C" void RecordInterrupt(int signal) { g_interrupt = signal; }

// A signal the process inherited as ignored (a background job of a script) stays ignored.
class InterruptHandlers {
 public:
  InterruptHandlers() {
    g_interrupt = 0;
    Install(SIGINT, &previous_int_);
    Install(SIGTERM, &previous_term_);
  }
  ~InterruptHandlers() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;
  int signal() const { return g_interrupt; }

 private:
  static void Install(int signal, struct sigaction* previous) {
    sigaction(signal, nullptr, previous);
    if (previous->sa_handler == SIG_IGN) return;
    struct sigaction action {};
    action.sa_handler = RecordInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART | SA_RESETHAND;
    sigaction(signal, &action, nullptr);
  }
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

const char* SignalName(int signal) { return signal == SIGINT ? "SIGINT" : "SIGTERM"; }

// What a checkpoint at the end of the run holds when the last output is not on the output grid:
// the run as it was before that partial row (a longer run has no row there).
struct OutputPosition {
  std::int64_t rows{};
  RunStatistics statistics;
  double time{};
  std::vector<double> workspace;
  std::vector<double> interval_peaks;  // the peaks since the last row (Checkpoint::interval_peaks)
};

// One dynamic run, in the order RunDynamics calls it: claim the folder → build → resume (or
// first row) → segments → finish. The integration is in segments of options.segment_revolutions
// shaft revolutions; the integrator restarts at every boundary, and checkpoints are written there.
class DynamicRun {
 public:
  DynamicRun(const BearingCase& c, const RunOptions& options);
  void Build();
  void ResumeOrStart();
  int Segments(const InterruptHandlers& interrupts);
  // Returns the exit code: `exit_code`, or 2 if a file could not be written.
  int Finish(int exit_code);

 private:
  // Shaft revolutions at t [s], through the schedule (docs/physics.md §10.7).
  double Revolutions(double t) const {
    return case_.operating.ShaftAngle(t) / (2.0 * std::numbers::pi);
  }
  // Time of segment boundary b [s]: b × segment_revolutions shaft revolutions.
  double BoundaryTime(long b) const {
    return case_.operating.TimeAtRevolutions(static_cast<double>(b) * segment_revolutions_);
  }
  double Now() const { return state_.t * ts_; }  // [s]
  IntegratorStats stats() const { return previous_segments_ + integrator_->Stats(); }
  void Advance(double t) { AdvanceScaled(t / ts_); }
  void AdvanceScaled(double tau) {
    integrator_->Advance(tau, &state_);
    for (const std::string& note : integrator_->TakeNotes()) log_->Append(note);
  }
  // Integrates up to the schedule's breakpoint t_b [s] and restarts just after it: to the last τ
  // whose t = τ T* is before t_b (the values of the piece that ends there), then τ moves to the
  // first at or after t_b (the next piece's, a change of t by rounding only), where the
  // integrator restarts and a DAE finds its consistent algebraic values (a step moves the balls'
  // equilibrium). Events within tolerance_ of the state are taken at the state.
  void CrossBreakpoint(double t_b);
  // Restarts the integrator at the current state (a segment boundary) and keeps the checkpoint
  // there (written every checkpoint_every boundaries, at the end, and when interrupted).
  void Restart(long k_next, const OutputPosition& position) {
    previous_segments_ = stats();
    integrator_->Reinit(state_);
    boundary_checkpoint_ = CheckpointAt(k_next, position);
  }
  CheckpointOwner Owner() const;
  void ReadCheckpointAndRows(const std::filesystem::path& rows_path);
  void AppendRow(double dt);
  // Adds the row in row_ (at `time` [s]) to the steady-state statistics.
  void AddToStatistics(double time) {
    const TimeSeriesSchema& schema = writer_->schema();
    const std::span<const double> values = row_->values();
    steady_->Add(SampleOf(
        [&](const char* name) {
          const ChannelId id = *schema.Find(name);
          return values.subspan(schema.offset(id), schema.channel(id).width());
        },
        time, case_.operating.ShaftAngle(time)));
  }
  Checkpoint CheckpointAt(long k_next, const OutputPosition& position) const;
  void SaveCheckpoint();
  OutputPosition Position() const {
    return {writer_->rows(), statistics_, t_prev_, formulation_->Workspace(), peaks_};
  }
  // Folds the pocket loads (signed, largest magnitude) and land forces of one instant into
  // peaks_; TrackPeaks does it after every integrator step.
  void FoldPeaks(const std::vector<double>& pockets, const std::vector<double>& lands) {
    for (size_t j = 0; j < pockets.size(); ++j) {
      if (std::fabs(pockets[j]) > std::fabs(peaks_[j])) peaks_[j] = pockets[j];
    }
    for (size_t k = 0; k < lands.size() && k < 2; ++k) {
      double& peak = peaks_[pockets.size() + k];
      peak = std::max(peak, lands[k]);
    }
  }
  void TrackPeaks(double tau, const double* y) {
    formulation_->ContactForces(tau, y, &pocket_scratch_, &land_scratch_);
    FoldPeaks(pocket_scratch_, land_scratch_);
  }
  bool AtBoundary() const { return std::fabs(BoundaryTime(boundary_) - Now()) <= tolerance_; }
  // "kept readable: ..." for a run that could not write a file.
  std::string KeptReadable() const;

  const BearingCase& case_;
  RunOptions options_;  // formulation "auto" resolved by Build
  const std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  const double cpu_start_ = CpuSeconds();
  const std::filesystem::path dir_;
  const RunFolderLock folder_;  // before anything is written into dir_
  std::unique_ptr<RunLog> log_;
  std::string case_hash_;
  nlohmann::json provenance_;  // RunSummary::provenance
  QuasiStaticAnalysis qs_;
  std::unique_ptr<const BearingModel> model_;
  std::unique_ptr<Formulation> formulation_;
  std::unique_ptr<TimeIntegrator> integrator_;
  IntegratorOptions integrator_options_;
  StartReport start_;
  IntegratorState state_;
  IntegratorStats previous_segments_;  // counters of the segments before the current one
  double ts_{};                        // T* [s]
  double end_time_{};                  // [s]
  double dt_out_{};                    // [s]
  double segment_revolutions_{};       // shaft revolutions per segment [-]
  double tolerance_{};                 // [s] events closer than this coincide (1e-9 dt_out)
  std::vector<double> breakpoints_;    // the schedule's [s]
  size_t next_breakpoint_{0};          // index of the first not yet crossed
  long outputs_{};
  RunChannels ids_;
  std::unique_ptr<TimeSeriesWriter> writer_;
  std::unique_ptr<TimeSeriesRow> row_;
  RunStatistics statistics_;
  // Since the last row: per pocket the signed load of largest magnitude, then per land (2) the
  // largest normal force [N]; pocket_scratch_, land_scratch_: TrackPeaks' buffers.
  std::vector<double> peaks_;
  std::vector<double> pocket_scratch_, land_scratch_;
  std::unique_ptr<SteadyStateAccumulator> steady_;
  double t_prev_{0};  // [s] time of the last row
  long k_next_{1};
  long boundary_{1};
  Checkpoint boundary_checkpoint_;          // at the last boundary (t = 0: the start)
  std::optional<double> saved_checkpoint_;  // [s] time of the checkpoint in dir_, if any
  RunExitStatus status_{RunExitStatus::kOk};
  std::string message_;
  std::optional<Checkpoint> checkpoint_;           // resume: what the previous run left
  std::optional<TimeSeriesReader> previous_rows_;  // resume: the rows it wrote
};

DynamicRun::DynamicRun(const BearingCase& c, const RunOptions& options)
    : case_(c),
      options_(options),
      dir_(OutputDir(c, options)),
      folder_(ClaimRunFolder(dir_, FolderUse(options))) {
  log_ = std::make_unique<RunLog>(dir_ / kRunLogFileName);
  log_->Append("rebdyn run " + c.source_file + " (" + c.name + "), formulation " +
               options.formulation + ", integrator " + options.integrator);
}

CheckpointOwner DynamicRun::Owner() const {
  CheckpointOwner o;
  o.rebdyn_version = RebdynVersion();
  o.case_hash = case_hash_;
  o.formulation = options_.formulation;
  o.integrator = options_.integrator;
  o.rtol = integrator_options_.rtol;
  o.output_interval = dt_out_;
  o.output_digits = options_.output_digits;
  o.state_layout = formulation_->layout().Describe();
  o.state_size = formulation_->layout().size();
  o.workspace_size = static_cast<std::int64_t>(formulation_->Workspace().size());
  return o;
}

// Quasi-static start, model, formulation, its integrator at the consistent start, and the
// time-series writer.
void DynamicRun::Build() {
  case_hash_ = CaseTextHash(case_.source_text);
  qs_ = AnalyzeQuasiStatic(case_, QuasiStaticOptions{});
  log_->Append("quasi-static start: cage " + std::to_string(Rpm(qs_.solution.cage_speed)) + " rpm");
  model_ = std::make_unique<const BearingModel>(case_, QuasiStaticModelOptions(case_));
  if (options_.formulation == "auto") {
    const FormulationChoice choice = ChooseFormulation(*model_, qs_.solution);
    options_.formulation = choice.formulation;
    options_.integrator = choice.integrator;
    log_->Append(choice.reason);
    std::cout << choice.reason << "\n";
  }
  DynamicsOptions dynamics;
  dynamics.threads = options_.threads > 0 ? options_.threads
                     : case_.solver.threads > 0
                         ? case_.solver.threads
                         : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  dynamics.dae_constraint = case_.solver.dae_constraint == "rapidreb" ? BallConstraint::kRapidreb
                                                                      : BallConstraint::kComplete;
  log_->Append("threads: " + std::to_string(dynamics.threads));
  if (options_.formulation == "dae") log_->Append("dae constraint: " + case_.solver.dae_constraint);
  formulation_ = MakeFormulation(options_.formulation, *model_, dynamics, qs_.solution);
  const BearingSystem& system = formulation_->system();
  ts_ = system.scales().time;
  const OperatingConditions& op = case_.operating;
  end_time_ = options_.revolutions > 0 ? op.TimeAtRevolutions(options_.revolutions)
              : options_.end_time > 0  ? options_.end_time
                                       : case_.solver.final_time * ts_;
  if (!std::isfinite(end_time_)) {
    throw InputError({FieldProblem("--revs", options_.revolutions, "rev",
                                   "[0, " + FormatValue(Revolutions(op.ScheduleEnd())) +
                                       "]: the schedule stops the shaft after its last point")});
  }
  // --output-interval [s] overrides the case's solver.output_interval [τ].
  const bool given = options_.output_interval > 0;
  dt_out_ = given ? options_.output_interval : std::max(case_.solver.output_interval, 1e-6) * ts_;
  const double output_interval = given ? dt_out_ / ts_ : case_.solver.output_interval;  // [τ]
  log_->Append("output interval: " + FormatValue(dt_out_) + " s" +
               (given ? " (--output-interval)" : " (solver.output_interval × T*)"));
  segment_revolutions_ = std::max(options_.segment_revolutions, 1e-6);
  tolerance_ = 1e-9 * dt_out_;
  breakpoints_ = op.schedule.breakpoints();
  outputs_ = std::max(1L, static_cast<long>(std::ceil(end_time_ / dt_out_ - 1e-9)));
  const double run_revolutions = Revolutions(end_time_);
  if (options_.settle_revolutions >= run_revolutions) {
    throw InputError({FieldProblem(
        "--settle", options_.settle_revolutions, "rev",
        "[0, " + FormatValue(run_revolutions) + "), the shaft revolutions of the run")});
  }
  for (const std::string& line : RingStartLines(system, qs_.solution)) log_->Append(line);
  IntegratorOptions& io = integrator_options_;
  io.rtol = options_.rtol > 0 ? options_.rtol : case_.solver.rtol;
  io.atol = io.rtol * TypicalStateMagnitudes(system.layout());
  io.initial_step = case_.solver.initial_step;
  io.max_step = case_.solver.max_step;
  integrator_ =
      formulation_->Start(options_.integrator, io, output_interval, qs_.solution, &state_, &start_);
  for (const std::string& note : start_.notes) log_->Append(note);
  if (options_.formulation == "constrained") {
    const auto steps =
        std::find_if(start_.details.begin(), start_.details.end(),
                     [](const auto& d) { return d.first == "explicit_stability_steps_per_rev"; });
    if (steps != start_.details.end() && steps->second > 2000.0) {
      std::cerr << "note: " << start_.notes.back()
                << " (traction stiffness); --formulation dae is not bound by it\n";
    }
  }
  provenance_ = {{"rebdyn_version", RebdynVersion()},
                 {"git_commit", RebdynGitCommit()},
                 {"command_line", options_.command_line},
                 {"case_file", case_.source_file},
                 {"case_hash", case_hash_},
                 {"case_text", case_.source_text},
                 {"solver_options",
                  {{"formulation", options_.formulation},
                   {"integrator", integrator_->name()},
                   {"rtol", io.rtol},
                   {"output_interval_s", dt_out_},
                   {"output_digits", options_.output_digits},
                   {"end_time_s", end_time_},
                   {"threads", dynamics.threads},
                   {"dae_constraint", case_.solver.dae_constraint},
                   {"segment_revolutions", options_.segment_revolutions},
                   {"checkpoint_every", options_.checkpoint_every},
                   {"settle_revolutions", options_.settle_revolutions},
                   {"resume", options_.resume}}}};
  TimeSeriesWriterOptions wo;
  wo.hdf5_path = dir_ / kTimeSeriesFileName;
  wo.deflate_level = 4;
  wo.significand_bits = OutputSignificandBits(options_.output_digits);
  if (options_.csv) wo.csv_path = dir_ / kTimeSeriesCsvFileName;
  wo.file_attributes = {{"case_name", case_.name},
                        {"case_file", case_.source_file},
                        {"formulation", options_.formulation},
                        {"integrator", integrator_->name()}};
  for (const char* key :
       {"rebdyn_version", "git_commit", "command_line", "case_hash", "case_text"}) {
    wo.file_attributes[key] = provenance_[key].get<std::string>();
  }
  wo.file_attributes["solver_options"] = provenance_["solver_options"].dump();
  if (options_.resume) {
    ReadCheckpointAndRows(wo.hdf5_path);
    // The rows kept go to new files that replace the old ones once complete (ResumeOrStart).
    for (std::filesystem::path* p : {&wo.hdf5_path, &wo.csv_path}) {
      if (!p->empty()) *p = TemporaryPathFor(*p);
    }
  }
  writer_ = std::make_unique<TimeSeriesWriter>(RunOutputSchema(model_->ball_count(), &ids_), wo);
  // The statistics' kinematic cage speed is at the mean contact angles of the quasi-static
  // solution at their operating point: the start's, or the schedule's last point's.
  QuasiStaticAnalysis steady_point;
  if (!op.schedule.empty()) {
    BearingCase end = case_;
    const OperatingPoint p = op.At(op.ScheduleEnd());
    end.operating.inner_speed = p.inner_speed;
    end.operating.axial_load = p.axial_load;
    end.operating.radial_load = p.radial_load;
    end.operating.schedule = OperatingSchedule();
    steady_point = AnalyzeQuasiStatic(end, QuasiStaticOptions{});
    log_->Append(
        "quasi-static solution at the schedule's last point (the statistics' contact "
        "angles): cage " +
        std::to_string(Rpm(steady_point.solution.cage_speed)) + " rpm");
  }
  const QuasiStaticSolution& angles = op.schedule.empty() ? qs_.solution : steady_point.solution;
  double inner_angle = 0.0, outer_angle = 0.0;  // mean contact angles [rad]
  for (const auto& b : angles.balls) {
    inner_angle += b.inner.contact_angle;
    outer_angle += b.outer.contact_angle;
  }
  const double balls = static_cast<double>(angles.balls.size());
  steady_ = std::make_unique<SteadyStateAccumulator>(
      SteadyReference(case_, inner_angle / balls, outer_angle / balls));
  row_ = std::make_unique<TimeSeriesRow>(writer_->MakeRow());
  peaks_.assign(formulation_->layout().balls() + 2, 0.0);
  integrator_->set_step_observer([this](double tau, const double* y) { TrackPeaks(tau, y); });
}

void DynamicRun::CrossBreakpoint(double t_b) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double before = t_b / ts_, after = before;
  while (before * ts_ >= t_b) before = std::nextafter(before, -kInf);
  while (after * ts_ < t_b) after = std::nextafter(after, kInf);
  if ((before - state_.t) * ts_ > tolerance_) AdvanceScaled(before);
  previous_segments_ = stats();
  state_.t = std::max(state_.t, after);
  integrator_->ReinitAfterJump(state_.t + dt_out_ / ts_, &state_);
  ++next_breakpoint_;
  std::ostringstream m;
  const OperatingPoint p = case_.operating.At(Now());
  m << "schedule: t = " << std::setprecision(17) << Now() << std::setprecision(6)
    << " s (revolution " << Revolutions(Now()) << "): restart at inner speed " << Rpm(p.inner_speed)
    << " rpm, acceleration " << p.inner_acceleration << " rad/s^2, axial load " << p.axial_load
    << " N, radial load " << p.radial_load << " N";
  log_->Append(m.str());
}

// Before the writer truncates timeseries.h5: the checkpoint, checked against this run (what it
// belongs to, its counters against the time grid and the rows already written), and those rows;
// the workspace and the integrator are restored here, so that nothing is rewritten unless the
// resume can go on.
void DynamicRun::ReadCheckpointAndRows(const std::filesystem::path& rows_path) {
  const std::filesystem::path path = dir_ / kCheckpointFileName;
  checkpoint_ = ReadCheckpoint(path);
  const Checkpoint& cp = *checkpoint_;
  std::vector<std::string> problems = CheckpointMismatches(cp.owner, Owner());
  if (!problems.empty()) {
    for (std::string& p : problems) p = path.string() + ": " + p;
    problems.push_back(path.string() + ": the checkpoint belongs to another run (written from " +
                       cp.case_file +
                       "); resume it with the same case file and options, or "
                       "start again with --overwrite");
    throw InputError(problems);
  }
  try {
    previous_rows_.emplace(rows_path);
  } catch (const std::runtime_error& e) {
    throw InputError(
        {rows_path.string() + ": cannot read the rows of the run to resume (" + e.what() + ")"});
  }
  // Without a schedule the boundaries are evenly spaced in time: b × the first one's.
  RunGrid grid{ts_, dt_out_, BoundaryTime(1), end_time_, {}};
  if (!case_.operating.schedule.empty()) {
    grid.boundary_time = [this](long b) { return BoundaryTime(b); };
  }
  CheckCheckpointFitsRun(cp, grid, *previous_rows_, path);
  state_ = cp.state;
  while (next_breakpoint_ < breakpoints_.size() &&
         breakpoints_[next_breakpoint_] <= Now() + tolerance_) {
    ++next_breakpoint_;
  }
  formulation_->RestoreWorkspace(cp.workspace);
  integrator_->Reinit(state_);
}

// Resume: counters and statistics from the checkpoint, and the rows up to it; otherwise the
// first row at t = 0. Either way the checkpoint of the first boundary (the start) is kept.
void DynamicRun::ResumeOrStart() {
  if (!options_.resume) {
    AppendRow(0.0);
    boundary_checkpoint_ = CheckpointAt(k_next_, Position());
    boundary_checkpoint_.boundary = 0;
    boundary_checkpoint_.integrator_stats = stats();  // the start's (dae: IDACalcIC)
    return;
  }
  const Checkpoint& cp = *checkpoint_;
  constexpr std::int64_t kBlock = 4096;  // rows read at a time: constant memory
  for (std::int64_t first = 0; first < cp.rows; first += kBlock) {
    const TimeSeriesData block = previous_rows_->Read(first, std::min(kBlock, cp.rows - first));
    for (std::int64_t r = 0; r < block.rows(); ++r) {
      for (const TimeSeriesChannelData& ch : block.channels) {
        const int w = ch.channel.width();
        row_->Set(*writer_->schema().Find(ch.channel.name),
                  std::span<const double>(ch.values.data() + r * w, w));
      }
      AddToStatistics(block.time[r]);
      writer_->Append(block.time[r], *row_);
    }
  }
  writer_->Flush();
  writer_->MoveTo(dir_ / kTimeSeriesFileName,
                  options_.csv ? dir_ / kTimeSeriesCsvFileName : std::filesystem::path());
  previous_rows_.reset();
  t_prev_ = cp.time;
  k_next_ = cp.k_next;
  boundary_ = cp.boundary + 1;
  statistics_ = cp.statistics;
  peaks_ = cp.interval_peaks;
  previous_segments_ = cp.integrator_stats;
  boundary_checkpoint_ = cp;
  saved_checkpoint_ = state_.t * ts_;
  log_->Append("resumed from " + (dir_ / kCheckpointFileName).string() +
               " at t = " + std::to_string(state_.t * ts_) + " s");
}

void DynamicRun::AppendRow(double dt) {
  const BearingObservables o = formulation_->Observe(state_);
  statistics_.Add(o, dt, OutputSignificandBits(options_.output_digits));
  FillRow(o, statistics_, case_, ids_, row_.get());
  std::vector<double> pockets, lands;
  for (const BallDynamics<double>& d : o.balls) pockets.push_back(d.pocket.normal_load);
  for (const CageLandInteraction<double>& land : o.lands) lands.push_back(land.normal_force);
  FoldPeaks(pockets, lands);
  const auto peaks = std::span<const double>(peaks_);
  row_->Set(ids_.ball_cage_peak_force, peaks.first(pockets.size()));
  row_->Set(ids_.cage_land_peak_force, peaks.subspan(pockets.size(), 2));
  std::fill(peaks_.begin(), peaks_.end(), 0.0);
  row_->RoundValues(OutputSignificandBits(options_.output_digits));  // as timeseries.h5 holds it
  AddToStatistics(state_.t * ts_);
  writer_->Append(state_.t * ts_, *row_);
}

Checkpoint DynamicRun::CheckpointAt(long k_next, const OutputPosition& position) const {
  Checkpoint cp;
  cp.owner = Owner();
  cp.case_file = case_.source_file;
  cp.time = position.time;
  cp.rows = position.rows;
  cp.k_next = k_next;
  cp.boundary = boundary_;
  cp.state = state_;
  cp.workspace = position.workspace;
  cp.statistics = position.statistics;
  cp.integrator_stats = previous_segments_;
  cp.interval_peaks = position.interval_peaks;
  return cp;
}

// The rows first (the checkpoint refers to them), then the checkpoint of the last boundary.
void DynamicRun::SaveCheckpoint() {
  writer_->Flush();
  WriteCheckpoint(boundary_checkpoint_, dir_ / kCheckpointFileName);
  saved_checkpoint_ = boundary_checkpoint_.state.t * ts_;
}

std::string DynamicRun::KeptReadable() const {
  std::ostringstream kept;
  if (writer_->flushed_rows() == 0) {
    kept << "kept: no rows of " << kTimeSeriesFileName;
  } else {
    kept << "kept readable: the first " << writer_->flushed_rows() << " rows of "
         << kTimeSeriesFileName << " (up to t = " << writer_->flushed_time() << " s)";
  }
  if (saved_checkpoint_) {
    kept << ", " << kCheckpointFileName << " at t = " << *saved_checkpoint_
         << " s (--resume continues from it)";
  }
  return kept.str();
}

// The output loop: rows every dt_out up to t_end, restarts (and checkpoints) at the segment
// boundaries, a stop after the current row on SIGINT/SIGTERM. Returns the exit code: 0; 2 for a
// solver failure or a file that could not be written, with the outputs so far kept; 128 + the
// signal when interrupted, with a checkpoint at the last boundary.
int DynamicRun::Segments(const InterruptHandlers& interrupts) {
  ProgressOptions po;
  po.t_start = 0.0;
  po.t_end = end_time_;
  po.revolutions = [this](double t) { return Revolutions(t); };
  ProgressBar progress =
      options_.progress ? ProgressBar::OnStderr(po) : ProgressBar(po, false, std::cerr);
  const bool checkpoints = options_.checkpoint_every > 0;
  std::optional<OutputPosition> end_position;
  try {
    for (long k = k_next_; k <= outputs_; ++k) {
      if (const int signal = interrupts.signal(); signal != 0) {
        SaveCheckpoint();
        std::ostringstream m;
        m << "interrupted by " << SignalName(signal) << " at t = " << t_prev_
          << " s; checkpoint at t = " << *saved_checkpoint_ << " s: --resume " << dir_.string()
          << " continues the run";
        message_ = m.str();
        status_ = RunExitStatus::kInterrupted;
        progress.Finish(t_prev_, stats().steps, "interrupted");
        return 128 + signal;
      }
      const double t_out = std::min(k * dt_out_, end_time_);
      // The events before this output, in time order: the schedule's breakpoints (up to the
      // output: its row is after a step there), and the segment boundaries (restart there, and
      // checkpoint).
      for (;;) {
        const double t_boundary = BoundaryTime(boundary_);
        const double t_break = next_breakpoint_ < breakpoints_.size()
                                   ? breakpoints_[next_breakpoint_]
                                   : std::numeric_limits<double>::infinity();
        if (t_break <= std::min(t_out, t_boundary) + tolerance_) {
          CrossBreakpoint(t_break);
        } else if (t_boundary < t_out - tolerance_) {
          if (!AtBoundary()) Advance(t_boundary);
          Restart(k, Position());
          if (checkpoints && boundary_ % options_.checkpoint_every == 0) SaveCheckpoint();
          ++boundary_;
        } else {
          break;
        }
      }
      if (t_out - Now() > tolerance_) Advance(t_out);
      // The last, partial output at t_end is not on the output grid: a checkpoint at t_end
      // must not contain it (a longer run has no row there).
      if (k == outputs_ && t_out < k * dt_out_) end_position = Position();
      AppendRow(state_.t * ts_ - t_prev_);
      t_prev_ = state_.t * ts_;
      progress.Update(t_prev_, stats().steps);
    }
    // A run that ends on a segment boundary leaves a checkpoint there, so that --resume with
    // more revolutions continues it exactly as an uninterrupted run would.
    if (AtBoundary()) {
      if (end_position) {
        Restart(outputs_, *end_position);
      } else {
        Restart(outputs_ + 1, Position());
      }
      if (checkpoints) SaveCheckpoint();
    }
    message_ = "reached t_end";
    progress.Finish(t_prev_, stats().steps, "done");
    return 0;
  } catch (const SolverError& e) {
    message_ = e.what();
    status_ = RunExitStatus::kSolverFailure;
    progress.Finish(t_prev_, stats().steps, "failed");
    log_->Append(std::string("solver failure: ") + e.what());
    return 2;
  } catch (const OutputError& e) {
    message_ = std::string(e.what()) + "; " + KeptReadable();
    status_ = RunExitStatus::kOutputFailure;
    progress.Finish(t_prev_, stats().steps, "failed");
    return 2;
  }
}

// Closes the time series and writes summary.json and the last run.log line. After a failed
// write these may fail too (a full disk): the run then says, in one line on stderr, which file
// could not be written and what was kept.
int DynamicRun::Finish(int exit_code) {
  std::string not_written;
  auto attempt = [&not_written](const auto& write) {
    try {
      write();
    } catch (const OutputError& e) {
      if (not_written.empty()) not_written = e.what();
    }
  };
  attempt([&] { writer_->Close(); });
  const IntegratorStats st = stats();
  RunSummary summary;
  summary.formulation = options_.formulation;
  summary.integrator = options_.integrator;
  summary.rtol = integrator_options_.rtol;
  summary.exit_status = status_;
  summary.exit_code = exit_code;
  summary.message = message_;
  summary.steps = st.steps;
  summary.rhs_evaluations = st.rhs_evaluations;
  summary.jacobian_evaluations = st.jacobian_evaluations;
  summary.nonlinear_iterations = st.nonlinear_iterations;
  summary.error_test_failures = st.error_test_failures;
  summary.convergence_failures = st.nonlinear_failures;
  summary.cpu_time = CpuSeconds() - cpu_start_;
  summary.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  summary.simulated_time = t_prev_;
  summary.shaft_revolutions = Revolutions(t_prev_);
  summary.mean_cage_speed = statistics_.mean_cage_speed();
  summary.max_ball_cage_force = statistics_.max_pocket_force;
  summary.max_cage_land_force = statistics_.max_land_force;
  summary.provenance = provenance_;
  summary.details = {{"jacobian_nonzeros", st.jacobian_nonzeros},
                     {"state_size", formulation_->layout().size()},
                     {"linear_setups", st.linear_setups},
                     {"algebraic_restarts", st.restarts},
                     {"integrator_name", integrator_->name()},
                     {"quasistatic_cage_speed_rpm", Rpm(qs_.solution.cage_speed)}};
  for (const auto& [key, value] : start_.details) summary.details[key] = value;
  std::string steady_text;
  if (writer_->rows() > 0) {
    try {
      const SteadyStateStatistics st = steady_->Statistics(
          options_.settle_revolutions >= 0 ? std::optional(options_.settle_revolutions)
                                           : std::nullopt);
      summary.steady_state = st.Json();
      if (status_ == RunExitStatus::kOk) steady_text = st.Text();
    } catch (const std::invalid_argument& e) {  // --settle beyond a run that ended early
      summary.steady_state = {{"error", e.what()}};
      steady_text = std::string("no steady-state statistics: ") + e.what() + "\n";
    }
  }
  constexpr double kWhirlThreshold = 0.5;  // whirl ratio [-]
  if (const std::optional<long> k = steady_->WhirlOnset(kWhirlThreshold)) {
    const double t = steady_->bins()[*k].start_time;
    summary.whirl_onset = {{"whirl_ratio_threshold", kWhirlThreshold},
                           {"revolution", *k},
                           {"time_s", t},
                           {"inner_speed_rpm", Rpm(case_.operating.At(t).inner_speed)},
                           {"whirl_ratio", steady_->WhirlRatio(*k)}};
  }
  attempt([&] { WriteRunSummary(summary, dir_ / kRunSummaryFileName); });
  std::ostringstream done;
  done << "finished: " << summary.message << "; " << st.steps << " steps, " << st.rhs_evaluations
       << " RHS, " << st.jacobian_evaluations << " Jacobians, " << summary.wall_time << " s wall";
  attempt([&] { log_->Append(done.str()); });
  std::cout << steady_text << done.str() << "\noutputs in " << dir_.string() << "\n";
  if (status_ == RunExitStatus::kOutputFailure) {
    std::cerr << "error: " << message_ << "\n";
    return exit_code;
  }
  if (not_written.empty()) return exit_code;
  std::cerr << "error: " << not_written << "; " << KeptReadable() << "\n";
  return exit_code == 0 ? 2 : exit_code;
}

}  // namespace

int OutputSignificandBits(int digits) {
  const int bits = static_cast<int>(std::ceil(digits * std::log2(10.0)));
  return std::min(digits <= 7 ? 23 : 52, bits);
}

std::string RunOptions::IsValid() const {
  if (formulation == "auto") {
    return integrator.empty() ? ""
                              : "--formulation auto chooses the integrator too: leave out "
                                "--integrator " +
                                    integrator;
  }
  if (const std::string p = IntegratorProblem(formulation, integrator); !p.empty()) return p;
  if (!(revolutions >= 0) || !(end_time >= 0)) return "--revs and --t-end must be >= 0";
  if (!(output_interval >= 0)) {
    return FieldProblem("--output-interval", output_interval, "s", "(0, inf)");
  }
  if (threads < 0) return "--threads must be >= 1";
  if (output_digits < 2 || output_digits > 16) {
    return FieldProblem("--output-digits", output_digits, "significant digits", "[2, 16]");
  }
  if (resume && overwrite)
    return "--resume continues the run in DIR, --overwrite deletes it: give one";
  if (!(rtol >= 0 && rtol < 1)) return "--rtol must be in (0, 1)";
  return {};
}

int RunDynamics(const BearingCase& c, const RunOptions& options) {
  if (const std::string p = options.IsValid(); !p.empty()) throw InputError({p});
  const InterruptHandlers interrupts;  // noticed from the first output row on
  DynamicRun run(c, options);
  run.Build();
  run.ResumeOrStart();
  return run.Finish(run.Segments(interrupts));
}

RunOptions WithCaseDefaults(const BearingCase& c, RunOptions options) {
  if (options.formulation.empty()) options.formulation = c.solver.formulation;
  if (options.integrator.empty() && options.formulation != "auto") {
    options.integrator = options.formulation == "dae"           ? "ida"
                         : options.formulation == "constrained" ? "erk"
                                                                : c.solver.integrator;
  }
  return options;
}

int RunRunCommand(const std::string& case_path, RunOptions options) {
  const BearingCase c = ReadCaseFile(case_path);
  return RunDynamics(c, WithCaseDefaults(c, std::move(options)));
}

}  // namespace rebdyn
