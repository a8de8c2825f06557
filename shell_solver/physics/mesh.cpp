#include "shell_solver/physics/mesh.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dfb::shell {

void Mesh::validate() const {
  const int n = num_nodes();
  for (int t = 0; t < num_triangles(); ++t) {
    const Tri& tr = triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tr[k] < 0 || tr[k] >= n) {
        throw std::invalid_argument("mesh: triangle " + std::to_string(t) + " has node index " +
                                    std::to_string(tr[k]) + " outside [0," + std::to_string(n) +
                                    ")");
      }
    }
    if (tr[0] == tr[1] || tr[1] == tr[2] || tr[0] == tr[2]) {
      throw std::invalid_argument("mesh: triangle " + std::to_string(t) + " repeats a node");
    }
    const Vec3 &a = nodes[tr[0]], &b = nodes[tr[1]], &c = nodes[tr[2]];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
                 cz = e1[0] * e2[1] - e1[1] * e2[0];
    if (!(std::sqrt(cx * cx + cy * cy + cz * cz) > 0.0)) {
      throw std::invalid_argument("mesh: triangle " + std::to_string(t) + " has zero area");
    }
  }
}

namespace {
int obj_index(const std::string& tok, int nverts, int line) {
  const std::string head = tok.substr(0, tok.find('/'));
  int i = 0;
  try {
    i = std::stoi(head);
  } catch (const std::exception&) {
    throw std::runtime_error("obj line " + std::to_string(line) + ": bad face index '" + tok + "'");
  }
  if (i < 0) i = nverts + i + 1;
  if (i < 1 || i > nverts) {
    throw std::runtime_error("obj line " + std::to_string(line) + ": face index " + head +
                             " outside [1," + std::to_string(nverts) + "]");
  }
  return i - 1;
}
}  // namespace

Mesh read_obj(std::istream& in) {
  Mesh m;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ss(line);
    std::string kw;
    if (!(ss >> kw) || kw[0] == '#') continue;
    if (kw == "v") {
      Vec3 p{};
      if (!(ss >> p[0] >> p[1] >> p[2])) {
        throw std::runtime_error("obj line " + std::to_string(lineno) + ": vertex needs x y z");
      }
      m.nodes.push_back(p);
    } else if (kw == "f") {
      std::vector<int> f;
      std::string tok;
      while (ss >> tok) f.push_back(obj_index(tok, m.num_nodes(), lineno));
      if (f.size() < 3) {
        throw std::runtime_error("obj line " + std::to_string(lineno) + ": face needs 3 nodes");
      }
      for (std::size_t k = 1; k + 1 < f.size(); ++k) m.triangles.push_back({f[0], f[k], f[k + 1]});
    }
  }
  m.validate();
  return m;
}

Mesh read_obj_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("obj: cannot open '" + path + "'");
  return read_obj(in);
}

}  // namespace dfb::shell
