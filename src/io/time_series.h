// Time series of a dynamic run (DESIGN.md §6 "Run outputs"): a schema of named channels, a
// streaming writer to HDF5 (and optionally CSV), and a reader for tests, checkpoint and
// compare tooling.
//
// File layout (DIR/timeseries.h5), one extendible, chunked dataset per channel (float64, or
// float32 with the values rounded to fewer significand bits: TimeSeriesWriterOptions):
//   /time                          [rows]            attribute units = "s"
//   /<group>/<quantity>            [rows]            a scalar channel
//   /<group>/<quantity>            [rows × columns]  a channel with labelled columns
// Every dataset carries string attributes `units` and `description`; a dataset with columns
// also carries `columns` (one label per column). The root group lists the channel names in
// schema order in its `channels` attribute, plus any file attributes the caller gives (case
// name, formulation, ...). CSV (optional): one header line `time [s],name [unit],...`, a
// column with labels expands to `name/label [unit]`, values with 17 significant digits.
//
// Naming convention: `<body or interaction>/<quantity>` in lower-case snake case; the
// column dimension, when present, indexes bodies of one kind: balls (labels "1".."Z", ball 1
// at azimuth 0), cage lands ("1", "2") or rings ("inner", "outer"). Vector components are
// separate channels with suffix _x, _y, _z. RunOutputSchema() below is the standard set,
// one channel per curve family of the seed's Figs. 6–14; plot_run.py draws those names.
//
// Streaming: the writer holds at most `chunk_rows` rows in memory; each time that buffer
// fills it writes one chunk per dataset and flushes the file (H5Fflush), so memory does not
// grow with the run and a run that fails (exit code 2) leaves a readable file with every
// row up to the last flush; destruction writes the rest.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "src/base/stored_rounding.h"

namespace rebdyn {

inline constexpr char kTimeSeriesFileName[] = "timeseries.h5";
inline constexpr char kTimeSeriesCsvFileName[] = "timeseries.csv";

// One quantity of the time series. No column labels: a scalar per row (dataset [rows]);
// n labels: n values per row (dataset [rows × n]).
struct TimeSeriesChannel {
  std::string name;                  // HDF5 path without leading '/', e.g. "ball/inner_load"
  std::string unit;                  // e.g. "N", "deg", "rad/s", "-" for dimensionless
  std::string description;           // one line, shown in plots and in the file
  std::vector<std::string> columns;  // column labels; empty for a scalar channel

  int width() const { return columns.empty() ? 1 : static_cast<int>(columns.size()); }

  static TimeSeriesChannel Scalar(std::string name, std::string unit, std::string description);
  // Columns labelled "1".."count" (balls, pockets, lands).
  static TimeSeriesChannel Numbered(std::string name, std::string unit, std::string description,
                                    int count);
};

// Index of a channel in its schema; obtained from TimeSeriesSchema::Add.
struct ChannelId {
  int index = -1;
};

// Ordered list of channels with validated, unique names.
class TimeSeriesSchema {
 public:
  // Throws std::invalid_argument naming the channel if the name is not `seg/seg/...` with
  // segments of [a-z0-9_], is "time", repeats a name, or is the group of another channel
  // (or vice versa); if the unit is empty; or if a column label is empty or repeated.
  ChannelId Add(TimeSeriesChannel channel);

  const std::vector<TimeSeriesChannel>& channels() const { return channels_; }
  const TimeSeriesChannel& channel(ChannelId id) const { return channels_.at(id.index); }
  std::optional<ChannelId> Find(std::string_view name) const;
  // Values per row, all channels together.
  int total_width() const { return total_width_; }
  // Position of the channel's first value in a row of total_width() values.
  int offset(ChannelId id) const { return offsets_.at(id.index); }

 private:
  std::vector<TimeSeriesChannel> channels_;
  std::vector<int> offsets_;
  int total_width_ = 0;
};

// The values of one output row, filled channel by channel; every channel must be set
// before the row is appended (a forgotten channel is an error, not a silent zero).
class TimeSeriesRow {
 public:
  explicit TimeSeriesRow(const TimeSeriesSchema& schema);

