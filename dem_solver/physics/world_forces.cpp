// Force evaluation of World in one pass over the grains ("sweep"): grain k's pairs (k, j > k)
// are evaluated and added to both grains' sums; once the sweep has passed k, every pair of k
// has been counted (pairs with a < k came earlier), so k's node and wall forces are added, its
// corrector runs and, inside step_n, its predictor for the next step. The state of a grain and
// of its list partners (nearby in index when grains are spatially ordered) is thus touched
// while in cache, and no per-pair results are stored.
//
// Summation order: grain k's sums start from its external load and receive its pair forces in
// increasing partner index (the pairs (a, k) in a order, then (k, b) in b order), then node
// forces, then walls; the same order whatever pairs (touching or not) the list holds, so
// results do not depend on the rebuild schedule.
//
// Threads: grains are split into contiguous blocks, one per thread. Pairs whose partner lies in
// a later block ("cross" pairs) are evaluated first and stored; after a barrier each thread
// sweeps its block, starting each grain's sums with its external load plus the cross pairs
// arriving from earlier blocks (partners of lower index than any in the block, in increasing
// order). Every grain therefore sums the same values in the same order for any thread count:
// results are bit-identical for 1, 2, ... threads.
#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include "dem_solver/physics/pair_batch.hpp"
#include "dem_solver/physics/parallel.hpp"
#include "dem_solver/physics/world.hpp"

