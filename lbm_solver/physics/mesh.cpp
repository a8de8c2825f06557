#include "lbm_solver/physics/mesh.hpp"

#include <algorithm>
#include <cmath>

#include "lbm_solver/physics/geometry.hpp"

namespace dfb::lbm {
namespace {

// x where the line {(t, y, z)} crosses triangle t, if it does.
bool cross_x(const Triangle& t, double y, double z, double& x) {
  const double y1 = t.a.y, z1 = t.a.z, y2 = t.b.y, z2 = t.b.z, y3 = t.c.y, z3 = t.c.z;
  const double det = (y2 - y1) * (z3 - z1) - (y3 - y1) * (z2 - z1);
  if (std::abs(det) < 1e-300) return false;  // triangle parallel to the ray
  const double l2 = ((y - y1) * (z3 - z1) - (y3 - y1) * (z - z1)) / det;
  const double l3 = ((y2 - y1) * (z - z1) - (y - y1) * (z2 - z1)) / det;
  const double l1 = 1.0 - l2 - l3;
  if (l1 < 0 || l2 < 0 || l3 < 0) return false;
  x = l1 * t.a.x + l2 * t.b.x + l3 * t.c.x;
  return true;
}

}  // namespace

std::vector<std::uint8_t> voxelize_mesh(const Grid& g, std::span<const Triangle> mesh) {
  std::vector<std::uint8_t> inside(g.cells(), 0);
  std::vector<double> xs;
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y) {
      const Vec3 c = g.centre(0, y, z);
      const double yr = c.y + 1.2732395447e-7 * g.dx, zr = c.z + 0.9189385332e-7 * g.dx;
      xs.clear();
      double x;
      for (const Triangle& t : mesh)
        if (cross_x(t, yr, zr, x)) xs.push_back(x);
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        for (int i = 0; i < g.nx; ++i) {
          const double cx = g.centre(i, y, z).x;
          if (cx > xs[k] && cx < xs[k + 1]) inside[g.index(i, y, z)] = 1;
        }
      }
    }
  return inside;
}

void mark_mesh_walls(State& s, std::span<const Triangle> mesh, Vec3 uw) {
  const std::vector<std::uint8_t> inside = voxelize_mesh(s.grid, mesh);
  const Grid g = s.grid;
  mark_walls(
      s,
      [&](const Vec3& p) {
        const int x = int(std::floor((p.x - g.origin.x) / g.dx));
        const int y = int(std::floor((p.y - g.origin.y) / g.dx));
        const int z = int(std::floor((p.z - g.origin.z) / g.dx));
        return inside[g.index(x, y, z)] != 0;
      },
      uw);
}

}  // namespace dfb::lbm
