#pragma once
// Candidate contact pairs. The linked-cell search is O(N); brute force is its reference twin.
// Both return the same list: pairs (i < j) with |x_i - x_j| < r_i + r_j + skin, sorted by (i, j),
// so the order (and every sum over it) does not depend on the thread count.
#include <cstdint>
#include <span>
#include <vector>

#include "dem_solver/physics/vec3.hpp"

namespace dfb::dem {

struct PairList {
  std::vector<std::uint32_t> i, j;
  std::size_t size() const { return i.size(); }
  void clear() {
    i.clear();
    j.clear();
  }
};

/// O(N^2) reference.
void brute_force_pairs(std::span<const Vec3> x, std::span<const double> r, double skin,
                       PairList& out);

/// O(N) linked cells of edge >= 2 r_max + skin over the grains' bounding box (the cell count
/// is capped at ~8 N so a stray grain far away cannot blow up memory). OpenMP-parallel over
/// contiguous blocks of grains, concatenated in order.
void linked_cell_pairs(std::span<const Vec3> x, std::span<const double> r, double skin,
                       PairList& out);

}  // namespace dfb::dem
