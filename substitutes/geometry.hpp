// Contact-point sets of a barrier for the substitutes: the generated half disc of the paper's
// reference barrier, or the vertices of an OBJ triangle mesh, with per-node unit normals.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/data/bulk.hpp"

namespace dfb::substitutes {

// Nodes of a half disc of `radius` in the plane x = center.x, below z = center.z, on a regular
// triangular lattice of `spacing` (rows every spacing * sqrt(3)/2, alternate rows shifted by
// spacing/2). Normals point upstream (-x). Ids are 1, 2, 3, ... in row order.
data::ContactNodes half_disc(const std::array<double, 3>& center, double radius, double spacing);

// Vertices of an OBJ (or STL) file, read by common/geometry (ids = 1-based vertex index), with
// area-weighted vertex normals from its faces; faces are optional (a single contact point).
// Throws SceneError naming the file and line of a malformed line.
data::ContactNodes obj_nodes(const std::string& path);

// Nodes of a triangle mesh (3 coordinates per node), ids 1, 2, 3, ..., with area-weighted unit
// vertex normals (-x for a node no triangle touches).
data::ContactNodes mesh_nodes(const std::vector<double>& xyz,
                              const std::vector<std::array<std::size_t, 3>>& triangles);

}  // namespace dfb::substitutes
