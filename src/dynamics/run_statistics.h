// Running statistics over a run's output rows (saved with checkpoints): plain numbers, so that
// the checkpoint file format (src/io/checkpoint.h) reads and writes them without linking the
// dynamics library; RunStatistics::Add is defined with the observables (observables.cc).
#pragma once

namespace rebdyn {

struct BearingObservables;

struct RunStatistics {
  double load_slip_integral{0};  // ∫ Σ load × slip dt, trapezoidal over rows [N m]
  double previous_load_slip{0};  // [N m/s]
  bool has_previous{false};
  double cage_speed_sum{0};  // Σ ω_cage,x over rows [rad/s]
  long rows{0};
  double max_pocket_force{0};  // max |ball/cage normal load| [N]
  double max_land_force{0};    // max land normal force [N]

  // Adds a row `dt` [s] after the previous one; the cage speed is summed and the forces' maxima
  // taken as a file with `significand_bits` stores them (RoundToStored), so that the rows kept
  // give them exactly (the load-slip integral is kept unrounded).
  void Add(const BearingObservables& o, double dt, int significand_bits = 52);
  double mean_cage_speed() const { return rows > 0 ? cage_speed_sum / rows : 0.0; }  // [rad/s]
};

}  // namespace rebdyn
