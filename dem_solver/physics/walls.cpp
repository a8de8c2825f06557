#include "dem_solver/physics/walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace dfb::dem {

// Uniform grid over the mesh's bounding box; cell c lists, in increasing order, the triangles
// whose bounding box overlaps it (CSR: tris[start[c] .. start[c + 1])).
struct TriMeshIndex {
  Vec3 lo, hi;  // bounding box of all triangles
  double inv_h = 0.0;
  int n[3] = {1, 1, 1};
  std::vector<std::uint32_t> start, tris;
  std::size_t triangles = 0;  // the count it was built for
};

namespace {

Vec3 unit(const Vec3& v) {
  return v * (1.0 / norm(v));
}

void plane_contact(const Plane& w, const Vec3& c, double r, WallContacts& out) {
  const Vec3 n = unit(w.normal);
  const double s = dot(c - w.point, n);
  if (s < r) out.push(n, r - s);
}

void box_contacts(const Box& b, const Vec3& c, double r, WallContacts& out) {
  if (b.inside) {
    const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int k = 0; k < 3; ++k) {
      const double lo = c[k] - b.lo[k], hi = b.hi[k] - c[k];
      if (lo < r) out.push(axes[k], r - lo);
      if (hi < r) out.push(-axes[k], r - hi);
    }
    return;
  }
  const Vec3 q{std::clamp(c.x, b.lo.x, b.hi.x), std::clamp(c.y, b.lo.y, b.hi.y),
               std::clamp(c.z, b.lo.z, b.hi.z)};
  const Vec3 d = c - q;
  const double dist = norm(d);
  if (dist > 0.0) {
    if (dist < r) out.push(d * (1.0 / dist), r - dist);
    return;
  }
  // Centre inside the block: push out through the nearest face.
  double best = 1e300;
  Vec3 n;
  for (int k = 0; k < 3; ++k) {
    const Vec3 e{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
    const double lo = c[k] - b.lo[k], hi = b.hi[k] - c[k];
    if (lo < best) {
      best = lo;
      n = -e;
    }
    if (hi < best) {
      best = hi;
      n = e;
    }
  }
  out.push(n, r + best);
}

void cylinder_contact(const Cylinder& w, const Vec3& c, double r, WallContacts& out) {
  const Vec3 a = unit(w.axis);
  const Vec3 rel = c - w.point;
  const Vec3 radial = rel - a * dot(rel, a);
  const double rho = norm(radial);
  if (rho <= 0.0) return;  // on the axis: direction undefined (only possible far from the wall)
  const Vec3 e = radial * (1.0 / rho);
  const double dist = w.inside ? w.radius - rho : rho - w.radius;
  if (dist >= r) return;
  if (w.cut) {
    const Vec3 p = w.point + a * dot(rel, a) + e * w.radius;
    if (dot(p - w.point, w.cut_normal) > 0.0) return;
  }
  out.push(w.inside ? -e : e, r - dist);
}

// The cell along axis a holding coordinate u (clamped into the grid as a double, so a far
// coordinate cannot overflow the int). Monotonic in u: the candidates argument below needs it.
int cell_of(const TriMeshIndex& g, int a, double u) {
  return static_cast<int>(
      std::clamp(std::floor((u - g.lo[a]) * g.inv_h), 0.0, static_cast<double>(g.n[a] - 1)));
}

// Cell range [i0, i1] along each axis of the cells that the box [c - r, c + r] overlaps;
// false if it misses the mesh's bounding box (or c is NaN).
bool cell_range(const TriMeshIndex& g, const Vec3& c, double r, int i0[3], int i1[3]) {
  for (int a = 0; a < 3; ++a) {
    if (!(c[a] + r >= g.lo[a] && c[a] - r <= g.hi[a])) return false;
    i0[a] = cell_of(g, a, c[a] - r);
    i1[a] = cell_of(g, a, c[a] + r);
  }
  return true;
}

// The triangles listed in the cells a sphere's box overlaps, ascending and without repeats.
// Every triangle that passes mesh_contacts' bounding-box test is among them: the test passes
// when [c - r, c + r] (as computed there) meets [min, max] on each axis, i.e. both contain
// p = max(c - r, min); the cell index floor((p - lo) / h) is monotonic in p, so p's cell lies
// in the query's cell range and in the triangle's.
// Returns a pointer to them (into the index when a single cell holds them all) and their count.
const std::uint32_t* index_candidates(const TriMeshIndex& g, const Vec3& c, double r,
                                      std::size_t& count) {
  count = 0;
  int i0[3], i1[3];
  if (!cell_range(g, c, r, i0, i1)) return nullptr;
  auto cell = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * g.n[1] + j) * g.n[0] + i;
  };
  if (i0[0] == i1[0] && i0[1] == i1[1] && i0[2] == i1[2]) {
    const std::size_t q = cell(i0[0], i0[1], i0[2]);
    count = g.start[q + 1] - g.start[q];
    return g.tris.data() + g.start[q];
  }
  thread_local std::vector<std::uint32_t> buf;
  buf.clear();
  for (int k = i0[2]; k <= i1[2]; ++k)
    for (int j = i0[1]; j <= i1[1]; ++j)
      for (int i = i0[0]; i <= i1[0]; ++i) {
        const std::size_t q = cell(i, j, k);
        buf.insert(buf.end(), g.tris.begin() + g.start[q], g.tris.begin() + g.start[q + 1]);
      }
  std::sort(buf.begin(), buf.end());
  buf.erase(std::unique(buf.begin(), buf.end()), buf.end());
  count = buf.size();
  return buf.data();
}

