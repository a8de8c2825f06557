// Grain-mesh contact queries against a terrain mesh of 2·10³, 2·10⁴ and 2·10⁵ triangles, with
// and without the mesh's grid index (walls.hpp: World::add_wall always builds it; the brute
// force search is the reference it must match). Figure of merit: queries per second, i.e.
// grain-wall tests per second for a grain resting on the mesh. Run:
//   build/release/bin/dem_bench --benchmark_filter=MeshContacts --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "dem_solver/physics/walls.hpp"
#include "tests/dem/terrain_mesh.hpp"

namespace dfb::dem {
namespace {

void BM_MeshContacts(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  TriMesh mesh = test::terrain(n, 7);
  if (state.range(1) != 0) index_mesh(mesh);
  // Grains of half a quad's size on the surface (the terrain's height without the vertices'
  // jitter: within a fraction of r of the faces, so most queries touch).
  const double r = 0.5 / n;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> centres(256);
  for (Vec3& c : centres) {
    const double x = u(rng), y = u(rng);
    c = {x, y, test::terrain_height(x, y) + 0.5 * r};
  }
  const Wall wall{mesh};  // once: a TriMesh passed as a Wall would be copied per call
  std::size_t contacts = 0, queries = 0;
  for (auto _ : state) {
    for (const Vec3& c : centres) {
      WallContacts out;
      wall_contacts(wall, c, r, out);
      contacts += static_cast<std::size_t>(out.size);
      benchmark::DoNotOptimize(out);
    }
    queries += centres.size();
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
  state.counters["queries_per_s"] =
      benchmark::Counter(static_cast<double>(queries), benchmark::Counter::kIsRate);
  state.counters["contacts_per_query"] =
      static_cast<double>(contacts) / static_cast<double>(queries);
  state.counters["cells"] = static_cast<double>(index_size(mesh).cells);
}
BENCHMARK(BM_MeshContacts)
    ->ArgsProduct({{32, 100, 316}, {0, 1}})
    ->ArgNames({"quads", "indexed"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dfb::dem
