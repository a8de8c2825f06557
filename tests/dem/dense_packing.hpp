#pragma once
// A small dense frictional viscous packing (the bench's, bench/dem/bench_packing.cpp, at a few
// hundred grains) and the largest eigenvalue of its damping matrix, for the stability tests.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dem_solver/physics/restitution.hpp"
#include "dem_solver/physics/world.hpp"

namespace dfb::dem::test {

/// FCC lattice of nearest-neighbour distance d = 1.95 r_max (radii uniform in [0.95, 1] r_max:
/// about half the 12 neighbours overlap, by up to 2.5 % of r), nx x ny x nz planes, in a closed
/// box whose faces lie d/2 beyond the outer planes; no gravity. The bench's soft grains: E = 5 MPa,
/// nu = 0.45, rho = 2500, e = 0.5 at 1 m/s, tan psi = 0.5, gamma = 0.5 (2/7) m_eff / 2e-5 s.
struct DensePacking {
  static constexpr double kRmax = 0.002;
  World world;
  Box box;
};

inline DensePacking make_dense_packing(int nx, int ny, int nz, Integrator kind = Integrator::kGear5,
                                       WorldConfig cfg = {}) {
  DensePacking pk;
  cfg.gravity = {0, 0, 0};
  cfg.integrator = kind;
  pk.world = World(cfg);
  World& w = pk.world;
  const double r_max = DensePacking::kRmax, d = 1.95 * r_max;
  ContactParams p;
  p.youngs_modulus = 5e6;
  p.poisson_ratio = 0.45;
  p.friction_angle = std::atan(0.5);
  const double r = 0.95 * r_max, m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  const ContactLaw law = make_contact_law(p, "packing");
  p.damping_a = damping_for_restitution(0.5, law.kappa(r / 2), m / 2, 1.0);
  p.shear_damping = 0.5 * (2.0 / 7.0) * (m / 2) / 2e-5;
  w.set_contact_params(Interaction::kGrainGrain, p);
  w.set_contact_params(Interaction::kGrainWall, p);
  const double h = d / std::sqrt(2.0);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ur(0.95 * r_max, r_max);
  std::vector<GrainInit> g;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        if ((x + y + z) % 2 == 0)
          g.push_back({g.size(), {x * h, y * h, z * h}, {}, {}, ur(rng), 2500});
  w.add_grains(g);
  const Vec3 half{d / 2, d / 2, d / 2};
  pk.box = Box{Vec3{} - half, Vec3{(nx - 1) * h, (ny - 1) * h, (nz - 1) * h} + half, true};
  w.add_wall(pk.box);
  return pk;
}

/// Sets every velocity and higher derivative to zero (a restart from rest at these positions).
inline void quench(World& w) {
  GrainState rest = w.grains();
  for (auto* f : {&rest.v, &rest.a, &rest.x3, &rest.x4, &rest.x5, &rest.w, &rest.dw, &rest.phi3,
                  &rest.phi4, &rest.phi5})
    std::fill(f->begin(), f->end(), Vec3{});
  World::Internal in = w.internal();
  in.primed = false;
  w.restore(rest, w.node_springs(), w.nodes(), w.node_impulse(), in);
}

/// Largest eigenvalue of M^{-1/2} D M^{-1/2}, D the damping matrix of the linear (uncapped)
/// viscous tangential and viscoelastic normal forces of the packing's present contacts (grain
/// pairs and box faces), by power iteration (the Rayleigh quotient: a lower bound converging to
/// it). q = (v, omega) per grain; D q = minus the contact forces and torques of the velocities q.
inline double damping_eigenvalue(const DensePacking& pk, int iterations = 400) {
  const World& w = pk.world;
  const GrainState& s = w.grains();
  const std::size_t n = s.size();
  const ContactLaw& gg = w.law(Interaction::kGrainGrain);
  const ContactLaw& gw = w.law(Interaction::kGrainWall);
  struct C {
    std::size_t i, j;  // j == n: a wall
    Vec3 nrm;
    double cn, gamma;
  };
  std::vector<C> cs;
  const PairList& pl = w.pairs();
  for (std::size_t q = 0; q < pl.size(); ++q) {
    const std::size_t i = pl.i[q], j = pl.j[q];
    const Vec3 dv = s.x[i] - s.x[j];
    const double dist = norm(dv), xi = s.radius[i] + s.radius[j] - dist;
    if (!(xi > 0)) continue;
    const double reff = s.radius[i] * s.radius[j] / (s.radius[i] + s.radius[j]);
    cs.push_back({i, j, dv * (1.0 / dist), gg.kappa(reff) * gg.p.damping_a * std::sqrt(xi),
                  gg.p.shear_damping});
  }
  for (std::size_t k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side) {
        const double dist = side == 0 ? s.x[k][a] - pk.box.lo[a] : pk.box.hi[a] - s.x[k][a];
        const double xi = s.radius[k] - dist;
        if (!(xi > 0)) continue;
        const double sg = side == 0 ? 1.0 : -1.0;
        const Vec3 nrm{a == 0 ? sg : 0.0, a == 1 ? sg : 0.0, a == 2 ? sg : 0.0};
        cs.push_back({k, n, nrm, gw.kappa(s.radius[k]) * gw.p.damping_a * std::sqrt(xi),
                      gw.p.shear_damping});
      }
  std::vector<Vec3> yv(n), yw(n), gv(n), gwv(n);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> nd;
  for (std::size_t k = 0; k < n; ++k) {
    yv[k] = {nd(rng), nd(rng), nd(rng)};
    yw[k] = {nd(rng), nd(rng), nd(rng)};
  }
  double lambda = 0;
  for (int it = 0; it < iterations; ++it) {
    double norm2 = 0;
    for (std::size_t k = 0; k < n; ++k) norm2 += dot(yv[k], yv[k]) + dot(yw[k], yw[k]);
    const double inv = 1.0 / std::sqrt(norm2);
    for (std::size_t k = 0; k < n; ++k) {
      yv[k] *= inv;
      yw[k] *= inv;
      gv[k] = gwv[k] = {};
    }
    auto vel = [&](std::size_t k) { return yv[k] * (1.0 / std::sqrt(s.mass[k])); };
    auto spin = [&](std::size_t k) { return yw[k] * (1.0 / std::sqrt(s.inertia[k])); };
    for (const C& c : cs) {
      Vec3 vrel = vel(c.i) + cross(spin(c.i), c.nrm * (-s.radius[c.i]));
      if (c.j < n) vrel -= vel(c.j) + cross(spin(c.j), c.nrm * s.radius[c.j]);
      const double vn = dot(vrel, c.nrm);
      const Vec3 ut = vrel - c.nrm * vn;
      const Vec3 f = ut * c.gamma + c.nrm * (c.cn * vn);  // minus the force on i
      const Vec3 nxu = cross(c.nrm, ut * c.gamma);
      gv[c.i] += f;
      gwv[c.i] -= nxu * s.radius[c.i];
      if (c.j < n) {
        gv[c.j] -= f;
        gwv[c.j] -= nxu * s.radius[c.j];
      }
    }
    double rq = 0;
    for (std::size_t k = 0; k < n; ++k) {
      gv[k] *= 1.0 / std::sqrt(s.mass[k]);
      gwv[k] *= 1.0 / std::sqrt(s.inertia[k]);
      rq += dot(gv[k], yv[k]) + dot(gwv[k], yw[k]);
    }
    lambda = rq;
    yv.swap(gv);
    yw.swap(gwv);
  }
  return lambda;
}

}  // namespace dfb::dem::test
