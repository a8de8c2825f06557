#include "common/geometry/triangle_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/error/error.hpp"
#include "common/scene/scene.hpp"

namespace dfb::geometry {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what);
}

TriangleMesh read_obj(std::istream& in, const std::string& path) {
  TriangleMesh m;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      std::array<double, 3> p{};
      if (!(words >> p[0] >> p[1] >> p[2]) || !std::isfinite(p[0] + p[1] + p[2]))
        fail(fmt::format("{}:{}: a vertex needs three finite numbers: '{}'", path, line_no, line));
      m.vertices.push_back(p);
    } else if (tag == "f") {
      std::vector<std::uint32_t> v;
      for (std::string w; words >> w;) {
        long idx = 0;
        try {
          idx = std::stol(w.substr(0, w.find('/')));
        } catch (const std::exception&) {
          fail(fmt::format("{}:{}: '{}' is not a vertex index", path, line_no, w));
        }
        if (idx < 0) idx += static_cast<long>(m.vertices.size()) + 1;  // OBJ relative index
        if (idx < 1 || static_cast<std::size_t>(idx) > m.vertices.size())
          fail(fmt::format("{}:{}: face refers to vertex {} of {}", path, line_no, idx,
                           m.vertices.size()));
        v.push_back(static_cast<std::uint32_t>(idx - 1));
      }
      if (v.size() < 3) fail(fmt::format("{}:{}: a face needs three vertices", path, line_no));
      for (std::size_t k = 1; k + 1 < v.size(); ++k) m.triangles.push_back({v[0], v[k], v[k + 1]});
    }
  }
  return m;
}

// Vertices of STL facets, merged by exact coordinates.
struct Merger {
  TriangleMesh mesh;
  std::map<std::array<double, 3>, std::uint32_t> index;
  std::uint32_t add(const std::array<double, 3>& p) {
    auto [it, fresh] = index.try_emplace(p, static_cast<std::uint32_t>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(p);
    return it->second;
  }
};

TriangleMesh read_stl_ascii(std::istream& in, const std::string& path) {
  Merger mg;
  int line_no = 0;
  std::vector<std::uint32_t> facet;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "vertex") {
      std::array<double, 3> p{};
      if (!(words >> p[0] >> p[1] >> p[2]) || !std::isfinite(p[0] + p[1] + p[2]))
        fail(fmt::format("{}:{}: a vertex needs three finite numbers: '{}'", path, line_no, line));
      facet.push_back(mg.add(p));
    } else if (tag == "endfacet") {
      if (facet.size() != 3)
        fail(fmt::format("{}:{}: a facet needs three vertices, has {}", path, line_no,
                         facet.size()));
      mg.mesh.triangles.push_back({facet[0], facet[1], facet[2]});
      facet.clear();
    }
  }
  return std::move(mg.mesh);
}

TriangleMesh read_stl_binary(const std::string& bytes, const std::string& path) {
  std::uint32_t count = 0;
  if (bytes.size() < 84) fail(path + ": too short for a binary STL (84-byte header)");
  std::memcpy(&count, bytes.data() + 80, 4);
  if (bytes.size() < 84 + 50ull * count)
    fail(fmt::format("{}: binary STL says {} triangles but has bytes for {}", path, count,
                     (bytes.size() - 84) / 50));
  Merger mg;
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* rec = bytes.data() + 84 + 50ull * t + 12;  // skip the normal
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 * k, 12);
      const std::array<double, 3> p{xyz[0], xyz[1], xyz[2]};
      if (!std::isfinite(p[0] + p[1] + p[2]))
        fail(fmt::format("{}: triangle {} has a non-finite vertex", path, t));
      tri[k] = mg.add(p);
    }
    mg.mesh.triangles.push_back(tri);
  }
  return std::move(mg.mesh);
}

}  // namespace

TriangleMesh read_triangle_mesh(const std::string& path, bool points_only) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path + ": cannot open the mesh file");
  TriangleMesh m;
  if (ext == ".obj") {
    m = read_obj(in, path);
  } else if (ext == ".stl") {
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // "solid" starts ASCII files, but some binary exporters write it into the header too: a
    // binary file is recognised by its size matching its triangle count.
    std::uint32_t count = 0;
    if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
    const bool binary = bytes.size() >= 84 && bytes.size() == 84 + 50ull * count;
    if (binary) {
      m = read_stl_binary(bytes, path);
    } else {
      std::istringstream text(bytes);
      m = read_stl_ascii(text, path);
      // No facet as text: a binary file of the wrong size (cut short); say so.
      if (m.triangles.empty() && bytes.size() >= 84) m = read_stl_binary(bytes, path);
    }
  } else {
    fail(path + ": unknown mesh format (allowed: .obj, .stl)");
  }
  if (m.vertices.empty()) fail(path + ": the mesh has no vertices");
  if (m.triangles.empty() && !points_only) fail(path + ": the mesh has no triangles");
  return m;
}

TriangleMesh read_scene_mesh(const scene::Node& item) {
  if (item.string("file").empty())
    throw SceneError(item.where("file") + ": a mesh file (OBJ or STL) is needed here");
  try {
    return read_triangle_mesh(item.file_path("file"));
  } catch (const std::runtime_error& e) {
    throw SceneError(item.where("file") + ": " + e.what());
  }
}

bool is_closed(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  return std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
}

}  // namespace dfb::geometry
