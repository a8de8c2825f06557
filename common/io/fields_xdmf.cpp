#include "common/io/fields_xdmf.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "common/io/hdf5_handle.hpp"

namespace dfb::io::detail {
namespace {

struct ArrayInfo {
  std::string path;  // "/point_data/velocity"
  std::string name;
  bool on_cells = false;
  std::vector<hsize_t> dims;
  std::size_t precision = 4;  // bytes
};

// What the XDMF needs of one frame file, read back from the file.
struct FrameInfo {
  double time = 0;
  std::string topology;
  hsize_t points = 0, triangles = 0;
  std::array<std::int64_t, 3> cells{0, 0, 0};
  std::array<double, 3> origin{0, 0, 0};
  double spacing = 0;
  std::vector<ArrayInfo> arrays;
};

[[noreturn]] void unreadable(const std::string& path, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: not a readable field frame ({})", path, what));
}

void read_attribute(hid_t object, const char* name, hid_t mem_type, void* out,
                    const std::string& path) {
  H5Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Aread(attr.get(), mem_type, out) < 0)
    unreadable(path, fmt::format("attribute {}", name));
}

std::string read_text_attribute(hid_t object, const char* name, const std::string& path) {
  H5Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) unreadable(path, fmt::format("attribute {}", name));
  H5Handle type(H5Aget_type(attr.get()), H5Tclose);
  std::string value(H5Tget_size(type.get()), '\0');
  if (H5Aread(attr.get(), type.get(), value.data()) < 0)
    unreadable(path, fmt::format("attribute {}", name));
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return value;
}

std::vector<hsize_t> dims_of(hid_t parent, const std::string& name, std::size_t* bytes,
                             const std::string& path) {
  H5Handle set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) unreadable(path, "dataset " + name);
  H5Handle space(H5Dget_space(set.get()), H5Sclose);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.get())));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  if (bytes) {
    H5Handle type(H5Dget_type(set.get()), H5Tclose);
    *bytes = H5Tget_size(type.get());
  }
  return dims;
}

herr_t collect(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

void read_arrays(hid_t file, const char* group, bool on_cells, FrameInfo& info,
                 const std::string& path) {
  if (H5Lexists(file, group, H5P_DEFAULT) <= 0) return;
  H5Handle g(H5Gopen2(file, group, H5P_DEFAULT), H5Gclose);
  std::vector<std::string> names;  // by name: a deterministic order
  if (!g.valid() || H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names) < 0)
    unreadable(path, fmt::format("group {}", group));
  for (const auto& n : names) {
    ArrayInfo a{fmt::format("/{}/{}", group, n), n, on_cells, {}, 4};
    a.dims = dims_of(g.get(), n, &a.precision, path);
    info.arrays.push_back(std::move(a));
  }
}

FrameInfo read_frame_info(const std::string& path) {
  H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) unreadable(path, "cannot open it as HDF5");
  FrameInfo info;
  read_attribute(file.get(), "time", H5T_NATIVE_DOUBLE, &info.time, path);
  info.topology = read_text_attribute(file.get(), "topology", path);
  H5Handle geometry(H5Gopen2(file.get(), "geometry", H5P_DEFAULT), H5Gclose);
  if (!geometry.valid()) unreadable(path, "group geometry");
  if (info.topology == "uniform_grid") {
    read_attribute(geometry.get(), "cells", H5T_NATIVE_INT64, info.cells.data(), path);
    read_attribute(geometry.get(), "origin", H5T_NATIVE_DOUBLE, info.origin.data(), path);
    read_attribute(geometry.get(), "spacing", H5T_NATIVE_DOUBLE, &info.spacing, path);
  } else if (info.topology == "points" || info.topology == "triangles") {
    info.points = dims_of(geometry.get(), "points", nullptr, path).at(0);
    if (info.topology == "triangles")
      info.triangles = dims_of(geometry.get(), "triangles", nullptr, path).at(0);
  } else {
    unreadable(path, "unknown topology '" + info.topology + "'");
  }
  read_arrays(file.get(), "point_data", false, info, path);
  read_arrays(file.get(), "cell_data", true, info, path);
  return info;
}

// Frame files already read by this process, so that rewriting the index after each of N frames
// opens each file once rather than N times. A file replaced since (another inode, size or
// modification time) is read again.
struct Stamp {
  ino_t inode = 0;
  off_t size = 0;
  std::int64_t mtime_ns = 0;
  bool operator==(const Stamp&) const = default;
};

FrameInfo cached_frame_info(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::pair<Stamp, FrameInfo>> cache;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) unreadable(path, "cannot stat it");
  const Stamp stamp{st.st_ino, st.st_size,
                    static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
  std::lock_guard lock(mutex);
  auto it = cache.find(path);
  if (it != cache.end() && it->second.first == stamp) return it->second.second;
  FrameInfo info = read_frame_info(path);
  cache[path] = {stamp, info};
  return info;
}

