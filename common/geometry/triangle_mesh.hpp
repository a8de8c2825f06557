// Triangle meshes from files, for walls of any shape (a surveyed gully bed, a dam, a pier):
// OBJ ("v x y z" and "f a b c ...", polygons fan-triangulated) and STL, ASCII or binary. One
// reader for every solver, so the DEM and the LBM see the same surface.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace dfb::scene {
class Node;
}

namespace dfb::geometry {

struct TriangleMesh {
  std::vector<std::array<double, 3>> vertices;          // m
  std::vector<std::array<std::uint32_t, 3>> triangles;  // vertex indices
};

// Reads an .obj or .stl file (by extension, case-insensitive). Throws std::runtime_error naming
// the file (and the line, for text formats) of anything malformed, and for a mesh without
// vertices or (unless points_only) without triangles. STL vertices are merged where their
// coordinates are equal.
TriangleMesh read_triangle_mesh(const std::string& path, bool points_only = false);

// The mesh named by the `file` key of a scene item (walls[] of type mesh), relative to the scene
// file; every error is a SceneError naming the file, line and key.
TriangleMesh read_scene_mesh(const scene::Node& item);

// True when every edge is shared by exactly two triangles (a closed surface, which encloses a
// solid that can be voxelized).
bool is_closed(const TriangleMesh& mesh);

}  // namespace dfb::geometry
