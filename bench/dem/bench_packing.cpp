// Particle-steps per second and contacts per grain for the same settled dense packing of 1e3,
// 1e4 and 1e5 frictional Hertz grains (paper law: Hertz + viscoelastic damping + viscous/Coulomb
// tangential), Gear and velocity Verlet, on 1 and 2 OpenMP threads (BM_DenseStep); and the cost
// growth from 1e3 to 1e5 grains on one thread, the two sizes interleaved in one run
// (BM_CostGrowth).
//
// The packing (docs/dem-performance.md, "The packing"): the cost of a step depends on the
// contacts and list pairs per grain, so every size must be the same kind of packing. A column
// settled under gravity is not: its stress, hence overlaps and contacts, grows with its height
// (N^{1/3} for a fixed aspect), and a tall column needs ~N^{1/3} times longer to settle (the
// former benchmark's 6000 steps gave 5.6 / 3.6 / 7.5 contacts per grain at 1e3 / 1e4 / 1e5).
// Instead: an FCC lattice of nearest-neighbour distance d = 1.95 r_max (the mean of r_i + r_j
// for radii uniform in [0.95, 1] r_max, so about half the 12 neighbours of a grain overlap, by
// up to 2.5 % of r), in a closed box whose walls lie d/2 from the outer lattice planes (where
// the mirror image of a grain would be), no gravity: the stress is uniform and the same at
// every size, and a grain's only imbalance comes from its neighbours' random radii, which
// damped contacts relax locally in a few contact periods (relax_steps()), not across the box.
// The box is a near-cube of nx x ny x nz lattice planes (extents within 20 % of each other;
// 12 x 12 x 14, 26 x 26 x 30, 55 x 56 x 65) chosen with the fewest sites >= N, all filled:
// 1008, 10140, 100100 grains for the nominal 1e3, 1e4, 1e5 (rates are per actual grain;
// vacancies instead, 0.8 / 1.4 / 0.1 %, lowered the coordination by twice their fraction). Grains
// are in lattice order (x fastest), a good spatial order. Counters: contacts_per_grain = (2
// grain-grain + grain-wall contacts) / N (the work per grain of the step); bulk_coordination =
// contacts of grains farther than 2 d from every wall (the packing's own coordination number, free
// of the surface layer, whose share shrinks as N^{-1/3}); mean_overlap = mean xi / r over the
// grain-grain contacts (r: mean of the two radii); kinetic_over_elastic at the start of the timed
// steps (settled: << 1); dt_us = the timed steps' Gear step, recommend_time_step's (since branch
// dem-dt: the dense packing's damped mode binds, 0.36 us; relaxation with Verlet, make_packing).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <random>
#include <utility>

#include "dem_solver/physics/diagnostics.hpp"
#include "dem_solver/physics/restitution.hpp"
#include "dem_solver/physics/timestep.hpp"
#include "dem_solver/physics/world.hpp"

