// LBM throughput benchmark (not a test): MLUPS of (a) a plain D3Q19 BGK box, (b) a free-surface
// Bingham dam break counting liquid + interface cells, (c) the dam break with 1000 immersed
// grains, each on 1 and 2 OpenMP threads, beside a STREAM-style triad measured in the same run
// and the roofline it implies; (d) is (c) with grains that move every window (re-mapped each
// window). A coupling window is two steps (the solver takes them as one in-place pair).
// Besides MLUPS per wall-clock second each case prints MLUPS per CPU second: cells / process CPU
// time of all threads, i.e. the rate of one core (on a shared machine the wall clock also counts
// the time spent waiting for a core).
// Case (a) runs the AA pattern (one array, two steps in place per pair, docs/lbm.md section 8),
// and so do (b)-(d), with the general sweep (SweepMode::kPush, then kLocal).
// (e) is the coupled runs' pattern: (c) in windows of one step, each followed by the drivers'
// per-window inspect(), taken in place (an AA pair spans two windows) and between two arrays
// (Solver::allow_in_place(false)), both in the same run.
// (b)-(e) run interleaved, ten steps of each in turn, so their ratios are taken over the same
// minutes of a host whose speed drifts (on this VM by up to 1.5x within an hour); only the
// solver's coupling and step (and in (e) the inspection) are timed.
// Usage: lbm_bench [--quick] [--case a|b|c|d|e] [--threads N] [--box N] [--dam-steps N]
//                  [--no-inspect]
// (--box N: the box of (a) is N x N x N/2, e.g. 24 to measure the kernel in cache; --dam-steps N:
// timed steps of (b)-(e), default 60, more for a profile; --no-inspect: (e) without the
// inspections, to see what they cost.)
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <vector>

#include "lbm_solver/physics/geometry.hpp"
#include "lbm_solver/physics/solver.hpp"

using namespace dfb::lbm;
using Clock = std::chrono::steady_clock;

namespace {

bool g_inspect = true;  // (e): inspect() after every window (--no-inspect: the steps alone)

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Process CPU time [s] (all threads): on a shared machine wall time includes waiting for a core.
double cpu_seconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}

// Best-of-10 triad a = b + s c over 3 x 128 MiB; bytes counted as STREAM does (24 per element,
// write-allocate traffic not counted).
double triad_gbs() {
  const std::size_t n = std::size_t(1) << 24;
  std::vector<double> a(n, 1.0), b(n, 2.0), c(n, 3.0);
  double best = 0;
  for (int r = 0; r < 10; ++r) {
    const auto t0 = Clock::now();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 1.5 * c[i];
    best = std::max(best, 24.0 * double(n) / seconds_since(t0) / 1e9);
  }
  if (a[7] != 2.0 + 1.5 * 3.0) std::printf("triad check failed\n");
  return best;
}

ModelSpec lattice_model(double tau, Vec3 g, bool bingham) {
  ModelSpec spec;
  spec.units = Units(1.0, 1.0, 1.0);
  spec.fluid.viscosity = (tau - 0.5) * kCs2;
  spec.gravity = g;
  if (bingham) {
    spec.fluid.rheology = RheologyKind::kBingham;
    spec.fluid.yield_stress = 2e-5;
    spec.collision = Collision::kTrt;
    spec.tau_max = 10.0;
  }
  return spec;
}

struct Result {
  double mlups;  // per wall-clock second
  double active_fraction;
  double mlups_cpu = 0;  // per CPU second (cells / CPU time of all threads): one core's rate
};

Result run_box(int n, int steps) {
  Grid g;
  g.nx = n;
  g.ny = n;
  g.nz = n / 2;
  g.periodic[0] = g.periodic[1] = g.periodic[2] = true;
  const ModelSpec spec = lattice_model(0.6, {1e-6, 0, 0}, false);
  State s(g);
  fill_region(s, [](const Vec3&) { return true; });
  finalize_fluid(s, make_lattice_model(spec), false);
  Solver solver(std::move(s), spec);
  solver.advance(2);
  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  solver.advance(steps);
  const double work = double(g.cells()) * steps / 1e6;
  return {work / seconds_since(t0), 1.0, work / (cpu_seconds() - c0)};
}

