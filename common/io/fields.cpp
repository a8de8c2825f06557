#include "common/io/fields.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "common/io/fields_xdmf.hpp"
#include "common/io/hdf5_handle.hpp"

namespace dfb::io {
namespace {

using Topology = FieldFrame::Topology;

bool valid_name(const std::string& s, bool allow_dash) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && !(allow_dash && c == '-'))
      return false;
  return true;
}

// What one array's values are counted over, e.g. {3, "point", 10}.
struct Count {
  std::size_t n;
  const char* per;
};

Count count_of(const FieldFrame& f, const FieldArray& a) {
  switch (f.topology) {
    case Topology::kUniformGrid:
      return {static_cast<std::size_t>(f.cells[0]) * static_cast<std::size_t>(f.cells[1]) *
                  static_cast<std::size_t>(f.cells[2]),
              "cell"};
    case Topology::kPoints:
      return {f.points.size() / 3, "point"};
    case Topology::kTriangles:
      if (a.on_cells) return {f.triangles.size() / 3, "triangle"};
      return {f.points.size() / 3, "node"};
  }
  return {0, "?"};
}

void validate(const std::string& name, const FieldFrame& f) {
  const std::string frame = fmt::format("field frame {} (index {})", name, f.index);
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(fmt::format("{}: {}", frame, what));
  };
  if (!valid_name(name, true))
    fail("the name must be letters, digits, '_' or '-' (it names files)");
  if (!std::isfinite(f.time)) fail(fmt::format("time = {} is not finite", f.time));
  if (f.topology == Topology::kUniformGrid) {
    if (f.cells[0] <= 0 || f.cells[1] <= 0 || f.cells[2] <= 0)
      fail(fmt::format("cells = ({}, {}, {}): every count must be positive", f.cells[0], f.cells[1],
                       f.cells[2]));
    if (!(f.spacing > 0) || !std::isfinite(f.spacing))
      fail(fmt::format("spacing = {} must be positive and finite", f.spacing));
  } else {
    if (f.points.size() % 3 != 0)
      fail(fmt::format("points has {} values; expected 3 per point", f.points.size()));
  }
  if (f.topology == Topology::kTriangles) {
    if (f.triangles.size() % 3 != 0)
      fail(fmt::format("triangles has {} indices; expected 3 per triangle", f.triangles.size()));
    const auto nodes = static_cast<std::int64_t>(f.points.size() / 3);
    for (std::size_t i = 0; i < f.triangles.size(); ++i)
      if (f.triangles[i] < 0 || f.triangles[i] >= nodes)
        fail(fmt::format("triangle {} refers to node {}; there are {} nodes", i / 3, f.triangles[i],
                         nodes));
  }
  std::set<std::string> seen;
  for (const FieldArray& a : f.arrays) {
    if (!valid_name(a.name, false))
      fail(fmt::format("array '{}': the name must be letters, digits or '_'", a.name));
    if (!seen.insert(a.name).second) fail(fmt::format("array '{}' is given twice", a.name));
    if (a.components != 1 && a.components != 3)
      fail(fmt::format("array '{}': components = {}; expected 1 (scalar) or 3 (vector)", a.name,
                       a.components));
    if (f.topology == Topology::kUniformGrid && !a.on_cells)
      fail(fmt::format("array '{}': on_cells = false, but a uniform grid carries cell data only",
                       a.name));
    const Count c = count_of(f, a);
    const std::size_t expected = c.n * static_cast<std::size_t>(a.components);
    if (a.values.size() != expected)
      fail(fmt::format("array '{}' has {} values; expected {} ({} per {} x {} {}s)", a.name,
                       a.values.size(), expected, a.components, c.per, c.n, c.per));
  }
}

// Writes one frame file. Every object is created without timestamps (same frame, same bytes).
class FrameWriter {
 public:
  explicit FrameWriter(const std::string& path)
      : path_(path),
        gcpl_(H5Pcreate(H5P_GROUP_CREATE), H5Pclose),
        dcpl_(H5Pcreate(H5P_DATASET_CREATE), H5Pclose),
        file_(create(path), H5Fclose) {
    H5Pset_obj_track_times(gcpl_.get(), false);
    H5Pset_obj_track_times(dcpl_.get(), false);
  }

  hid_t root() const { return file_.get(); }

