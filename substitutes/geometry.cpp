#include "substitutes/geometry.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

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

data::ContactNodes obj_nodes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(fmt::format("{}: cannot open the OBJ file", path));
  data::ContactNodes n;
  std::vector<double> normal_sum;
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
      n.id.push_back(n.id.size() + 1);
      n.position.insert(n.position.end(), {x, y, z});
    } else if (tag == "f") {
      std::vector<std::size_t> v;
      for (std::string w; words >> w;) {
        long idx = std::stol(w.substr(0, w.find('/')));
        if (idx < 1 || static_cast<std::size_t>(idx) > n.id.size())
          throw SceneError(fmt::format("{}:{}: face refers to vertex {} of {}", path, line_no, idx,
                                       n.id.size()));
        v.push_back(static_cast<std::size_t>(idx - 1));
      }
      normal_sum.resize(n.position.size(), 0.0);
      for (std::size_t k = 1; k + 1 < v.size(); ++k) {
        const double* a = &n.position[3 * v[0]];
        const double* b = &n.position[3 * v[k]];
        const double* c = &n.position[3 * v[k + 1]];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double cr[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                              u[0] * w[1] - u[1] * w[0]};
        for (std::size_t i : {v[0], v[k], v[k + 1]})
          for (int d = 0; d < 3; ++d) normal_sum[3 * i + d] += cr[d];
      }
    }
  }
  if (n.id.empty()) throw SceneError(fmt::format("{}: no vertices ('v x y z' lines)", path));
  normal_sum.resize(n.position.size(), 0.0);
  n.velocity.assign(n.position.size(), 0.0);
  n.normal.resize(n.position.size());
  for (std::size_t i = 0; i < n.id.size(); ++i) {
    const double* s = &normal_sum[3 * i];
    const double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int d = 0; d < 3; ++d) n.normal[3 * i + d] = len > 0 ? s[d] / len : (d == 0 ? -1 : 0);
  }
  return n;
}

}  // namespace dfb::substitutes
