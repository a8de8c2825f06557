#pragma once
// Small meshes for the shell tests.
#include <cmath>
#include <numbers>

#include "shell_solver/physics/mesh.hpp"

namespace dfb::shell::testing {

/// Disc of `rings` rings around a centre node of valence `sectors` (5 or 7: extraordinary);
/// every other interior node has valence 6.
inline Mesh polygon_disc(int sectors, int rings, double radius = 1.0) {
  Mesh m;
  m.nodes.push_back({0, 0, 0});
  std::vector<int> first(rings + 1, 0);
  for (int k = 1; k <= rings; ++k) {
    first[k] = m.num_nodes();
    for (int j = 0; j < sectors * k; ++j) {
      const double th = 2 * std::numbers::pi * j / (sectors * k);
      const double r = radius * k / rings;
      m.nodes.push_back({r * std::cos(th), r * std::sin(th), 0});
    }
  }
  auto node = [&](int k, int j) {
    if (k == 0) return 0;
    return first[k] + (j % (sectors * k));
  };
  for (int k = 1; k <= rings; ++k) {
    for (int s = 0; s < sectors; ++s) {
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
  for (Tri& t : m.triangles) {
    const Vec3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
    const double nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (nz < 0) std::swap(t[1], t[2]);
  }
  return m;
}

/// Deterministic pseudo-random numbers in [-1, 1].
struct Lcg {
  unsigned long long s = 12345;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / static_cast<double>(1ULL << 53) * 2.0 - 1.0;
  }
};

}  // namespace dfb::shell::testing
