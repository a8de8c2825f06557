add_library(dfb_substitute_options STATIC options.cpp)
target_include_directories(dfb_substitute_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dfb_substitute_options PUBLIC dfb_common_base
                      PRIVATE dfb_scene yaml-cpp dfb_warnings)

add_library(dfb_substitute_geometry STATIC geometry.cpp)
target_include_directories(dfb_substitute_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dfb_substitute_geometry PUBLIC dfb_common_base PRIVATE dfb_geometry dfb_warnings)

# Substitutes: real executables speaking the protocol, to stand in for a solver.
add_executable(rigid_barrier rigid_barrier.cpp)
target_link_libraries(rigid_barrier PRIVATE dfb_participant dfb_substitute_options
                                            dfb_substitute_geometry dfb_shell_physics dfb_scene
                                            dfb_io dfb_warnings)

add_executable(prescribed_grains prescribed_grains.cpp)
target_link_libraries(prescribed_grains PRIVATE dfb_participant dfb_substitute_options dfb_scene
                                                dfb_io dfb_warnings)

add_executable(replay_solver replay_solver.cpp)
target_link_libraries(replay_solver PRIVATE dfb_participant dfb_substitute_options dfb_scene
                                            dfb_io dfb_protocol dfb_warnings)
