#include "dem_solver/physics/generate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "dem_solver/physics/params.hpp"

namespace dfb::dem {

namespace {

class SpatialHash {
 public:
  explicit SpatialHash(double h) : h_(h) {}
  void insert(const Vec3& x, double r) {
    cells_[key(cell(x.x), cell(x.y), cell(x.z))].push_back(static_cast<std::uint32_t>(xs_.size()));
    xs_.push_back(x);
    rs_.push_back(r);
  }
  bool free(const Vec3& x, double r) const {
    const long cx = cell(x.x), cy = cell(x.y), cz = cell(x.z);
    for (long z = cz - 1; z <= cz + 1; ++z)
      for (long y = cy - 1; y <= cy + 1; ++y)
        for (long xx = cx - 1; xx <= cx + 1; ++xx) {
          const auto it = cells_.find(key(xx, y, z));
          if (it == cells_.end()) continue;
          for (auto k : it->second) {
            const double reach = r + rs_[k];
            if (norm2(x - xs_[k]) < reach * reach) return false;
          }
        }
    return true;
  }

 private:
  long cell(double v) const { return static_cast<long>(std::floor(v / h_)); }
  static long long key(long x, long y, long z) {
    return (static_cast<long long>(x) * 73856093LL) ^ (static_cast<long long>(y) * 19349663LL) ^
           (static_cast<long long>(z) * 83492791LL);
  }
  double h_;
  std::unordered_map<long long, std::vector<std::uint32_t>> cells_;
  std::vector<Vec3> xs_;
  std::vector<double> rs_;
};

void check_box(const Box& b, const char* name, double r) {
  for (int k = 0; k < 3; ++k)
    if (!(b.hi[k] - b.lo[k] > 2.0 * r))
      throw std::invalid_argument(std::string("GenerationSpec.") + name +
                                  " is thinner than a grain diameter 2 r_max in some direction");
}

}  // namespace

std::vector<GrainInit> generate_grains(const GenerationSpec& spec, std::mt19937_64& rng,
                                       std::span<const GrainInit> existing) {
  if (!(spec.r_min > 0.0))
    throw std::invalid_argument(range_message("GenerationSpec", "r_min", spec.r_min, "(0, inf) m"));
  if (!(spec.r_max >= spec.r_min))
    throw std::invalid_argument(
        range_message("GenerationSpec", "r_max", spec.r_max, "[r_min, inf) m"));
  if (!(spec.density > 0.0))
    throw std::invalid_argument(
        range_message("GenerationSpec", "density", spec.density, "(0, inf) kg/m^3"));
  if (spec.count == 0 && !(spec.solid_volume > 0.0))
    throw std::invalid_argument("GenerationSpec: give count > 0 or solid_volume > 0");
  if (!(spec.dense_fraction >= 0.0 && spec.dense_fraction <= 1.0))
    throw std::invalid_argument(
        range_message("GenerationSpec", "dense_fraction", spec.dense_fraction, "[0, 1]"));
  check_box(spec.region, "region", spec.r_max);
  Box dense{};
  if (spec.dense_region) {
    dense.lo = {std::max(spec.dense_region->lo.x, spec.region.lo.x),
                std::max(spec.dense_region->lo.y, spec.region.lo.y),
                std::max(spec.dense_region->lo.z, spec.region.lo.z)};
    dense.hi = {std::min(spec.dense_region->hi.x, spec.region.hi.x),
                std::min(spec.dense_region->hi.y, spec.region.hi.y),
                std::min(spec.dense_region->hi.z, spec.region.hi.z)};
    check_box(dense, "dense_region (within region)", spec.r_max);
  }

  // Radii first (reproducible whatever the placement), placed largest first.
  std::uniform_real_distribution<double> radius(spec.r_min, spec.r_max);
  std::vector<double> radii;
  double volume = 0.0;
  while (spec.count ? radii.size() < spec.count : volume < spec.solid_volume) {
    const double r = radius(rng);
    radii.push_back(r);
    volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  std::sort(radii.begin(), radii.end(), std::greater<>());
  const std::size_t n_dense =
      spec.dense_region ? static_cast<std::size_t>(
                              std::llround(spec.dense_fraction * static_cast<double>(radii.size())))
                        : 0;

  double rmax = spec.r_max;
  for (const auto& g : existing) rmax = std::max(rmax, g.radius);
  SpatialHash hash(2.0 * rmax);
  for (const auto& g : existing) hash.insert(g.x, g.radius);

  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<GrainInit> out;
  out.reserve(radii.size());
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double r = radii[k];
    // Interleave dense-region grains evenly so they do not all take the big radii.
    const bool in_dense =
        n_dense > 0 && (k * n_dense) / radii.size() != ((k + 1) * n_dense) / radii.size();
    const Box& b = in_dense ? dense : spec.region;
    bool placed = false;
    for (std::size_t t = 0; t < spec.max_attempts && !placed; ++t) {
      const Vec3 x{b.lo.x + r + (b.hi.x - b.lo.x - 2 * r) * u01(rng),
                   b.lo.y + r + (b.hi.y - b.lo.y - 2 * r) * u01(rng),
                   b.lo.z + r + (b.hi.z - b.lo.z - 2 * r) * u01(rng)};
      if (!hash.free(x, r)) continue;
      hash.insert(x, r);
      out.push_back({spec.first_id + out.size(), x, spec.velocity, {}, r, spec.density});
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("generate_grains: placed " + std::to_string(out.size()) + " of " +
                               std::to_string(radii.size()) + " grains in " +
                               std::to_string(spec.max_attempts) +
                               " attempts; enlarge the region or ask for fewer grains");
  }
  return out;
}

std::string save_rng(const std::mt19937_64& rng) {
  std::ostringstream os;
  os << rng;
  return os.str();
}

void load_rng(std::mt19937_64& rng, const std::string& state) {
  std::istringstream is(state);
  is >> rng;
  if (is.fail()) throw std::invalid_argument("load_rng: not a std::mt19937_64 state");
}

}  // namespace dfb::dem
