add_executable(shell_solver driver/main.cpp)
target_link_libraries(shell_solver PRIVATE dfb_participant dfb_warnings)