namespace dfb::dem {
namespace {

constexpr double kRmax = 0.002, kRho = 2500;
constexpr double kSpacing = 1.95 * kRmax;  // nearest-neighbour distance d
constexpr int kStepsPerIteration = 10;
// An integer knob from the environment: `fallback` when unset, at least `least`.
int env_count(const char* name, int fallback, int least) {
  const char* s = std::getenv(name);
  return s ? std::max(std::atoi(s), least) : fallback;
}
// Relaxation steps before the timed ones; DFB_DEM_BENCH_SETTLE overrides it (profiling runs,
// or checking that the counters no longer change with it).
int relax_steps() {
  return env_count("DFB_DEM_BENCH_SETTLE", 1200, 3);
}

struct Packing {
  World world;
  double dt = 0;
  Box box;
  double kinetic_over_elastic = 0;
};

// Lattice planes per axis (sites: grid points with x + y + z even, spacing d / sqrt 2): the
// near-cube (extents within 20 %) with the fewest sites beyond n.
std::array<int, 3> lattice_dims(std::size_t n) {
  const int c = static_cast<int>(std::cbrt(2.0 * static_cast<double>(n)));
  std::array<int, 3> best{};
  std::size_t best_sites = SIZE_MAX;
  for (int x = std::max(2, c - 6); x <= c + 8; ++x)
    for (int y = x; y <= c + 8; ++y)
      for (int z = y; z <= c + 8; ++z) {
        if (z - 1 > 1.2 * (x - 1)) continue;  // extents (planes - 1) within 20 %
        const std::size_t sites = (static_cast<std::size_t>(x) * y * z + 1) / 2;
        if (sites >= n && sites < best_sites) {
          best_sites = sites;
          best = {x, y, z};
        }
      }
  return best;
}

// The packing's world (grains, box, law) for the integrator `kind`.
World make_world(std::size_t n, Integrator kind, Box& box) {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};  // uniform stress: the same packing at every size (see above)
  cfg.integrator = kind;
  if (const char* r = std::getenv("DFB_DEM_BENCH_REORDER"))  // steps between sorts; 0: none
    cfg.reorder_interval = std::strtoull(r, nullptr, 10);
  World w(cfg);
  ContactParams p;  // LIGGGHTS-like soft grains
  p.youngs_modulus = 5e6;
  p.poisson_ratio = 0.45;
  p.friction_angle = std::atan(0.5);
  const double r = 0.95 * kRmax, m = kRho * 4.0 / 3.0 * M_PI * r * r * r;
  const ContactLaw law = make_contact_law(p, "bench");
  p.damping_a = damping_for_restitution(0.5, law.kappa(r / 2), m / 2, 1.0);
  p.shear_damping = 0.5 * (2.0 / 7.0) * (m / 2) / 2e-5;
  w.set_contact_params(Interaction::kGrainGrain, p);
  w.set_contact_params(Interaction::kGrainWall, p);
  const std::array<int, 3> dims = lattice_dims(n);
  const double h = kSpacing / std::sqrt(2.0);  // grid spacing
  std::vector<Vec3> sites;
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x)
        if ((x + y + z) % 2 == 0) sites.push_back({x * h, y * h, z * h});
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ur(0.95 * kRmax, kRmax);
  std::vector<GrainInit> g;
  for (const Vec3& x : sites) g.push_back({g.size(), x, {}, {}, ur(rng), kRho});
  // DFB_DEM_BENCH_SHUFFLE=1: rows in random order, as generate_grains gives them (ids kept).
  if (const char* sh = std::getenv("DFB_DEM_BENCH_SHUFFLE"); sh && std::atoi(sh) != 0)
    std::shuffle(g.begin(), g.end(), rng);
  w.add_grains(g);
  const Vec3 half{kSpacing / 2, kSpacing / 2, kSpacing / 2};
  box = Box{Vec3{} - half, Vec3{(dims[0] - 1) * h, (dims[1] - 1) * h, (dims[2] - 1) * h} + half,
            true};
  w.add_wall(box);
  return w;
}

// All velocities and higher derivatives to zero (a restart from rest at these positions), into
// `to` (the same grains and walls, any integrator).
void quench_into(const World& from, World& to) {
  GrainState rest = from.grains();
  for (auto* f : {&rest.v, &rest.a, &rest.x3, &rest.x4, &rest.x5, &rest.w, &rest.dw, &rest.phi3,
                  &rest.phi4, &rest.phi5})
    std::fill(f->begin(), f->end(), Vec3{});
  World::Internal in = from.internal();
  in.primed = false;  // accelerations from the forces at rest
  to.restore(rest, from.node_springs(), from.nodes(), from.node_impulse(), in);
}

std::unique_ptr<Packing> make_packing(std::size_t n, Integrator kind) {
  auto pk = std::make_unique<Packing>();
  omp_set_num_threads(omp_get_num_procs());  // same bits on any thread count; only quicker
  // Relaxed with velocity Verlet at its recommended step (4.4e-6 s: its damped-mode limit is 12x
  // Gear's), quenched, relaxed again, quenched into the Gear world of the timed steps, which
  // run at Gear's recommended step (3.6e-7 s, the dense packing's damped mode: docs/dem-
  // timestep.md). The former bench relaxed and ran with Gear at half the former
  // recommendation, 4.0e-6 s, where the spin was unstable (2.4x the measured mode's limit).
  World relax = make_world(n, Integrator::kVelocityVerlet, pk->box);
  const double dt_relax = recommend_time_step(relax, 1.0, 0.02, false).dt;
  const auto steps = static_cast<std::uint64_t>(relax_steps());
  relax.step_n(steps - steps / 3, dt_relax);
  quench_into(relax, relax);
  relax.step_n(steps / 3, dt_relax);
  pk->world = make_world(n, kind, pk->box);
  World& w = pk->world;
  quench_into(relax, w);
  pk->dt = recommend_time_step(w, 1.0, 0.02, false).dt;
  w.step_n(1, pk->dt);  // builds the pair list that energies() reads
  const Energies e = energies(w);
  pk->kinetic_over_elastic = (e.translational + e.rotational) / e.elastic;
  return pk;
}

