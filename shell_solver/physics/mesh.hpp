#pragma once
// Triangle control mesh of the subdivision shell, its generators, OBJ import and node sets.
// Node ids are the indices into Mesh::nodes; they are stable (never reordered by this library),
// so a driver can key state and coupling data by them.

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace dfb::shell {

using Vec3 = std::array<double, 3>;
using Tri = std::array<int, 3>;

struct Mesh {
  std::vector<Vec3> nodes;     ///< reference (stress-free) control-point positions [m]
  std::vector<Tri> triangles;  ///< counter-clockwise node indices; normal = (b-a)x(c-a)

  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_triangles() const { return static_cast<int>(triangles.size()); }
  /// Throws std::invalid_argument if an index is out of range or a triangle is degenerate.
  void validate() const;
};

/// Regular grid on [0,lx]x[0,ly] in the plane z=0, nx*ny cells, each split into two triangles
/// along the same diagonal, so every interior vertex has valence 6.
Mesh make_rectangle(double lx, double ly, int nx, int ny);

/// Half disc of the given radius in the plane x=0: the diameter (free top edge) along y at
/// z=radius, the arc below it down to z=0 (a barrier spanning a cylindrical channel of diameter
/// 2*radius whose axis is at height radius). Built from half of a hexagonal patch of the regular
/// triangular lattice mapped onto the disc, so all interior vertices have valence 6; ring
/// spacing = radius / round(radius/spacing).
Mesh make_half_disc(double radius, double spacing);

/// Maps a flat mesh (z ignored) onto the cylinder of radius r around the x axis: the mesh's x is
/// kept, its y in [y0,y1] becomes the angle in [phi0,phi1] measured from +z toward +y.
void wrap_on_cylinder(Mesh& mesh, double radius, double y0, double y1, double phi0, double phi1);

/// Wavefront OBJ: `v x y z` and `f a b c ...` lines (polygons fan-triangulated, `a/b/c` forms
/// accepted, negative indices relative). Throws std::runtime_error naming the line on bad input.
Mesh read_obj(std::istream& in);
Mesh read_obj_file(const std::string& path);

/// Gmsh .msh, ASCII format 2.2 or 4.1: 3-node triangles (type 2); other elements skipped,
/// nodes not used by a triangle dropped (indices follow file order). Throws std::runtime_error.
Mesh read_gmsh(std::istream& in);
Mesh read_gmsh_file(const std::string& path);

// ---- node sets chosen by geometry (indices sorted ascending) ----
std::vector<int> nodes_in_box(const Mesh& m, const Vec3& lo, const Vec3& hi);
/// Nodes within tol of the plane through `point` with normal `normal`.
std::vector<int> nodes_on_plane(const Mesh& m, const Vec3& point, const Vec3& normal, double tol);
/// Nodes within tol of the circle of `radius` around the axis through `center` along `axis`
/// (distance to the axis within tol of radius, and within tol of the circle's plane).
std::vector<int> nodes_on_arc(const Mesh& m, const Vec3& center, const Vec3& axis, double radius,
                              double tol);
/// Validates an explicit list (throws on out-of-range), returns it sorted and unique.
std::vector<int> nodes_by_index(const Mesh& m, std::vector<int> ids);
/// Triangles whose three nodes all lie in `nodes`.
std::vector<int> triangles_with_all_nodes_in(const Mesh& m, const std::vector<int>& nodes);

}  // namespace dfb::shell
