#pragma once
// Observables and divergence checks computed from a World's state (pure; the driver decides
// when to call them and what to do with the result).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem_solver/physics/world.hpp"

namespace dfb::dem {

struct Energies {
  double translational = 0.0, rotational = 0.0;
  double potential = 0.0;  ///< -sum m g.x (zero at the origin)
  double elastic = 0.0;    ///< sum over contacts of (2/5) kappa xi^{5/2}
  double total() const { return translational + rotational + potential + elastic; }
};
Energies energies(const World& world);

struct OverlapPeak {
  double ratio = 0.0;  ///< max xi / r over contacts (r: the smaller radius)
  std::uint64_t grain_id = 0;
};
OverlapPeak max_overlap_ratio(const World& world);

/// Ids of grains whose centre lies outside `domain`, in state order.
std::vector<std::uint64_t> grains_outside(const World& world, const Box& domain);

struct DivergenceLimits {
  double max_overlap_ratio = 0.1;   ///< xi/r above this is a divergence
  double max_energy_growth = 0.05;  ///< relative growth of total energy above the reference
  std::optional<Box> domain;        ///< grains outside are reported (criterion "left domain")
};

struct Divergence {
  std::uint64_t grain_id = 0;
  std::uint64_t step = 0;
  std::string criterion;  ///< "nan", "overlap", "energy growth", "left domain"
  std::string message;
};

/// First failing criterion in the order nan, overlap, energy growth, left domain.
/// reference_energy: total energy the caller expects not to be exceeded (e.g. at window start
/// plus the work of external loads); pass NaN to skip the energy check.
std::optional<Divergence> check_divergence(const World& world, const DivergenceLimits& limits,
                                           double reference_energy);

}  // namespace dfb::dem
