#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "shell_solver/physics/mesh.hpp"

namespace dfb::shell {

Mesh make_rectangle(double lx, double ly, int nx, int ny) {
  if (!(lx > 0) || !(ly > 0)) {
    throw std::invalid_argument("make_rectangle: lx, ly must be > 0, got " + std::to_string(lx) +
                                ", " + std::to_string(ly));
  }
  if (nx < 1 || ny < 1) {
    throw std::invalid_argument("make_rectangle: nx, ny must be >= 1, got " + std::to_string(nx) +
                                ", " + std::to_string(ny));
  }
  Mesh m;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) m.nodes.push_back({lx * i / nx, ly * j / ny, 0.0});
  }
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

Mesh make_half_disc(double radius, double spacing) {
  if (!(radius > 0) || !(spacing > 0) || spacing > radius) {
    throw std::invalid_argument("make_half_disc: need 0 < spacing <= radius, got radius=" +
                                std::to_string(radius) + " spacing=" + std::to_string(spacing));
  }
  const int rings = std::max(1, static_cast<int>(std::lround(radius / spacing)));
  Mesh m;
  // ring k has 3k+1 nodes (k >= 1), ring 0 is the centre of the top edge.
  std::vector<int> first(rings + 1);
  m.nodes.push_back({0.0, 0.0, radius});
  first[0] = 0;
  for (int k = 1; k <= rings; ++k) {
    first[k] = m.num_nodes();
    const double r = radius * k / rings;
    for (int j = 0; j <= 3 * k; ++j) {
      const double th = std::numbers::pi * j / (3.0 * k);
      m.nodes.push_back({0.0, r * std::cos(th), radius - r * std::sin(th)});
    }
  }
  auto node = [&](int k, int j) { return k == 0 ? 0 : first[k] + j; };
  for (int k = 1; k <= rings; ++k) {
    for (int s = 0; s < 3; ++s) {
      for (int i = 0; i < k; ++i) {
        m.triangles.push_back(
            {node(k, s * k + i), node(k, s * k + i + 1), node(k - 1, s * (k - 1) + i)});
        if (i + 1 < k) {
          m.triangles.push_back({node(k - 1, s * (k - 1) + i), node(k, s * k + i + 1),
                                 node(k - 1, s * (k - 1) + i + 1)});
        }
      }
    }
  }
  // Orient every triangle so that its normal points along +x (downstream).
  for (Tri& t : m.triangles) {
    const Vec3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
    const double nx = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
    if (nx < 0) std::swap(t[1], t[2]);
  }
  m.validate();
  return m;
}

void wrap_on_cylinder(Mesh& mesh, double radius, double y0, double y1, double phi0, double phi1) {
  if (!(radius > 0) || !(y1 > y0)) {
    throw std::invalid_argument("wrap_on_cylinder: need radius > 0 and y1 > y0");
  }
  for (Vec3& p : mesh.nodes) {
    const double phi = phi0 + (phi1 - phi0) * (p[1] - y0) / (y1 - y0);
    p = {p[0], radius * std::sin(phi), radius * std::cos(phi)};
  }
}

}  // namespace dfb::shell