  H5Handle group(const char* name) {
    H5Handle g(H5Gcreate2(file_.get(), name, H5P_DEFAULT, gcpl_.get(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(fmt::format("cannot create group {}", name));
    return g;
  }

  void dataset(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type,
               const void* data, const std::vector<hsize_t>& dims, const std::string& unit) {
    H5Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
    H5Handle set(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl_.get(),
                            H5P_DEFAULT),
                 H5Dclose);
    if (!set.valid()) fail("cannot create dataset " + name);
    hsize_t n = 1;
    for (hsize_t d : dims) n *= d;
    if (n > 0 && H5Dwrite(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      fail("cannot write dataset " + name);
    if (!unit.empty()) text_attribute(set.get(), "unit", unit);
  }

  void text_attribute(hid_t object, const char* name, const std::string& value) {
    H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), std::max<std::size_t>(1, value.size()));
    H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    H5Handle attr(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                  H5Aclose);
    if (!attr.valid() || H5Awrite(attr.get(), type.get(), value.c_str()) < 0)
      fail(fmt::format("cannot write attribute {}", name));
  }

  // A scalar attribute when n == 0, else a 1-D one of n values.
  void number_attribute(hid_t object, const char* name, hid_t file_type, hid_t mem_type,
                        const void* data, hsize_t n) {
    H5Handle space(n == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
    H5Handle attr(H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                  H5Aclose);
    if (!attr.valid() || H5Awrite(attr.get(), mem_type, data) < 0)
      fail(fmt::format("cannot write attribute {}", name));
  }

  void finish() {
    if (!file_.close()) fail("cannot finish writing (disk full?)");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: {}", path_, what));
  }

 private:
  static hid_t create(const std::string& path) {
    H5Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    H5Pset_obj_track_times(fcpl.get(), false);  // the root group too
    hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT);
    if (file < 0) throw std::runtime_error(fmt::format("{}: cannot create the file", path));
    return file;
  }

  std::string path_;
  H5Handle gcpl_, dcpl_, file_;
};

const char* topology_name(Topology t) {
  switch (t) {
    case Topology::kUniformGrid:
      return "uniform_grid";
    case Topology::kPoints:
      return "points";
    case Topology::kTriangles:
      return "triangles";
  }
  return "?";
}

void write_geometry(FrameWriter& w, const FieldFrame& f) {
  H5Handle geometry = w.group("geometry");
  if (f.topology == Topology::kUniformGrid) {
    const std::int64_t cells[3] = {f.cells[0], f.cells[1], f.cells[2]};
    w.number_attribute(geometry.get(), "cells", H5T_STD_I64LE, H5T_NATIVE_INT64, cells, 3);
    w.number_attribute(geometry.get(), "origin", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.origin.data(),
                       3);
    w.number_attribute(geometry.get(), "spacing", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &f.spacing, 0);
    return;
  }
  const hsize_t n = f.points.size() / 3;
  w.dataset(geometry.get(), "points", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.points.data(), {n, 3},
            "m");
  if (f.topology == Topology::kPoints) {
    // XDMF counts Polyvertex cells from a connectivity array; without one ParaView shows none.
    std::vector<std::int64_t> vertices(n);
    for (hsize_t i = 0; i < n; ++i) vertices[i] = static_cast<std::int64_t>(i);
    w.dataset(geometry.get(), "vertices", H5T_STD_I64LE, H5T_NATIVE_INT64, vertices.data(), {n},
              "");
  } else {
    w.dataset(geometry.get(), "triangles", H5T_STD_I64LE, H5T_NATIVE_INT64, f.triangles.data(),
              {f.triangles.size() / 3, 3}, "");
  }
}

void write_arrays(FrameWriter& w, const FieldFrame& f, bool cell_group) {
  std::vector<const FieldArray*> mine;
  for (const FieldArray& a : f.arrays) {
    const bool on_cells =
        f.topology == Topology::kUniformGrid || (f.topology == Topology::kTriangles && a.on_cells);
    if (on_cells == cell_group) mine.push_back(&a);
  }
  if (mine.empty()) return;
  H5Handle group = w.group(cell_group ? "cell_data" : "point_data");
  for (const FieldArray* a : mine) {
    std::vector<hsize_t> dims;
    if (f.topology == Topology::kUniformGrid)  // C order (nz, ny, nx): x varies fastest
      dims = {static_cast<hsize_t>(f.cells[2]), static_cast<hsize_t>(f.cells[1]),
              static_cast<hsize_t>(f.cells[0])};
    else
      dims = {a->values.size() / static_cast<std::size_t>(a->components)};
    if (a->components == 3) dims.push_back(3);
    if (a->store_double) {
      w.dataset(group.get(), a->name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, a->values.data(), dims,
                a->unit);
    } else {
      const std::vector<float> narrow(a->values.begin(), a->values.end());
      w.dataset(group.get(), a->name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, narrow.data(), dims,
                a->unit);
    }
  }
}

void write_frame_file(const std::string& path, const FieldFrame& f) {
  FrameWriter w(path);
  w.number_attribute(w.root(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &f.time, 0);
  w.number_attribute(w.root(), "index", H5T_STD_U64LE, H5T_NATIVE_UINT64, &f.index, 0);
  w.text_attribute(w.root(), "topology", topology_name(f.topology));
  write_geometry(w, f);
  write_arrays(w, f, false);
  write_arrays(w, f, true);
  w.finish();
}

}  // namespace

void write_field_frame(const std::string& directory, const std::string& name,
                       const FieldFrame& frame) {
  validate(name, frame);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not dumps
  const std::string folder = directory + "/" + name;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec)
    throw std::runtime_error(fmt::format("{}: cannot create the folder: {}", folder, ec.message()));
  const std::string path = folder + "/" + detail::frame_file_name(name, frame.index);
  const std::string tmp = path + ".tmp";
  try {
    write_frame_file(tmp, frame);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(fmt::format("cannot rename {} to {}", tmp, path));
  detail::write_xdmf_index(directory, name);
}

}  // namespace dfb::io
