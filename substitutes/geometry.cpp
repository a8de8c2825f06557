#include "substitutes/geometry.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/error/error.hpp"

namespace dfb::substitutes {

data::ContactNodes half_disc(const std::array<double, 3>& c, double radius, double spacing) {
  data::ContactNodes n;
  const double dz = spacing * std::sqrt(3.0) / 2;
  std::uint64_t id = 1;
  for (int row = 0; row * dz <= radius * (1 + 1e-12); ++row) {
    const double z = -row * dz;
    const double half_width = std::sqrt(std::max(0.0, radius * radius - z * z));
    const double shift = (row % 2) ? spacing / 2 : 0;
    const int k_max = static_cast<int>(std::floor((half_width + shift) / spacing + 1e-9));
    for (int k = -k_max; k <= k_max; ++k) {
      const double y = k * spacing - shift;
      if (std::abs(y) > half_width * (1 + 1e-12)) continue;
      n.id.push_back(id++);
      n.position.insert(n.position.end(), {c[0], c[1] + y, c[2] + z});
      n.velocity.insert(n.velocity.end(), {0, 0, 0});
      n.normal.insert(n.normal.end(), {-1, 0, 0});
    }
  }
  return n;
}

data::ContactNodes mesh_nodes(const std::vector<double>& xyz,
                              const std::vector<std::array<std::size_t, 3>>& triangles) {
  data::ContactNodes n;
  const std::size_t count = xyz.size() / 3;
  n.resize(count);
  n.position = xyz;
  for (std::size_t i = 0; i < count; ++i) n.id[i] = i + 1;
  std::vector<double> sum(xyz.size(), 0.0);
  for (const auto& t : triangles) {
    const double* a = &xyz[3 * t[0]];
    const double* b = &xyz[3 * t[1]];
    const double* c = &xyz[3 * t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double cr[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                          u[0] * w[1] - u[1] * w[0]};
    for (std::size_t i : t)
      for (int d = 0; d < 3; ++d) sum[3 * i + d] += cr[d];  // area-weighted (|cr| = 2 area)
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double* v = &sum[3 * i];
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int d = 0; d < 3; ++d) n.normal[3 * i + d] = len > 0 ? v[d] / len : (d == 0 ? -1 : 0);
    for (int d = 0; d < 3; ++d) n.velocity[3 * i + d] = 0.0;
  }
  return n;
}

data::ContactNodes obj_nodes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(fmt::format("{}: cannot open the OBJ file", path));
  std::vector<double> xyz;
  std::vector<std::array<std::size_t, 3>> triangles;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      double x, y, z;
      if (!(words >> x >> y >> z))
        throw SceneError(
            fmt::format("{}:{}: a vertex needs three numbers: '{}'", path, line_no, line));
      xyz.insert(xyz.end(), {x, y, z});
    } else if (tag == "f") {
      std::vector<std::size_t> v;
      for (std::string w; words >> w;) {
        long idx = std::stol(w.substr(0, w.find('/')));
        if (idx < 1 || static_cast<std::size_t>(idx) > xyz.size() / 3)
          throw SceneError(fmt::format("{}:{}: face refers to vertex {} of {}", path, line_no, idx,
                                       xyz.size() / 3));
        v.push_back(static_cast<std::size_t>(idx - 1));
      }
      for (std::size_t k = 1; k + 1 < v.size(); ++k) triangles.push_back({v[0], v[k], v[k + 1]});
    }
  }
  if (xyz.empty()) throw SceneError(fmt::format("{}: no vertices ('v x y z' lines)", path));
  return mesh_nodes(xyz, triangles);
}

}  // namespace dfb::substitutes
