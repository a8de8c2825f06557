# LBM throughput benchmark; run by hand (not part of ctest): build/release/bench/lbm/lbm_bench
add_executable(lbm_bench lbm_bench.cpp)
target_link_libraries(lbm_bench PRIVATE dfb_lbm_physics dfb_warnings OpenMP::OpenMP_CXX)
# Prototype: the two-array box kernel against the AA pattern, alternately in one run
# (docs/lbm-performance.md, "AA pattern").
add_executable(lbm_aa_proto lbm_aa_proto.cpp)
target_link_libraries(lbm_aa_proto PRIVATE dfb_lbm_physics dfb_warnings OpenMP::OpenMP_CXX)
