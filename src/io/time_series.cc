#include "src/io/time_series.h"

#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "src/io/atomic_write.h"

namespace rebdyn {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// HDF5 plumbing: RAII handles, and errors that name the failed call and HDF5's reason.

// HDF5 prints nothing (a full disk made it print thousands of lines); its errors become
// exceptions (ThrowHdf5). Called by every entry point: a thread-safe HDF5 keeps the setting per
// thread. Nor does HDF5 close files at exit (H5dont_atexit, before its first call): the writer
// closes its file, and a file whose close failed on a full disk made HDF5's exit handler crash.
void SilenceHdf5() {
  static const bool no_exit_handler = H5dont_atexit() >= 0;
  (void)no_exit_handler;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// C callback: keeps the description of the innermost entry (the last of a downward walk).
herr_t KeepInnermost(unsigned /*n*/, const H5E_error2_t* e, void* client) noexcept {
  try {
    *static_cast<std::string*>(client) = e->desc ? e->desc : "";
    return 0;
  } catch (...) {
    return -1;
  }
}

// The system's reason alone where HDF5's file driver gives one ("... errno = 28, error message =
// 'No space left on device', ..."), else HDF5's description.
std::string Hdf5Reason(const std::string& desc) {
  const std::string key = "error message = '";
  const size_t start = desc.find(key);
  if (start == std::string::npos) return desc;
  const size_t end = desc.find('\'', start + key.size());
  return desc.substr(start + key.size(), end - start - key.size());
}

[[noreturn]] void ThrowHdf5(std::string_view call, std::string_view what) {
  std::string innermost;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, KeepInnermost, &innermost);
  H5Eclear2(H5E_DEFAULT);
  throw std::runtime_error(std::string(call) + " failed for " + std::string(what) +
                           (innermost.empty() ? "" : " (" + Hdf5Reason(innermost) + ")"));
}

void CheckStatus(herr_t status, std::string_view call, std::string_view what) {
  if (status < 0) ThrowHdf5(call, what);
}

// Dataset access without HDF5's chunk cache. Rows are written and read in whole chunks or
// blocks of them, so the cache saves nothing, and its default 1 MB per dataset filled with
// written chunks: 38 MB over a 10 000-revolution run of the engine case.
hid_t UncachedDatasetAccess(std::string_view what) {
  const hid_t dapl = H5Pcreate(H5P_DATASET_ACCESS);
  if (dapl < 0) ThrowHdf5("H5Pcreate", what);
  if (H5Pset_chunk_cache(dapl, H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0, H5D_CHUNK_CACHE_W0_DEFAULT) < 0) {
    H5Pclose(dapl);
    ThrowHdf5("H5Pset_chunk_cache", what);
  }
  return dapl;
}

// An owned HDF5 identifier, closed with the function that matches its kind.
class Hdf5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Hdf5Handle() = default;
  // Takes ownership of `id`; throws naming `call` if it is invalid.
  Hdf5Handle(hid_t id, Closer close, std::string_view call, std::string_view what)
      : id_(id), close_(close) {
    if (id_ < 0) ThrowHdf5(call, what);
  }
  ~Hdf5Handle() { Reset(); }
  Hdf5Handle(Hdf5Handle&& o) noexcept
      : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  Hdf5Handle& operator=(Hdf5Handle&& o) noexcept {
    if (this != &o) {
      Reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      close_ = o.close_;
    }
    return *this;
  }
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;

  hid_t get() const { return id_; }
  // Closes now and reports a failure (the destructor cannot).
  void Close(std::string_view call, std::string_view what) {
    if (id_ < 0) return;
    const herr_t status = close_(std::exchange(id_, H5I_INVALID_HID));
    CheckStatus(status, call, what);
  }

