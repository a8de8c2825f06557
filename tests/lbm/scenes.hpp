#pragma once
// Small scenes shared by the LBM tests, in lattice-like SI units (dx = dt = 1 m, 1 s,
// rho = 1 kg/m^3, so SI values equal lattice values unless a test says otherwise).

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "lbm_solver/physics/geometry.hpp"
#include "lbm_solver/physics/solver.hpp"

namespace dfb::lbm::test {

/// Largest absolute difference of two equal-length arrays (distributions, fields).
inline double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

inline ModelSpec lattice_spec(double tau, Vec3 g = {}) {
  ModelSpec spec;
  spec.units = Units(1.0, 1.0, 1.0);
  spec.fluid.viscosity = (tau - 0.5) * kCs2;
  spec.gravity = g;
  return spec;
}

inline Grid make_grid(int nx, int ny, int nz, bool px, bool py, bool pz) {
  Grid g;
  g.nx = nx;
  g.ny = ny;
  g.nz = nz;
  g.periodic[0] = px;
  g.periodic[1] = py;
  g.periodic[2] = pz;
  return g;
}

// All cells liquid at rest.
inline State full_state(const Grid& g, const LatticeModel& m) {
  State s(g);
  fill_region(s, [](const Vec3&) { return true; });
  finalize_fluid(s, m, false);
  return s;
}

// Velocity of cell i from the stored post-collision f: (sum f c - F/2)/rho with F = rho g.
inline Vec3 velocity(const State& s, const LatticeModel& m, std::size_t i) {
  const std::size_t n = s.grid.stride();  // of s.f
  double f[kQ], rho, j[3];
  for (int q = 0; q < kQ; ++q) f[q] = s.f[q * n + i];
  moments(f, rho, j);
  return {j[0] / rho - 0.5 * m.g[0], j[1] / rho - 0.5 * m.g[1], j[2] / rho - 0.5 * m.g[2]};
}

inline double density(const State& s, std::size_t i) {
  const std::size_t n = s.grid.stride();  // of s.f
  double r = 0;
  for (int q = 0; q < kQ; ++q) r += s.f[q * n + i];
  return r;
}

// Sets cell i to equilibrium with density rho and velocity u.
inline void set_equilibrium(State& s, std::size_t i, double rho, Vec3 u) {
  const std::size_t n = s.grid.stride();  // of s.f
  const double uu[3] = {u.x, u.y, u.z};
  for (int q = 0; q < kQ; ++q) s.f[q * n + i] = equilibrium_q(q, rho, uu);
  s.mass[i] = rho;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

inline bool same_state(const State& a, const State& b) {
  return same_bits(a.f, b.f) && same_bits(a.mass, b.mass) && same_bits(a.fill, b.fill) &&
         same_bits(a.flag, b.flag) && a.step == b.step &&
         std::memcmp(&a.outflow_mass, &b.outflow_mass, sizeof(double)) == 0 &&
         a.clamp_low == b.clamp_low && a.clamp_high == b.clamp_high;
}

// Small free-surface dam break: water column in the lower-left corner of a closed box.
inline State dam_break_state(const LatticeModel& m, int nx, int ny, int nz, int w, int h) {
  State s(make_grid(nx, ny, nz, false, true, false));
  fill_region(s, box_region({0, -1, 0}, {double(w), double(ny) + 1, double(h)}));
  finalize_fluid(s, m, true);
  return s;
}

/// Deterministic non-uniform flow on the liquid cells (equilibrium of a density and velocity
/// wave), so that a wrong neighbour or a swapped direction changes a kernel's result.
inline void perturb(State& s) {
  const Grid& g = s.grid;
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t i = g.index(x, y, z);
        if (s.flag[i] != Cell::kLiquid) continue;
        set_equilibrium(s, i, 1.0 + 0.01 * std::sin(0.7 * x + 0.3 * z + 0.2 * y),
                        {0.03 * std::sin(0.5 * y + 0.1 * x), 0.02 * std::cos(0.4 * z + x),
                         0.01 * std::sin(0.9 * x - 0.6 * y)});
      }
}

}  // namespace dfb::lbm::test
