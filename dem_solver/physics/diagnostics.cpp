#include "dem_solver/physics/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dfb::dem {

namespace {
// Calls f(grain index, overlap, r_eff, radius used for the ratio, law) for every contact.
template <class F>
void for_each_contact(const World& world, F&& f) {
  const GrainState& s = world.grains();
  const PairList& p = world.pairs();
  for (std::size_t c = 0; c < p.size(); ++c) {
    const auto i = p.i[c], j = p.j[c];
    if (i >= s.size() || j >= s.size()) continue;  // list stale after removal: skip
    const double dist = norm(s.x[i] - s.x[j]), ri = s.radius[i], rj = s.radius[j];
    if (dist < ri + rj)
      f(ri <= rj ? i : j, ri + rj - dist, ri * rj / (ri + rj), std::min(ri, rj),
        world.law(Interaction::kGrainGrain));
  }
  for (std::size_t k = 0; k < s.size(); ++k) {
    for (const Wall& w : world.walls()) {
      WallContacts wc;
      wall_contacts(w, s.x[k], s.radius[k], wc);
      for (int c = 0; c < wc.size; ++c)
        f(k, wc[c].overlap, s.radius[k], s.radius[k], world.law(Interaction::kGrainWall));
    }
  }
  const NodeSet& nodes = world.nodes();
  const double tau = world.time() - world.internal().exchange_time;
  for (std::size_t k = 0; k < s.size() && !nodes.id.empty(); ++k)
    for (std::size_t a = 0; a < nodes.id.size(); ++a) {
      const double dist = norm(s.x[k] - (nodes.x[a] + nodes.v[a] * tau));
      if (dist < s.radius[k])
        f(k, s.radius[k] - dist, s.radius[k], s.radius[k], world.law(Interaction::kGrainNode));
    }
}
}  // namespace

Energies energies(const World& world) {
  const GrainState& s = world.grains();
  Energies e;
  for (std::size_t k = 0; k < s.size(); ++k) {
    e.translational += 0.5 * s.mass[k] * norm2(s.v[k]);
    e.rotational += 0.5 * s.inertia[k] * norm2(s.w[k]);
    e.potential -= s.mass[k] * dot(world.config().gravity, s.x[k]);
  }
  for_each_contact(world, [&](std::size_t, double xi, double r_eff, double, const ContactLaw& law) {
    e.elastic += hertz_elastic_energy(law, r_eff, xi);
  });
  return e;
}

OverlapPeak max_overlap_ratio(const World& world) {
  OverlapPeak peak;
  const GrainState& s = world.grains();
  for_each_contact(world, [&](std::size_t k, double xi, double, double r, const ContactLaw&) {
    if (xi / r > peak.ratio) peak = {xi / r, s.id[k]};
  });
  return peak;
}

std::vector<std::uint64_t> grains_outside(const World& world, const Box& d) {
  const GrainState& s = world.grains();
  std::vector<std::uint64_t> out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec3& x = s.x[k];
    if (x.x < d.lo.x || x.y < d.lo.y || x.z < d.lo.z || x.x > d.hi.x || x.y > d.hi.y ||
        x.z > d.hi.z)
      out.push_back(s.id[k]);
  }
  return out;
}

std::optional<Divergence> check_divergence(const World& world, const DivergenceLimits& limits,
                                           double reference_energy) {
  const GrainState& s = world.grains();
  const std::uint64_t step = world.step_count();
  std::ostringstream os;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double probe = norm2(s.x[k]) + norm2(s.v[k]) + norm2(s.w[k]);
    if (!std::isfinite(probe)) {
      os << "grain " << s.id[k] << " has a non-finite position or velocity at step " << step;
      return Divergence{s.id[k], step, "nan", os.str()};
    }
  }
  const OverlapPeak peak = max_overlap_ratio(world);
  if (peak.ratio > limits.max_overlap_ratio) {
    os << "grain " << peak.grain_id << " overlaps by xi/r = " << peak.ratio << " > "
       << limits.max_overlap_ratio << " at step " << step << "; reduce the time step";
    return Divergence{peak.grain_id, step, "overlap", os.str()};
  }
  if (std::isfinite(reference_energy)) {
    const double e = energies(world).total();
    const double scale = std::max(std::abs(reference_energy), 1e-300);
    if (e - reference_energy > limits.max_energy_growth * scale) {
      std::size_t fastest = 0;
      for (std::size_t k = 1; k < s.size(); ++k)
        if (s.mass[k] * norm2(s.v[k]) > s.mass[fastest] * norm2(s.v[fastest])) fastest = k;
      const std::uint64_t id = s.size() ? s.id[fastest] : 0;
      os << "total energy " << e << " J exceeds the reference " << reference_energy
         << " J by more than " << limits.max_energy_growth * 100.0 << " % at step " << step
         << " (most energetic grain " << id << "); reduce the time step";
      return Divergence{id, step, "energy growth", os.str()};
    }
  }
  if (limits.domain) {
    const auto out = grains_outside(world, *limits.domain);
    if (!out.empty()) {
      os << out.size() << " grain(s) left the domain at step " << step << ", first id "
         << out.front();
      return Divergence{out.front(), step, "left domain", os.str()};
    }
  }
  return std::nullopt;
}

}  // namespace dfb::dem
