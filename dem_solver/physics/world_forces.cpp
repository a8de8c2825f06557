// Force evaluation of World: grain-grain pairs (computed once per pair, then gathered per grain
// in partner order: deterministic and exactly action = -reaction), walls (per grain), nodes
// (serial, in grain order, because they update the shared spring map and node impulses).
#include <algorithm>
#include <cmath>

#include "dem_solver/physics/parallel.hpp"
#include "dem_solver/physics/world.hpp"

namespace dfb::dem {

bool World::needs_rebuild() const {
  if (!list_valid_ || x_at_build_.size() != s_.size()) return true;
  const long n = static_cast<long>(s_.size());
  double worst = 0.0;
#pragma omp parallel for schedule(static) reduction(max : worst) if (n >= kParallelMin)
  for (long k = 0; k < n; ++k) worst = std::max(worst, norm2(s_.x[k] - x_at_build_[k]));
  // Two grains approaching each other by skin/2 each close the skin.
  return 4.0 * worst >= skin_ * skin_;
}

void World::rebuild_neighbours() {
  double rmax = 0.0;
  for (double r : s_.radius) rmax = std::max(rmax, r);
  skin_ = cfg_.skin_factor * rmax;
  if (cfg_.brute_force_neighbours) {
    brute_force_pairs(s_.x, s_.radius, skin_, pairs_);
  } else {
    linked_cell_pairs(s_.x, s_.radius, skin_, pairs_);
  }
  x_at_build_ = s_.x;
  list_valid_ = true;
  // Incidence lists: pairs are sorted by (i, j), so appending in pair order lists each grain's
  // partners in increasing index order, whatever pairs (touching or not) the list holds.
  const std::size_t n = s_.size(), np = pairs_.size();
  inc_start_.assign(n + 1, 0);
  for (std::size_t p = 0; p < np; ++p) {
    ++inc_start_[pairs_.i[p] + 1];
    ++inc_start_[pairs_.j[p] + 1];
  }
  for (std::size_t k = 0; k < n; ++k) inc_start_[k + 1] += inc_start_[k];
  inc_.resize(2 * np);
  std::vector<std::uint32_t> fill(inc_start_.begin(), inc_start_.end() - 1);
  for (std::size_t p = 0; p < np; ++p) {
    inc_[fill[pairs_.i[p]]++] = static_cast<std::uint32_t>(2 * p);
    inc_[fill[pairs_.j[p]]++] = static_cast<std::uint32_t>(2 * p + 1);
  }
  pair_reff_.resize(np);
  pair_kappa_.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    const double ri = s_.radius[pairs_.i[p]], rj = s_.radius[pairs_.j[p]];
    pair_reff_[p] = ri * rj / (ri + rj);
    pair_kappa_[p] = laws_[0].kappa(pair_reff_[p]);
  }
  pf_.resize(np);
  pti_.resize(np);
  ptj_.resize(np);
  touching_.resize(np);
}

void World::grain_grain_forces(double dt) {
  const ContactLaw& law = laws_[0];
  const long np = static_cast<long>(pairs_.size());
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count) if (np >= kParallelMin)
  for (long p = 0; p < np; ++p) {
    const std::uint32_t i = pairs_.i[p], j = pairs_.j[p];
    const Vec3 d = s_.x[i] - s_.x[j];
    const double ri = s_.radius[i], rj = s_.radius[j];
    const double reach = ri + rj, dist2 = norm2(d);
    if (dist2 >= reach * reach || dist2 <= 0.0) {
      touching_[p] = 0;
      continue;
    }
    const double dist = std::sqrt(dist2);
    const ContactGeometry g{d * (1.0 / dist), reach - dist, pair_reff_[p], ri, rj, pair_kappa_[p]};
    const ContactKinematics kin{s_.v[i], s_.w[i], s_.v[j], s_.w[j]};
    const ContactResult r = evaluate_contact(law, g, kin, dt, nullptr);
    pf_[p] = r.force;
    pti_[p] = r.torque_i;
    ptj_[p] = r.torque_j;
    touching_[p] = 1;
    ++count;
  }
  n_grain_contacts_ = count;
}

