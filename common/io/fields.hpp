// Field output for ParaView and h5py: one HDF5 file per output window plus one XDMF 3 file that
// lists them as a time series. Each role writes its own NAME ("fluid", "grains", "barrier") into
// RUN_DIR/fields/. Layout of a frame file (docs/outputs.md):
//
//   /                      attributes time (float64, s), index (uint64), topology (string)
//   /geometry/points       (n, 3) float64, m          points and triangles
//   /geometry/vertices     (n) int64 = 0..n-1        points: the Polyvertex connectivity XDMF needs
//   /geometry/triangles    (m, 3) int64               triangles: node indices
//   /geometry              attributes cells (nx, ny, nz), origin (x, y, z), spacing: uniform grid
//   /point_data/NAME       (n[, 3])                   per point / node, attribute unit
//   /cell_data/NAME        (m[, 3]) or (nz, ny, nx[, 3])  per triangle / grid cell, attribute unit
//
// Files carry no timestamps: the same frame gives the same bytes (restart tests compare them).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace dfb::io {

struct FieldArray {
  std::string name;    // "velocity": letters, digits, '_' (it is an HDF5 name and an XDMF one)
  std::string unit;    // "m/s" (HDF5 attribute "unit")
  int components = 1;  // 1 (scalar) or 3 (vector)
  // Uniform grid: must be true; points: ignored (always per point); triangles: per element
  // (true) or per node (false).
  bool on_cells = true;
  std::vector<double> values;  // `components` values per cell/point/element/node, xyz interleaved
  bool store_double = false;   // float32 on disk by default (fields are big), float64 if true
};

struct FieldFrame {
  enum class Topology { kUniformGrid, kPoints, kTriangles };
  Topology topology = Topology::kPoints;
  double time = 0;          // s
  std::uint64_t index = 0;  // window index; names the file, so rewriting a frame replaces it
  // kUniformGrid: cell-centred data on cells[0]*cells[1]*cells[2] cells, x fastest; origin is
  // the LOWER CORNER of cell (0,0,0); spacing equal in x, y, z.
  std::array<int, 3> cells{0, 0, 0};
  std::array<double, 3> origin{0, 0, 0};
  double spacing = 0;
  std::vector<double> points;           // kPoints and kTriangles: 3 per point/node
  std::vector<std::int64_t> triangles;  // kTriangles: 3 node indices per triangle
  std::vector<FieldArray> arrays;
};

// Writes DIRECTORY/NAME/NAME_<index, 8 digits>.h5 (temporary name + rename) and rewrites
// DIRECTORY/NAME.xdmf (temporary + rename): a temporal collection of every frame file present
// in DIRECTORY/NAME/ (sorted by index), each with its time. Creates the directories. Validates
// sizes and throws std::runtime_error naming the array, the expected and the actual size, or
// the file on I/O failure. NAME: letters, digits, '_' and '-'.
void write_field_frame(const std::string& directory, const std::string& name,
                       const FieldFrame& frame);

}  // namespace dfb::io
