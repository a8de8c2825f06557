// Prototype comparison (not a test, not run by ctest): the plain-box kernel with two arrays
// (sweep_box: pull, non-temporal stores out of cache) against the AA pattern on one array
// (sweep_box_aa_pair), alternately in the same run, on the box of lbm_bench (a): 128x128x64,
// D3Q19 BGK, tau 0.6, g = (1e-6, 0, 0). First checks that both give the same bits after 4 and
// 10 steps, for 1 and 2 threads. Prints MLUPS per wall second and per CPU second per round.
// Usage: lbm_aa_proto [--rounds R] [--steps S] [--threads N] [--box N]
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "lbm_solver/physics/sweep_box.hpp"
#include "lbm_solver/physics/sweep_box_aa.hpp"

using namespace dfb::lbm;
using Clock = std::chrono::steady_clock;

namespace {

// A smooth, non-uniform initial state: equilibrium of a density and velocity wave.
void init(const Grid& g, std::vector<double>& f) {
  f.assign(kQ * g.stride(), 0.0);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const double a = 2 * M_PI * x / g.nx, b = 2 * M_PI * y / g.ny, c = 2 * M_PI * z / g.nz;
        const double rho = 1.0 + 0.01 * std::sin(a) * std::cos(c);
        const double u[3] = {0.02 * std::sin(b), 0.01 * std::cos(a), 0.01 * std::sin(a + c)};
        double feq[kQ];
        equilibrium(rho, u, feq);
        for (int q = 0; q < kQ; ++q) f[q * g.stride() + g.index(x, y, z)] = feq[q];
      }
}

struct Timing {
  double wall, cpu;
};

Timing run_two(const Grid& g, const LatticeModel& m, std::vector<double>& a, std::vector<double>& b,
               int steps) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  for (int s = 0; s < steps; ++s) {
    sweep_box(g, m, a.data(), b.data());
    a.swap(b);
  }
  return {std::chrono::duration<double>(Clock::now() - t0).count(),
          double(std::clock() - c0) / CLOCKS_PER_SEC};
}

Timing run_aa(const Grid& g, const LatticeModel& m, std::vector<double>& a, int steps) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  for (int s = 0; s < steps; s += 2) sweep_box_aa_pair(g, m, a.data());
  return {std::chrono::duration<double>(Clock::now() - t0).count(),
          double(std::clock() - c0) / CLOCKS_PER_SEC};
}

bool same_bits(const Grid& g, const LatticeModel& m, int steps, int threads) {
  omp_set_num_threads(threads);
  std::vector<double> a, b, c;
  init(g, a);
  b = a;
  c = a;
  run_two(g, m, a, b, steps);
  run_aa(g, m, c, steps);
  return std::memcmp(a.data(), c.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 5, steps = 30, box = 128;
  std::vector<int> thread_counts = {1, 2};
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--rounds") == 0)
      rounds = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--steps") == 0)
      steps = std::atoi(argv[++i]) / 2 * 2;
    else if (std::strcmp(argv[i], "--threads") == 0)
      thread_counts = {std::atoi(argv[++i])};
    else if (std::strcmp(argv[i], "--box") == 0)
      box = std::atoi(argv[++i]);
  }
  Grid g;
  g.nx = g.ny = box;
  g.nz = box / 2;
  g.periodic[0] = g.periodic[1] = g.periodic[2] = true;
  LatticeModel m;
  m.tau0 = 0.6;
  m.g[0] = 1e-6;
  for (int t : {1, 2}) {
    for (int s : {4, 10}) {
      std::printf("bit-identical two arrays vs AA after %d steps, %d thread(s): %s\n", s, t,
                  same_bits(g, m, s, t) ? "yes" : "NO");
    }
  }
  const double work = double(g.cells()) * steps / 1e6;
  for (int threads : thread_counts) {
    omp_set_num_threads(threads);
    std::vector<double> a, b, c;
    init(g, a);
    b = a;
    c = a;
    run_two(g, m, a, b, 2);  // warm up (first touch)
    run_aa(g, m, c, 2);
    std::printf("threads %d, box %dx%dx%d, %d steps per round, MLUPS wall (per CPU s)\n", threads,
                g.nx, g.ny, g.nz, steps);
    double sum_ratio = 0;
    for (int r = 0; r < rounds; ++r) {
      const Timing t2 = run_two(g, m, a, b, steps);
      const Timing ta = run_aa(g, m, c, steps);
      const double ratio = t2.wall / ta.wall;
      sum_ratio += ratio;
      std::printf("  round %d: two arrays %6.1f (%6.1f)   AA %6.1f (%6.1f)   AA/two %.2f\n", r,
                  work / t2.wall, work / t2.cpu, work / ta.wall, work / ta.cpu, ratio);
    }
    std::printf("  mean AA/two (wall) %.2f\n", sum_ratio / rounds);
  }
  return 0;
}
