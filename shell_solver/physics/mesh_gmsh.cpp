// Gmsh .msh import (ASCII, format 2.2 and 4.1): nodes and 3-node triangles (type 2); other
// element types are skipped. Node tags are mapped to consecutive indices in file order.
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "shell_solver/physics/mesh.hpp"

namespace dfb::shell {

namespace {
[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("gmsh: " + what);
}

void expect_section_end(std::istream& in, const std::string& name) {
  std::string tok;
  in >> tok;
  if (tok != "$End" + name) fail("expected $End" + name + ", found '" + tok + "'");
}
}  // namespace

Mesh read_gmsh(std::istream& in) {
  Mesh m;
  std::unordered_map<long, int> index_of;
  std::vector<std::array<long, 3>> tris;
  double version = 0;
  std::string tok;
  while (in >> tok) {
    if (tok == "$MeshFormat") {
      int file_type = 0, dsize = 0;
      in >> version >> file_type >> dsize;
      if (file_type != 0) fail("binary .msh files are not supported (save as ASCII)");
      if (version < 2 || version >= 5)
        fail("unsupported format version " + std::to_string(version));
      expect_section_end(in, "MeshFormat");
    } else if (tok == "$Nodes") {
      if (version >= 4) {
        long blocks = 0, n = 0, lo = 0, hi = 0;
        in >> blocks >> n >> lo >> hi;
        for (long b = 0; b < blocks; ++b) {
          int dim = 0, tag = 0, param = 0;
          long count = 0;
          in >> dim >> tag >> param >> count;
          if (param) fail("parametric node coordinates are not supported");
          std::vector<long> tags(count);
          for (long& t : tags) in >> t;
          for (long t : tags) {
            Vec3 p{};
            in >> p[0] >> p[1] >> p[2];
            index_of[t] = m.num_nodes();
            m.nodes.push_back(p);
          }
        }
      } else {
        long n = 0;
        in >> n;
        for (long i = 0; i < n; ++i) {
          long t = 0;
          Vec3 p{};
          in >> t >> p[0] >> p[1] >> p[2];
          index_of[t] = m.num_nodes();
          m.nodes.push_back(p);
        }
      }
      if (!in) fail("truncated $Nodes section");
      expect_section_end(in, "Nodes");
    } else if (tok == "$Elements") {
      if (version >= 4) {
        long blocks = 0, n = 0, lo = 0, hi = 0;
        in >> blocks >> n >> lo >> hi;
        for (long b = 0; b < blocks; ++b) {
          int dim = 0, tag = 0, type = 0;
          long count = 0;
          in >> dim >> tag >> type >> count;
          std::string line;
          std::getline(in, line);
          for (long e = 0; e < count; ++e) {
            std::getline(in, line);
            if (type != 2) continue;
            std::istringstream ls(line);
            long id = 0;
            std::array<long, 3> t{};
            ls >> id >> t[0] >> t[1] >> t[2];
            tris.push_back(t);
          }
        }
      } else {
        long n = 0;
        in >> n;
        std::string line;
        std::getline(in, line);
        for (long e = 0; e < n; ++e) {
          std::getline(in, line);
          std::istringstream ls(line);
          long id = 0;
          int type = 0, ntags = 0;
          ls >> id >> type >> ntags;
          for (int k = 0; k < ntags; ++k) {
            long dummy = 0;
            ls >> dummy;
          }
          if (type != 2) continue;
          std::array<long, 3> t{};
          ls >> t[0] >> t[1] >> t[2];
          tris.push_back(t);
        }
      }
      if (!in) fail("truncated $Elements section");
      expect_section_end(in, "Elements");
    }
  }
  if (version == 0) fail("no $MeshFormat section");
  for (const auto& t : tris) {
    Tri tr{};
    for (int k = 0; k < 3; ++k) {
      auto it = index_of.find(t[k]);
      if (it == index_of.end()) fail("triangle refers to unknown node tag " + std::to_string(t[k]));
      tr[k] = it->second;
    }
    m.triangles.push_back(tr);
  }
  if (m.triangles.empty()) fail("no 3-node triangles (element type 2) found");
  // drop nodes used by no triangle (points, line nodes), keeping file order
  std::vector<int> remap(m.nodes.size(), -1);
  for (const Tri& t : m.triangles) {
    for (int v : t) remap[v] = 0;
  }
  Mesh out;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (remap[i] == 0) {
      remap[i] = out.num_nodes();
      out.nodes.push_back(m.nodes[i]);
    }
  }
  for (const Tri& t : m.triangles) out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  out.validate();
  return out;
}

Mesh read_gmsh_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("gmsh: cannot open '" + path + "'");
  return read_gmsh(in);
}

}  // namespace dfb::shell
