# Benchmarks of the thin-shell library (not in ctest): element evaluations per second, explicit
# step, implicit step split into assembly / factorisation / solve.
add_executable(bench_shell bench_shell.cpp)
target_link_libraries(bench_shell PRIVATE dfb_shell_physics benchmark::benchmark dfb_warnings)
