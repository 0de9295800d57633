// What the end-to-end run tests share: a fast case and bit-for-bit comparisons of two runs.
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/io/time_series.h"
#include "tests/io/test_support.h"

namespace rebdyn_cli_test {

namespace fs = std::filesystem;

using rebdyn_test::ReadText;

// The engine case with a coarse traction quadrature (8 strips × 1 point) so that a few
// revolutions run in about a second; written to a fresh temporary folder (per test), with
// `from` → `to` replaced in its text if given.
inline fs::path FastCase(const std::string& from = "", const std::string& to = "") {
  const fs::path dir = rebdyn_test::FreshTestDir("rebdyn_run_test");
  std::string text = ReadText(std::string(REBDYN_SOURCE_DIR) + "/data/cases/engine_100mm.yaml");
  auto replace = [&text](const std::string& a, const std::string& b) {
    text.replace(text.find(a), a.size(), b);
  };
  replace("traction_strips: 24", "traction_strips: 8");
  replace("traction_points: 4", "traction_points: 1");
  replace("lubricant: mil_l_7808",
          "lubricant: " + std::string(REBDYN_SOURCE_DIR) + "/data/lubricants/mil_l_7808.yaml");
  if (!from.empty()) replace(from, to);
  std::ofstream(dir / "case.yaml") << text;
  return dir;
}

// The bytes of an HDF5 dataset or attribute with the dims and the in-file type, for comparison:
// variable-length strings are read as text, numbers and fixed strings as the type's native bytes.
// References (the dimension-scale bookkeeping DIMENSION_LIST and REFERENCE_LIST: vlen of object
// references, compounds holding them) are file addresses, not compared as bytes: the scales a
// dataset is attached to are compared by name instead (CollectHdf5Object).
struct Hdf5Value {
  std::vector<hsize_t> dims;
  std::string type;  // class and size, e.g. "1:8" (H5T_FLOAT, 8 bytes), "3:vlen"
  std::vector<char> bytes;
  bool operator==(const Hdf5Value&) const = default;
};

inline std::string Hdf5TypeName(hid_t type) {
  const bool vlen = H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0;
  return std::to_string(static_cast<int>(H5Tget_class(type))) + ":" +
         (vlen ? std::string("vlen") : std::to_string(H5Tget_size(type)));
}

// `read(native_type, buffer)` reads the whole value.
template <typename Read>
Hdf5Value ReadHdf5Value(hid_t space, hid_t file_type, const Read& read) {
  Hdf5Value v;
  const int rank = H5Sget_simple_extent_ndims(space);
  v.dims.resize(static_cast<size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, v.dims.data(), nullptr);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  v.type = Hdf5TypeName(file_type);
  const H5T_class_t kind = H5Tget_class(file_type);
  if (kind == H5T_VLEN || kind == H5T_REFERENCE || kind == H5T_COMPOUND) return v;
  const hid_t native = H5Tget_native_type(file_type, H5T_DIR_ASCEND);
  if (kind == H5T_STRING && H5Tis_variable_str(file_type) > 0) {
    std::vector<char*> strings(static_cast<size_t>(n));
    read(native, strings.data());
    for (char* c : strings) {
      const std::string text = c ? c : "";
      v.bytes.insert(v.bytes.end(), text.begin(), text.end());
      v.bytes.push_back('\0');
    }
    H5Dvlen_reclaim(native, space, H5P_DEFAULT, strings.data());
  } else {
    v.bytes.resize(static_cast<size_t>(n) * H5Tget_size(native));
    read(native, v.bytes.data());
  }
  H5Tclose(native);
  return v;
}

// Every object of an HDF5 file by path ("/", "/time", "/ball/inner_load", ...): for a dataset its
// value under "", and every attribute of every object under its name.
using Hdf5Contents = std::map<std::string, std::map<std::string, Hdf5Value>>;

inline herr_t CollectHdf5Attribute(hid_t object, const char* name, const H5A_info_t*, void* out) {
  const hid_t a = H5Aopen(object, name, H5P_DEFAULT);
  const hid_t space = H5Aget_space(a);
  const hid_t type = H5Aget_type(a);
  (*static_cast<std::map<std::string, Hdf5Value>*>(out))[name] = ReadHdf5Value(
      space, type, [&](hid_t native, void* buffer) { H5Aread(a, native, buffer); });
  H5Tclose(type);
  H5Sclose(space);
  H5Aclose(a);
  return 0;
}

inline void CollectHdf5Object(hid_t file, const std::string& path, Hdf5Contents* out) {
  const hid_t o = H5Oopen(file, path.c_str(), H5P_DEFAULT);
  std::map<std::string, Hdf5Value>& entry = (*out)[path];
  hsize_t index = 0;
  H5Aiterate2(o, H5_INDEX_NAME, H5_ITER_INC, &index, CollectHdf5Attribute, &entry);
  if (H5Iget_type(o) == H5I_DATASET) {
    const hid_t space = H5Dget_space(o);
    const hid_t type = H5Dget_type(o);
    entry[""] = ReadHdf5Value(space, type, [&](hid_t native, void* buffer) {
      H5Dread(o, native, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
    });
    for (unsigned dim = 0; dim < entry[""].dims.size(); ++dim) {
      Hdf5Value& scales = entry["dimension scale " + std::to_string(dim)];
      H5DSiterate_scales(
          o, dim, nullptr,
          [](hid_t, unsigned, hid_t scale, void* names) -> herr_t {
            char name[256] = {};
            H5Iget_name(scale, name, sizeof name);
            auto& bytes = static_cast<Hdf5Value*>(names)->bytes;
            bytes.insert(bytes.end(), name, name + std::strlen(name) + 1);
            return 0;
          },
          &scales);
    }
    H5Tclose(type);
    H5Sclose(space);
  }
  H5Oclose(o);
}

inline herr_t CollectHdf5Link(hid_t, const char* name, const H5L_info_t*, void* paths) {
  static_cast<std::vector<std::string>*>(paths)->push_back(std::string("/") + name);
  return 0;
}

inline Hdf5Contents ReadHdf5Contents(const fs::path& path) {
  const hid_t file = H5Fopen(path.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0) << path;
  Hdf5Contents contents;
  if (file < 0) return contents;
  std::vector<std::string> paths{"/"};
  H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC, CollectHdf5Link, &paths);
  for (const std::string& p : paths) CollectHdf5Object(file, p, &contents);
  H5Fclose(file);
  return contents;
}

// Two runs' timeseries.h5 equal bit for bit: the same objects, every dataset's dims, type and
// bytes, every attribute of every group and dataset, but the two root attributes a resumed (or
// differently threaded) run writes for itself, command_line and solver_options (README
// "provenance"). Also the rows as ReadTimeSeries reads them, for the messages.
inline void ExpectIdentical(const fs::path& a, const fs::path& b) {
  const rebdyn::TimeSeriesData da = rebdyn::ReadTimeSeries(a / rebdyn::kTimeSeriesFileName);
  const rebdyn::TimeSeriesData db = rebdyn::ReadTimeSeries(b / rebdyn::kTimeSeriesFileName);
  ASSERT_EQ(da.rows(), db.rows());
  ASSERT_GT(da.rows(), 10);
  Hdf5Contents ca = ReadHdf5Contents(a / rebdyn::kTimeSeriesFileName);
  Hdf5Contents cb = ReadHdf5Contents(b / rebdyn::kTimeSeriesFileName);
  for (const char* own : {"command_line", "solver_options"}) {
    ASSERT_EQ(ca["/"].erase(own), 1u) << own;
    ASSERT_EQ(cb["/"].erase(own), 1u) << own;
  }
  ASSERT_GT(ca.size(), da.channels.size()) << "every channel, /time and the groups";
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, _] : ca) names_a.push_back(name);
  for (const auto& [name, _] : cb) names_b.push_back(name);
  ASSERT_EQ(names_a, names_b);
  int datasets = 0;
  for (const auto& [name, values] : ca) {
    const auto& other = cb.at(name);
    datasets += values.count("") ? 1 : 0;
    if (values.count("")) {
      EXPECT_EQ(values.at("").dims.front(), static_cast<hsize_t>(da.rows())) << name;
    }
    for (const auto& [key, value] : values) {
      ASSERT_TRUE(other.count(key)) << name << " " << key;
      EXPECT_TRUE(value == other.at(key)) << name << (key.empty() ? "" : " attribute ") << key;
    }
    EXPECT_EQ(values.size(), other.size()) << name;
  }
  EXPECT_EQ(datasets, static_cast<int>(da.channels.size()) + 1) << "the channels and /time";
}

// Every summary.json field of two runs equal but the clocks and the provenance's command line and
// options (a resumed run's differ from those of the run it continues).
inline void ExpectSameSummary(const fs::path& a, const fs::path& b) {
  nlohmann::json sa = nlohmann::json::parse(ReadText(a / "summary.json"));
  nlohmann::json sb = nlohmann::json::parse(ReadText(b / "summary.json"));
  for (const char* clock : {"cpu_time_s", "wall_time_s"}) {
    sa.erase(clock);
    sb.erase(clock);
  }
  for (const char* own : {"command_line", "solver_options"}) {
    sa["provenance"].erase(own);
    sb["provenance"].erase(own);
  }
  EXPECT_EQ(sa, sb) << sa.dump(1) << "\n" << sb.dump(1);
}

}  // namespace rebdyn_cli_test