namespace dfb::dem {

namespace {
constexpr std::uint32_t kChunk = PairBatch::kMax;  // pairs tested at once in the sweep
constexpr double kEps = std::numeric_limits<double>::epsilon();
// How far ahead the sweep prefetches, in grains: the rows after the group being integrated,
// and the grains after the partners' front (8, 16 and 32 for the former measured alike:
// docs/dem-performance.md, "Prefetch").
constexpr std::size_t kAhead = 24;

// Requests the cache lines of [first, end) (kWrite: to be written). Integer addresses: the
// line-aligned start may lie before the array, which a pointer must not.
template <int kWrite>
[[gnu::always_inline]] inline void prefetch_lines(const void* first, const void* end) {
  const auto e = reinterpret_cast<std::uintptr_t>(end);
  for (auto a = reinterpret_cast<std::uintptr_t>(first) & ~std::uintptr_t{63}; a < e; a += 64)
    __builtin_prefetch(reinterpret_cast<const void*>(a), kWrite, 3);
}
}  // namespace

double World::max_displacement2() const {
  if (x_at_build_.size() != s_.size()) return 0.0;
  const long n = static_cast<long>(s_.size());
  double worst = 0.0;
#pragma omp parallel for schedule(static) reduction(max : worst) if (n >= kParallelMin)
  for (long k = 0; k < n; ++k) worst = std::max(worst, norm2(s_.x[k] - x_at_build_[k]));
  return worst;
}

bool World::needs_rebuild() {
  if (!list_valid_ || x_at_build_.size() != s_.size()) return true;
  // Two grains approaching each other by skin/2 each close the skin. The bound decides without
  // reading x_at_build_ while it is below skin/2 (margin: the bound's own round-off); beyond,
  // the displacements are measured, and the measured criterion decides, as it always did.
  if (2.0 * disp_bound_ * (1.0 + 1e-9) < skin_) return false;
  const double d2 = max_displacement2();
  disp_bound_ = std::sqrt(d2) * (1.0 + 4.0 * kEps);
  return 4.0 * d2 >= skin_ * skin_;
}

void World::note_displacement(double dmax) {
  // A grain's displacement grows by at most |increment| <= sqrt(3) dmax, plus the rounding of
  // its new position (half an ulp per component; disp_slack_ covers |x| up to the largest
  // coordinate at the build plus the skin, which a grain cannot pass before the next build).
  disp_bound_ += std::sqrt(3.0) * dmax * (1.0 + 4.0 * kEps) + disp_slack_;
}

void World::predict_all(double dt) {
  const StepFactors f(dt);
  const long n = static_cast<long>(s_.size());
  double worst = 0.0;  // the largest |component| of a position increment (exact: any threads)
#pragma omp parallel for schedule(static) reduction(max : worst) if (n >= kParallelMin)
  for (long k0 = 0; k0 < n; k0 += kRangeGrains) {
    const long k1 = std::min(n, k0 + kRangeGrains);
    worst = std::max(worst, predict_range(cfg_.integrator, s_, static_cast<std::size_t>(k0),
                                          static_cast<std::size_t>(k1 - k0), f));
  }
  note_displacement(worst);
}

void World::rebuild_neighbours() {
  // A non-finite position, or positions so far apart that the extent overflows, would make the
  // cell grid meaningless (or endless): stop here, with the grain, as check_divergence would.
  Vec3 lo = s_.x.empty() ? Vec3{} : s_.x[0], hi = lo;
  std::size_t far = 0;
  double far_coord = 0.0;
  for (std::size_t k = 0; k < s_.size(); ++k) {
    const Vec3& x = s_.x[k];
    const double c = std::max({std::abs(x.x), std::abs(x.y), std::abs(x.z)});
    if (!std::isnan(far_coord) && !(c <= far_coord)) {  // the first NaN stays the far one
      far = k;
      far_coord = c;
    }
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  if (!s_.x.empty() && !std::isfinite(norm2(hi - lo) + far_coord)) {
    const std::string id = std::to_string(s_.id[far]), step = std::to_string(steps_ + 1);
    throw DivergenceError(s_.id[far], steps_ + 1, "nan",
                          "nan: grain " + id + " has a non-finite position at step " + step +
                              " (or one too far from the others to search neighbours); "
                              "reduce the time step");
  }
  double rmax = 0.0;
  for (double r : s_.radius) rmax = std::max(rmax, r);
  skin_ = cfg_.skin_factor * rmax;
  if (cfg_.brute_force_neighbours) {
    brute_force_pairs(s_.x, s_.radius, skin_, pairs_);
  } else {
    linked_cell_pairs(s_.x, s_.radius, skin_, pairs_);
  }
  x_at_build_ = s_.x;
  disp_bound_ = 0.0;
  disp_slack_ = 4.0 * kEps * (far_coord + skin_);
  list_valid_ = true;
  wall_flags_valid_ = false;
  part_valid_ = false;
  const std::size_t n = s_.size(), np = pairs_.size();
  row_start_.assign(n + 1, 0);
  for (std::size_t p = 0; p < np; ++p) ++row_start_[pairs_.i[p] + 1];
  for (std::size_t k = 0; k < n; ++k) row_start_[k + 1] += row_start_[k];
  // 1/m and 1/I as the force loop used to divide them (same bits), without a division per step.
  inv_mass_.resize(n);
  inv_inertia_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    inv_mass_[k] = 1.0 / s_.mass[k];
    inv_inertia_[k] = 1.0 / s_.inertia[k];
  }
}

void World::build_partition(int threads) {
  const std::size_t n = s_.size(), nb = static_cast<std::size_t>(threads);
  block_.resize(nb + 1);
  for (std::size_t b = 0; b <= nb; ++b) block_[b] = n * b / nb;
  cross_pair_.clear();
  cross_block_start_.assign(nb + 1, 0);
  for (std::size_t b = 0; b < nb; ++b) {
    cross_block_start_[b] = static_cast<std::uint32_t>(cross_pair_.size());
    for (std::uint32_t p = row_start_[block_[b]]; p < row_start_[block_[b + 1]]; ++p)
      if (pairs_.j[p] >= block_[b + 1]) cross_pair_.push_back(p);
  }
  cross_block_start_[nb] = static_cast<std::uint32_t>(cross_pair_.size());
  // Arrivals per grain in cross order = pair order, i.e. increasing partner index.
  const std::size_t nc = cross_pair_.size();
  cross_in_start_.assign(n + 1, 0);
  for (std::uint32_t p : cross_pair_) ++cross_in_start_[pairs_.j[p] + 1];
  for (std::size_t k = 0; k < n; ++k) cross_in_start_[k + 1] += cross_in_start_[k];
  cross_in_.resize(nc);
  std::vector<std::uint32_t> fill(cross_in_start_.begin(), cross_in_start_.end() - 1);
  for (std::size_t c = 0; c < nc; ++c)
    cross_in_[fill[pairs_.j[cross_pair_[c]]]++] = static_cast<std::uint32_t>(c);
  // Each block's ring of sums: while the sweep is at a group starting at g, the grains with
  // sums in play are [g, started), started <= (the group's, at most kChunk grains, farthest
  // in-block partner) + 1 (sweep: need_of), so reach + kChunk slots suffice.
  ring_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    std::size_t reach = 1;
    for (std::size_t k = block_[b]; k < block_[b + 1]; ++k) {
      const std::uint32_t r0 = row_start_[k], r1 = row_start_[k + 1];
      if (r1 > r0)
        reach = std::max(reach, std::min<std::size_t>(pairs_.j[r1 - 1] + 1, block_[b + 1]) - k);
    }
    ring_[b].assign(std::bit_ceil(reach + kChunk + 1), SumSlot{});
  }
  cross_f_.resize(nc);
  cross_ti_.resize(nc);
  cross_tj_.resize(nc);
  cross_touch_.resize(nc);
  part_threads_ = threads;
  part_valid_ = true;
}

