# DEM physics library: pure kernels (contact laws, walls, neighbour search, integrators, world).
# No protocol, I/O or clock here; the driver lives beside it.
add_library(dfb_dem_physics STATIC
  physics/params.cpp
  physics/restitution.cpp
  physics/contact.cpp
  physics/walls.cpp
  physics/neighbor.cpp
  physics/integrator.cpp
  physics/world.cpp
  physics/world_forces.cpp
  physics/world_nodes.cpp
  physics/world_walls.cpp
  physics/world_order.cpp
  physics/checkpoint.cpp
  physics/generate.cpp
  physics/timestep.cpp
  physics/stability.cpp
  physics/diagnostics.cpp)
target_include_directories(dfb_dem_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dfb_dem_physics PUBLIC OpenMP::OpenMP_CXX PRIVATE dfb_warnings)
# sqrt without errno (never read here): lets the batched contact law vectorize (pair_batch.hpp);
# square roots stay exact, so no result changes.
target_compile_options(dfb_dem_physics PRIVATE -fno-math-errno)
option(DFB_DEM_NATIVE "Compile the DEM kernels for the build machine's CPU (-march=native)" ON)
if(DFB_DEM_NATIVE AND NOT DFB_SANITIZE)
  target_compile_options(dfb_dem_physics PRIVATE -march=native)
endif()

# The program: protocol participant and standalone runner.
# The DEM's half of the contact-node filter (common/coupling/node_reach.hpp), tested alone.
add_library(dfb_dem_reach STATIC driver/reach_tracker.cpp)
target_link_libraries(dfb_dem_reach PUBLIC dfb_dem_physics dfb_common_base PRIVATE dfb_warnings)

add_executable(dem_solver driver/main.cpp driver/dem_adapter.cpp driver/dem_scene.cpp)
target_link_libraries(dem_solver PRIVATE dfb_dem_reach dfb_dem_physics dfb_participant dfb_scene dfb_io dfb_geometry
                                         dfb_warnings)
