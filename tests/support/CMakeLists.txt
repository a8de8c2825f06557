# Test solvers: programs that speak the protocol with a known exact behaviour.
add_executable(coupled_mass coupled_mass.cpp)
target_link_libraries(coupled_mass PRIVATE dfb_participant dfb_substitute_options dfb_scene dfb_io
                                           dfb_warnings)