namespace {
// A pair touches when 0 < |d|^2 < (r_i + r_j)^2; branch-free (touching or not is a coin toss
// for the branch predictor).
DFB_DEM_INLINE bool touching(double dist2, double reach) {
  return !((dist2 >= reach * reach) | (dist2 <= 0.0));
}
// The law for lanes [0, m) of `batch`, whose geometry is set; lane e is the pair of grains
// (lane_i[e], lane_j[e]). The one evaluation of both the cross-pair pass and the sweep, so a
// pair gives the same bits whichever pass evaluates it.
DFB_DEM_INLINE void evaluate_lanes(PairBatch& batch, int m, const std::uint32_t* lane_i,
                                   const std::uint32_t* lane_j, const GrainState& s,
                                   const ContactLaw& law) {
  for (int e = 0; e < m; ++e) {
    const std::uint32_t i = lane_i[e], j = lane_j[e];
    batch.set_motion(e, s.v[i], s.w[i], s.v[j], s.w[j]);
  }
  batch.m = m;
  batch.evaluate(law);
}
}  // namespace

std::size_t World::cross_pairs(std::uint32_t c_begin, std::uint32_t c_end) {
  const ContactLaw& law = laws_[0];
  std::size_t count = 0;
  PairBatch batch;
  std::uint32_t lane_c[kChunk], lane_i[kChunk], lane_j[kChunk];
  for (std::uint32_t c0 = c_begin; c0 < c_end; c0 += kChunk) {
    const std::uint32_t c1 = std::min(c_end, c0 + kChunk);
    int m = 0;
    for (std::uint32_t c = c0; c < c1; ++c) {
      const std::uint32_t p = cross_pair_[c], i = pairs_.i[p], j = pairs_.j[p];
      const Vec3 d = s_.x[i] - s_.x[j];
      const double dist2 = norm2(d);
      const bool touch = touching(dist2, s_.radius[i] + s_.radius[j]);
      cross_touch_[c] = touch ? 1 : 0;
      batch.set_geometry(m, d, dist2, s_.radius[i], s_.radius[j]);
      lane_c[m] = c;
      lane_i[m] = i;
      lane_j[m] = j;
      m += touch ? 1 : 0;
    }
    evaluate_lanes(batch, m, lane_i, lane_j, s_, law);
    for (int e = 0; e < m; ++e) {
      const std::uint32_t c = lane_c[e];
      cross_f_[c] = batch.force(e);
      cross_ti_[c] = batch.torque_i(e);
      cross_tj_[c] = batch.torque_j(e);
    }
    count += static_cast<std::size_t>(m);
  }
  return count;
}

