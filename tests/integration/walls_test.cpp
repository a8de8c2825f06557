// Walls of any shape from a mesh file: a grain dropped on a flat two-triangle OBJ floor comes to
// rest exactly as on the plane it describes (the DEM merges contacts with coincident normals, so
// a flat mesh acts as one plane), through the scene's walls list and the real dem_solver.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tests/integration/harness.hpp"

namespace {
using namespace dfb::testing;

std::string drop_scene(const std::string& dir, const std::string& wall) {
  const std::string path = dir + "/drop.yaml";
  std::ofstream(path) << "run: {name: drop, duration: 0.3}\n"
                         "coupling: {dem_steps_per_exchange: 500}\n"
                         "grains:\n"
                         "  density: 2500\n  young_modulus: 1.0e8\n  restitution: 0.1\n"
                         "  impact_speed: 2.0\n"
                         "  list: [{id: 1, position: [0.2, 0.3, 0.12], radius: 0.1}]\n"
                         "walls: ["
                      << wall << "]\n";
  return path;
}

TEST(Walls, GrainOnAFlatMeshFloorRestsAsOnThePlane) {
  const std::string dir = fresh_dir("walls");
  std::ofstream(dir + "/floor.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n";
  double energy[2];
  int k = 0;
  for (const std::string wall :
       {"{type: plane, point: [0, 0, 0], normal: [0, 0, 1]}", "{type: mesh, file: floor.obj}"}) {
    const std::string out = dir + "/out" + std::to_string(k);
    ASSERT_EQ(orchestrate(drop_scene(dir, wall), out), 0) << read_file(out + ".log");
    const auto f = report(out)["final_figures"];
    EXPECT_EQ(f["dem.wall_contacts"].get<double>(), 1.0) << wall;
    energy[k++] = f["dem.potential_energy"].get<double>();
  }
  // Resting on the floor: overlap small, so the potential energy is m g (r - overlap); the two
  // walls give the same to round-off.
  EXPECT_NEAR(energy[1], energy[0], 1e-9 * std::abs(energy[0]));
}

TEST(Walls, MissingMeshFileIsRefusedNamingTheKey) {
  const std::string dir = fresh_dir("walls-missing");
  const std::string out = dir + "/out";
  EXPECT_NE(orchestrate(drop_scene(dir, "{type: mesh, file: nowhere.stl}"), out), 0);
  EXPECT_THAT(report(out)["status"].get<std::string>(),
              ::testing::HasSubstr("walls[0].file: " + dir + "/nowhere.stl: cannot open"));
}

}  // namespace
