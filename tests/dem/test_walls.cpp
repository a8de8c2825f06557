// Unit tests of wall geometry: overlaps and normals checkable by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem_solver/physics/walls.hpp"
#include "tests/dem/terrain_mesh.hpp"

namespace dfb::dem {
namespace {

WallContacts contacts(const Wall& w, Vec3 c, double r) {
  WallContacts out;
  wall_contacts(w, c, r, out);
  return out;
}

TEST(DemWalls, PlaneOverlapAndNormal) {
  const auto c = contacts(Plane{{0, 0, 1}, {0, 0, 2}}, {5, 3, 1.08}, 0.1);
  ASSERT_EQ(c.size, 1);
  EXPECT_NEAR(c[0].overlap, 0.02, 1e-12);
  EXPECT_EQ(c[0].normal, (Vec3{0, 0, 1}));
  EXPECT_EQ(contacts(Plane{{0, 0, 1}, {0, 0, 1}}, {0, 0, 1.2}, 0.1).size, 0);
}

TEST(DemWalls, BoxInsideCornerGivesThreeContacts) {
  const Box b{{0, 0, 0}, {1, 1, 1}, true};
  const auto c = contacts(b, {0.05, 0.95, 0.08}, 0.1);
  ASSERT_EQ(c.size, 3);
  EXPECT_NEAR(c[0].overlap, 0.05, 1e-12);
  EXPECT_EQ(c[0].normal, (Vec3{1, 0, 0}));
  EXPECT_EQ(c[1].normal, (Vec3{0, -1, 0}));
  EXPECT_NEAR(c[2].overlap, 0.02, 1e-12);
}

TEST(DemWalls, BoxOutsideEdgeAndInterior) {
  const Box b{{0, 0, 0}, {1, 1, 1}, false};
  const auto edge = contacts(b, {1.05, 0.5, 1.05}, 0.1);
  ASSERT_EQ(edge.size, 1);
  EXPECT_NEAR(edge[0].overlap, 0.1 - std::sqrt(2.0) * 0.05, 1e-12);
  const auto inner = contacts(b, {0.5, 0.5, 0.97}, 0.1);
  ASSERT_EQ(inner.size, 1);
  EXPECT_EQ(inner[0].normal, (Vec3{0, 0, 1}));
  EXPECT_NEAR(inner[0].overlap, 0.13, 1e-12);
}

TEST(DemWalls, HalfPipeChannelInsideWithCut) {
  const Cylinder pipe{{0, 0, 0}, {1, 0, 0}, 1.0, true, true, {0, 0, 1}};
  const auto bottom = contacts(pipe, {3, 0, -0.95}, 0.1);
  ASSERT_EQ(bottom.size, 1);
  EXPECT_NEAR(bottom[0].overlap, 0.05, 1e-12);
  EXPECT_NEAR(bottom[0].normal.z, 1.0, 1e-12);           // points back to the axis
  EXPECT_EQ(contacts(pipe, {3, 0, 0.95}, 0.1).size, 0);  // upper half is open
  const Cylinder full{{0, 0, 0}, {1, 0, 0}, 1.0, true};
  EXPECT_EQ(contacts(full, {3, 0, 0.95}, 0.1).size, 1);
}

TEST(DemWalls, CylinderOutside) {
  const Cylinder post{{0, 0, 0}, {0, 0, 2}, 0.5, false};
  const auto c = contacts(post, {0.3, 0.4, 7}, 0.1);  // rho = 0.5: touching the surface
  ASSERT_EQ(c.size, 1);
  EXPECT_NEAR(c[0].overlap, 0.1, 1e-12);
  EXPECT_NEAR(c[0].normal.x, 0.6, 1e-12);
}

// may_touch(wall, c, r + 2 delta) false must keep a sphere of radius r apart from the wall after
// the sphere and the wall each move by less than delta (the sweep's near-wall flags rely on
// it), and a contact for radius r must always be a may_touch. Random spheres around every wall
// kind, including the cut half pipe's rim (a sphere beside it touches once it moves below).
TEST(DemWalls, MayTouchHoldsUnderMovesSmallerThanItsMargin) {
  const std::vector<Wall> walls = {
      Plane{{0, 0, 0.1}, {0.2, 0.1, 1}},
      Box{{-0.8, -0.7, -0.9}, {0.8, 0.7, 0.9}, true},
      Box{{-0.3, -0.2, -0.4}, {0.3, 0.2, 0.4}, false},
      Cylinder{{0, 0, 0}, {1, 0, 0}, 0.9, true, true, {0, 0, 1}},
      Cylinder{{0, 0, 0}, {1, 0.2, 0}, 0.4, false, true, {0, 0.3, 1}},
      TriMesh{{{-1, -1, 0}, {1, -1, 0.2}, {1, 1, 0}, {-1, 1, 0.3}}, {{{0, 1, 2}}, {{0, 2, 3}}}},
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-1.1, 1.1), unit(-1.0, 1.0), rad(0.01, 0.1);
  auto small_move = [&](double delta) {
    Vec3 d;
    do d = {unit(rng), unit(rng), unit(rng)};
    while (norm2(d) > 1.0);
    return d * delta;
  };
  for (std::size_t wi = 0; wi < walls.size(); ++wi) {
    int far = 0, near = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      const Vec3 c{pos(rng), pos(rng), pos(rng)};
      const double r = rad(rng), delta = 0.5 * rad(rng);
      WallContacts now;
      wall_contacts(walls[wi], c, r, now);
      if (now.size > 0) {
        EXPECT_TRUE(may_touch(walls[wi], c, r)) << "wall " << wi;
      }
      if (may_touch(walls[wi], c, r + 2 * delta)) {
        ++near;
        continue;
      }
      ++far;
      for (int m = 0; m < 8; ++m) {
        WallContacts later;  // the sphere moved by < delta, the wall by < delta (c - shift)
        wall_contacts(walls[wi], c + small_move(delta) - small_move(delta), r, later);
        ASSERT_EQ(later.size, 0) << "wall " << wi << " centre " << c.x << " " << c.y << " " << c.z
                                 << " r " << r << " delta " << delta;
      }
    }
    EXPECT_GT(far, 1000) << "wall " << wi;  // both outcomes are exercised
    EXPECT_GT(near, 1000) << "wall " << wi;
  }
}

TEST(DemWalls, ClosestPointOnTriangleRegions) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const Vec3 f = closest_point_on_triangle({0.2, 0.2, 1}, a, b, c);
  EXPECT_NEAR(norm(f - Vec3{0.2, 0.2, 0}), 0.0, 1e-15);
  EXPECT_EQ(closest_point_on_triangle({-1, -1, 0}, a, b, c), a);
  const Vec3 e = closest_point_on_triangle({1, 1, 0}, a, b, c);
  EXPECT_NEAR(e.x, 0.5, 1e-15);
  EXPECT_NEAR(e.y, 0.5, 1e-15);
}