void mesh_contacts(const TriMesh& m, const Vec3& c, double r, WallContacts& out) {
  // Per contact: normal, overlap, closest point q, and whether q lies inside the face (c
  // projects onto the triangle) rather than on an edge or vertex.
  constexpr int kMax = WallContacts::kCapacity;
  Vec3 fn[kMax], fq[kMax];
  double fxi[kMax];
  bool fface[kMax];
  int nf = 0;
  // Candidates in triangle order: all triangles, or the index's cells around the sphere (a
  // superset of those passing the bounding-box test below, so the same contacts).
  const bool indexed = m.index != nullptr && m.index->triangles == m.triangles.size();
  std::size_t count = m.triangles.size();
  const std::uint32_t* cand = indexed ? index_candidates(*m.index, c, r, count) : nullptr;
  for (std::size_t e = 0; e < count; ++e) {
    const auto& t = m.triangles[indexed ? cand[e] : e];
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
    if (c.x + r < std::min({a.x, b.x, d.x}) || c.x - r > std::max({a.x, b.x, d.x}) ||
        c.y + r < std::min({a.y, b.y, d.y}) || c.y - r > std::max({a.y, b.y, d.y}) ||
        c.z + r < std::min({a.z, b.z, d.z}) || c.z - r > std::max({a.z, b.z, d.z}))
      continue;
    const Vec3 q = closest_point_on_triangle(c, a, b, d);
    const Vec3 dv = c - q;
    const double dist = norm(dv);
    if (dist >= r) continue;
    const Vec3 face_n = unit(cross(b - a, d - a));
    const Vec3 n = dist > 0.0 ? dv * (1.0 / dist) : face_n;
    const bool face = dist - std::abs(dot(c - a, face_n)) <= 1e-12 * r;
    // Merge contacts with the same normal (shared edge/vertex of coplanar triangles): keep the
    // deepest, so a flat mesh pushes like a single plane.
    int same = -1;
    for (int k = 0; k < nf; ++k) {
      if (dot(fn[k], n) > 1.0 - 1e-9) same = k;
    }
    if (same < 0 && nf < kMax) {
      fn[nf] = n;
      fq[nf] = q;
      fxi[nf] = r - dist;
      fface[nf++] = face;
    } else if (same >= 0 && r - dist > fxi[same]) {
      fn[same] = n;
      fq[same] = q;
      fxi[same] = r - dist;
      fface[same] = face;
    }
  }
  // An edge or vertex contact whose closest point lies in the plane of a face contact is that
  // face's continuation (a grain near the shared edge of a flat mesh: the neighbour triangle's
  // edge is nearer than r but at a slant): the face contact already holds it, drop it. Ridges
  // (no face contact) and folds (the faces' own contacts) keep theirs.
  for (int k = 0; k < nf; ++k) {
    bool covered = false;
    for (int f = 0; f < nf && !fface[k]; ++f)
      if (fface[f] && std::abs(dot(fq[k] - fq[f], fn[f])) <= 1e-9 * r) covered = true;
    if (!covered) out.push(fn[k], fxi[k]);
  }
}

[[noreturn]] void bad(const std::string& msg) {
  throw std::invalid_argument(msg);
}

void check_mesh(const TriMesh& m) {
  for (std::size_t v = 0; v < m.vertices.size(); ++v)
    if (!std::isfinite(norm2(m.vertices[v])))
      bad("TriMesh vertex " + std::to_string(v) + " is not finite; give coordinates in m");
  for (const auto& t : m.triangles)
    for (auto v : t)
      if (v >= m.vertices.size())
        bad("TriMesh triangle vertex index " + std::to_string(v) + " is outside [0, " +
            std::to_string(m.vertices.size()) + ")");
}

}  // namespace

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