const Packing& packing(std::size_t n, Integrator kind) {
  static std::map<std::pair<std::size_t, Integrator>, std::unique_ptr<Packing>> cache;
  auto& p = cache[{n, kind}];
  if (!p) p = make_packing(n, kind);
  return *p;
}

struct PackingStats {
  double bulk_coordination = 0, mean_overlap = 0;
};
PackingStats packing_stats(const World& w, const Box& box) {
  const GrainState& s = w.grains();
  const double margin = 2.0 * kSpacing;
  auto bulk = [&](std::size_t k) {
    const Vec3& x = s.x[k];
    for (int a = 0; a < 3; ++a)
      if (x[a] - box.lo[a] < margin || box.hi[a] - x[a] < margin) return false;
    return true;
  };
  std::size_t bulk_grains = 0, bulk_contacts = 0, contacts = 0;
  double overlap = 0;
  for (std::size_t k = 0; k < s.size(); ++k) bulk_grains += bulk(k) ? 1 : 0;
  const PairList& pl = w.pairs();
  for (std::size_t p = 0; p < pl.size(); ++p) {
    const std::uint32_t i = pl.i[p], j = pl.j[p];
    const double xi = s.radius[i] + s.radius[j] - norm(s.x[i] - s.x[j]);
    if (!(xi > 0)) continue;
    ++contacts;
    overlap += xi / (0.5 * (s.radius[i] + s.radius[j]));
    bulk_contacts += (bulk(i) ? 1 : 0) + (bulk(j) ? 1 : 0);
  }
  return {static_cast<double>(bulk_contacts) /
              static_cast<double>(std::max<std::size_t>(bulk_grains, 1)),
          overlap / static_cast<double>(std::max<std::size_t>(contacts, 1))};
}

void BM_DenseStep(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(1));
  const Integrator kind = state.range(2) == 0 ? Integrator::kGear5 : Integrator::kVelocityVerlet;
  const Packing& ref = packing(static_cast<std::size_t>(state.range(0)), kind);
  const std::size_t n = ref.world.grains().size();  // the lattice's, >= the nominal count
  Packing pk = ref;                                 // copy: every run starts from the same state
  omp_set_num_threads(threads);
  // CPU time of all threads, so the per-core rate can be read on a machine shared with others.
  const std::clock_t c0 = std::clock();
  for (auto _ : state) {
    pk.world.step_n(kStepsPerIteration, pk.dt);
  }
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const double psteps =
      static_cast<double>(n * kStepsPerIteration) * static_cast<double>(state.iterations());
  state.counters["psteps_per_cpu_s"] = psteps / cpu;
  const World& w = pk.world;
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(n * kStepsPerIteration), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts_per_grain"] = (2.0 * static_cast<double>(w.grain_contact_count()) +
                                          static_cast<double>(w.wall_contact_count())) /
                                         static_cast<double>(n);
  const PackingStats st = packing_stats(w, pk.box);
  state.counters["bulk_coordination"] = st.bulk_coordination;
  state.counters["mean_overlap"] = st.mean_overlap;
  state.counters["kinetic_over_elastic"] = ref.kinetic_over_elastic;
  state.counters["dt_us"] = ref.dt * 1e6;  // the integrator's recommended step, microseconds
  state.counters["threads"] = threads;
  state.counters["grains"] = static_cast<double>(n);
}