  // Throws std::invalid_argument if the channel is not a scalar (or not of this schema).
  void Set(ChannelId id, double value);
  // Throws std::invalid_argument if values.size() differs from the channel's width.
  void Set(ChannelId id, std::span<const double> values);
  // Writable view of the channel's values; marks the channel as set.
  std::span<double> Slot(ChannelId id);

  // Empty if every channel was set, else the name of the first one that was not.
  std::string FirstUnset() const;
  // Marks every channel unset (values are kept).
  void Clear();
  // Rounds every value to what a file with that many significand bits stores (RoundToStored).
  void RoundValues(int significand_bits);
  std::span<const double> values() const { return values_; }

 private:
  const TimeSeriesSchema* schema_;  // not owned; must outlive the row
  std::vector<double> values_;      // [total_width]
  std::vector<bool> set_;           // [channels]
};

struct TimeSeriesWriterOptions {
  std::filesystem::path hdf5_path;  // empty: no HDF5 file
  std::filesystem::path csv_path;   // empty: no CSV file
  // Rows per HDF5 chunk, and the most rows held in memory before they are written and the
  // files flushed (so also the most rows lost if the process is killed).
  int chunk_rows = 256;
  // 0: no compression; 1..9: byte shuffle + gzip of that level (HDF5 "shuffle" and "deflate"
  // filters; lossless, any HDF5 reader decodes them). The partial last chunk that a Flush()
  // writes (at a checkpoint) is stored unfiltered (H5D_CHUNK_DONT_FILTER_PARTIAL_CHUNKS), so
  // that rewriting it at the next flush is in place: a compressed chunk that is rewritten moves
  // in the file, and a disk that fills during that write left it unreadable. On a run's rows
  // of float64 values, shuffle + deflate saves only 20 %; with significand_bits 14, 78 %.
  int deflate_level = 0;
  // Significand bits kept per value of every channel (/time is always float64): 52 keeps every
  // double; 1..23 store float32, rounded to that many bits (RoundToStored), so that the zero
  // low bits compress. The file's root attribute `significand_bits` records it.
  int significand_bits = 52;
  std::map<std::string, std::string> file_attributes;  // root-group string attributes

  // Empty if valid, else one line per bad field.
  std::string IsValid() const;
};

// Streams rows to the files of TimeSeriesWriterOptions. A failed write throws OutputError, one
// line naming the HDF5 function, the file and dataset, and the reason (e.g. "No space left on
// device"); HDF5 prints nothing.
// One writer per file, used from one thread (the serial HDF5 library is not thread-safe).
class TimeSeriesWriter {
 public:
  // Creates (truncates) the files and writes the empty datasets with their attributes.
  // Throws std::invalid_argument for invalid options or an empty schema.
  TimeSeriesWriter(TimeSeriesSchema schema, TimeSeriesWriterOptions options);
  // Writes the buffered rows and closes the files; errors are swallowed (use Close()).
  ~TimeSeriesWriter();
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter& operator=(const TimeSeriesWriter&) = delete;

  // Appends one row at `time` [s]. Throws std::invalid_argument if time is not finite or
  // is before the previous row's, or if a channel of the row was not set; the row is then
  // not written. Clears the row after copying it.
  void Append(double time, TimeSeriesRow& row);
  // Writes the buffered rows and flushes both files to disk.
  void Flush();
  // Flush() and close; further Append() calls throw std::logic_error.
  void Close();
  // Renames the files (kept open) to these paths, e.g. files written under temporary names
  // that replace the previous ones once they hold what they must; an empty path keeps its
  // file's name. Throws OutputError.
  void MoveTo(const std::filesystem::path& hdf5_path, const std::filesystem::path& csv_path);