 private:
  void Reset() {
    if (id_ >= 0) close_(std::exchange(id_, H5I_INVALID_HID));
  }
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Variable-length UTF-8 string type (h5py reads it as str).
Hdf5Handle StringType() {
  Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy", "a string type");
  CheckStatus(H5Tset_size(type.get(), H5T_VARIABLE), "H5Tset_size", "a string type");
  CheckStatus(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset", "a string type");
  return type;
}

void WriteStringAttribute(hid_t object, const std::string& name, const std::string& value,
                          const std::string& where) {
  const std::string what = "attribute '" + name + "' of " + where;
  const Hdf5Handle type = StringType();
  const Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate", what);
  const Hdf5Handle attr(
      H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
      "H5Acreate2", what);
  const char* text = value.c_str();
  CheckStatus(H5Awrite(attr.get(), type.get(), &text), "H5Awrite", what);
}

void WriteStringArrayAttribute(hid_t object, const std::string& name,
                               const std::vector<std::string>& values, const std::string& where) {
  const std::string what = "attribute '" + name + "' of " + where;
  const Hdf5Handle type = StringType();
  const hsize_t n = values.size();
  const Hdf5Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple", what);
  const Hdf5Handle attr(
      H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
      "H5Acreate2", what);
  std::vector<const char*> text;
  for (const std::string& v : values) text.push_back(v.c_str());
  CheckStatus(H5Awrite(attr.get(), type.get(), text.data()), "H5Awrite", what);
}

// Reads a string attribute (scalar or 1-D, variable- or fixed-length) as a list of strings.
std::vector<std::string> ReadStrings(hid_t object, const std::string& name,
                                     const std::string& where) {
  const std::string what = "attribute '" + name + "' of " + where;
  const Hdf5Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "H5Aopen", what);
  const Hdf5Handle file_type(H5Aget_type(attr.get()), H5Tclose, "H5Aget_type", what);
  if (H5Tget_class(file_type.get()) != H5T_STRING) {
    throw std::runtime_error(what + " is not a string");
  }
  const Hdf5Handle space(H5Aget_space(attr.get()), H5Sclose, "H5Aget_space", what);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0) ThrowHdf5("H5Sget_simple_extent_npoints", what);
  std::vector<std::string> out;
  const htri_t variable = H5Tis_variable_str(file_type.get());
  if (variable < 0) ThrowHdf5("H5Tis_variable_str", what);
  if (variable > 0) {
    const Hdf5Handle type = StringType();
    std::vector<char*> text(static_cast<size_t>(count), nullptr);
    CheckStatus(H5Aread(attr.get(), type.get(), text.data()), "H5Aread", what);
    for (char* t : text) {
      out.emplace_back(t ? t : "");
      H5free_memory(t);
    }
  } else {
    const size_t size = H5Tget_size(file_type.get());
    if (size == 0) ThrowHdf5("H5Tget_size", what);
    Hdf5Handle type(H5Tcopy(file_type.get()), H5Tclose, "H5Tcopy", what);
    std::vector<char> text(size * static_cast<size_t>(count), '\0');
    CheckStatus(H5Aread(attr.get(), type.get(), text.data()), "H5Aread", what);
    for (hssize_t i = 0; i < count; ++i) {
      std::string s(text.data() + i * size, size);
      s.erase(s.find_last_not_of(std::string(" \0", 2)) + 1);
      out.push_back(s);
    }
  }
  return out;
}

std::string ReadString(hid_t object, const std::string& name, const std::string& where) {
  const std::vector<std::string> v = ReadStrings(object, name, where);
  if (v.size() != 1)
    throw std::runtime_error("attribute '" + name + "' of " + where + " holds " +
                             std::to_string(v.size()) + " strings, expected 1");
  return v.front();
}

bool HasAttribute(hid_t object, const std::string& name, const std::string& where) {
  const htri_t exists = H5Aexists(object, name.c_str());
  if (exists < 0) ThrowHdf5("H5Aexists", "attribute '" + name + "' of " + where);
  return exists > 0;
}

// ---------------------------------------------------------------------------------------
// Schema validation.

bool ValidSegment(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

bool ValidName(std::string_view name) {
  size_t start = 0;
  while (true) {
    const size_t slash = name.find('/', start);
    if (!ValidSegment(name.substr(start, slash - start))) return false;
    if (slash == std::string_view::npos) return true;
    start = slash + 1;
  }
}

// Text that can sit in a CSV header cell `name/label [unit]` without quoting.
bool CsvSafe(std::string_view s) { return s.find_first_of(",\"\n\r[]") == std::string_view::npos; }

bool IsGroupOf(std::string_view group, std::string_view name) {
  return name.size() > group.size() && name.starts_with(group) && name[group.size()] == '/';
}

void AppendNumber(std::string& out, double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip
  out.append(buf, ec == std::errc() ? end : buf);
}

}  // namespace

// -----------------------------------------------------------------------------------------
// TimeSeriesChannel, TimeSeriesSchema, TimeSeriesRow

TimeSeriesChannel TimeSeriesChannel::Scalar(std::string name, std::string unit,
                                            std::string description) {
  return {std::move(name), std::move(unit), std::move(description), {}};
}

TimeSeriesChannel TimeSeriesChannel::Numbered(std::string name, std::string unit,
                                              std::string description, int count) {
  std::vector<std::string> columns;
  for (int i = 1; i <= count; ++i) columns.push_back(std::to_string(i));
  return {std::move(name), std::move(unit), std::move(description), std::move(columns)};
}

ChannelId TimeSeriesSchema::Add(TimeSeriesChannel channel) {
  const std::string& n = channel.name;
  auto bad = [&n](const std::string& why) {
    return std::invalid_argument("time-series channel '" + n + "': " + why);
  };
  if (!ValidName(n)) {
    throw bad("the name must be segments of [a-z0-9_] separated by '/'");
  }
  if (n == "time") throw bad("'time' is reserved for the time dataset");
  for (const TimeSeriesChannel& c : channels_) {
    if (c.name == n) throw bad("declared twice");
    if (IsGroupOf(c.name, n) || IsGroupOf(n, c.name)) {
      throw bad("conflicts with channel '" + c.name + "' (a name cannot also be a group)");
    }
  }
  if (channel.unit.empty() || !CsvSafe(channel.unit)) {
    throw bad("the unit must be non-empty (\"-\" if dimensionless), without , \" [ ]");
  }
  if (channel.description.find_first_of("\n\r") != std::string::npos) {
    throw bad("the description must be one line");
  }
  for (size_t i = 0; i < channel.columns.size(); ++i) {
    const std::string& label = channel.columns[i];
    if (label.empty() || !CsvSafe(label) || label.find('/') != std::string::npos) {
      throw bad("column label '" + label + "' must be non-empty, without / , \" [ ]");
    }
    if (std::find(channel.columns.begin(), channel.columns.begin() + i, label) !=
        channel.columns.begin() + i) {
      throw bad("column label '" + label + "' repeats");
    }
  }
  offsets_.push_back(total_width_);
  total_width_ += channel.width();
  channels_.push_back(std::move(channel));
  return ChannelId{static_cast<int>(channels_.size()) - 1};
}

