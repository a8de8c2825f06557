# The conformance kit: `conformance PROGRAM --role ROLE --scene SCENE` for any solver; every
# shipped solver and substitute is checked here.
add_executable(conformance conformance.cpp)
target_include_directories(conformance PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(conformance PRIVATE dfb_orchestrator dfb_protocol dfb_proto CLI11::CLI11
                                          dfb_warnings)

set(scenes ${CMAKE_CURRENT_SOURCE_DIR})
set(integration ${PROJECT_SOURCE_DIR}/tests/integration/scenes)
set(bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
add_test(NAME conformance.coupled_mass
         COMMAND conformance ${bin}/coupled_mass --role dem --scene ${scenes}/coupled_mass.yaml)
add_test(NAME conformance.rigid_barrier
         COMMAND conformance ${bin}/rigid_barrier --role shell
                 --scene ${PROJECT_SOURCE_DIR}/scenes/demo.yaml)
add_test(NAME conformance.prescribed_grains
         COMMAND conformance ${bin}/prescribed_grains --role dem
                 --scene ${scenes}/prescribed_grains.yaml)
add_test(NAME conformance.dem_solver
         COMMAND conformance ${bin}/dem_solver --role dem
                 --scene ${PROJECT_SOURCE_DIR}/scenes/demo.yaml --windows 20)
add_test(NAME conformance.shell_solver
         COMMAND conformance ${bin}/shell_solver --role shell
                 --scene ${PROJECT_SOURCE_DIR}/scenes/demo.yaml --windows 20)
add_test(NAME conformance.lbm_solver
         COMMAND conformance ${bin}/lbm_solver --role lbm
                 --scene ${PROJECT_SOURCE_DIR}/scenes/dam_break.yaml --windows 20)
set_tests_properties(conformance.coupled_mass conformance.rigid_barrier
                     conformance.prescribed_grains conformance.lbm_solver conformance.dem_solver
                     conformance.shell_solver PROPERTIES LABELS conformance TIMEOUT 120)