// One dam-break case: 'b' without grains; 'c' with 1000 immersed grains (radius 1-2.5 cells)
// re-set every window; 'd' the same grains drifting by up to 0.01 cells per step along each
// axis, so the cells they cover are mapped again every window (at rest the solver keeps the map
// and updates the velocities only); 'e' (in place) and 'f' (two arrays): 'c' in windows of one
// step, each inspected.
class DamCase {
 public:
  explicit DamCase(char which)
      : which_(which), window_(which >= 'e' ? 1 : 2), solver_(make_solver()) {
    solver_.allow_in_place(which != 'f');
    const int grains = which == 'b' ? 0 : 1000;
    unsigned long long lcg = 12345;
    auto rnd = [&] {
      lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
      return double(lcg >> 11) / double(1ULL << 53);
    };
    for (int i = 0; i < grains; ++i)
      gs_.push_back(
          {i, 1.0 + 1.5 * rnd(), {3 + 54 * rnd(), 3 + 34 * rnd(), 3 + 42 * rnd()}, {}, {}});
    drift_.resize(gs_.size());
    for (Vec3& d : drift_) d = {0.02 * (rnd() - 0.5), 0.02 * (rnd() - 0.5), 0.02 * (rnd() - 0.5)};
    solver_.advance(20);  // let the column start moving
    // The first map allocates the per-cell grain arrays (~30 ms, mostly page faults): setup,
    // like the solver's construction, kept out of the timed steps.
    if (!gs_.empty()) solver_.set_grains(gs_);
  }

  // `steps` more timed steps. Only the coupling and the step are timed: counting the active
  // cells scans the whole grid and is the bench's work, not the solver's.
  // Windows of two steps: the active cells are counted before and after a window (their mean
  // stands for both steps; a dam break changes them by ~0.1 % per step).
  void run(int steps) {
    auto active = [&] {
      long long a = 0;
      for (Cell f : solver_.flags()) a += f == Cell::kLiquid || f == Cell::kInterface;
      return a;
    };
    for (int k = 0; k < steps; k += window_) {
      const long long before = active();
      const auto t0 = Clock::now();
      const double c0 = cpu_seconds();
      if (which_ == 'd') {  // moving grains
        for (std::size_t i = 0; i < gs_.size(); ++i) {
          gs_[i].velocity = drift_[i];  // lattice units: dx = dt = 1, two steps per window
          gs_[i].position = {gs_[i].position.x + 2 * drift_[i].x,
                             gs_[i].position.y + 2 * drift_[i].y,
                             gs_[i].position.z + 2 * drift_[i].z};
        }
      }
      if (!gs_.empty()) solver_.set_grains(gs_);  // one coupling window
      solver_.advance(window_);
      if (window_ == 1 && g_inspect && solver_.inspect().divergence) std::printf("diverged\n");
      seconds_ += seconds_since(t0);
      cpu_ += cpu_seconds() - c0;
      active_ += (before + active()) * window_ / 2;
      steps_ += window_;
    }
  }

  char which() const { return which_; }
  Result result() const {
    const Grid& g = solver_.grid();
    return {double(active_) / seconds_ / 1e6, double(active_) / steps_ / double(g.cells()),
            double(active_) / cpu_ / 1e6};
  }

 private:
  static Solver make_solver() {
    Grid g;
    g.nx = 160;
    g.ny = 40;
    g.nz = 64;
    const ModelSpec spec = lattice_model(0.55, {0, 0, -1e-4}, true);
    State s(g);
    fill_region(s, box_region({0, 0, 0}, {60, 40, 48}));
    finalize_fluid(s, make_lattice_model(spec), true);
    return Solver(std::move(s), spec);
  }

