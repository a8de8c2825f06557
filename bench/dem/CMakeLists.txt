# DEM throughput on settled dense packings (not part of ctest). Run:
#   build/release/bin/dem_bench --benchmark_counters_tabular=true
# (bench_mesh.cpp: grain-mesh contact queries, --benchmark_filter=MeshContacts)
add_executable(dem_bench bench_packing.cpp bench_mesh.cpp)
target_link_libraries(dem_bench PRIVATE dfb_dem_physics benchmark::benchmark dfb_warnings)