World::SweepCounts World::sweep(int block, double dt, const StepFactors* corrector,
                                const StepFactors* next) {
  const ContactLaw& law = laws_[0];
  const ContactLaw& wlaw = laws_[1];
  const std::size_t b0 = block_[block], b1 = block_[block + 1];
  SweepCounts out;
  PairBatch batch;
  std::vector<WallHit>& wall_hits = wall_hits_[static_cast<std::size_t>(block)];
  std::uint32_t c = cross_block_start_[block];  // next cross pair met in this block
  std::size_t started = b0;                     // grains [b0, started) have their sums begun
  // Below cfg_.prefetch_min_grains the state (~0.7 kB per grain) stays in this machine's L3
  // share and the prefetch instructions cost ~8 % of a step; from 2·10^4 on they pay.
  const bool prefetch = s_.size() >= cfg_.prefetch_min_grains;
  std::size_t front = b0;  // grains [.., front) of the partners' front prefetched
  // The sums of the grains in play, in the block's ring (build_partition: no two of them share
  // a slot).
  SumSlot* const ring = ring_[static_cast<std::size_t>(block)].data();
  const std::size_t mask = ring_[static_cast<std::size_t>(block)].size() - 1;
  auto sums = [&](std::size_t q) -> SumSlot& { return ring[q & mask]; };
  auto begin_sums = [&](std::size_t need) {
    for (; started < need; ++started) {
      const std::size_t q = started;
      Vec3 f, t;
      if (has_ext_loads_) {
        f = s_.ext_force[q];
        t = s_.ext_torque[q];
      }
      for (std::uint32_t e = cross_in_start_[q]; e < cross_in_start_[q + 1]; ++e) {
        const std::uint32_t cc = cross_in_[e];
        if (!cross_touch_[cc]) continue;
        f -= cross_f_[cc];
        t += cross_tj_[cc];
      }
      sums(q) = {f, t};
    }
  };
  // Grain k and its in-block partners must have their sums begun before k's pairs are added.
  auto need_of = [&](std::size_t k) {
    const std::uint32_t r0 = row_start_[k], r1 = row_start_[k + 1];
    return r1 > r0 ? std::max(k + 1, std::min<std::size_t>(pairs_.j[r1 - 1] + 1, b1)) : k + 1;
  };
  // Pairs [q0, q1) of grain k into the batch's lanes from `m` on (touching test without a
  // branch per pair: touching or not is a coin toss for the branch predictor), cross pairs
  // (evaluated before the sweep) that touch into chit from `mc` on.
  std::uint32_t lane_i[kChunk], lane_j[kChunk], chit[kChunk];
  auto collect = [&](std::size_t k, std::uint32_t q0, std::uint32_t q1, int& m, std::uint32_t& mc) {
    const Vec3 xk = s_.x[k];
    const double rk = s_.radius[k];
    for (std::uint32_t p = q0; p < q1; ++p) {
      const std::uint32_t j = pairs_.j[p];
      if (j >= b1) {
        chit[mc] = c;
        mc += cross_touch_[c++] != 0 ? 1u : 0u;
        continue;
      }
      const Vec3 d = xk - s_.x[j];
      const double rj = s_.radius[j], dist2 = norm2(d);
      batch.set_geometry(m, d, dist2, rk, rj);
      lane_i[m] = static_cast<std::uint32_t>(k);
      lane_j[m] = j;
      m += touching(dist2, rk + rj) ? 1 : 0;
    }
  };
  auto evaluate = [&](int m) {
    evaluate_lanes(batch, m, lane_i, lane_j, s_, law);
    out.grain += static_cast<std::size_t>(m);
  };
  // Lanes [e0, e1) and cross hits [c0, c1) into grain k's sums f, t and its partners', in pair
  // order (a row is sorted by partner and cross partners, j >= b1, come after all in-block ones).
  auto add = [&](int e0, int e1, std::uint32_t c0, std::uint32_t c1, Vec3& f, Vec3& t) {
    for (int e = e0; e < e1; ++e) {
      SumSlot& partner = sums(lane_j[e]);
      const Vec3 fe = batch.force(e);
      f += fe;
      t += batch.torque_i(e);
      partner.f -= fe;
      partner.t += batch.torque_j(e);
    }
    for (std::uint32_t e = c0; e < c1; ++e) {
      f += cross_f_[chit[e]];
      t += cross_ti_[chit[e]];
    }
  };
  // Every pair of k counted: node and wall forces, then k's accelerations.
  auto accelerations = [&](std::size_t k, Vec3 f, Vec3 t, Vec3& acc, Vec3& ang) {
    if (has_node_forces_) {
      f += nf_[k];
      t += nt_[k];
    }
    const double rad = s_.radius[k];
    // Walls at their position at the evaluation time (the grain shifted by -offset; a static
    // wall's offset is 0, so its bits are unchanged) and velocity (world_walls.cpp).
    const std::size_t nw = near_wall_[k] ? walls_.size() : 0;  // refresh_wall_flags
    for (std::size_t wi = 0; wi < nw; ++wi) {
      WallContacts wc;
      wall_contacts(walls_[wi], s_.x[k] - wall_shift_[wi], rad, wc);
      for (int q = 0; q < wc.size; ++q) {
        const ContactGeometry g{wc[q].normal, wc[q].overlap, rad, rad, 0.0};
        const ContactKinematics kin{s_.v[k], s_.w[k], wall_velocity_[wi], {}};
        const ContactResult res = evaluate_contact(wlaw, g, kin, dt, nullptr);
        f += res.force;
        t += res.torque_i;
        wall_hits.push_back({static_cast<std::uint32_t>(wi), res.force, res.normal_force});
        ++out.wall;
      }
    }
    acc = f * inv_mass_[k] + cfg_.gravity;
    ang = t * inv_inertia_[k];
  };
  // Prefetch. Beyond the L3 share (10^4 grains and up) the sweep's ~20 streams come from memory
  // and the hardware prefetcher does not keep up with so many (docs/dem-performance.md,
  // "Prefetch"; no effect on the results). Two kinds are requested by hand: the data a grain's
  // own turn reads first (the Gear derivatives, read and written by the integrator; 1/m, 1/I,
  // the list row, the held loads) for the rows kAhead on, here; and x, v, w, r of the grains
  // just past the partners' front, which a group meets for the first time, in the group loop.
  // Kept inline: in a lambda of its own, GCC 12 judged the call free of side effects and
  // dropped it, prefetches and all.
  // Grains [k0, k0 + count) with their accelerations: corrector and next predictor at once.
  auto integrate = [&](std::size_t k0, std::size_t count, const Vec3* acc, const Vec3* ang) {
    if (const std::size_t f0 = k0 + kAhead; prefetch && f0 + count < b1) {
      if (cfg_.integrator == Integrator::kGear5)
        for (std::vector<Vec3>* arr :
             {&s_.a, &s_.x3, &s_.x4, &s_.x5, &s_.phi, &s_.dw, &s_.phi3, &s_.phi4, &s_.phi5})
          prefetch_lines<1>(arr->data() + f0, arr->data() + f0 + count);
      prefetch_lines<0>(inv_mass_.data() + f0, inv_mass_.data() + f0 + count);
      prefetch_lines<0>(inv_inertia_.data() + f0, inv_inertia_.data() + f0 + count);
      prefetch_lines<0>(pairs_.j.data() + row_start_[f0], pairs_.j.data() + row_start_[f0 + count]);
      if (has_ext_loads_) {
        prefetch_lines<0>(s_.ext_force.data() + f0, s_.ext_force.data() + f0 + count);
        prefetch_lines<0>(s_.ext_torque.data() + f0, s_.ext_torque.data() + f0 + count);
      }
      if (has_node_forces_) {
        prefetch_lines<0>(nf_.data() + f0, nf_.data() + f0 + count);
        prefetch_lines<0>(nt_.data() + f0, nt_.data() + f0 + count);
      }
    }
    if (corrector == nullptr) {
      for (std::size_t q = 0; q < count; ++q) {
        s_.a[k0 + q] = acc[q];
        s_.dw[k0 + q] = ang[q];
      }
      return;
    }
    if (next == nullptr) {
      correct_range(cfg_.integrator, s_, k0, count, acc, ang, *corrector);
      return;
    }
    out.dmax = std::max(out.dmax, correct_predict_range(cfg_.integrator, s_, k0, count, acc, ang,
                                                        *corrector, *next));
  };
  // Grains in groups whose candidate pairs fill one batch together, so the law runs on many
  // lanes at once; the group's pairs are all evaluated before any of its grains is corrected
  // (a pair reads both grains' predicted state, as when grain by grain). A grain with more
  // candidates than a batch holds is a group alone, its row taken in batch-sized chunks.
  std::uint8_t lane_end[kChunk], chit_end[kChunk];  // per grain of the group
  Vec3 acc[kChunk], ang[kChunk];
  for (std::size_t k = b0; k < b1;) {
    const std::uint32_t len = row_start_[k + 1] - row_start_[k];
    if (len > kChunk) {
      begin_sums(need_of(k));
      Vec3 f = sums(k).f, t = sums(k).t;
      for (std::uint32_t q0 = row_start_[k]; q0 < row_start_[k + 1]; q0 += kChunk) {
        int m = 0;
        std::uint32_t mc = 0;
        collect(k, q0, std::min(row_start_[k + 1], q0 + kChunk), m, mc);
        evaluate(m);
        add(0, m, 0, mc, f, t);
      }
      accelerations(k, f, t, acc[0], ang[0]);
      integrate(k, 1, acc, ang);
      ++k;
      continue;
    }
    const std::size_t g0 = k;
    std::uint32_t cand = 0, mc = 0;
    int m = 0;
    std::size_t need = k + 1;
    while (k < b1 && k - g0 < kChunk) {
      const std::uint32_t r0 = row_start_[k], r1 = row_start_[k + 1];
      if (cand + (r1 - r0) > kChunk) break;
      cand += r1 - r0;
      need = std::max(need, need_of(k));
      collect(k, r0, r1, m, mc);
      lane_end[k - g0] = static_cast<std::uint8_t>(m);
      chit_end[k - g0] = static_cast<std::uint8_t>(mc);
      ++k;
    }
    // The front: grains [need, need + kAhead) are the next partners met for the first time.
    if (const std::size_t hi = std::min(need + kAhead, b1); prefetch && hi > front) {
      const std::size_t f0 = std::max(front, need);
      prefetch_lines<0>(s_.x.data() + f0, s_.x.data() + hi);
      prefetch_lines<0>(s_.v.data() + f0, s_.v.data() + hi);
      prefetch_lines<0>(s_.w.data() + f0, s_.w.data() + hi);
      prefetch_lines<0>(s_.radius.data() + f0, s_.radius.data() + hi);
      front = hi;
    }
    evaluate(m);
    begin_sums(need);
    int e0 = 0;
    std::uint32_t c0 = 0;
    for (std::size_t q = g0; q < k; ++q) {
      Vec3 f = sums(q).f, t = sums(q).t;
      add(e0, lane_end[q - g0], c0, chit_end[q - g0], f, t);
      e0 = lane_end[q - g0];
      c0 = chit_end[q - g0];
      accelerations(q, f, t, acc[q - g0], ang[q - g0]);
    }
    integrate(g0, k - g0, acc, ang);
  }
  return out;
}

