#pragma once
// Rigid, static walls: geometry only. Each returns the contacts of a sphere (centre c, radius r)
// as (unit normal from the wall towards the centre, overlap xi = r - distance > 0).
#include <array>
#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "dem_solver/physics/vec3.hpp"

namespace dfb::dem {

/// Half-space boundary: grains live on the side `normal` points to (normal need not be unit).
struct Plane {
  Vec3 point;
  Vec3 normal{0, 0, 1};
};

/// Axis-aligned box. inside = true: grains kept inside (up to 3 face contacts in a corner);
/// false: a solid block, grains outside.
struct Box {
  Vec3 lo, hi;
  bool inside = true;
};

/// Infinite cylinder (axis through `point` along `axis`). inside = true: grains inside the
/// pipe. With `cut`, the wall exists only where dot(p - point, cut_normal) <= 0 for the contact
/// point p: e.g. axis (1,0,0), cut_normal (0,0,1) gives the lower half pipe (a channel).
struct Cylinder {
  Vec3 point;
  Vec3 axis{1, 0, 0};
  double radius = 1.0;
  bool inside = true;
  bool cut = false;
  Vec3 cut_normal{0, 0, 1};
};

struct TriMeshIndex;  // uniform grid over a mesh's triangles (walls.cpp)

/// Triangle mesh, two-sided. Contacts with coincident normals (a grain on a shared edge or
/// vertex) are merged so a flat mesh acts like one plane. The triangles a sphere may touch are
/// found through `index` (a uniform grid of the triangles' bounding boxes, built by
/// `index_mesh`; World::add_wall builds it), else by a bounding-box test of every triangle.
/// Both visit the candidates in triangle order, so they give the same contacts, bit for bit;
/// with the index the cost per query no longer grows with the number of triangles.
struct TriMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// Built for these vertices and triangles: rebuild with index_mesh after editing them (an
  /// index for another triangle count is ignored).
  std::shared_ptr<const TriMeshIndex> index = nullptr;
};

/// Builds m.index (cells about the triangles' mean bounding-box size, at most ~4 per triangle).
void index_mesh(TriMesh& m);

/// Cells and stored triangle references of a mesh's index (0, 0 without one): for tests and
/// benchmarks.
struct TriMeshIndexSize {
  std::size_t cells = 0, references = 0;
};
TriMeshIndexSize index_size(const TriMesh& m);

using Wall = std::variant<Plane, Box, Cylinder, TriMesh>;

struct WallContact {
  Vec3 normal;
  double overlap = 0.0;
};

/// Fixed-capacity list, deliberately left uninitialised beyond `size` (it is created per grain
/// and wall in the force loop, where zeroing it cost more than the geometry).
struct WallContacts {
  static constexpr int kCapacity = 8;
  int size = 0;
  void push(const Vec3& n, double xi) {
    if (size < kCapacity) set(size++, n, xi);
  }
  void set(int k, const Vec3& n, double xi) {
    nx[k] = n.x;
    ny[k] = n.y;
    nz[k] = n.z;
    xi_[k] = xi;
  }
  WallContact operator[](int k) const { return {{nx[k], ny[k], nz[k]}, xi_[k]}; }

 private:
  double nx[kCapacity], ny[kCapacity], nz[kCapacity], xi_[kCapacity];
};

/// Appends the contacts of sphere (centre, radius) with `wall` to `out`.
void wall_contacts(const Wall& wall, const Vec3& centre, double radius, WallContacts& out);

/// Whether a sphere (centre, reach) may touch `wall`: true whenever wall_contacts would report
/// a contact for that radius, and also for a cut cylinder's full pipe (the cut can start to
/// apply when the sphere moves), so that `distance > reach` can be trusted to hold a contact
/// off while the sphere and the wall each move by less than (reach - radius) / 2.
bool may_touch(const Wall& wall, const Vec3& centre, double reach);

/// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Throws std::invalid_argument for degenerate walls (zero normal/axis, radius <= 0, lo > hi,
/// triangle index out of range).
void validate(const Wall& wall);

}  // namespace dfb::dem