  const TimeSeriesSchema& schema() const;
  TimeSeriesRow MakeRow() const { return TimeSeriesRow(schema()); }
  // Rows appended since the last flush (held in memory); never reaches chunk_rows.
  int buffered_rows() const;
  // Rows appended in total (written or buffered).
  std::int64_t rows() const;
  // Rows on disk after the last successful Flush() (what a reader finds after a failed write),
  // and the time [s] of the last of them.
  std::int64_t flushed_rows() const;
  double flushed_time() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// One channel read back: its declaration and its values, row-major [rows × width].
struct TimeSeriesChannelData {
  TimeSeriesChannel channel;
  std::vector<double> values;

  double at(std::int64_t row, int column = 0) const {
    return values.at(static_cast<size_t>(row) * channel.width() + column);
  }
};

struct TimeSeriesData {
  std::vector<double> time;                     // [s], one per row
  std::vector<TimeSeriesChannelData> channels;  // in schema order
  std::map<std::string, std::string> file_attributes;

  std::int64_t rows() const { return static_cast<std::int64_t>(time.size()); }
  // Throws std::out_of_range naming the channel if it is absent.
  const TimeSeriesChannelData& Channel(std::string_view name) const;
};

// A file written by TimeSeriesWriter (also a partial one left by a failed run: rows are those
// of the `time` dataset), open for reading blocks of rows, so that a long run is read in
// constant memory. Throws std::runtime_error naming the file, the HDF5 function and HDF5's
// reason on failure.
class TimeSeriesReader {
 public:
  explicit TimeSeriesReader(const std::filesystem::path& path);
  ~TimeSeriesReader();
  TimeSeriesReader(TimeSeriesReader&&) noexcept;
  TimeSeriesReader& operator=(TimeSeriesReader&&) noexcept;

