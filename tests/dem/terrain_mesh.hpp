#pragma once
// A test mesh shared by the wall tests and the mesh benchmark (bench/dem/bench_mesh.cpp).
#include <cmath>
#include <cstdint>
#include <random>

#include "dem_solver/physics/walls.hpp"

namespace dfb::dem::test {

// The terrain's height at (x, y): its vertices lie on it (the faces within a fraction of a quad).
inline double terrain_height(double x, double y) {
  return 0.03 * std::sin(7 * x) * std::cos(5 * y) + 0.02 * x * y;
}

// A bumpy terrain of n x n quads over [0, 1]^2 (heights up to 0.05, jittered vertices), plus one
// large slanted triangle across it: triangles of very different sizes in one index.
inline TriMesh terrain(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  TriMesh m;
  const double h = 1.0 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = (i + (i % n ? jitter(rng) : 0.0)) * h, y = (j + jitter(rng)) * h;
      m.vertices.push_back({x, y, terrain_height(x, y)});
    }
  auto v = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      m.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {{0.1, 0.1, 0.0}, {0.9, 0.2, 0.1}, {0.5, 0.9, 0.05}});
  m.triangles.push_back({base, base + 1, base + 2});
  return m;
}

}  // namespace dfb::dem::test
