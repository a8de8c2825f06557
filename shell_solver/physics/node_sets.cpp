#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "shell_solver/physics/mesh.hpp"

namespace dfb::shell {

namespace {
double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 unit(const Vec3& a, const char* what) {
  const double n = std::sqrt(dot(a, a));
  if (!(n > 0)) throw std::invalid_argument(std::string(what) + ": zero direction vector");
  return {a[0] / n, a[1] / n, a[2] / n};
}
}  // namespace

std::vector<int> nodes_in_box(const Mesh& m, const Vec3& lo, const Vec3& hi) {
  std::vector<int> out;
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vec3& p = m.nodes[i];
    bool in = true;
    for (int k = 0; k < 3; ++k) in = in && p[k] >= lo[k] && p[k] <= hi[k];
    if (in) out.push_back(i);
  }
  return out;
}

std::vector<int> nodes_on_plane(const Mesh& m, const Vec3& point, const Vec3& normal, double tol) {
  const Vec3 n = unit(normal, "nodes_on_plane");
  std::vector<int> out;
  for (int i = 0; i < m.num_nodes(); ++i) {
    if (std::abs(dot(sub(m.nodes[i], point), n)) <= tol) out.push_back(i);
  }
  return out;
}

std::vector<int> nodes_on_arc(const Mesh& m, const Vec3& center, const Vec3& axis, double radius,
                              double tol) {
  const Vec3 a = unit(axis, "nodes_on_arc");
  std::vector<int> out;
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vec3 d = sub(m.nodes[i], center);
    const double along = dot(d, a);
    const Vec3 radial = {d[0] - along * a[0], d[1] - along * a[1], d[2] - along * a[2]};
    if (std::abs(along) <= tol && std::abs(std::sqrt(dot(radial, radial)) - radius) <= tol) {
      out.push_back(i);
    }
  }
  return out;
}

std::vector<int> nodes_by_index(const Mesh& m, std::vector<int> ids) {
  for (int i : ids) {
    if (i < 0 || i >= m.num_nodes()) {
      throw std::invalid_argument("nodes_by_index: node " + std::to_string(i) + " outside [0," +
                                  std::to_string(m.num_nodes()) + ")");
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::vector<int> triangles_with_all_nodes_in(const Mesh& m, const std::vector<int>& nodes) {
  std::vector<char> in(m.nodes.size(), 0);
  for (int i : nodes) in.at(i) = 1;
  std::vector<int> out;
  for (int t = 0; t < m.num_triangles(); ++t) {
    const Tri& tr = m.triangles[t];
    if (in[tr[0]] && in[tr[1]] && in[tr[2]]) out.push_back(t);
  }
  return out;
}

}  // namespace dfb::shell
