add_executable(lbm_solver driver/main.cpp)
target_link_libraries(lbm_solver PRIVATE dfb_participant dfb_warnings)