void index_mesh(TriMesh& m) {
  check_mesh(m);
  const std::size_t nt = m.triangles.size();
  m.index = nullptr;
  if (nt == 0) return;
  auto g = std::make_shared<TriMeshIndex>();
  g->triangles = nt;
  // Triangle boxes, their union and mean largest extent (the cell size: a grain-sized query
  // then overlaps a few cells of a few triangles each).
  std::vector<Vec3> blo(nt), bhi(nt);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  double mean = 0.0;
  for (std::size_t e = 0; e < nt; ++e) {
    const auto& t = m.triangles[e];
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
    blo[e] = {std::min({a.x, b.x, d.x}), std::min({a.y, b.y, d.y}), std::min({a.z, b.z, d.z})};
    bhi[e] = {std::max({a.x, b.x, d.x}), std::max({a.y, b.y, d.y}), std::max({a.z, b.z, d.z})};
    lo = {std::min(lo.x, blo[e].x), std::min(lo.y, blo[e].y), std::min(lo.z, blo[e].z)};
    hi = {std::max(hi.x, bhi[e].x), std::max(hi.y, bhi[e].y), std::max(hi.z, bhi[e].z)};
    mean += std::max({bhi[e].x - blo[e].x, bhi[e].y - blo[e].y, bhi[e].z - blo[e].z});
  }
  const Vec3 ext = hi - lo;
  const double span = std::max({ext.x, ext.y, ext.z});
  double h = std::max(mean / static_cast<double>(nt), 1e-9 * span);
  if (!(h > 0.0)) h = 1.0;  // all triangles in one point: one cell
  const double cap = 4.0 * static_cast<double>(nt) + 64.0;
  auto dims = [&](double hh, int n[3]) {
    const double e[3] = {ext.x, ext.y, ext.z};
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
      n[a] = static_cast<int>(std::clamp(std::ceil(e[a] / hh), 1.0, 1e6));
      cells *= n[a];
    }
    return cells;
  };
  while (dims(h, g->n) > cap) h *= 1.25;
  g->lo = lo;
  g->hi = hi;
  g->inv_h = 1.0 / h;
  const std::size_t ncell = static_cast<std::size_t>(g->n[0]) * g->n[1] * g->n[2];
  // Counting pass, then filling in triangle order: each cell's list ascends.
  std::vector<std::uint32_t> count(ncell + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t e = 0; e < nt; ++e) {
      int i0[3], i1[3];
      for (int a = 0; a < 3; ++a) {
        i0[a] = cell_of(*g, a, blo[e][a]);
        i1[a] = cell_of(*g, a, bhi[e][a]);
      }
      for (int k = i0[2]; k <= i1[2]; ++k)
        for (int j = i0[1]; j <= i1[1]; ++j)
          for (int i = i0[0]; i <= i1[0]; ++i) {
            const std::size_t q = (static_cast<std::size_t>(k) * g->n[1] + j) * g->n[0] + i;
            if (pass == 0)
              ++count[q + 1];
            else
              g->tris[count[q]++] = static_cast<std::uint32_t>(e);
          }
    }
    if (pass == 0) {
      for (std::size_t q = 0; q < ncell; ++q) count[q + 1] += count[q];
      g->start = count;
      g->tris.resize(count[ncell]);
    }
  }
  m.index = std::move(g);
}

TriMeshIndexSize index_size(const TriMesh& m) {
  if (m.index == nullptr) return {};
  return {m.index->start.size() - 1, m.index->tris.size()};
}

void wall_contacts(const Wall& wall, const Vec3& centre, double radius, WallContacts& out) {
  std::visit(
      [&](const auto& w) {
        using T = std::decay_t<decltype(w)>;
        if constexpr (std::is_same_v<T, Plane>) plane_contact(w, centre, radius, out);
        if constexpr (std::is_same_v<T, Box>) box_contacts(w, centre, radius, out);
        if constexpr (std::is_same_v<T, Cylinder>) cylinder_contact(w, centre, radius, out);
        if constexpr (std::is_same_v<T, TriMesh>) mesh_contacts(w, centre, radius, out);
      },
      wall);
}

bool may_touch(const Wall& wall, const Vec3& centre, double reach) {
  if (const auto* cyl = std::get_if<Cylinder>(&wall)) {
    // The full pipe: the distance to it changes by at most the sphere's displacement, which
    // does not hold for the cut (a sphere beside the rim touches the wall once it moves below).
    const Vec3 a = unit(cyl->axis), rel = centre - cyl->point;
    const double rho = norm(rel - a * dot(rel, a));
    if (!(rho > 0.0)) return true;
    return (cyl->inside ? cyl->radius - rho : rho - cyl->radius) < reach;
  }
  WallContacts wc;
  wall_contacts(wall, centre, reach, wc);
  return wc.size > 0;
}

void validate(const Wall& wall) {
  if (const auto* p = std::get_if<Plane>(&wall)) {
    if (!(norm2(p->normal) > 0.0)) bad("Plane.normal is zero or NaN; give a non-zero normal");
  } else if (const auto* b = std::get_if<Box>(&wall)) {
    if (!(b->lo.x < b->hi.x && b->lo.y < b->hi.y && b->lo.z < b->hi.z))
      bad("Box.lo must be below Box.hi in x, y and z");
  } else if (const auto* c = std::get_if<Cylinder>(&wall)) {
    if (!(norm2(c->axis) > 0.0)) bad("Cylinder.axis is zero or NaN; give a direction");
    if (!(c->radius > 0.0))
      bad("Cylinder.radius = " + std::to_string(c->radius) + " is outside (0, inf) m");
    if (c->cut && !(norm2(c->cut_normal) > 0.0)) bad("Cylinder.cut_normal is zero or NaN");
  } else if (const auto* m = std::get_if<TriMesh>(&wall)) {
    check_mesh(*m);
  }
}

}  // namespace dfb::dem
