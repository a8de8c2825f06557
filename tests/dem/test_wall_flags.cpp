// The sweep tries the walls only for grains flagged near one (World::refresh_wall_flags): a
// grain farther than radius + skin from every wall at the list build cannot reach one before
// the next build. Checked against the reference twin that tries every wall for every grain
// (WorldConfig::brute_force_neighbours): grains thrown around a channel (the cut half pipe)
// with a moving piston, an end plane, a block and a mesh ramp, many list rebuilds and wall
// flag refreshes on the way, must give the same bits. Grains start beside the pipe's rim,
// where the cut makes the wall appear as they fall below it (the case a flag that honoured the
// cut would miss).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "dem_solver/physics/checkpoint.hpp"
#include "dem_solver/physics/generate.hpp"
#include "dem_solver/physics/timestep.hpp"
#include "helpers.hpp"

namespace dfb::dem {
namespace {

double make_channel(World& w) {
  ContactParams p = test::elastic(1e7, 0.3);
  p.damping_a = 1e-4;
  p.friction_angle = std::atan(0.5);
  p.shear_damping = 1.0;
  test::set_all(w, p);
  w.add_wall(Cylinder{{0, 0, 0.1}, {1, 0, 0}, 0.1, true, true, {0, 0, 1}});  // rim at z = 0.1
  w.add_wall(Plane{{-0.15, 0, 0}, {1, 0, 0}}, {0.8, 0, 0});                  // piston
  w.add_wall(Plane{{0.15, 0, 0}, {-1, 0, 0}});
  w.add_wall(Box{{-0.01, -0.03, 0}, {0.01, 0.03, 0.03}, false});
  w.add_wall(TriMesh{{{0.08, -0.1, 0}, {0.15, -0.1, 0.06}, {0.15, 0.1, 0.06}, {0.08, 0.1, 0}},
                     {{{0, 1, 2}}, {{0, 2, 3}}}});
  GenerationSpec g;
  g.region = {{-0.14, -0.06, 0.03}, {0.07, 0.06, 0.09}};
  g.count = 150;
  g.r_min = 0.004;
  g.r_max = 0.006;
  g.density = 2500;
  std::mt19937_64 rng(11);
  std::vector<GrainInit> grains = generate_grains(g, rng);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (GrainInit& gi : grains) gi.v = {u(rng), u(rng), u(rng)};
  // Beside the rim, outside the pipe's radius but above the cut: no contact until they fall.
  for (int k = 0; k < 6; ++k) {
    const double side = k % 2 == 0 ? 1.0 : -1.0;
    grains.push_back({1000 + static_cast<std::uint64_t>(k),
                      {-0.1 + 0.04 * k, side * 0.0955, 0.112},
                      {0, 0, -1.0},
                      {},
                      0.005,
                      2500});
  }
  w.add_grains(grains);
  return contact_time_step(w, 3.0).dt;
}

TEST(DemWallFlags, AddWallIndexesAMesh) {
  World w;
  make_channel(w);
  const TriMeshIndexSize size = index_size(std::get<TriMesh>(w.walls()[4]));
  EXPECT_GE(size.cells, 1u);
  EXPECT_GE(size.references, 2u);  // both triangles
}

TEST(DemWallFlags, SameBitsAsTryingEveryWallForEveryGrain) {
  WorldConfig reference;
  reference.brute_force_neighbours = true;
  World fast, slow(reference);
  const double dt = make_channel(fast);
  make_channel(slow);
  // ~25 ms: the piston moves 20 mm, 40 times the skin of 0.6 mm.
  const int steps = static_cast<int>(std::ceil(0.025 / dt));
  std::size_t wall_contacts = 0;
  for (int k = 0; k < steps; ++k) {
    fast.step(dt);
    slow.step(dt);
    ASSERT_EQ(fast.wall_contact_count(), slow.wall_contact_count()) << "step " << k;
    wall_contacts += fast.wall_contact_count();
  }
  std::cout << "[wall flags] " << steps << " steps of " << dt << " s, " << wall_contacts
            << " wall contacts\n";
  EXPECT_TRUE(test::same_bits(save_checkpoint(fast), save_checkpoint(slow)));
  EXPECT_GT(wall_contacts, static_cast<std::size_t>(steps));  // the walls were busy
  // The rim grains reached the pipe: they are below the rim at the end, inside the pipe.
  const GrainState& s = fast.grains();
  for (int k = 0; k < 6; ++k) {
    const std::size_t i = *fast.index_of(1000 + static_cast<std::uint64_t>(k));
    EXPECT_LT(s.x[i].z, 0.1) << "rim grain " << k;
  }
}

// The margins at their limits, without gravity, each case in its own world so that no other
// grain triggers list rebuilds. (a) Grains approach a piston at the speed it approaches them:
// the list is rebuilt each time they move skin/2, and the wall closes another skin/2 meanwhile
// (a flag margin of skin/2 would miss the grains whose gap was between skin/2 and skin).
// (b) A block sweeps at 3 m/s onto grains at rest: nothing moves them before the block does,
// so only the walls' own displacement check refreshes the flags in time.
struct Closing {
  double dt = 0.0;
  std::size_t wall_contacts = 0;
  bool same = false;
  GrainState grains;
};

// The same grains (radius 5 mm) and one moving wall in the flagged world and the reference.
Closing run_closing(const Wall& wall, const Vec3& wall_velocity,
                    const std::vector<GrainInit>& grains, double duration) {
  WorldConfig cfg, reference;
  cfg.gravity = reference.gravity = {0, 0, 0};
  reference.brute_force_neighbours = true;
  World fast(cfg), slow(reference);
  Closing out;
  for (World* w : {&fast, &slow}) {
    ContactParams p = test::elastic(1e7, 0.3);
    p.damping_a = 1e-4;
    test::set_all(*w, p);
    w->add_wall(wall, wall_velocity);
    w->add_grains(grains);
    out.dt = contact_time_step(*w, 5.0).dt;
  }
  const int steps = static_cast<int>(std::ceil(duration / out.dt));
  for (int k = 0; k < steps; ++k) {
    fast.step(out.dt);
    slow.step(out.dt);
    EXPECT_EQ(fast.wall_contact_count(), slow.wall_contact_count()) << "step " << k;
    out.wall_contacts += fast.wall_contact_count();
  }
  out.same = test::same_bits(save_checkpoint(fast), save_checkpoint(slow));
  out.grains = fast.grains();
  return out;
}

GrainInit grain(int k, const Vec3& x, const Vec3& v) {
  return {static_cast<std::uint64_t>(k), x, v, {}, 0.005, 2500};
}

TEST(DemWallFlags, PistonAndGrainsClosingAtTheMarginsLimit) {
  std::vector<GrainInit> g;
  for (int k = 0; k < 20; ++k)  // gaps 2 + 0.13 k mm, 12 mm apart in y: no grain pairs
    g.push_back(grain(k, {0.007 + 0.00013 * k, 0.012 * k, 0}, {-1, 0, 0}));
  const Closing c = run_closing(Plane{{0, 0, 0}, {1, 0, 0}}, {1.0, 0, 0}, g, 0.004);
  EXPECT_TRUE(c.same);
  for (std::size_t i = 0; i < c.grains.size(); ++i)  // every grain was hit and moves away
    EXPECT_GT(c.grains.v[i].x, 0.0) << "grain " << c.grains.id[i];
}

TEST(DemWallFlags, FastBlockOntoGrainsAtRest) {
  std::vector<GrainInit> g;
  for (int k = 0; k < 10; ++k)  // gaps 0.6 + 0.35 k mm, beyond the skin of 0.5 mm
    g.push_back(grain(k, {0.012 * k, 0.6, 0.2944 - 0.00035 * k}, {}));
  const Closing c =
      run_closing(Box{{-0.5, 0.5, 0.3}, {0.5, 0.7, 0.4}, false}, {0, 0, -3.0}, g, 0.003);
  EXPECT_TRUE(c.same);
  for (std::size_t i = 0; i < c.grains.size(); ++i)  // every grain was hit and moves down
    EXPECT_LT(c.grains.v[i].z, 0.0) << "grain " << c.grains.id[i];
}

}  // namespace
}  // namespace dfb::dem