std::optional<ChannelId> TimeSeriesSchema::Find(std::string_view name) const {
  for (size_t i = 0; i < channels_.size(); ++i) {
    if (channels_[i].name == name) return ChannelId{static_cast<int>(i)};
  }
  return std::nullopt;
}

TimeSeriesRow::TimeSeriesRow(const TimeSeriesSchema& schema)
    : schema_(&schema),
      values_(static_cast<size_t>(schema.total_width()), 0.0),
      set_(schema.channels().size(), false) {}

std::span<double> TimeSeriesRow::Slot(ChannelId id) {
  if (id.index < 0 || id.index >= static_cast<int>(set_.size())) {
    throw std::invalid_argument("time-series row: channel id " + std::to_string(id.index) +
                                " is not in this schema");
  }
  set_[id.index] = true;
  return std::span<double>(values_).subspan(schema_->offset(id), schema_->channel(id).width());
}

void TimeSeriesRow::Set(ChannelId id, double value) { Set(id, std::span<const double>(&value, 1)); }

void TimeSeriesRow::Set(ChannelId id, std::span<const double> values) {
  if (id.index >= 0 && id.index < static_cast<int>(set_.size()) &&
      values.size() != static_cast<size_t>(schema_->channel(id).width())) {
    throw std::invalid_argument("time-series channel '" + schema_->channel(id).name +
                                "': " + std::to_string(values.size()) + " value(s) given, " +
                                std::to_string(schema_->channel(id).width()) + " expected");
  }
  const std::span<double> slot = Slot(id);
  std::copy(values.begin(), values.end(), slot.begin());
}

std::string TimeSeriesRow::FirstUnset() const {
  for (size_t i = 0; i < set_.size(); ++i) {
    if (!set_[i]) return schema_->channels()[i].name;
  }
  return "";
}

void TimeSeriesRow::Clear() { std::fill(set_.begin(), set_.end(), false); }

void TimeSeriesRow::RoundValues(int significand_bits) {
  if (significand_bits >= 52) return;
  for (double& v : values_) v = RoundToStored(v, significand_bits);
}


// -----------------------------------------------------------------------------------------
// TimeSeriesWriter

std::string TimeSeriesWriterOptions::IsValid() const {
  std::string p;
  if (hdf5_path.empty() && csv_path.empty()) p += "hdf5_path, csv_path: both are empty\n";
  if (chunk_rows < 1 || chunk_rows > (1 << 20)) {
    p += "chunk_rows = " + std::to_string(chunk_rows) + ": must be in [1, 1048576]\n";
  }
  if (deflate_level < 0 || deflate_level > 9) {
    p += "deflate_level = " + std::to_string(deflate_level) + ": must be in [0, 9]\n";
  }
  if (significand_bits < 1 || significand_bits > 52) {
    p += "significand_bits = " + std::to_string(significand_bits) + ": must be in [1, 52]\n";
  }
  for (const auto& [key, value] : file_attributes) {
    if (key.empty() || key == "channels" || key == "significand_bits") {
      p += "file_attributes: key '" + key + "' is empty or reserved\n";
    }
  }
  return p;
}

class TimeSeriesWriter::Impl {
 public:
  Impl(TimeSeriesSchema schema, TimeSeriesWriterOptions options)
      : schema_(std::move(schema)), options_(std::move(options)) {
    if (const std::string p = options_.IsValid(); !p.empty()) {
      throw std::invalid_argument("time-series writer options:\n" + p);
    }
    if (schema_.channels().empty()) {
      throw std::invalid_argument("time-series writer: the schema has no channels");
    }
    SilenceHdf5();
    if (!options_.hdf5_path.empty()) CreateHdf5();
    if (!options_.csv_path.empty()) CreateCsv();
    Flush();
  }

  void Append(double time, TimeSeriesRow& row) {
    if (closed_) throw std::logic_error("time-series writer: Append() after Close()");
    if (!std::isfinite(time) || (rows_ > 0 && time < last_time_)) {
      std::string t, last;
      AppendNumber(t, time);
      AppendNumber(last, last_time_);
      throw std::invalid_argument("time-series row at time " + t +
                                  " s: time must be finite and not before the previous row (" +
                                  last + " s)");
    }
    if (const std::string unset = row.FirstUnset(); !unset.empty()) {
      std::string t;
      AppendNumber(t, time);
      throw std::invalid_argument("time-series row at time " + t + " s: channel '" + unset +
                                  "' was not set");
    }
    const std::span<const double> v = row.values();
    if (v.size() != static_cast<size_t>(schema_.total_width())) {
      throw std::invalid_argument("time-series row: " + std::to_string(v.size()) +
                                  " values, the writer's schema has " +
                                  std::to_string(schema_.total_width()));
    }
    if (buffered_ == options_.chunk_rows) Flush();  // the last flush failed: retry first
    row.RoundValues(options_.significand_bits);
    if (file_.get() >= 0) {
      time_.buffer[buffered_] = time;
      for (size_t c = 0; c < channels_.size(); ++c) {
        Dataset& d = channels_[c];
        const auto first = v.begin() + schema_.offset(ChannelId{static_cast<int>(c)});
        std::copy(first, first + d.width, d.buffer.begin() + buffered_ * d.width);
      }
    }
    ++buffered_;
    if (csv_.is_open()) WriteCsvLine(time, v);
    ++rows_;
    last_time_ = time;
    row.Clear();
    if (buffered_ == options_.chunk_rows) Flush();
  }

