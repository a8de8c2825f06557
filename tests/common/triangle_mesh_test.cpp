// Mesh walls from files: OBJ, ASCII STL and binary STL of the same cube read to the same mesh;
// closedness; malformed files refused naming the file and line.
#include "common/geometry/triangle_mesh.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace {

using namespace dfb::geometry;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

// Unit cube [0,1]^3: 8 corners, 12 outward triangles.
const double kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kTri[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                         {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

std::string dir() {
  const fs::path d = fs::temp_directory_path() / ("dfb-mesh-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d.string();
}

std::string write(const std::string& name, const std::string& bytes) {
  const std::string p = dir() + "/" + name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string fmt_v(const double* c) {
  return "v " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) +
         "\n";
}

std::string cube_obj(int faces = 12) {
  std::string s = "# cube\n";
  for (const auto& c : kCorner) s += fmt_v(c);
  for (int t = 0; t < faces; ++t)
    s += "f " + std::to_string(kTri[t][0] + 1) + " " + std::to_string(kTri[t][1] + 1) + " " +
         std::to_string(kTri[t][2] + 1) + "\n";
  return s;
}

std::string cube_stl_ascii() {
  std::string s = "solid cube\n";
  for (const auto& t : kTri) {
    s += "facet normal 0 0 0\n outer loop\n";
    for (int k : t)
      s += "  vertex " + std::to_string(kCorner[k][0]) + " " + std::to_string(kCorner[k][1]) + " " +
           std::to_string(kCorner[k][2]) + "\n";
    s += " endloop\nendfacet\n";
  }
  return s + "endsolid cube\n";
}

std::string cube_stl_binary() {
  std::string s(80, ' ');
  s.replace(0, 5, "solid");  // as some exporters do: the size tells it is binary
  const std::uint32_t n = 12;
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : kTri) {
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) rec[3 + 3 * k + a] = static_cast<float>(kCorner[t[k]][a]);
    s.append(reinterpret_cast<const char*>(rec), sizeof rec);
    s.append(2, '\0');
  }
  return s;
}

TEST(TriangleMesh, ObjAsciiStlAndBinaryStlOfACubeAgree) {
  for (const auto& [name, bytes] :
       {std::pair{"cube.obj", cube_obj()}, std::pair{"cube.STL", cube_stl_ascii()},
        std::pair{"cube_bin.stl", cube_stl_binary()}}) {
    const TriangleMesh m = read_triangle_mesh(write(name, bytes));
    EXPECT_EQ(m.vertices.size(), 8u) << name;  // STL corners merged
    EXPECT_EQ(m.triangles.size(), 12u) << name;
    EXPECT_TRUE(is_closed(m)) << name;
  }
}

TEST(TriangleMesh, OpenMeshIsNotClosed) {
  EXPECT_FALSE(is_closed(read_triangle_mesh(write("open.obj", cube_obj(10)))));
}

TEST(TriangleMesh, MalformedFilesAreRefusedNamingFileAndLine) {
  auto message = [](const std::string& path) {
    try {
      read_triangle_mesh(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string bad_v = write("bad_v.obj", "v 0 0 0\nv 1 x 0\n");
  EXPECT_THAT(message(bad_v), HasSubstr(bad_v + ":2: a vertex needs three finite numbers"));
  const std::string bad_f = write("bad_f.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  EXPECT_THAT(message(bad_f), HasSubstr(bad_f + ":4: face refers to vertex 9 of 3"));
  EXPECT_THAT(message(write("none.obj", "v 0 0 0\n")), HasSubstr("the mesh has no triangles"));
  EXPECT_THAT(message(write("cube.ply", "ply\n")), HasSubstr("unknown mesh format"));
  std::string truncated = cube_stl_binary();
  truncated.resize(84 + 50 * 5);
  EXPECT_THAT(message(write("cut.stl", truncated)),
              HasSubstr("binary STL says 12 triangles but has bytes for 5"));
}

}  // namespace