TEST(DemWalls, FlatMeshActsAsOnePlaneOnASharedEdge) {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const auto c = contacts(m, {0.5, 0.5, 0.05}, 0.1);  // on the diagonal shared by both
  ASSERT_EQ(c.size, 1);
  EXPECT_NEAR(c[0].overlap, 0.05, 1e-12);
  // Just off the shared edge: the neighbour triangle's edge is nearer than r, at a slant; the
  // face contact alone remains, as on the plane.
  const auto off = contacts(m, {0.5 + 1e-3, 0.5 - 1e-3, 0.05}, 0.1);
  ASSERT_EQ(off.size, 1);
  EXPECT_NEAR(off[0].overlap, 0.05, 1e-12);
  EXPECT_NEAR(off[0].normal.z, 1.0, 1e-12);
  // A concave fold keeps both faces.
  TriMesh v;
  v.vertices = {{0, 0, 0}, {0, 1, 0}, {1, 0, 1}, {-1, 0, 1}, {1, 1, 1}, {-1, 1, 1}};
  v.triangles = {{0, 1, 2}, {1, 4, 2}, {0, 3, 1}, {1, 3, 5}};
  EXPECT_EQ(contacts(v, {0, 0.5, 0.12}, 0.1).size, 2);
}

TEST(DemWalls, ValidationNamesTheProblem) {
  EXPECT_THROW(validate(Wall{Plane{{0, 0, 0}, {0, 0, 0}}}), std::invalid_argument);
  EXPECT_THROW(validate(Wall{Cylinder{{0, 0, 0}, {1, 0, 0}, -1.0}}), std::invalid_argument);
  TriMesh m;
  m.vertices = {{0, 0, 0}};
  m.triangles = {{0, 0, 3}};
  EXPECT_THROW(validate(Wall{m}), std::invalid_argument);
}

