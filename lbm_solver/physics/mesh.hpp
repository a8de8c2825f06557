#pragma once
// Voxelization of a closed triangle mesh (e.g. read from STL/OBJ by a driver; no file I/O here).
// A cell is inside when its centre is: a ray along +x from the centre crosses the surface an odd
// number of times. Rays are cast once per (y, z) row, so the cost is rows x triangles.
// The ray origin is offset by ~1e-7 dx (fixed irrational fractions) so that rays through mesh
// edges or vertices, common when vertices sit on cell faces, are not counted twice.

#include <cstdint>
#include <span>
#include <vector>

#include "lbm_solver/physics/lattice.hpp"
#include "lbm_solver/physics/state.hpp"

namespace dfb::lbm {

struct Triangle {
  Vec3 a, b, c;  // [m]
};

// Per cell 1 if its centre lies inside the closed mesh, else 0.
std::vector<std::uint8_t> voxelize_mesh(const Grid& grid, std::span<const Triangle> mesh);

// Flags the cells inside the mesh as walls (moving if wall_velocity_lattice is non-zero).
void mark_mesh_walls(State& s, std::span<const Triangle> mesh, Vec3 wall_velocity_lattice = {});

}  // namespace dfb::lbm
