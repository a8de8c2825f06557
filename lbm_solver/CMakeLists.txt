# Lattice-Boltzmann physics library: pure kernels, no I/O (see docs/lbm.md).
option(DFB_LBM_NATIVE "Compile the LBM kernels for the build machine's CPU (-march=native)" ON)

add_library(
  dfb_lbm_physics STATIC
  physics/diagnostics.cpp
  physics/free_surface.cpp
  physics/geometry.cpp
  physics/grains.cpp
  physics/mesh.cpp
  physics/model.cpp
  physics/reference.cpp
  physics/solver.cpp
  physics/state.cpp
  physics/sweep_box.cpp
  physics/sweep_box_aa.cpp
  physics/sweep_general.cpp
  physics/collide_cell.cpp
  physics/units.cpp
  physics/validate.cpp)
target_include_directories(dfb_lbm_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dfb_lbm_physics PUBLIC OpenMP::OpenMP_CXX PRIVATE dfb_warnings)
if(DFB_SANITIZE)
  target_compile_definitions(dfb_lbm_physics PRIVATE DFB_LBM_NO_FORCE_INLINE)
endif()
if(DFB_LBM_NATIVE AND NOT DFB_SANITIZE)
  target_compile_options(dfb_lbm_physics PRIVATE -march=native)
endif()

# The driver (scene -> model, the participant adapter, field output) and the program: protocol
# participant and standalone runner.
add_library(dfb_lbm_driver STATIC driver/lbm_adapter.cpp driver/lbm_scene.cpp driver/lbm_fields.cpp)
target_link_libraries(dfb_lbm_driver PUBLIC dfb_lbm_physics dfb_participant dfb_scene dfb_io dfb_geometry
                                     PRIVATE dfb_warnings)
add_executable(lbm_solver driver/main.cpp)
target_link_libraries(lbm_solver PRIVATE dfb_lbm_driver dfb_warnings)