void World::forces_and_correct(double dt, bool apply_corrector, double predict_next) {
  if (needs_rebuild()) rebuild_neighbours();
  const std::size_t n = s_.size();
  const int threads =
      n >= static_cast<std::size_t>(kParallelMin) ? std::max(1, omp_get_max_threads()) : 1;
  if (!part_valid_ || part_threads_ != threads) build_partition(threads);
  node_forces_step(dt);
  begin_wall_step(dt, threads);
  refresh_wall_flags();
  std::size_t grain = 0, wall = 0;
  double dmax = 0.0;
  // Factors only for steps that run (dt = 0 when priming: no corrector).
  const StepFactors fc(apply_corrector ? dt : 1.0), fp(predict_next > 0.0 ? predict_next : 1.0);
  const StepFactors* corrector = apply_corrector ? &fc : nullptr;
  const StepFactors* next = predict_next > 0.0 ? &fp : nullptr;
#pragma omp parallel num_threads(threads) if (threads > 1) reduction(+ : grain, wall) \
    reduction(max : dmax)
  {
    // The cross pairs of all blocks (one array, block after block) in equal shares: each is
    // evaluated alone, so who evaluates it does not change its bits. Blocks are dealt
    // round-robin, so fewer threads than blocks (dynamic teams) still work.
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::uint64_t nc = cross_block_start_[threads];
    grain += cross_pairs(static_cast<std::uint32_t>(nc * t / nt),
                         static_cast<std::uint32_t>(nc * (t + 1) / nt));
#pragma omp barrier
    for (int b = t; b < threads; b += nt) {
      const SweepCounts sc = sweep(b, dt, corrector, next);
      grain += sc.grain;
      wall += sc.wall;
      dmax = std::max(dmax, sc.dmax);
    }
  }
  end_wall_step(dt);
  n_grain_contacts_ = grain;
  n_wall_contacts_ = wall;
  if (predict_next > 0.0) note_displacement(dmax);
}

}  // namespace dfb::dem
