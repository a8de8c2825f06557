add_executable(dem_solver driver/main.cpp)
target_link_libraries(dem_solver PRIVATE dfb_participant dfb_warnings)
