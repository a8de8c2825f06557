#include "dem_solver/physics/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dem_solver/physics/parallel.hpp"

namespace dfb::dem {

namespace {
const char* kInteractionName[3] = {"grain_grain", "grain_wall", "grain_node"};
}

World::World(const WorldConfig& cfg) : cfg_(cfg) {
  if (!(cfg.skin_factor >= 0.0))
    throw std::invalid_argument(
        range_message("WorldConfig", "skin_factor", cfg.skin_factor, "[0, inf)"));
  ContactParams node;
  node.tangential = TangentialModel::kSpring;
  laws_[0] = make_contact_law(ContactParams{}, kInteractionName[0]);
  laws_[1] = make_contact_law(ContactParams{}, kInteractionName[1]);
  laws_[2] = make_contact_law(node, kInteractionName[2]);
}

void World::set_contact_params(Interaction which, const ContactParams& p) {
  const int k = static_cast<int>(which);
  if (which != Interaction::kGrainNode && p.tangential == TangentialModel::kSpring)
    throw std::invalid_argument(std::string(kInteractionName[k]) +
                                ".tangential = spring is not supported (only grain_node "
                                "contacts keep springs); use viscous");
  laws_[k] = make_contact_law(p, kInteractionName[k]);
  list_valid_ = false;  // per-pair constants (kappa) are cached at rebuild
}

void World::add_grains(std::span<const GrainInit> grains) {
  const std::size_t n0 = s_.size();
  for (const auto& g : grains) {
    if (!(g.radius > 0.0))
      throw std::invalid_argument(
          range_message("grain " + std::to_string(g.id), "radius", g.radius, "(0, inf) m"));
    if (!(g.density > 0.0))
      throw std::invalid_argument(
          range_message("grain " + std::to_string(g.id), "density", g.density, "(0, inf) kg/m^3"));
    if (index_.count(g.id))
      throw std::invalid_argument("grain id " + std::to_string(g.id) + " is already in use");
    index_[g.id] = s_.size();
    s_.resize(s_.size() + 1);
    const std::size_t k = s_.size() - 1;
    s_.id[k] = g.id;
    s_.radius[k] = g.radius;
    s_.mass[k] = g.density * 4.0 / 3.0 * std::numbers::pi * g.radius * g.radius * g.radius;
    s_.inertia[k] = 0.4 * s_.mass[k] * g.radius * g.radius;
    s_.x[k] = g.x;
    s_.v[k] = g.v;
    s_.w[k] = g.w;
  }
  if (s_.size() != n0) {
    list_valid_ = false;
    primed_ = false;  // new grains need their initial accelerations
  }
}

std::optional<std::size_t> World::index_of(std::uint64_t id) const {
  const auto it = index_.find(id);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

void World::rebuild_index() {
  index_.clear();
  for (std::size_t k = 0; k < s_.size(); ++k) index_[s_.id[k]] = k;
}

void World::remove_grains(std::span<const std::uint64_t> ids) {
  std::vector<unsigned char> drop(s_.size(), 0);
  for (auto id : ids)
    if (auto k = index_of(id)) drop[*k] = 1;
  std::size_t out = 0;
  for (std::size_t k = 0; k < s_.size(); ++k) {
    if (drop[k]) continue;
    if (out != k) s_.move_row(k, out);
    ++out;
  }
  s_.resize(out);
  for (auto it = springs_.begin(); it != springs_.end();)
    it = std::find(ids.begin(), ids.end(), it->first.grain) != ids.end() ? springs_.erase(it)
                                                                         : std::next(it);
  rebuild_index();
  list_valid_ = false;
}

void World::set_external_loads(std::span<const std::uint64_t> ids, std::span<const Vec3> force,
                               std::span<const Vec3> torque) {
  if (force.size() != ids.size() || torque.size() != ids.size())
    throw std::invalid_argument("set_external_loads: ids, force and torque differ in length");
  for (std::size_t k = 0; k < s_.size(); ++k) s_.ext_force[k] = s_.ext_torque[k] = {};
  for (std::size_t m = 0; m < ids.size(); ++m) {
    const auto k = index_of(ids[m]);
    if (!k)
      throw std::invalid_argument("set_external_loads: unknown grain id " + std::to_string(ids[m]));
    s_.ext_force[*k] = force[m];
    s_.ext_torque[*k] = torque[m];
  }
  note_external_loads();
}

void World::note_external_loads() {
  auto zero = [](const Vec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; };
  has_ext_loads_ = !std::all_of(s_.ext_force.begin(), s_.ext_force.end(), zero) ||
                   !std::all_of(s_.ext_torque.begin(), s_.ext_torque.end(), zero);
}

void World::begin_exchange(const NodeSet& nodes) {
  const std::size_t m = nodes.id.size();
  if (nodes.x.size() != m || nodes.v.size() != m ||
      (nodes.normal.size() != m && !nodes.normal.empty()))
    throw std::invalid_argument("begin_exchange: node id, x, v, normal differ in length");
  nodes_ = nodes;
  exchange_time_ = time_;
  node_impulse_.assign(m, Vec3{});
}

std::vector<Vec3> World::node_forces() const {
  const double elapsed = time_ - exchange_time_;
  std::vector<Vec3> f(node_impulse_.size());
  if (elapsed <= 0.0) return f;
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = node_impulse_[k] * (1.0 / elapsed);
  return f;
}

void World::step(double dt) {
  step_n(1, dt);
}

void World::step_n(std::uint64_t count, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument(range_message("World::step", "dt", dt, "(0, inf) s"));
  if (count == 0) return;
  if (!primed_) {
    // Initial accelerations at t (no history is advanced: dt = 0, impulses unchanged).
    disp_bound_ = std::numeric_limits<double>::infinity();  // unknown: measured before use
    forces_and_correct(0.0, false, 0.0);
    primed_ = true;
  }
  predict_all(dt);
  for (std::uint64_t k = 0; k < count; ++k) {
    if (reorder_due()) reorder_rows();
    // All but the last step also predict the next one (same dt) in their corrector pass; the
    // state seen outside step_n is therefore always a corrected one.
    forces_and_correct(dt, true, k + 1 < count ? dt : 0.0);
    time_ += dt;
    ++steps_;
  }
}

void World::advance(double duration, double dt_max) {
  if (!(duration >= 0.0) || !(dt_max > 0.0))
    throw std::invalid_argument("World::advance: duration must be >= 0 and dt_max > 0");
  const auto n = static_cast<long>(std::ceil(duration / dt_max - 1e-9));
  if (n <= 0) return;
  step_n(static_cast<std::uint64_t>(n), duration / static_cast<double>(n));
}

void World::restore(const GrainState& s, const NodeSprings& springs, const NodeSet& nodes,
                    const std::vector<Vec3>& node_impulse, const Internal& in) {
  s_ = s;
  springs_ = springs;
  nodes_ = nodes;
  node_impulse_ = node_impulse;
  time_ = in.time;
  steps_ = in.steps;
  primed_ = in.primed;
  exchange_time_ = in.exchange_time;
  node_work_ = in.node_work;
  node_power_ = in.node_power;
  note_external_loads();
  rebuild_index();
  list_valid_ = false;
}

}  // namespace dfb::dem
