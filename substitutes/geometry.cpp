#include "substitutes/geometry.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "common/error/error.hpp"
#include "common/geometry/triangle_mesh.hpp"

namespace dfb::substitutes {

data::ContactNodes half_disc(const std::array<double, 3>& c, double radius, double spacing) {
  data::ContactNodes n;
  const double dz = spacing * std::sqrt(3.0) / 2;
  std::uint64_t id = 1;
  for (int row = 0; row * dz <= radius * (1 + 1e-12); ++row) {
    const double z = -row * dz;
    const double half_width = std::sqrt(std::max(0.0, radius * radius - z * z));
    const double shift = (row % 2) ? spacing / 2 : 0;
    const int k_max = static_cast<int>(std::floor((half_width + shift) / spacing + 1e-9));
    for (int k = -k_max; k <= k_max; ++k) {
      const double y = k * spacing - shift;
      if (std::abs(y) > half_width * (1 + 1e-12)) continue;
      n.id.push_back(id++);
      n.position.insert(n.position.end(), {c[0], c[1] + y, c[2] + z});
      n.velocity.insert(n.velocity.end(), {0, 0, 0});
      n.normal.insert(n.normal.end(), {-1, 0, 0});
    }
  }
  return n;
}

data::ContactNodes mesh_nodes(const std::vector<double>& xyz,
                              const std::vector<std::array<std::size_t, 3>>& triangles) {
  data::ContactNodes n;
  const std::size_t count = xyz.size() / 3;
  n.resize(count);
  n.position = xyz;
  for (std::size_t i = 0; i < count; ++i) n.id[i] = i + 1;
  std::vector<double> sum(xyz.size(), 0.0);
  for (const auto& t : triangles) {
    const double* a = &xyz[3 * t[0]];
    const double* b = &xyz[3 * t[1]];
    const double* c = &xyz[3 * t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double cr[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                          u[0] * w[1] - u[1] * w[0]};
    for (std::size_t i : t)
      for (int d = 0; d < 3; ++d) sum[3 * i + d] += cr[d];  // area-weighted (|cr| = 2 area)
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double* v = &sum[3 * i];
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int d = 0; d < 3; ++d) n.normal[3 * i + d] = len > 0 ? v[d] / len : (d == 0 ? -1 : 0);
    for (int d = 0; d < 3; ++d) n.velocity[3 * i + d] = 0.0;
  }
  return n;
}

data::ContactNodes obj_nodes(const std::string& path) {
  geometry::TriangleMesh m;
  try {
    m = geometry::read_triangle_mesh(path, /*points_only=*/true);  // a single contact point is fine
  } catch (const std::runtime_error& e) {
    throw SceneError(e.what());
  }
  std::vector<double> xyz;
  for (const auto& v : m.vertices) xyz.insert(xyz.end(), v.begin(), v.end());
  std::vector<std::array<std::size_t, 3>> tris;
  for (const auto& t : m.triangles) tris.push_back({t[0], t[1], t[2]});
  return mesh_nodes(xyz, tris);
}

}  // namespace dfb::substitutes
