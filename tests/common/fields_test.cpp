// Unit tests of the field output (common/io/fields.hpp): frames of each topology read back with
// the HDF5 C API, the XDMF index, size checks, replacement of a frame and byte-identical files.
#include "common/io/fields.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace {
using namespace dfb;
using ::testing::HasSubstr;
namespace fs = std::filesystem;
using Topology = io::FieldFrame::Topology;

// A fresh temporary folder, removed with everything in it at the end of the test.
struct TempDir {
  explicit TempDir(const std::string& tag)
      : path((fs::temp_directory_path() / ("dfb-fields-" + tag + "-" + std::to_string(::getpid())))
                 .string()) {
    fs::remove_all(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string path;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One dataset read back as double, with its shape, on-disk element size and unit.
struct Dataset {
  std::vector<hsize_t> dims;
  std::size_t bytes = 0;
  std::vector<double> values;
  std::string unit;
};

Dataset read(const std::string& file, const std::string& name) {
  Dataset out;
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << file << ":" << name;
  hid_t s = H5Dget_space(d);
  out.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
  H5Sget_simple_extent_dims(s, out.dims.data(), nullptr);
  hid_t t = H5Dget_type(d);
  out.bytes = H5Tget_size(t);
  H5Tclose(t);
  out.values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  if (!out.values.empty())
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data());
  if (H5Aexists(d, "unit") > 0) {
    hid_t a = H5Aopen(d, "unit", H5P_DEFAULT);
    hid_t at = H5Aget_type(a);
    out.unit.assign(H5Tget_size(at), '\0');
    H5Aread(a, at, out.unit.data());
    H5Tclose(at);
    H5Aclose(a);
  }
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

std::vector<double> read_attribute(const std::string& file, const std::string& object,
                                   const std::string& name) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t a = H5Aopen_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  hid_t s = H5Aget_space(a);
  std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  H5Aread(a, H5T_NATIVE_DOUBLE, out.data());
  H5Sclose(s);
  H5Aclose(a);
  H5Fclose(f);
  return out;
}

bool dataset_exists(const std::string& file, const std::string& name) {
  if (!fs::exists(file)) return false;
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  bool ok = f >= 0 && H5Lexists(f, name.c_str(), H5P_DEFAULT) > 0;
  if (f >= 0) H5Fclose(f);
  return ok;
}

io::FieldFrame two_grains(std::uint64_t index, double time) {
  io::FieldFrame f;
  f.topology = Topology::kPoints;
  f.index = index;
  f.time = time;
  f.points = {0, 0, 0, 1, 2, 3};
  f.arrays = {{"id", "", 1, true, {7, 9}, true},
              {"radius", "m", 1, true, {0.1, 0.25}, false},
              {"velocity", "m/s", 3, true, {1, 2, 3, 4, 5, 6}, false}};
  return f;
}

// Every piece of `text` between `open` and the next `close` (the XDMF is simple enough).
std::vector<std::string> between(const std::string& text, const std::string& open,
                                 const std::string& close) {
  std::vector<std::string> out;
  for (auto at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
    at += open.size();
    const auto end = text.find(close, at);
    out.push_back(text.substr(at, end - at));
  }
  return out;
}

// The message of the std::runtime_error that writing `f` throws, or "" if it does not.
std::string error_of(const std::string& dir, const std::string& name, const io::FieldFrame& f) {
  try {
    io::write_field_frame(dir, name, f);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Fields, PointsFrameReadsBack) {
  const TempDir tmp("points");
  const std::string& dir = tmp.path;
  io::write_field_frame(dir, "grains", two_grains(12, 0.25));
  const std::string file = dir + "/grains/grains_00000012.h5";
  ASSERT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  EXPECT_EQ(read_attribute(file, "/", "time"), std::vector<double>{0.25});
  EXPECT_EQ(read_attribute(file, "/", "index"), std::vector<double>{12});
  Dataset p = read(file, "/geometry/points");
  EXPECT_EQ(p.dims, (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(p.values, (std::vector<double>{0, 0, 0, 1, 2, 3}));
  EXPECT_EQ(read(file, "/geometry/vertices").values, (std::vector<double>{0, 1}));
  Dataset v = read(file, "/point_data/velocity");
  EXPECT_EQ(v.dims, (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(v.bytes, 4u) << "float32 unless store_double";
  EXPECT_EQ(v.values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(v.unit, "m/s");
  Dataset r = read(file, "/point_data/radius");
  EXPECT_EQ(r.dims, (std::vector<hsize_t>{2}));
  EXPECT_FLOAT_EQ(static_cast<float>(r.values[1]), 0.25f);
  Dataset id = read(file, "/point_data/id");
  EXPECT_EQ(id.bytes, 8u);
  EXPECT_EQ(id.values, (std::vector<double>{7, 9}));
  EXPECT_TRUE(fs::exists(dir + "/grains.xdmf"));
}

TEST(Fields, UniformGridIsStoredZYXWithCellData) {
  const TempDir tmp("grid");
  const std::string& dir = tmp.path;
  io::FieldFrame f;
  f.topology = Topology::kUniformGrid;
  f.cells = {4, 3, 2};
  f.origin = {1.0, 2.0, 3.0};
  f.spacing = 0.5;
  std::vector<double> density(24), velocity(72);
  for (int i = 0; i < 24; ++i) density[i] = i;  // x fastest
  for (int i = 0; i < 72; ++i) velocity[i] = i;
  f.arrays = {{"density", "kg/m^3", 1, true, density, false},
              {"velocity", "m/s", 3, true, velocity, true}};
  io::write_field_frame(dir, "fluid", f);
  const std::string file = dir + "/fluid/fluid_00000000.h5";
  Dataset d = read(file, "/cell_data/density");
  EXPECT_EQ(d.dims, (std::vector<hsize_t>{2, 3, 4}));
  EXPECT_EQ(d.values, density);  // [k][j][i] = i + 4 j + 12 k
  Dataset v = read(file, "/cell_data/velocity");
  EXPECT_EQ(v.dims, (std::vector<hsize_t>{2, 3, 4, 3}));
  EXPECT_EQ(v.bytes, 8u);
  EXPECT_EQ(read_attribute(file, "/geometry", "cells"), (std::vector<double>{4, 3, 2}));
  EXPECT_EQ(read_attribute(file, "/geometry", "origin"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(read_attribute(file, "/geometry", "spacing"), std::vector<double>{0.5});
  const std::string xdmf = read_text(dir + "/fluid.xdmf");
  // Node counts, slowest first; origin z y x.
  EXPECT_THAT(xdmf, HasSubstr("TopologyType=\"3DCoRectMesh\" Dimensions=\"3 4 5\""));
  EXPECT_THAT(xdmf, HasSubstr("Format=\"XML\">3 2 1</DataItem>"));
  EXPECT_THAT(xdmf, HasSubstr("Format=\"XML\">0.5 0.5 0.5</DataItem>"));
  EXPECT_THAT(xdmf, HasSubstr("AttributeType=\"Vector\" Center=\"Cell\""));
  EXPECT_THAT(xdmf, HasSubstr("Dimensions=\"2 3 4 3\" NumberType=\"Float\" Precision=\"8\""));
}

TEST(Fields, TrianglesCarryElementAndNodeData) {
  const TempDir tmp("tri");
  const std::string& dir = tmp.path;
  io::FieldFrame f;
  f.topology = Topology::kTriangles;
  f.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  f.triangles = {0, 1, 2, 1, 3, 2};
  f.arrays = {{"stress", "Pa", 1, true, {10, 20}, false},
              {"displacement", "m", 3, false, std::vector<double>(12, 0.5), false}};
  io::write_field_frame(dir, "barrier", f);
  const std::string file = dir + "/barrier/barrier_00000000.h5";
  Dataset t = read(file, "/geometry/triangles");
  EXPECT_EQ(t.dims, (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(t.bytes, 8u);
  EXPECT_EQ(t.values, (std::vector<double>{0, 1, 2, 1, 3, 2}));
  EXPECT_EQ(read(file, "/cell_data/stress").values, (std::vector<double>{10, 20}));
  EXPECT_EQ(read(file, "/point_data/displacement").dims, (std::vector<hsize_t>{4, 3}));
  const std::string xdmf = read_text(dir + "/barrier.xdmf");
  EXPECT_THAT(xdmf, HasSubstr("TopologyType=\"Triangle\" NumberOfElements=\"2\""));
  EXPECT_THAT(xdmf, HasSubstr("Name=\"stress\" AttributeType=\"Scalar\" Center=\"Cell\""));
  EXPECT_THAT(xdmf, HasSubstr("Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\""));
}

TEST(Fields, XdmfListsEveryFrameInIndexOrderWithItsTime) {
  const TempDir tmp("index");
  const std::string& dir = tmp.path;
  for (auto [index, time] : {std::pair{5, 0.5}, {2, 0.2}, {10, 1.0}})
    io::write_field_frame(dir, "grains", two_grains(index, time));
  std::ofstream(dir + "/grains/grains_00000007.h5.tmp") << "left by a crash";
  std::ofstream(dir + "/grains/grains_3.h5") << "not a name this library writes";
  const std::string xdmf = read_text(dir + "/grains.xdmf");
  EXPECT_THAT(xdmf, HasSubstr("<Xdmf Version=\"3.0\">"));
  EXPECT_THAT(xdmf, HasSubstr("CollectionType=\"Temporal\""));

  const std::vector<std::string> times = between(xdmf, "<Time Value=\"", "\"/>");
  std::vector<std::string> grids;
  for (const auto& g : between(xdmf, "<Grid Name=\"", "\""))
    if (g != "grains") grids.push_back(g);
  EXPECT_EQ(times, (std::vector<std::string>{"0.2", "0.5", "1"}));
  EXPECT_EQ(grids,
            (std::vector<std::string>{"grains_00000002", "grains_00000005", "grains_00000010"}));

  // Every heavy-data reference, relative to the xdmf file, names an existing dataset.
  int refs = 0;
  for (const auto& ref : between(xdmf, "Format=\"HDF\">", "</DataItem>")) {
    ++refs;
    const auto colon = ref.find(':');
    EXPECT_TRUE(dataset_exists(dir + "/" + ref.substr(0, colon), ref.substr(colon + 1))) << ref;
  }
  EXPECT_EQ(refs, 3 * 5);  // vertices, points, id, radius, velocity per frame
  EXPECT_EQ(xdmf.find("grains_3.h5"), std::string::npos);
  EXPECT_EQ(xdmf.find("00000007"), std::string::npos);
}

TEST(Fields, SizeMismatchNamesTheArrayAndBothSizes) {
  const TempDir tmp("sizes");
  const std::string& dir = tmp.path;
  io::FieldFrame f = two_grains(0, 0);
  f.arrays[2].values.pop_back();
  EXPECT_THAT(error_of(dir, "grains", f), HasSubstr("array 'velocity' has 5 values; expected 6"));
  EXPECT_FALSE(fs::exists(dir + "/grains.xdmf"));

  io::FieldFrame g;
  g.topology = Topology::kUniformGrid;
  g.cells = {2, 2, 2};
  g.spacing = 1;
  g.arrays = {{"density", "", 1, false, std::vector<double>(8), false}};
  EXPECT_THAT(error_of(dir, "fluid", g), HasSubstr("array 'density': on_cells = false"));

  io::FieldFrame t;
  t.topology = Topology::kTriangles;
  t.points = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  t.triangles = {0, 1, 3};
  EXPECT_THAT(error_of(dir, "barrier", t),
              HasSubstr("triangle 0 refers to node 3; there are 3 nodes"));
}

TEST(Fields, UnwritableDirectoryIsNamed) {
  const TempDir tmp("unwritable");
  const std::string& dir = tmp.path;
  fs::create_directories(dir);
  std::ofstream(dir + "/file") << "a file, not a folder";
  EXPECT_THAT(error_of(dir + "/file", "grains", two_grains(0, 0)), HasSubstr(dir + "/file/grains"));
}

TEST(Fields, RewritingAFrameReplacesIt) {
  const TempDir tmp("rewrite");
  const std::string& dir = tmp.path;
  io::write_field_frame(dir, "grains", two_grains(3, 0.3));
  io::FieldFrame three = two_grains(3, 0.3);
  three.points.insert(three.points.end(), {5, 5, 5});
  three.arrays = {{"radius", "m", 1, true, {1, 2, 3}, false}};
  io::write_field_frame(dir, "grains", three);
  const std::string file = dir + "/grains/grains_00000003.h5";
  EXPECT_EQ(read(file, "/geometry/points").dims, (std::vector<hsize_t>{3, 3}));
  EXPECT_FALSE(dataset_exists(file, "/point_data/velocity"));
  const std::string xdmf = read_text(dir + "/grains.xdmf");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir + "/grains"), fs::directory_iterator{}), 1);
  EXPECT_THAT(xdmf, HasSubstr("NumberOfElements=\"3\""));
  EXPECT_EQ(xdmf.find("velocity"), std::string::npos);
}

// Restart tests compare run outputs byte for byte: nothing in the files may depend on the clock
// (HDF5 stores object times with a one-second resolution, hence the pause).
TEST(Fields, SameFrameGivesTheSameBytes) {
  const TempDir ta("bytes-a"), tb("bytes-b");
  const std::string &a = ta.path, &b = tb.path;
  io::write_field_frame(a, "grains", two_grains(1, 0.1));
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  io::write_field_frame(b, "grains", two_grains(1, 0.1));
  EXPECT_EQ(read_text(a + "/grains/grains_00000001.h5"),
            read_text(b + "/grains/grains_00000001.h5"));
  EXPECT_EQ(read_text(a + "/grains.xdmf"), read_text(b + "/grains.xdmf"));
}

// h5py is what engineers read the files with; the script also parses the XDMF as XML.
TEST(Fields, H5pyReadsTheFrames) {
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with h5py is not installed";
  const TempDir tmp("h5py");
  const std::string& dir = tmp.path;
  io::write_field_frame(dir, "grains", two_grains(4, 0.4));
  io::FieldFrame g;
  g.topology = Topology::kUniformGrid;
  g.cells = {4, 3, 2};
  g.spacing = 0.5;
  std::vector<double> density(24);
  for (int i = 0; i < 24; ++i) density[i] = i;
  g.arrays = {{"density", "kg/m^3", 1, true, density, false}};
  io::write_field_frame(dir, "fluid", g);
  const std::string cmd = "/usr/bin/python3 " DFB_SOURCE_DIR "/tests/common/read_fields.py " + dir +
                          " > " + dir + "/h5py.log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read_text(dir + "/h5py.log");
}

}  // namespace