  std::int64_t rows() const;
  const std::map<std::string, std::string>& file_attributes() const;
  const std::vector<TimeSeriesChannel>& channels() const;  // in schema order
  // The root attribute significand_bits (52 if absent: files written before it).
  int significand_bits() const;
  // Rows [first, first + count) of every channel, clipped to the file's rows.
  TimeSeriesData Read(std::int64_t first, std::int64_t count) const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Every row of a file (TimeSeriesReader::Read of all rows).
TimeSeriesData ReadTimeSeries(const std::filesystem::path& path);

// The standard channels of a dynamic run: one per curve family of the seed's Figs. 6–14
// (Gupta, "RAPIDREB"). Units: SI, angles in degrees. Frames: x is the bearing axis; ball
// angular velocities are in the ball's orbital frame (seed components 1, 2, 3), cage
// quantities in the inertial frame.
struct RunChannels {
  // Fig. 6, per ball.
  ChannelId inner_load;           // ball/inner_load [N], normal load at the inner race
  ChannelId outer_load;           // ball/outer_load [N]
  ChannelId inner_contact_angle;  // ball/inner_contact_angle [deg]
  ChannelId outer_contact_angle;  // ball/outer_contact_angle [deg]
  ChannelId inner_spin_to_roll;   // ball/inner_spin_to_roll [-]
  ChannelId outer_spin_to_roll;   // ball/outer_spin_to_roll [-]
  // Fig. 7, per ball.
  ChannelId ball_angular_velocity_x;  // ball/angular_velocity_x [rad/s]
  ChannelId ball_angular_velocity_y;  // ball/angular_velocity_y [rad/s]
  ChannelId ball_angular_velocity_z;  // ball/angular_velocity_z [rad/s]
  // Fig. 8, per pocket (pocket i holds ball i).
  ChannelId ball_cage_force;          // ball_cage/normal_force [N]
  ChannelId ball_cage_contact_angle;  // ball_cage/contact_angle [deg]; 0: cage drives ball
  ChannelId ball_cage_approach;       // ball_cage/approach_ratio [-], approach / radial
                                      // pocket clearance; ≥ 1 is metal contact
  // Fig. 9, per land ("1", "2").
  ChannelId cage_land_normal_force;    // cage_land/normal_force [N]
  ChannelId cage_land_traction_force;  // cage_land/traction_force [N]
  ChannelId cage_land_min_film;        // cage_land/min_film [m], thinnest film C − e (< 0:
                                       // penetration); below the critical film: metal contact
  ChannelId cage_land_wear_power;      // cage_land/metal_sliding_power [W], metal load × slip
                                       // speed (Archard: wear volume rate × H/k)
  ChannelId cage_land_pv;              // cage_land/pv_factor [Pa*m/s], normal force / (2 R_c
                                       // w_L) × slip speed
  ChannelId ball_cage_wear_power;      // ball_cage/metal_sliding_power [W], per pocket
  // Fig. 10: cage mass-centre position (orbit in the y–z plane).
  ChannelId cage_position_x;  // cage/position_x [m]
  ChannelId cage_position_y;  // cage/position_y [m]
  ChannelId cage_position_z;  // cage/position_z [m]
  // Fig. 11: cage mass-centre velocity and its orbital (whirl) angular speed.
  ChannelId cage_velocity_x;     // cage/velocity_x [m/s]
  ChannelId cage_velocity_y;     // cage/velocity_y [m/s]
  ChannelId cage_velocity_z;     // cage/velocity_z [m/s]
  ChannelId cage_orbital_speed;  // cage/orbital_speed [rad/s]
  // Fig. 12.
  ChannelId cage_angular_velocity_x;  // cage/angular_velocity_x [rad/s]
  ChannelId cage_angular_velocity_y;  // cage/angular_velocity_y [rad/s]
  ChannelId cage_angular_velocity_z;  // cage/angular_velocity_z [rad/s]
  // Fig. 13.
  ChannelId cage_whirl_ratio;  // cage/whirl_ratio [-], orbital speed / cage angular speed (x)
  ChannelId cage_skid_ratio;   // cage/skid_ratio [-], cage angular speed (x) / shaft speed
  // Fig. 14.
  ChannelId ring_torque;         // bearing/torque [N*m], columns "inner", "outer" (ring)
  ChannelId inner_ring_force;    // bearing/inner_ring_force [N], columns x, y, z: contact
                                 // forces on the inner ring (for a prescribed ring, minus the
                                 // force that holds it: the seed's "APPLIED PARAMETERS")
  ChannelId outer_ring_force;    // bearing/outer_ring_force [N], columns x, y, z: contact forces
                                 // on the outer ring (what its housing carries)
  // The rings' poses (docs/physics.md §10.4): displacement from the concentric position
  // and tilt; held values for a prescribed inner ring, zero for a fixed outer ring.
  ChannelId inner_ring_position;  // inner_ring/position [m], columns x, y, z
  ChannelId inner_ring_tilt;      // inner_ring/tilt [rad], columns y, z
  ChannelId outer_ring_position;  // outer_ring/position [m], columns x, y, z
  ChannelId outer_ring_tilt;      // outer_ring/tilt [rad], columns y, z
  ChannelId power_loss;          // bearing/power_loss [W]
  ChannelId power_loss_by_interaction;  // bearing/power_loss_by_interaction [W], columns race,
                                        // pocket, drag, land
  ChannelId load_slip_integral;  // bearing/load_slip_integral [N*m], ∫ Σ Q·|slip| dt
  // Peaks between rows: the largest value since the previous row, over the integrator's steps
  // and this row (peak-preserving: an impact between two rows is kept).
  ChannelId ball_cage_peak_force;   // ball_cage/peak_normal_force [N], signed, largest |load|
  ChannelId cage_land_peak_force;   // cage_land/peak_normal_force [N]
  // The operating point (the case's schedule, docs/physics.md §10.7).
  ChannelId inner_speed;         // bearing/inner_speed [rad/s], ω_i of the inner ring
  ChannelId inner_acceleration;  // bearing/inner_acceleration [rad/s^2], α_i = dω_i/dt
};

// Schema of the RunChannels above for `ball_count` balls; `ids` receives their ids.
// Callers may Add() further channels to the returned schema.
TimeSeriesSchema RunOutputSchema(int ball_count, RunChannels* ids);

}  // namespace rebdyn