void World::node_forces_step(double dt) {
  has_node_forces_ = false;
  if (nodes_.id.empty()) {
    springs_.clear();
    return;
  }
  has_node_forces_ = true;
  nf_.assign(s_.size(), Vec3{});
  nt_.assign(s_.size(), Vec3{});
  const ContactLaw& law = laws_[2];
  const std::size_t m = nodes_.id.size(), n = s_.size();
  // Node positions at the time of this force evaluation (end of the step being taken).
  const double tau = time_ + dt - exchange_time_;
  std::vector<Vec3> xn(m);
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (std::size_t a = 0; a < m; ++a) {
    xn[a] = nodes_.x[a] + nodes_.v[a] * tau;
    lo = {std::min(lo.x, xn[a].x), std::min(lo.y, xn[a].y), std::min(lo.z, xn[a].z)};
    hi = {std::max(hi.x, xn[a].x), std::max(hi.y, xn[a].y), std::max(hi.z, xn[a].z)};
  }
  double rmax = 0.0;
  for (double r : s_.radius) rmax = std::max(rmax, r);
  // Bin the nodes in cells of edge 2 rmax (at least) over their bounding box.
  const double h = std::max(2.0 * rmax, 1e-12);
  long d[3];
  for (int k = 0; k < 3; ++k) d[k] = static_cast<long>((hi[k] - lo[k]) / h) + 1;
  while (static_cast<double>(d[0]) * static_cast<double>(d[1]) * static_cast<double>(d[2]) >
         4.0 * static_cast<double>(m) + 64.0) {
    for (int k = 0; k < 3; ++k) d[k] = std::max(1L, (d[k] + 1) / 2);
  }
  const double hx = (hi.x - lo.x) / static_cast<double>(d[0]) + 1e-300,
               hy = (hi.y - lo.y) / static_cast<double>(d[1]) + 1e-300,
               hz = (hi.z - lo.z) / static_cast<double>(d[2]) + 1e-300;
  auto cell_of = [&](const Vec3& p, long c[3]) {
    c[0] = std::clamp(static_cast<long>((p.x - lo.x) / hx), 0L, d[0] - 1);
    c[1] = std::clamp(static_cast<long>((p.y - lo.y) / hy), 0L, d[1] - 1);
    c[2] = std::clamp(static_cast<long>((p.z - lo.z) / hz), 0L, d[2] - 1);
  };
  const std::size_t ncell = static_cast<std::size_t>(d[0] * d[1] * d[2]);
  std::vector<std::uint32_t> start(ncell + 1, 0), items(m), cidx(m);
  for (std::size_t a = 0; a < m; ++a) {
    long c[3];
    cell_of(xn[a], c);
    cidx[a] = static_cast<std::uint32_t>((c[2] * d[1] + c[1]) * d[0] + c[0]);
    ++start[cidx[a] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t a = 0; a < m; ++a) items[fill[cidx[a]]++] = static_cast<std::uint32_t>(a);
  }
  NodeSprings next;
  std::vector<std::uint32_t> cand;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& c = s_.x[k];
    const double r = s_.radius[k];
    if (c.x + r < lo.x || c.x - r > hi.x || c.y + r < lo.y || c.y - r > hi.y || c.z + r < lo.z ||
        c.z - r > hi.z)
      continue;
    long c0[3], c1[3];
    cell_of(c - Vec3{r, r, r}, c0);
    cell_of(c + Vec3{r, r, r}, c1);
    // Visit candidate nodes in increasing node index for a fixed summation order.
    cand.clear();
    for (long z = c0[2]; z <= c1[2]; ++z)
      for (long y = c0[1]; y <= c1[1]; ++y)
        for (long x = c0[0]; x <= c1[0]; ++x) {
          const auto cc = static_cast<std::size_t>((z * d[1] + y) * d[0] + x);
          for (std::uint32_t s = start[cc]; s < start[cc + 1]; ++s) cand.push_back(items[s]);
        }
    std::sort(cand.begin(), cand.end());
    for (std::uint32_t a : cand) {
      const Vec3 dv = c - xn[a];
      const double dist2 = norm2(dv);
      if (dist2 >= r * r || dist2 <= 0.0) continue;
      const double dist = std::sqrt(dist2);
      ContactGeometry g{dv * (1.0 / dist), r - dist, r, r, 0.0};
      const ContactKinematics kin{s_.v[k], s_.w[k], nodes_.v[a], {}};
      const NodeContactKey key{s_.id[k], nodes_.id[a]};
      Vec3 zeta{};
      if (auto it = springs_.find(key); it != springs_.end()) zeta = it->second;
      const ContactResult res = evaluate_contact(law, g, kin, dt, &zeta);
      next[key] = zeta;
      nf_[k] += res.force;
      nt_[k] += res.torque_i;
      node_impulse_[a] -= res.force * dt;
    }
  }
  springs_.swap(next);
}

// Per grain, in a fixed order: external load, pair forces (partner order), node forces, walls;
// then the accelerations. One pass over the grains.
void World::grain_loop(double dt, bool apply_corrector) {
  const ContactLaw& law = laws_[1];
  const long n = static_cast<long>(s_.size());
  const bool walls = !walls_.empty();
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count) if (n >= kParallelMin)
  for (long k = 0; k < n; ++k) {
    Vec3 f = s_.ext_force[k], t = s_.ext_torque[k];
    for (std::uint32_t e = inc_start_[k]; e < inc_start_[k + 1]; ++e) {
      const std::uint32_t p = inc_[e] >> 1;
      if (!touching_[p]) continue;
      if ((inc_[e] & 1u) == 0) {
        f += pf_[p];
        t += pti_[p];
      } else {
        f -= pf_[p];
        t += ptj_[p];
      }
    }
    if (has_node_forces_) {
      f += nf_[k];
      t += nt_[k];
    }
    if (walls) {
      const double r = s_.radius[k];
      for (const Wall& w : walls_) {
        WallContacts wc;
        wall_contacts(w, s_.x[k], r, wc);
        for (int c = 0; c < wc.size; ++c) {
          const WallContact con = wc[c];
          const ContactGeometry g{con.normal, con.overlap, r, r, 0.0};
          const ContactKinematics kin{s_.v[k], s_.w[k], {}, {}};
          const ContactResult res = evaluate_contact(law, g, kin, dt, nullptr);
          f += res.force;
          t += res.torque_i;
          ++count;
        }
      }
    }
    const Vec3 acc = f * (1.0 / s_.mass[k]) + cfg_.gravity;
    const Vec3 ang = t * (1.0 / s_.inertia[k]);
    // Grain k's own state is no longer read by anyone in this pass (pair and node forces are
    // done), so its corrector can run here, saving a pass over the state.
    if (apply_corrector) {
      correct_one(cfg_.integrator, s_, static_cast<std::size_t>(k), acc, ang, dt);
    } else {
      s_.a[k] = acc;
      s_.dw[k] = ang;
    }
  }
  n_wall_contacts_ = count;
}

void World::forces_and_correct(double dt, bool apply_corrector) {
  if (needs_rebuild()) rebuild_neighbours();
  grain_grain_forces(dt);
  node_forces_step(dt);
  grain_loop(dt, apply_corrector);
}

}  // namespace dfb::dem
