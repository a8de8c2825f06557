// Triangle-mesh voxelization: a closed cube mesh whose vertices lie on cell faces (the
// degenerate case for ray casting) voxelizes to exactly the cells of the same box.
#include <gtest/gtest.h>

#include "lbm_solver/physics/mesh.hpp"
#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

namespace {

std::vector<Triangle> cube(Vec3 lo, Vec3 hi) {
  const Vec3 v[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                     {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                     {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  std::vector<Triangle> t;
  for (const auto& i : f) t.push_back({v[i[0]], v[i[1]], v[i[2]]});
  return t;
}

}  // namespace

TEST(lbm_Mesh, CubeMeshVoxelizesLikeTheBox) {
  Grid g = make_grid(12, 10, 9, false, false, false);
  g.dx = 0.5;
  const Vec3 lo{1.0, 1.5, 0.5}, hi{4.0, 3.5, 3.0};  // on cell faces
  const std::vector<Triangle> mesh = cube(lo, hi);
  const std::vector<std::uint8_t> in = voxelize_mesh(g, mesh);
  const Region box = box_region(lo, hi);
  int count = 0;
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const bool expect = box(g.centre(x, y, z));
        EXPECT_EQ(in[g.index(x, y, z)] != 0, expect) << x << " " << y << " " << z;
        count += expect;
      }
  EXPECT_EQ(count, 6 * 4 * 5);
  State s(g);
  mark_mesh_walls(s, mesh);
  EXPECT_EQ(s.flag[g.index(3, 4, 2)], Cell::kWall);
  EXPECT_EQ(s.flag[g.index(0, 0, 0)], Cell::kGas);
}