  void Flush() {
    SilenceHdf5();
    WriteBuffered();
    if (file_.get() >= 0) {
      CheckStatus(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), "H5Fflush", Where());
      // HDF5 keeps freed blocks on free lists, one per block size; compressed chunks of every
      // size made them grow with the run. Releasing them at each flush keeps memory flat.
      CheckStatus(H5garbage_collect(), "H5garbage_collect", Where());
    }
    if (csv_.is_open()) {
      csv_.flush();
      if (!csv_) throw OutputError(CannotWrite(options_.csv_path, errno));
    }
    flushed_rows_ = rows_;
    flushed_time_ = last_time_;
  }

  void Close() {
    if (closed_) return;
    closed_ = true;  // even if the flush below fails: the files are not to be used again
    Flush();
    SilenceHdf5();
    for (Dataset& d : channels_) d.id.Close("H5Dclose", Where(d.name));
    time_.id.Close("H5Dclose", Where("time"));
    file_.Close("H5Fclose", Where());
    if (csv_.is_open()) {
      csv_.close();
      if (!csv_) throw OutputError(CannotWrite(options_.csv_path, errno));
    }
  }

  void MoveTo(const fs::path& hdf5_path, const fs::path& csv_path) {
    for (auto [from, to] :
         {std::pair{&options_.hdf5_path, hdf5_path}, std::pair{&options_.csv_path, csv_path}}) {
      if (from->empty() || to.empty()) continue;
      std::error_code ec;
      fs::rename(*from, to, ec);
      if (ec) {
        throw OutputError(to.string() + ": cannot replace it by " + from->string() + " (" +
                          ec.message() + ")");
      }
      *from = to;
    }
  }

  const TimeSeriesSchema& schema() const { return schema_; }
  int buffered_rows() const { return buffered_; }
  std::int64_t rows() const { return rows_; }
  std::int64_t flushed_rows() const { return flushed_rows_; }
  double flushed_time() const { return flushed_time_; }

 private:
  // One dataset and its in-memory chunk, row-major [chunk_rows × width].
  struct Dataset {
    std::string name;
    int width = 1;
    bool two_dimensional = false;
    Hdf5Handle id;
    std::vector<double> buffer;
  };

  std::string Where(const std::string& dataset = "") const {
    return options_.hdf5_path.string() + (dataset.empty() ? "" : ":/" + dataset);
  }

  void CreateHdf5() {
    const fs::path& path = options_.hdf5_path;
    if (path.has_parent_path() && !fs::is_directory(path.parent_path())) {
      throw std::runtime_error(path.string() + ": directory " + path.parent_path().string() +
                               " does not exist");
    }
    // Default (earliest) file format: no "file open for writing" flag in the superblock,
    // so a file left by a killed run opens without h5clear.
    file_ = Hdf5Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                       "H5Fcreate", Where());
    std::vector<std::string> names;
    for (const TimeSeriesChannel& c : schema_.channels()) names.push_back(c.name);
    WriteStringArrayAttribute(file_.get(), "channels", names, Where("(root)"));
    for (const auto& [key, value] : options_.file_attributes) {
      WriteStringAttribute(file_.get(), key, value, Where("(root)"));
    }
    WriteStringAttribute(file_.get(), "significand_bits",
                         std::to_string(options_.significand_bits), Where("(root)"));
    time_ = CreateDataset(TimeSeriesChannel::Scalar("time", "s", "simulated time"), H5T_IEEE_F64LE);
    // /time is the dimension scale of every channel's rows (HDF5 dimension scales: tools such as
    // h5py, HDFView and xarray then know the time of each row).
    CheckStatus(H5DSset_scale(time_.id.get(), "time"), "H5DSset_scale", Where("time"));
    for (const TimeSeriesChannel& c : schema_.channels()) {
      channels_.push_back(
          CreateDataset(c, options_.significand_bits <= 23 ? H5T_IEEE_F32LE : H5T_IEEE_F64LE));
      CheckStatus(H5DSattach_scale(channels_.back().id.get(), time_.id.get(), 0),
                  "H5DSattach_scale", Where(c.name));
    }
  }

  Dataset CreateDataset(const TimeSeriesChannel& c, hid_t file_type) {
    Dataset d;
    d.name = c.name;
    d.width = c.width();
    d.two_dimensional = !c.columns.empty();
    d.buffer.assign(static_cast<size_t>(options_.chunk_rows) * d.width, 0.0);
    const std::string what = Where(c.name);
    const int rank = d.two_dimensional ? 2 : 1;
    const std::array<hsize_t, 2> dims = {0, static_cast<hsize_t>(d.width)};
    const std::array<hsize_t, 2> max_dims = {H5S_UNLIMITED, static_cast<hsize_t>(d.width)};
    const std::array<hsize_t, 2> chunk = {static_cast<hsize_t>(options_.chunk_rows),
                                          static_cast<hsize_t>(d.width)};
    const Hdf5Handle space(H5Screate_simple(rank, dims.data(), max_dims.data()), H5Sclose,
                           "H5Screate_simple", what);
    const Hdf5Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "H5Pcreate", what);
    CheckStatus(H5Pset_chunk(dcpl.get(), rank, chunk.data()), "H5Pset_chunk", what);
    if (options_.deflate_level > 0) {
      CheckStatus(H5Pset_shuffle(dcpl.get()), "H5Pset_shuffle", what);
      CheckStatus(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(options_.deflate_level)),
                  "H5Pset_deflate", what);
      CheckStatus(H5Pset_chunk_opts(dcpl.get(), H5D_CHUNK_DONT_FILTER_PARTIAL_CHUNKS),
                  "H5Pset_chunk_opts", what);
    }
    const Hdf5Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "H5Pcreate", what);
    const Hdf5Handle dapl(UncachedDatasetAccess(what), H5Pclose, "H5Pcreate", what);
    CheckStatus(H5Pset_create_intermediate_group(lcpl.get(), 1), "H5Pset_create_intermediate_group",
                what);
    d.id = Hdf5Handle(H5Dcreate2(file_.get(), c.name.c_str(), file_type, space.get(),
                                 lcpl.get(), dcpl.get(), dapl.get()),
                      H5Dclose, "H5Dcreate2", what);
    WriteStringAttribute(d.id.get(), "units", c.unit, what);
    WriteStringAttribute(d.id.get(), "description", c.description, what);
    if (d.two_dimensional) WriteStringArrayAttribute(d.id.get(), "columns", c.columns, what);
    return d;
  }

  // Extends every dataset by the buffered rows and writes them; `time` last, so that a
  // failure in between leaves the readable row count (the length of `time`) unchanged.
  void WriteBuffered() {
    if (buffered_ == 0) return;
    if (file_.get() >= 0) {
      for (Dataset& d : channels_) WriteRows(d);
      WriteRows(time_);
    }
    written_ += buffered_;
    buffered_ = 0;
  }

  void WriteRows(Dataset& d) {
    const std::string what = Where(d.name);
    const int rank = d.two_dimensional ? 2 : 1;
    const std::array<hsize_t, 2> size = {static_cast<hsize_t>(written_ + buffered_),
                                         static_cast<hsize_t>(d.width)};
    const std::array<hsize_t, 2> start = {static_cast<hsize_t>(written_), 0};
    const std::array<hsize_t, 2> count = {static_cast<hsize_t>(buffered_),
                                          static_cast<hsize_t>(d.width)};
    CheckStatus(H5Dset_extent(d.id.get(), size.data()), "H5Dset_extent", what);
    const Hdf5Handle file_space(H5Dget_space(d.id.get()), H5Sclose, "H5Dget_space", what);
    CheckStatus(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr,
                                    count.data(), nullptr),
                "H5Sselect_hyperslab", what);
    const Hdf5Handle memory_space(H5Screate_simple(rank, count.data(), nullptr), H5Sclose,
                                  "H5Screate_simple", what);
    CheckStatus(H5Dwrite(d.id.get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                         H5P_DEFAULT, d.buffer.data()),
                "H5Dwrite", what);
  }

  void CreateCsv() {
    csv_.open(options_.csv_path, std::ios::out | std::ios::trunc);
    if (!csv_) throw OutputError(CannotWrite(options_.csv_path, errno));
    std::string header = "time [s]";
    for (const TimeSeriesChannel& c : schema_.channels()) {
      if (c.columns.empty()) {
        header += "," + c.name + " [" + c.unit + "]";
      } else {
        for (const std::string& label : c.columns) {
          header += "," + c.name + "/" + label + " [" + c.unit + "]";
        }
      }
    }
    csv_ << header << "\n";
  }

  void WriteCsvLine(double time, std::span<const double> values) {
    line_.clear();
    AppendNumber(line_, time);
    for (double v : values) {
      line_ += ',';
      AppendNumber(line_, v);
    }
    line_ += '\n';
    csv_ << line_;
  }

  TimeSeriesSchema schema_;
  TimeSeriesWriterOptions options_;
  Hdf5Handle file_;
  Dataset time_;
  std::vector<Dataset> channels_;  // [schema channels]
  std::ofstream csv_;
  std::string line_;  // reused CSV line, so appending allocates nothing in steady state
  int buffered_ = 0;
  std::int64_t written_ = 0;       // rows in the HDF5 datasets
  std::int64_t rows_ = 0;          // rows appended
  double last_time_ = 0.0;         // [s]
  std::int64_t flushed_rows_ = 0;  // rows on disk after the last successful Flush()
  double flushed_time_ = 0.0;      // [s] time of the last of them
  bool closed_ = false;
};

