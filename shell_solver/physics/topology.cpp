#include "shell_solver/physics/topology.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dfb::shell {

std::uint64_t Topology::key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

Topology::Topology(const Mesh& mesh, double corner_angle_deg) : mesh_(&mesh) {
  mesh.validate();
  const int n = mesh.num_nodes();
  node_tris_.assign(n, {});
  node_nbrs_.assign(n, {});
  boundary_.assign(n, 0);
  corner_.assign(n, 0);
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const Tri& tr = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tr[k], b = tr[(k + 1) % 3];
      node_tris_[a].push_back(t);
      auto& e = edge_tris_[key(a, b)];
      e.push_back(t);
      if (e.size() > 2) {
        throw std::invalid_argument("topology: edge (" + std::to_string(a) + "," +
                                    std::to_string(b) + ") is shared by more than 2 triangles");
      }
    }
  }
  for (const auto& [k, tris] : edge_tris_) {
    const int a = static_cast<int>(k & 0xffffffffu), b = static_cast<int>(k >> 32);
    node_nbrs_[a].push_back(b);
    node_nbrs_[b].push_back(a);
    if (tris.size() == 1) boundary_[a] = boundary_[b] = 1;
    if (tris.size() == 2) {
      // consistent orientation: the two triangles traverse the edge in opposite directions
      auto dir = [&](int t) {
        const Tri& tr = mesh.triangles[t];
        for (int q = 0; q < 3; ++q) {
          if (tr[q] == a && tr[(q + 1) % 3] == b) return 1;
        }
        return -1;
      };
      if (dir(tris[0]) == dir(tris[1])) {
        throw std::invalid_argument("topology: triangles " + std::to_string(tris[0]) + " and " +
                                    std::to_string(tris[1]) + " have opposite orientation");
      }
    }
  }
  for (auto& v : node_nbrs_) std::sort(v.begin(), v.end());
  const double cos_lim = std::cos(corner_angle_deg * std::numbers::pi / 180.0);
  for (int i = 0; i < n; ++i) {
    if (!boundary_[i]) continue;
    std::vector<int> bn;
    for (int j : node_nbrs_[i]) {
      if (edge_triangle_count(i, j) == 1) bn.push_back(j);
    }
    if (node_tris_[i].size() == 1 || bn.size() != 2) {
      corner_[i] = 1;
      continue;
    }
    const Vec3 &p = mesh.nodes[i], &a = mesh.nodes[bn[0]], &b = mesh.nodes[bn[1]];
    double d1[3], d2[3], n1 = 0, n2 = 0, c = 0;
    for (int k = 0; k < 3; ++k) {
      d1[k] = p[k] - a[k];
      d2[k] = b[k] - p[k];
      n1 += d1[k] * d1[k];
      n2 += d2[k] * d2[k];
      c += d1[k] * d2[k];
    }
    if (c / std::sqrt(n1 * n2) < cos_lim) corner_[i] = 1;
  }
}

int Topology::edge_triangle_count(int a, int b) const {
  auto it = edge_tris_.find(key(a, b));
  return it == edge_tris_.end() ? 0 : static_cast<int>(it->second.size());
}

int Topology::opposite(int a, int b, int not_this) const {
  auto it = edge_tris_.find(key(a, b));
  if (it == edge_tris_.end()) return -1;
  for (int t : it->second) {
    for (int v : mesh_->triangles[t]) {
      if (v != a && v != b && v != not_this) return v;
    }
  }
  return -1;
}

bool Topology::is_regular(int tri) const {
  for (int v : mesh_->triangles[tri]) {
    if (boundary_[v] || node_tris_[v].size() != 6) return false;
  }
  return true;
}

}  // namespace dfb::shell
