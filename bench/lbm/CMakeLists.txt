# LBM throughput benchmark; run by hand (not part of ctest): build/release/bench/lbm/lbm_bench
add_executable(lbm_bench lbm_bench.cpp)
target_link_libraries(lbm_bench PRIVATE dfb_lbm_physics dfb_warnings OpenMP::OpenMP_CXX)