// integrator: 0 Gear (the paper's), 1 velocity Verlet (the shipped scenes').
BENCHMARK(BM_DenseStep)
    ->ArgNames({"grains", "threads", "integrator"})
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The cost growth 10^3 -> 10^5 measured in one run: the host's speed drifts by up to 1.5x within
// minutes (docs/dem-performance.md), more than the 30 % the aim allows, so the two sizes run
// interleaved, in slices of ~100-200 ms each (`DFB_DEM_BENCH_LARGE_STEPS` steps of 10^5 grains,
// default 10 as a driver window: a step_n call's first predictor is a pass of its own; then as
// many 10^3 steps as took as long in the previous slice), for `DFB_DEM_BENCH_ROUNDS` rounds
// (default 20). Both worlds continue from their prepared packings. Counters: the particle-steps per
// second of each size and cost_growth = (time per particle-step at 10^5) / (at 10^3). One thread:
// the aim is per core, and the 10^3 packing (1008 grains, below kParallelMin) runs on one thread
// anyway.
void BM_CostGrowth(benchmark::State& state) {
  const Integrator kind = state.range(0) == 0 ? Integrator::kGear5 : Integrator::kVelocityVerlet;
  Packing small = packing(1000, kind), large = packing(100000, kind);
  const int rounds = env_count("DFB_DEM_BENCH_ROUNDS", 20, 1);
  omp_set_num_threads(1);
  using Clock = std::chrono::steady_clock;
  auto timed = [](Packing& pk, std::uint64_t steps) {
    const auto t0 = Clock::now();
    pk.world.step_n(steps, pk.dt);
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const double grains_small = static_cast<double>(small.world.grains().size());
  const double grains_large = static_cast<double>(large.world.grains().size());
  const auto large_steps =
      static_cast<std::uint64_t>(env_count("DFB_DEM_BENCH_LARGE_STEPS", 10, 1));
  double t_small = 0, t_large = 0, steps_small = 0, steps_large = 0;
  std::uint64_t slice = 100;  // 10^3 steps per slice, matched to the last 10^5 slice's time
  for (auto _ : state) {
    for (int round = 0; round < rounds; ++round) {
      const double tl = timed(large, large_steps);
      const double ts = timed(small, slice);
      t_large += tl;
      t_small += ts;
      steps_large += large_steps;
      steps_small += static_cast<double>(slice);
      slice = std::clamp<std::uint64_t>(
          static_cast<std::uint64_t>(static_cast<double>(slice) * tl / std::max(ts, 1e-9)), 10,
          100000);
    }
  }
  const double rate_small = grains_small * steps_small / t_small;
  const double rate_large = grains_large * steps_large / t_large;
  state.counters["psteps_1e3"] = rate_small;
  state.counters["psteps_1e5"] = rate_large;
  state.counters["cost_growth"] = rate_small / rate_large;
}

BENCHMARK(BM_CostGrowth)
    ->ArgNames({"integrator"})
    ->ArgsProduct({{0, 1}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The cost per particle-step against the packing's size, all sizes interleaved in one run (as
// BM_CostGrowth, whose 10^3 and 10^5 it repeats): each round runs every size for ~60 ms
// (steps per slice from the size's previous slice, at least 10, so the one predictor pass of a
// step_n call weighs as little as in a long window). Counters `cost_<N>`: time per
// particle-step relative to the smallest size; `psteps_<N>`: its rate. One thread. Shows where
// between 10^3 and 10^5 the cost grows (the cache levels' capacities: docs/dem-performance.md).
void BM_SizeScan(benchmark::State& state) {
  const Integrator kind = state.range(0) == 0 ? Integrator::kGear5 : Integrator::kVelocityVerlet;
  constexpr std::size_t sizes[] = {1000, 2000, 5000, 10000, 20000, 50000, 100000};
  constexpr int kSizes = static_cast<int>(std::size(sizes));
  std::vector<Packing> pk;
  for (std::size_t n : sizes) pk.push_back(packing(n, kind));
  const int rounds = env_count("DFB_DEM_BENCH_ROUNDS", 10, 1);
  omp_set_num_threads(1);
  using Clock = std::chrono::steady_clock;
  double t[kSizes] = {}, psteps[kSizes] = {};
  std::uint64_t slice[kSizes];
  for (int i = 0; i < kSizes; ++i) slice[i] = 10;
  for (auto _ : state)
    for (int round = 0; round < rounds; ++round)
      for (int i = 0; i < kSizes; ++i) {
        const auto t0 = Clock::now();
        pk[i].world.step_n(slice[i], pk[i].dt);
        const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
        t[i] += dt;
        psteps[i] += static_cast<double>(slice[i] * pk[i].world.grains().size());
        slice[i] = std::clamp<std::uint64_t>(
            static_cast<std::uint64_t>(static_cast<double>(slice[i]) * 0.06 / std::max(dt, 1e-9)),
            10, 100000);
      }
  for (int i = 0; i < kSizes; ++i) {
    const std::string n = std::to_string(sizes[i]);
    state.counters["psteps_" + n] = psteps[i] / t[i];
    state.counters["cost_" + n] = (t[i] / psteps[i]) / (t[0] / psteps[0]);
  }
}
BENCHMARK(BM_SizeScan)
    ->ArgNames({"integrator"})
    ->ArgsProduct({{0, 1}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dfb::dem

BENCHMARK_MAIN();
