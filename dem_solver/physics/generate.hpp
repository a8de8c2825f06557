#pragma once
// Grain generation by random sequential addition: radii uniform in [r_min, r_max], centres
// uniform in a box such that grains lie inside it and overlap neither each other nor the
// grains given as `existing`. Seeded std::mt19937_64 (its state can be saved as text).
#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "dem_solver/physics/state.hpp"
#include "dem_solver/physics/walls.hpp"

namespace dfb::dem {

struct GenerationSpec {
  Box region;                 ///< grains are placed entirely inside (Box::inside ignored)
  std::size_t count = 0;      ///< number of grains; if 0, solid_volume is used
  double solid_volume = 0.0;  ///< [m^3] grains are drawn until their volume reaches this
  double r_min = 0.0, r_max = 0.0;
  double density = 0.0;
  /// Optional sub-region (e.g. the flow front) receiving `dense_fraction` of the grains.
  std::optional<Box> dense_region;
  double dense_fraction = 0.0;
  Vec3 velocity;                     ///< initial velocity of all grains
  std::uint64_t first_id = 0;        ///< ids first_id, first_id + 1, ...
  std::size_t max_attempts = 20000;  ///< per grain, before giving up
};

/// Throws std::invalid_argument for bad parameters, or std::runtime_error naming how many
/// grains were placed when the region is too full.
std::vector<GrainInit> generate_grains(const GenerationSpec& spec, std::mt19937_64& rng,
                                       std::span<const GrainInit> existing = {});

/// Text form of the generator state (operator<<), and its inverse.
std::string save_rng(const std::mt19937_64& rng);
void load_rng(std::mt19937_64& rng, const std::string& state);

}  // namespace dfb::dem