namespace {

// A failed HDF5 or CSV write of the writer is an OutputError (the reader's stay runtime_error).
template <class F>
decltype(auto) AsOutputError(F&& f) {
  try {
    return f();
  } catch (const OutputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
}

}  // namespace

TimeSeriesWriter::TimeSeriesWriter(TimeSeriesSchema schema, TimeSeriesWriterOptions options)
    : impl_(AsOutputError(
          [&] { return std::make_unique<Impl>(std::move(schema), std::move(options)); })) {}

TimeSeriesWriter::~TimeSeriesWriter() {
  try {
    impl_->Close();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw; see Close()
  }
}

void TimeSeriesWriter::Append(double time, TimeSeriesRow& row) {
  AsOutputError([&] { impl_->Append(time, row); });
}
void TimeSeriesWriter::Flush() {
  AsOutputError([&] { impl_->Flush(); });
}
void TimeSeriesWriter::Close() {
  AsOutputError([&] { impl_->Close(); });
}
void TimeSeriesWriter::MoveTo(const fs::path& hdf5_path, const fs::path& csv_path) {
  impl_->MoveTo(hdf5_path, csv_path);
}
const TimeSeriesSchema& TimeSeriesWriter::schema() const { return impl_->schema(); }
int TimeSeriesWriter::buffered_rows() const { return impl_->buffered_rows(); }
std::int64_t TimeSeriesWriter::rows() const { return impl_->rows(); }
std::int64_t TimeSeriesWriter::flushed_rows() const { return impl_->flushed_rows(); }
double TimeSeriesWriter::flushed_time() const { return impl_->flushed_time(); }

// -----------------------------------------------------------------------------------------
// Reader

const TimeSeriesChannelData& TimeSeriesData::Channel(std::string_view name) const {
  for (const TimeSeriesChannelData& c : channels) {
    if (c.channel.name == name) return c;
  }
  throw std::out_of_range("time series: no channel '" + std::string(name) + "'");
}

namespace {

// Names of the root group's attributes (collected in a C callback that never throws).
herr_t CollectAttributeName(hid_t /*location*/, const char* name, const H5A_info_t* /*info*/,
                            void* client) noexcept {
  try {
    static_cast<std::vector<std::string>*>(client)->emplace_back(name);
    return 0;
  } catch (...) {
    return -1;
  }
}

// Reads rows [first, first + count) of a dataset [rows] or [rows × width] into a vector; `rows`
// is the file's row count (that of /time), which the dataset must have at least.
std::vector<double> ReadRows(hid_t dataset, std::int64_t rows, std::int64_t first,
                             std::int64_t count, int* width, const std::string& what) {
  const Hdf5Handle space(H5Dget_space(dataset), H5Sclose, "H5Dget_space", what);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank != 1 && rank != 2) {
    throw std::runtime_error(what + ": rank " + std::to_string(rank) + ", expected 1 or 2");
  }
  std::array<hsize_t, 2> dims = {0, 1};
  CheckStatus(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr),
              "H5Sget_simple_extent_dims", what);
  if (dims[0] < static_cast<hsize_t>(rows)) {
    throw std::runtime_error(what + ": " + std::to_string(dims[0]) + " rows, fewer than the " +
                             std::to_string(rows) + " of /time");
  }
  *width = static_cast<int>(dims[1]);
  std::vector<double> values(static_cast<size_t>(count) * dims[1]);
  if (count == 0) return values;
  const std::array<hsize_t, 2> start = {static_cast<hsize_t>(first), 0};
  const std::array<hsize_t, 2> extent = {static_cast<hsize_t>(count), dims[1]};
  CheckStatus(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr,
                                  extent.data(), nullptr),
              "H5Sselect_hyperslab", what);
  const Hdf5Handle memory(H5Screate_simple(rank, extent.data(), nullptr), H5Sclose,
                          "H5Screate_simple", what);
  CheckStatus(
      H5Dread(dataset, H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT, values.data()),
      "H5Dread", what);
  return values;
}

}  // namespace

