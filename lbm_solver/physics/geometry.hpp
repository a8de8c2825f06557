#pragma once
// Voxelized walls and initial fluid, in SI coordinates (cell centres, see Grid). A cell belongs
// to a shape when its centre does. Call the wall functions first, then the fluid functions,
// then finalize_fluid() once.

#include <functional>

#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/state.hpp"

namespace dfb::lbm {

using Region = std::function<bool(const Vec3&)>;

Region box_region(Vec3 lo, Vec3 hi);
// Points p with (p - point) . normal < 0 ("below" a plane whose normal points up).
Region below_plane_region(Vec3 point, Vec3 normal);
// Infinite cylinder around the axis through `point` along `axis`.
Region cylinder_region(Vec3 point, Vec3 axis, double radius);
Region union_region(Region a, Region b);
Region intersect_region(Region a, Region b);
Region subtract_region(Region a, Region b);

// Flags every cell of `region` as wall with the given wall velocity [lattice units]
// (moving walls get a new tag; a resting wall uses tag 0).
void mark_walls(State& s, const Region& region, Vec3 wall_velocity_lattice = {});
// Flags cells of `region` as outflow (fluid leaving through them is counted and removed).
void mark_outflow(State& s, const Region& region);
// Half-pipe channel along x: axis at height axis_z, centred at axis_y, radius R. Walls are the
// cells outside the circle below the axis and the cells with |y - axis_y| > R above it.
void mark_half_pipe(State& s, double axis_y, double axis_z, double radius);

// Marks the non-wall cells of `region` as fluid (fill 1).
void fill_region(State& s, const Region& region);
// Fills `volume` [m^3] into the non-wall cells of `region`, lowest first along gravity
// (ties in cell order); the last cell gets a partial fill. Returns the volume placed, which is
// `volume` unless the region is too small.
double fill_reservoir(State& s, const Region& region, Vec3 gravity, double volume);

// Turns fill levels into flags (fluid with a gas neighbour: interface, else liquid; fill 0: gas)
// and sets f to equilibrium at rest. hydrostatic: density rho_G + 3 |g| depth below the highest
// fluid cell along gravity (in lattice units), so a still liquid starts at rest.
void finalize_fluid(State& s, const LatticeModel& m, bool hydrostatic);

}  // namespace dfb::lbm