bool same_bits(const WallContacts& a, const WallContacts& b) {
  if (a.size != b.size) return false;
  for (int k = 0; k < a.size; ++k)
    if (!(a[k].normal == b[k].normal) || a[k].overlap != b[k].overlap) return false;
  return true;
}

// The index must find every triangle the brute-force search finds, in the same order: then
// the contacts are the same bits (a missed triangle, e.g. one cell of the query box left out,
// changes or drops contacts and fails this). Spheres from far below a cell to several cells
// across, centred near the surface, on it and beyond the mesh's bounding box.
TEST(DemWalls, IndexedMeshGivesTheBruteForceContactsBitForBit) {
  const TriMesh brute = test::terrain(40, 7);
  TriMesh indexed = brute;
  index_mesh(indexed);
  const TriMeshIndexSize size = index_size(indexed);
  EXPECT_GT(size.cells, 100u);  // a real grid, not one cell holding everything
  EXPECT_GE(size.references, brute.triangles.size());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 1.1), dz(-0.06, 0.1), lr(std::log(1e-3), 0.0);
  int touching = 0, several = 0;
  for (int q = 0; q < 20000; ++q) {
    const double r = 0.1 * std::exp(lr(rng));  // 1e-4 .. 0.1: up to 4 cells of 0.025
    const Vec3 c{u(rng), u(rng), dz(rng)};
    const WallContacts a = contacts(brute, c, r), b = contacts(indexed, c, r);
    ASSERT_TRUE(same_bits(a, b)) << "sphere " << q << " at (" << c.x << ", " << c.y << ", " << c.z
                                 << "), r = " << r << ": " << a.size << " contacts "
                                 << "by brute force, " << b.size << " indexed";
    touching += a.size > 0;
    several += a.size > 1;
  }
  // The comparison is only worth something if many spheres touch (guards the set-up).
  EXPECT_GT(touching, 2500);  // 3109 of 20000 with these seeds
  EXPECT_GT(several, 100);
}

TEST(DemWalls, MeshIndexForOtherTrianglesIsIgnored) {
  TriMesh m = test::terrain(4, 1);
  index_mesh(m);
  // A triangle added after indexing, far from the others: found (the stale index is not used).
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {{5, 5, 0}, {6, 5, 0}, {5, 6, 0}});
  m.triangles.push_back({base, base + 1, base + 2});
  const auto c = contacts(m, {5.2, 5.2, 0.05}, 0.1);
  ASSERT_EQ(c.size, 1);
  EXPECT_NEAR(c[0].overlap, 0.05, 1e-12);
}

TEST(DemWalls, MeshWithNonFiniteVertexIsRejected) {
  TriMesh m = test::terrain(2, 1);
  m.vertices[4].z = std::nan("");
  EXPECT_THROW(validate(Wall{m}), std::invalid_argument);
  EXPECT_THROW(index_mesh(m), std::invalid_argument);
}

}  // namespace
}  // namespace dfb::dem
