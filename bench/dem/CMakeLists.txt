# DEM throughput on settled dense packings (not part of ctest). Run:
#   build/release/bench/dem/dem_bench --benchmark_counters_tabular=true
add_executable(dem_bench bench_packing.cpp)
target_link_libraries(dem_bench PRIVATE dfb_dem_physics benchmark::benchmark dfb_warnings)