class TimeSeriesReader::Impl {
 public:
  explicit Impl(const fs::path& path) : file_(path.string()) {
    if (!fs::is_regular_file(path)) throw std::runtime_error(file_ + ": no such file");
    SilenceHdf5();
    h_ = Hdf5Handle(H5Fopen(file_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "H5Fopen",
                    file_);
    std::vector<std::string> root_attributes;
    hsize_t index = 0;
    CheckStatus(H5Aiterate2(h_.get(), H5_INDEX_NAME, H5_ITER_INC, &index, CollectAttributeName,
                            &root_attributes),
                "H5Aiterate2", file_ + ":/");
    std::vector<std::string> names;
    for (const std::string& a : root_attributes) {
      if (a == "channels") {
        names = ReadStrings(h_.get(), a, file_ + ":/");
      } else {
        file_attributes_[a] = ReadString(h_.get(), a, file_ + ":/");
      }
    }
    const Hdf5Handle dapl(UncachedDatasetAccess(file_), H5Pclose, "H5Pcreate", file_);
    time_ = Hdf5Handle(H5Dopen2(h_.get(), "time", dapl.get()), H5Dclose, "H5Dopen2",
                       file_ + ":/time");
    {
      const Hdf5Handle space(H5Dget_space(time_.get()), H5Sclose, "H5Dget_space",
                             file_ + ":/time");
      rows_ = H5Sget_simple_extent_npoints(space.get());
      if (rows_ < 0) ThrowHdf5("H5Sget_simple_extent_npoints", file_ + ":/time");
    }
    for (const std::string& name : names) {
      const std::string what = file_ + ":/" + name;
      Hdf5Handle d(H5Dopen2(h_.get(), name.c_str(), dapl.get()), H5Dclose, "H5Dopen2", what);
      TimeSeriesChannel c;
      c.name = name;
      c.unit = ReadString(d.get(), "units", what);
      c.description = ReadString(d.get(), "description", what);
      if (HasAttribute(d.get(), "columns", what)) c.columns = ReadStrings(d.get(), "columns", what);
      channels_.push_back(std::move(c));
      datasets_.push_back(std::move(d));
    }
  }

  TimeSeriesData Read(std::int64_t first, std::int64_t count) const {
    SilenceHdf5();
    first = std::clamp<std::int64_t>(first, 0, rows_);
    count = std::clamp<std::int64_t>(count, 0, rows_ - first);
    TimeSeriesData data;
    data.file_attributes = file_attributes_;
    int width = 0;
    data.time = ReadRows(time_.get(), rows_, first, count, &width, file_ + ":/time");
    for (size_t i = 0; i < channels_.size(); ++i) {
      const std::string what = file_ + ":/" + channels_[i].name;
      TimeSeriesChannelData c{channels_[i], {}};
      c.values = ReadRows(datasets_[i].get(), rows_, first, count, &width, what);
      if (width != c.channel.width()) {
        throw std::runtime_error(what + ": " + std::to_string(width) + " columns but " +
                                 std::to_string(c.channel.width()) + " column labels");
      }
      data.channels.push_back(std::move(c));
    }
    return data;
  }

  std::int64_t rows() const { return rows_; }
  const std::map<std::string, std::string>& file_attributes() const { return file_attributes_; }
  const std::vector<TimeSeriesChannel>& channels() const { return channels_; }

 private:
  std::string file_;
  Hdf5Handle h_;
  Hdf5Handle time_;
  std::vector<Hdf5Handle> datasets_;  // [channels_]
  std::vector<TimeSeriesChannel> channels_;
  std::map<std::string, std::string> file_attributes_;
  std::int64_t rows_ = 0;
};

TimeSeriesReader::TimeSeriesReader(const fs::path& path) : impl_(std::make_unique<Impl>(path)) {}
TimeSeriesReader::~TimeSeriesReader() = default;
TimeSeriesReader::TimeSeriesReader(TimeSeriesReader&&) noexcept = default;
TimeSeriesReader& TimeSeriesReader::operator=(TimeSeriesReader&&) noexcept = default;
std::int64_t TimeSeriesReader::rows() const { return impl_->rows(); }
const std::map<std::string, std::string>& TimeSeriesReader::file_attributes() const {
  return impl_->file_attributes();
}
const std::vector<TimeSeriesChannel>& TimeSeriesReader::channels() const {
  return impl_->channels();
}
TimeSeriesData TimeSeriesReader::Read(std::int64_t first, std::int64_t count) const {
  return impl_->Read(first, count);
}
int TimeSeriesReader::significand_bits() const {
  const auto it = impl_->file_attributes().find("significand_bits");
  if (it == impl_->file_attributes().end()) return 52;  // files written before the attribute
  int bits = 0;
  const auto [end, ec] = std::from_chars(it->second.data(), it->second.data() + it->second.size(), bits);
  if (ec != std::errc() || end != it->second.data() + it->second.size() || bits < 1 || bits > 52) {
    throw std::runtime_error("time series: root attribute significand_bits = '" + it->second +
                             "': expected an integer in [1, 52]");
  }
  return bits;
}

TimeSeriesData ReadTimeSeries(const fs::path& path) {
  const TimeSeriesReader reader(path);
  return reader.Read(0, reader.rows());
}

// -----------------------------------------------------------------------------------------
// Standard channels of a dynamic run (Figs. 6–14 of the seed).

TimeSeriesSchema RunOutputSchema(int ball_count, RunChannels* ids) {
  if (ball_count < 1) {
    throw std::invalid_argument("RunOutputSchema: ball_count = " + std::to_string(ball_count) +
                                ": must be >= 1");
  }
  TimeSeriesSchema s;
  RunChannels& r = *ids;
  using C = TimeSeriesChannel;
  const int z = ball_count;
  r.inner_load = s.Add(C::Numbered("ball/inner_load", "N", "ball/inner-race normal load", z));
  r.outer_load = s.Add(C::Numbered("ball/outer_load", "N", "ball/outer-race normal load", z));
  r.inner_contact_angle =
      s.Add(C::Numbered("ball/inner_contact_angle", "deg", "ball/inner-race contact angle", z));
  r.outer_contact_angle =
      s.Add(C::Numbered("ball/outer_contact_angle", "deg", "ball/outer-race contact angle", z));
  r.inner_spin_to_roll =
      s.Add(C::Numbered("ball/inner_spin_to_roll", "-", "spin-to-roll ratio at the inner race", z));
  r.outer_spin_to_roll =
      s.Add(C::Numbered("ball/outer_spin_to_roll", "-", "spin-to-roll ratio at the outer race", z));
  r.ball_angular_velocity_x = s.Add(C::Numbered(
      "ball/angular_velocity_x", "rad/s", "ball angular velocity, orbital frame x (axial)", z));
  r.ball_angular_velocity_y = s.Add(
      C::Numbered("ball/angular_velocity_y", "rad/s", "ball angular velocity, orbital frame y", z));
  r.ball_angular_velocity_z = s.Add(
      C::Numbered("ball/angular_velocity_z", "rad/s", "ball angular velocity, orbital frame z", z));
  r.ball_cage_force =
      s.Add(C::Numbered("ball_cage/normal_force", "N", "ball/cage pocket normal force", z));
  r.ball_cage_contact_angle =
      s.Add(C::Numbered("ball_cage/contact_angle", "deg",
                        "ball/cage contact angle (0: cage drives ball, 180: ball drives cage)", z));
  r.ball_cage_approach = s.Add(C::Numbered("ball_cage/approach_ratio", "-",
                                           "ball/cage approach / radial pocket clearance", z));
  r.cage_land_normal_force =
      s.Add(C::Numbered("cage_land/normal_force", "N", "cage/land normal force", 2));
  r.cage_land_traction_force =
      s.Add(C::Numbered("cage_land/traction_force", "N", "cage/land traction force", 2));
  r.cage_land_min_film = s.Add(C::Numbered(
      "cage_land/min_film", "m", "cage/land thinnest film (< critical film: metal contact)", 2));
  r.cage_land_wear_power =
      s.Add(C::Numbered("cage_land/metal_sliding_power", "W",
                        "cage/land metal-contact load x slip speed (Archard wear power)", 2));
  r.cage_land_pv = s.Add(C::Numbered("cage_land/pv_factor", "Pa*m/s",
                                     "cage/land PV factor: load / projected area x slip speed", 2));
  r.ball_cage_wear_power =
      s.Add(C::Numbered("ball_cage/metal_sliding_power", "W",
                        "ball/cage metal-contact load x slip speed (Archard wear power)", z));
  r.cage_position_x = s.Add(C::Scalar("cage/position_x", "m", "cage mass centre, axial"));
  r.cage_position_y = s.Add(C::Scalar("cage/position_y", "m", "cage mass centre, y"));
  r.cage_position_z = s.Add(C::Scalar("cage/position_z", "m", "cage mass centre, z"));
  r.cage_velocity_x = s.Add(C::Scalar("cage/velocity_x", "m/s", "cage mass-centre velocity, x"));
  r.cage_velocity_y = s.Add(C::Scalar("cage/velocity_y", "m/s", "cage mass-centre velocity, y"));
  r.cage_velocity_z = s.Add(C::Scalar("cage/velocity_z", "m/s", "cage mass-centre velocity, z"));
  r.cage_orbital_speed = s.Add(
      C::Scalar("cage/orbital_speed", "rad/s", "orbital (whirl) angular speed of the cage centre"));
  r.cage_angular_velocity_x =
      s.Add(C::Scalar("cage/angular_velocity_x", "rad/s", "cage angular velocity, x (axial)"));
  r.cage_angular_velocity_y =
      s.Add(C::Scalar("cage/angular_velocity_y", "rad/s", "cage angular velocity, y"));
  r.cage_angular_velocity_z =
      s.Add(C::Scalar("cage/angular_velocity_z", "rad/s", "cage angular velocity, z"));
  r.cage_whirl_ratio = s.Add(
      C::Scalar("cage/whirl_ratio", "-", "cage whirl ratio: orbital speed / cage angular speed"));
  r.cage_skid_ratio =
      s.Add(C::Scalar("cage/skid_ratio", "-", "cage skid ratio: cage angular speed / shaft speed"));
  r.ring_torque = s.Add(
      C{"bearing/torque", "N*m", "bearing torque on each ring about the axis", {"inner", "outer"}});
  r.inner_ring_force = s.Add(C{"bearing/inner_ring_force",
                               "N",
                               "sum of the ball and cage/land forces on the inner ring",
                               {"x", "y", "z"}});
  r.outer_ring_force = s.Add(C{"bearing/outer_ring_force",
                               "N",
                               "sum of the ball and cage/land forces on the outer ring",
                               {"x", "y", "z"}});
  r.inner_ring_position = s.Add(C{"inner_ring/position",
                                  "m",
                                  "inner-ring displacement from the concentric position",
                                  {"x", "y", "z"}});
  r.inner_ring_tilt = s.Add(C{"inner_ring/tilt", "rad", "inner-ring tilt", {"y", "z"}});
  r.outer_ring_position = s.Add(C{"outer_ring/position",
                                  "m",
                                  "outer-ring displacement (0 when it is fixed)",
                                  {"x", "y", "z"}});
  r.outer_ring_tilt = s.Add(C{"outer_ring/tilt", "rad", "outer-ring tilt", {"y", "z"}});
  r.power_loss = s.Add(C::Scalar("bearing/power_loss", "W", "bearing power loss"));
  r.power_loss_by_interaction = s.Add(C{"bearing/power_loss_by_interaction",
                                        "W",
                                        "power loss of the race contacts, pockets, ball drag and churning, lands",
                                        {"race", "pocket", "drag", "land"}});
  r.load_slip_integral = s.Add(C::Scalar("bearing/load_slip_integral", "N*m",
                                         "cumulative load-slip integral over all contacts"));
  r.ball_cage_peak_force = s.Add(C::Numbered(
      "ball_cage/peak_normal_force", "N",
      "ball/cage pocket normal force of largest magnitude since the previous row (every step)", z));
  r.cage_land_peak_force = s.Add(
      C::Numbered("cage_land/peak_normal_force", "N",
                  "largest cage/land normal force since the previous row (every step)", 2));
  r.inner_speed = s.Add(C::Scalar("bearing/inner_speed", "rad/s",
                                  "inner-ring angular velocity about the axis (the schedule's)"));
  r.inner_acceleration = s.Add(C::Scalar("bearing/inner_acceleration", "rad/s^2",
                                         "inner-ring angular acceleration (the schedule's)"));
  return s;
}

}  // namespace rebdyn