  char which_;
  int window_;  // steps per coupling window
  Solver solver_;
  std::vector<GrainState> gs_;
  std::vector<Vec3> drift_;
  long long active_ = 0, steps_ = 0;
  double seconds_ = 0, cpu_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  char only = 0;
  int box_arg = 0, dam_arg = 0;
  std::vector<int> thread_counts = {1, 2};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    if (std::strcmp(argv[i], "--case") == 0 && i + 1 < argc) only = argv[++i][0];
    if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc)
      thread_counts = {std::atoi(argv[++i])};
    if (std::strcmp(argv[i], "--box") == 0 && i + 1 < argc) box_arg = std::atoi(argv[++i]);
    if (std::strcmp(argv[i], "--dam-steps") == 0 && i + 1 < argc) dam_arg = std::atoi(argv[++i]);
    if (std::strcmp(argv[i], "--no-inspect") == 0) g_inspect = false;
  }
  const int box_n = box_arg > 0 ? box_arg : (quick ? 64 : 128);
  const int dam_steps = dam_arg > 0 ? dam_arg : (quick ? 5 : 60);
  // About 30 M cell updates (a), whatever the box size.
  const int box_steps = std::max(5, int((quick ? 6e6 : 3e7) / (box_n * box_n * (box_n / 2))));
  std::printf("# lbm_bench: D3Q19 double; AA pattern on one array (in place), (e) also two\n");
  std::printf("# arrays (pull scheme); bytes per cell update: 19 loads + 19 stores of 8 B =\n");
  std::printf("# 304 B (STREAM counting; AA stores into the lines it loaded);\n");
  std::printf("# roofline MLUPS = triad GB/s / 304 B\n");
  std::printf("# \"per CPU s\": cell updates / CPU time of all threads (one core's rate)\n");
  for (int threads : thread_counts) {
    omp_set_num_threads(threads);
    const double bw = triad_gbs();
    const double roof = bw * 1e9 / 304.0 / 1e6;
    std::printf("threads %d: triad %.1f GB/s -> roofline %.0f MLUPS\n", threads, bw, roof);
    // The triad's store reads its line first (write-allocate): it moves 32 B per element, not
    // 24. The AA kernel of (a) stores into lines it has just loaded, so it can exceed the
    // STREAM-counted roofline; this is the bound for it.
    std::printf("  (bytes moved incl. the triad's write-allocate: %.1f GB/s -> %.0f MLUPS)\n",
                bw * 32.0 / 24.0, roof * 32.0 / 24.0);
    if (!only || only == 'a') {
      const Result a = run_box(box_n, box_steps);
      std::printf(
          "  (a) plain BGK box %dx%dx%d      : %7.1f MLUPS (%.0f %% of roofline), %.1f per CPU s\n",
          box_n, box_n, box_n / 2, a.mlups, 100 * a.mlups / roof, a.mlups_cpu);
    }
    // (b)-(d) are interleaved, kChunk steps of each in turn, so that a change in the machine's
    // speed (a shared host) affects them alike and the ratios (c)/(b), (d)/(b) are taken over
    // the same minutes. Each case runs its own dam break from the same start.
    std::vector<std::unique_ptr<DamCase>> cases;
    for (const char which : {'b', 'c', 'd', 'e', 'f'})
      if (!only || only == which || (only == 'e' && which == 'f'))
        cases.push_back(std::make_unique<DamCase>(which));
    constexpr int kChunk = 10;
    for (int done = 0; done < dam_steps; done += kChunk)
      for (auto& dc : cases) dc->run(std::min(kChunk, dam_steps - done));
    double b_mlups = 0, b_cpu = 0, e_mlups = 0, e_cpu = 0;
    for (const auto& dc : cases) {
      const Result r = dc->result();
      const char which = dc->which();
      if (which == 'e') {
        e_mlups = r.mlups;
        e_cpu = r.mlups_cpu;
        std::printf(
            "  (e) (c) in 1-step windows + inspect, in place : %7.1f MLUPS, %.1f per CPU s\n",
            r.mlups, r.mlups_cpu);
        continue;
      }
      if (which == 'f') {
        std::printf("      the same between two arrays             : %7.1f MLUPS, %.1f per CPU s",
                    r.mlups, r.mlups_cpu);
        if (e_mlups > 0)
          std::printf(" (in place %.2fx, per CPU s %.2fx)", e_mlups / r.mlups, e_cpu / r.mlups_cpu);
        std::printf("\n");
        continue;
      }
      if (which == 'b') {
        b_mlups = r.mlups;
        b_cpu = r.mlups_cpu;
        std::printf(
            "  (b) FS Bingham dam break        : %7.1f MLUPS of active cells (%.0f %% active), "
            "%.1f per CPU s\n",
            r.mlups, 100 * r.active_fraction, r.mlups_cpu);
        continue;
      }
      std::printf("  (%c) dam break + 1000 %s: %7.1f MLUPS of active cells", which,
                  which == 'c' ? "grains       " : "moving grains", r.mlups);
      if (b_mlups > 0) std::printf(" (%.0f %% of b)", 100 * r.mlups / b_mlups);
      std::printf(", %.1f per CPU s", r.mlups_cpu);
      if (b_cpu > 0) std::printf(" (%.0f %% of b)", 100 * r.mlups_cpu / b_cpu);
      std::printf("\n");
    }
  }
  return 0;
}
