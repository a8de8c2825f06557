// Walls of World: rigid translation at constant velocity, and the loads the walls receive.
// The sweep (world_forces.cpp) evaluates grain k against wall i at the wall's position at the
// time of the force evaluation, by shifting the grain instead of the wall: the contacts of a
// sphere at c with a wall translated by D are those of a sphere at c - D with the wall, same
// normals and overlaps (a translation changes neither). The partner velocity of the contact is
// the wall's, so damping and friction see the relative velocity grain - wall.
//
// Loads: each block of the sweep lists its grains' wall contacts in grain order (wall, force on
// the grain, normal force magnitude); after the sweep the lists are read in block order, i.e.
// in grain order, each wall summing the force it receives (-F) and the normal forces, times dt
// the step's impulse. The sum is the same sequence of additions for any thread count, so the
// wall loads are bit-identical whatever the thread count, as the grains' motion is (until
// 2026-12-14 each block summed per wall and the block sums were added: another grouping, which
// differed by round-off between thread counts).
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem_solver/physics/parallel.hpp"
#include "dem_solver/physics/world.hpp"

namespace dfb::dem {

void World::add_wall(const Wall& w, const Vec3& velocity) {
  validate(w);
  if (!std::isfinite(norm2(velocity)))
    throw std::invalid_argument("wall velocity is not finite; give a finite velocity in m/s");
  walls_.push_back(w);
  if (auto* mesh = std::get_if<TriMesh>(&walls_.back())) index_mesh(*mesh);  // same contacts
  wall_velocity_.push_back(velocity);
  wall_loads_.push_back({});
  wall_flags_valid_ = false;
}

void World::truncate_walls(std::size_t count) {
  if (count >= walls_.size()) return;
  walls_.resize(count);
  wall_velocity_.resize(count);
  wall_loads_.resize(count);
  wall_flags_valid_ = false;
}

void World::reset_wall_loads() {
  for (WallLoad& l : wall_loads_) l = {};
  wall_load_time_ = time_;
}

std::vector<World::WallLoad> World::wall_forces() const {
  const double elapsed = time_ - wall_load_time_;
  std::vector<WallLoad> f(wall_loads_.size());
  if (!(elapsed > 0.0)) return f;
  for (std::size_t i = 0; i < f.size(); ++i)
    f[i] = {wall_loads_[i].impulse * (1.0 / elapsed), wall_loads_[i].normal_impulse / elapsed};
  return f;
}

void World::restore_walls(const WallInternal& in) {
  if (in.loads.size() != walls_.size())
    throw std::invalid_argument("restore_walls: " + std::to_string(in.loads.size()) +
                                " wall loads for " + std::to_string(walls_.size()) + " walls");
  wall_loads_ = in.loads;
  wall_load_time_ = in.load_time;
  wall_work_ = in.work;
  wall_power_ = in.power;
}

void World::begin_wall_step(double dt, int blocks) {
  // Forces are evaluated at the predicted state, i.e. at the end of the step (time_ when
  // priming with dt = 0), as the barrier nodes are (world_nodes.cpp).
  const double t = time_ + dt;
  const std::size_t m = walls_.size();
  wall_shift_.resize(m);
  for (std::size_t i = 0; i < m; ++i) wall_shift_[i] = wall_offset(i, t);
  wall_hits_.resize(static_cast<std::size_t>(blocks));
  for (std::vector<WallHit>& h : wall_hits_) h.clear();
}

void World::refresh_wall_flags() {
  // Between list builds a grain stays within skin/2 of x_at_build_ (needs_rebuild); the flags
  // are reset when a wall has moved by skin/2 since they were set. A grain farther than
  // radius + skin from a wall at the flags' time is then still apart from it: the distance to a
  // wall changes by at most the grain's plus the wall's displacement (may_touch). The factor
  // 1 + 1e-6 keeps round-off of the distances (~1e-16 of the coordinates) on the safe side.
  const std::size_t m = walls_.size();
  bool valid = wall_flags_valid_ && flag_shift_.size() == m && near_wall_.size() == s_.size();
  for (std::size_t i = 0; valid && i < m; ++i)
    valid = 4.0 * norm2(wall_shift_[i] - flag_shift_[i]) < skin_ * skin_;
  if (valid) return;
  const double margin = skin_ * (1.0 + 1e-6);
  const long n = static_cast<long>(s_.size());
  near_wall_.assign(s_.size(), cfg_.brute_force_neighbours ? 1 : 0);
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
  for (long k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < m && !near_wall_[k]; ++i)
      near_wall_[k] = may_touch(walls_[i], x_at_build_[k] - wall_shift_[i], s_.radius[k] + margin);
  }
  flag_shift_ = wall_shift_;
  wall_flags_valid_ = true;
}

void World::end_wall_step(double dt) {
  const std::size_t m = walls_.size();
  if (m == 0) {
    wall_work_ += 0.5 * wall_power_ * dt;
    wall_power_ = 0.0;
    return;
  }
  // Blocks in block order are the grains in order: each wall sums its contacts in grain order.
  std::vector<WallLoad> sums(m);
  for (const std::vector<WallHit>& hits : wall_hits_)
    for (const WallHit& h : hits) {
      sums[h.wall].impulse -= h.force;
      sums[h.wall].normal_impulse += h.normal;
    }
  double power = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const WallLoad& sum = sums[i];
    wall_loads_[i].impulse += sum.impulse * dt;
    wall_loads_[i].normal_impulse += sum.normal_impulse * dt;
    power -= dot(wall_velocity_[i], sum.impulse);  // the grains get -(what the wall receives)
  }
  wall_work_ += 0.5 * (wall_power_ + power) * dt;
  wall_power_ = power;
}

}  // namespace dfb::dem