std::string join(const std::vector<hsize_t>& dims) {
  std::string s;
  for (hsize_t d : dims) {
    if (!s.empty()) s += ' ';
    s += std::to_string(d);
  }
  return s;
}

std::string data_item(const std::vector<hsize_t>& dims, bool integer, std::size_t precision,
                      const std::string& reference) {
  return fmt::format(
      "<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}"
      "</DataItem>",
      join(dims), integer ? "Int" : "Float", precision, reference);
}

void append_grid(std::string& out, const std::string& name, std::uint64_t index,
                 const FrameInfo& f) {
  const std::string file = name + "/" + frame_file_name(name, index);
  const std::string pad = "      ";
  out += fmt::format("{}<Grid Name=\"{}_{:08d}\" GridType=\"Uniform\">\n", pad, name, index);
  out += fmt::format("{}  <Time Value=\"{}\"/>\n", pad, f.time);
  if (f.topology == "uniform_grid") {
    // XDMF orders every triple slowest first (z y x); a CoRectMesh counts nodes, not cells.
    out += fmt::format("{}  <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"{} {} {}\"/>\n",
                       pad, f.cells[2] + 1, f.cells[1] + 1, f.cells[0] + 1);
    out += fmt::format("{}  <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n", pad);
    out += fmt::format(
        "{}    <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" "
        "Format=\"XML\">{} {} {}</DataItem>\n",
        pad, f.origin[2], f.origin[1], f.origin[0]);
    out += fmt::format(
        "{}    <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" "
        "Format=\"XML\">{} {} {}</DataItem>\n",
        pad, f.spacing, f.spacing, f.spacing);
  } else {
    const bool points = f.topology == "points";
    const hsize_t cells = points ? f.points : f.triangles;
    out += fmt::format("{}  <Topology TopologyType=\"{}\" NumberOfElements=\"{}\"{}>\n", pad,
                       points ? "Polyvertex" : "Triangle", cells,
                       points ? " NodesPerElement=\"1\"" : "");
    out +=
        fmt::format("{}    {}\n", pad,
                    points ? data_item({f.points}, true, 8, file + ":/geometry/vertices")
                           : data_item({f.triangles, 3}, true, 8, file + ":/geometry/triangles"));
    out += fmt::format("{}  </Topology>\n", pad);
    out += fmt::format("{}  <Geometry GeometryType=\"XYZ\">\n", pad);
    out += fmt::format("{}    {}\n", pad,
                       data_item({f.points, 3}, false, 8, file + ":/geometry/points"));
  }
  out += fmt::format("{}  </Geometry>\n", pad);
  for (const ArrayInfo& a : f.arrays) {
    const bool vector = a.dims.size() == (f.topology == "uniform_grid" ? 4u : 2u);
    out += fmt::format("{}  <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"{}\">\n", pad,
                       a.name, vector ? "Vector" : "Scalar", a.on_cells ? "Cell" : "Node");
    out +=
        fmt::format("{}    {}\n", pad, data_item(a.dims, false, a.precision, file + ":" + a.path));
    out += fmt::format("{}  </Attribute>\n", pad);
  }
  out += fmt::format("{}</Grid>\n", pad);
}

// Index of a canonical frame file name of this series, or -1.
std::int64_t index_of(const std::string& file, const std::string& name) {
  const std::string prefix = name + "_";
  if (!file.starts_with(prefix) || !file.ends_with(".h5")) return -1;
  const std::string digits = file.substr(prefix.size(), file.size() - prefix.size() - 3);
  if (digits.empty() || digits.size() > 18 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  const auto index = static_cast<std::int64_t>(std::stoll(digits));
  // Only the name this library writes: "grains_12.h5" beside "grains_00000012.h5" is not a frame.
  return frame_file_name(name, static_cast<std::uint64_t>(index)) == file ? index : -1;
}

}  // namespace

std::string frame_file_name(const std::string& name, std::uint64_t index) {
  return fmt::format("{}_{:08d}.h5", name, index);
}

void write_xdmf_index(const std::string& directory, const std::string& name) {
  std::map<std::int64_t, std::string> frames;  // sorted by index
  for (const auto& entry : std::filesystem::directory_iterator(directory + "/" + name)) {
    const std::string file = entry.path().filename().string();
    const std::int64_t index = index_of(file, name);
    if (index >= 0 && entry.is_regular_file()) frames[index] = entry.path().string();
  }
  std::string out = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  out += fmt::format("    <Grid Name=\"{}\" GridType=\"Collection\" CollectionType=\"Temporal\">\n",
                     name);
  for (const auto& [index, path] : frames)
    append_grid(out, name, static_cast<std::uint64_t>(index), cached_frame_info(path));
  out += "    </Grid>\n  </Domain>\n</Xdmf>\n";

  const std::string path = directory + "/" + name + ".xdmf";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << out;
    f.close();
    if (!f) {
      std::remove(tmp.c_str());
      throw std::runtime_error(fmt::format("{}: cannot write (disk full?)", tmp));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(fmt::format("cannot rename {} to {}", tmp, path));
}

}  // namespace dfb::io::detail
