#pragma once
// Connectivity of a triangle control mesh: incident triangles, one-ring neighbours, edge
// adjacency, boundary and corner classification. Built once from a Mesh; immutable after.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "shell_solver/physics/mesh.hpp"

namespace dfb::shell {

class Topology {
 public:
  /// Throws std::invalid_argument on a non-manifold edge (more than two triangles) or
  /// inconsistent orientation. corner_angle_deg: a boundary node is a corner (interpolated by
  /// the subdivision rules) if its boundary edges turn by more than this angle, or if it has a
  /// single incident triangle.
  explicit Topology(const Mesh& mesh, double corner_angle_deg = 30.0);

  int num_nodes() const { return static_cast<int>(node_tris_.size()); }
  const std::vector<int>& node_triangles(int n) const { return node_tris_[n]; }
  const std::vector<int>& node_neighbours(int n) const { return node_nbrs_[n]; }
  int valence(int n) const { return static_cast<int>(node_nbrs_[n].size()); }
  bool is_boundary_node(int n) const { return boundary_[n] != 0; }
  bool is_corner_node(int n) const { return corner_[n] != 0; }
  /// Number of triangles on edge (a,b): 0 (no edge), 1 (boundary) or 2.
  int edge_triangle_count(int a, int b) const;
  /// Third node of the triangle on edge (a,b) that does not contain `not_this`, or -1.
  int opposite(int a, int b, int not_this) const;
  /// True if the triangle's three nodes are interior with valence 6 (regular box-spline patch).
  bool is_regular(int tri) const;
  const Mesh& mesh() const { return *mesh_; }

 private:
  static std::uint64_t key(int a, int b);
  const Mesh* mesh_;
  std::vector<std::vector<int>> node_tris_, node_nbrs_;
  std::vector<char> boundary_, corner_;
  std::unordered_map<std::uint64_t, std::vector<int>> edge_tris_;  // key(min,max) -> triangles
};

}  // namespace dfb::shell
