#include "lbm_solver/physics/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "lbm_solver/physics/free_surface.hpp"
#include "lbm_solver/physics/sweep_box.hpp"
#include "lbm_solver/physics/sweep_box_aa.hpp"

namespace dfb::lbm {

// Per-slot passes over the grain cells run in parallel from this many slots on: below, a fork
// and join costs more than the pass (microseconds on a quiet machine, far more on a loaded one,
// where a thread waits for a core).
constexpr std::size_t kParallelSlots = std::size_t(1) << 17;

Solver::Solver(State initial, const ModelSpec& spec)
    : state_(std::move(initial)), units_(spec.units), model_(make_lattice_model(spec)) {
  validate(state_.grid);
  if (std::abs(state_.grid.dx - units_.dx()) > 1e-12 * units_.dx())
    throw std::invalid_argument("grid.dx differs from units.dx; build both from the same dx");
  const std::size_t n = state_.grid.cells();
  if (state_.f.size() != kQ * state_.grid.stride() || state_.flag.size() != n ||
      state_.mass.size() != n || state_.fill.size() != n || state_.wall_tag.size() != n)
    throw std::invalid_argument("state arrays do not match the grid size");
  other_ = state_.f;
  rho_.assign(n, 1.0);
  row_outflow_.assign(std::size_t(state_.grid.ny) * state_.grid.nz, 0.0);
  const int dims[3] = {state_.grid.nx, state_.grid.ny, state_.grid.nz};
  for (int a = 0; a < 3; ++a) axis_[a] = axis_table(dims[a], state_.grid.periodic[a]);
  refresh_features();
  reference_mass_ = lattice_mass(state_) + state_.outflow_mass;
}

void Solver::refresh_features() {
  // One pass over the flags, eight at a time, that stops at the first gas or interface cell
  // (run at every set_grains, i.e. every coupling window).
  const Cell* fl = state_.flag.data();
  const std::size_t n = state_.flag.size();
  bool gas_or_interface = false, all_liquid = true;
  constexpr std::uint64_t kOnes = 0x0101010101010101ULL, kHigh = 0x8080808080808080ULL;
  std::size_t i = 0;
  for (; i + 8 <= n && !gas_or_interface; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, fl + i, 8);
    all_liquid = all_liquid && w == kOnes;
    // A byte in {0 (gas), 2 (interface)} is zero once bit 1 is cleared.
    const std::uint64_t t = w & ~(2 * kOnes);
    gas_or_interface = ((t - kOnes) & ~t & kHigh) != 0;
  }
  for (; i < n && !gas_or_interface; ++i) {
    all_liquid = all_liquid && fl[i] == Cell::kLiquid;
    gas_or_interface = fl[i] == Cell::kGas || fl[i] == Cell::kInterface;
  }
  features_.free_surface = gas_or_interface;
  features_.rheology = model_.rheology.kind != RheologyKind::kNewtonian;
  features_.grains = !map_.cell.empty();
  const Grid& g = state_.grid;
  plain_box_ = !gas_or_interface && all_liquid && g.periodic[0] && g.periodic[1] && g.periodic[2] &&
               !features_.rheology && !features_.grains;
}

Kernel Solver::kernel() const {
  return plain_box_ ? Kernel::kPlainBox : Kernel::kGeneral;
}

void Solver::restore(const State& s) {
  if (s.grid.nx != state_.grid.nx || s.grid.ny != state_.grid.ny || s.grid.nz != state_.grid.nz)
    throw std::invalid_argument("restore: state grid differs from the solver grid");
  if (s.f.size() != kQ * s.grid.stride() || s.flag.size() != s.grid.cells())
    throw std::invalid_argument("restore: state arrays do not match the grid size");
  state_ = s;
  other_ = state_.f;
  map_valid_ = false;  // the wall flags may differ
  refresh_features();
}

void Solver::set_grains(std::span<const GrainState> grains) {
  // The cells a grain covers depend on its radius and position (and on the wall flags, which
  // only restore() changes): a set with the same geometry as the last one, as a packed bed at
  // rest or a driver that re-sends the same grains, keeps the map and only gets new velocities.
  const bool same = map_valid_ && grains.size() == grains_.size() &&
                    std::equal(grains.begin(), grains.end(), grains_.begin(),
                               [](const GrainState& a, const GrainState& b) {
                                 return a.radius == b.radius && a.position.x == b.position.x &&
                                        a.position.y == b.position.y &&
                                        a.position.z == b.position.z;
                               });
  auto eq = [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  // Velocities and ids too: the very grains of the last call (a bed at rest re-sent every
  // window), already validated and with the slot velocities in place.
  const bool identical = same && std::equal(grains.begin(), grains.end(), grains_.begin(),
                                            [&](const GrainState& a, const GrainState& b) {
                                              return a.id == b.id && eq(a.velocity, b.velocity) &&
                                                     eq(a.angular_velocity, b.angular_velocity);
                                            });
  if (same && !identical) {
    update_grain_velocities(units_, grains, map_);  // validates first, may throw
  } else if (!same) {
    map_valid_ = false;
    map_grains(state_.grid, state_.flag, units_, grains, map_);  // validates first, may throw
    map_valid_ = true;
  }
  grains_.assign(grains.begin(), grains.end());
  slot_force_.assign(map_.cell.size(), Vec3{});
  force_sum_.assign(grains_.size(), Vec3{});
  torque_sum_.assign(grains_.size(), Vec3{});
  window_steps_ = 0;
  refresh_features();
}

void Solver::advance(int steps) {
  if (steps < 0) throw std::invalid_argument("advance: steps must be >= 0");
  int i = 0;
  if (plain_box_) {
    // AA pattern: two steps in place on one array per call (sweep_box_aa.hpp), which leaves
    // state_.f in the usual layout. An odd last step takes the two-array kernel; both give the
    // same bits, so how a run is cut into advance() calls changes no result.
    for (; i + 2 <= steps; i += 2) {
      sweep_box_aa_pair(state_.grid, model_, state_.f.data());
      state_.step += 2;
    }
  }
  for (; i < steps; ++i) step();
}

void Solver::step() {
  if (plain_box_) {
    sweep_box(state_.grid, model_, state_.f.data(), other_.data());
    state_.f.swap(other_);
    ++state_.step;
    return;
  }
  std::fill(slot_force_.begin(), slot_force_.end(), Vec3{});
  SweepInput in;
  in.grid = &state_.grid;
  in.model = &model_;
  in.fin = state_.f.data();
  in.fout = other_.data();
  in.flag = state_.flag.data();
  in.wall_tag = state_.wall_tag.data();
  in.wall_velocity = state_.wall_velocity.data();
  in.mass = state_.mass.data();
  in.fill = state_.fill.data();
  in.rho_out = rho_.data();
  in.grain_slot = map_.slot_of_cell.empty() ? nullptr : map_.slot_of_cell.data();
  in.slot_velocity = map_.velocity.data();
  in.slot_force = slot_force_.data();
  in.row_outflow = row_outflow_.data();
  for (int a = 0; a < 3; ++a) in.axis[a] = &axis_[a];
  sweep_general(in, features_);
  state_.f.swap(other_);
  for (double r : row_outflow_) state_.outflow_mass += r;
  state_.clamp_low += in.clamp_low;
  state_.clamp_high += in.clamp_high;
  if (features_.free_surface) convert_cells(state_, other_, rho_, model_, conversion_);
  if (features_.grains) {
    // Per grain over its slots in order (GrainMap::slots: increasing cell index, the canonical
    // layout): the same sums, in the same order, whatever the number of threads and however the
    // map was built. Summed in lattice units and converted once per grain (linear).
    const std::int64_t ng = std::int64_t(grains_.size());
#pragma omp parallel for schedule(static) if (map_.cell.size() >= kParallelSlots)
    for (std::int64_t i = 0; i < ng; ++i) {
      Vec3 ps{}, ts{};
      for (std::int32_t j = map_.first[i]; j < map_.first[i + 1]; ++j) {
        const std::size_t k = std::size_t(map_.slots[j]);
        const Vec3 p = slot_force_[k], r = map_.arm[k];
        ps = {ps.x + p.x, ps.y + p.y, ps.z + p.z};
        ts = {ts.x + r.y * p.z - r.z * p.y, ts.y + r.z * p.x - r.x * p.z,
              ts.z + r.x * p.y - r.y * p.x};
      }
      // The grain gets -p: F = -sum p, T = -sum r x p.
      const Vec3 f = force_sum_[i], t = torque_sum_[i];
      force_sum_[i] = {f.x - units_.force_to_si(ps.x), f.y - units_.force_to_si(ps.y),
                       f.z - units_.force_to_si(ps.z)};
      torque_sum_[i] = {t.x - units_.force_to_si(ts.x), t.y - units_.force_to_si(ts.y),
                        t.z - units_.force_to_si(ts.z)};
    }
    ++window_steps_;
  }
  ++state_.step;
}

std::vector<GrainLoad> Solver::window_loads() const {
  std::vector<GrainLoad> out(grains_.size());
  const double inv = window_steps_ > 0 ? 1.0 / double(window_steps_) : 0.0;
  for (std::size_t i = 0; i < grains_.size(); ++i) {
    out[i].id = grains_[i].id;
    out[i].force = {force_sum_[i].x * inv, force_sum_[i].y * inv, force_sum_[i].z * inv};
    out[i].torque = {torque_sum_[i].x * inv, torque_sum_[i].y * inv, torque_sum_[i].z * inv};
  }
  return out;
}

std::optional<Divergence> Solver::check(const DivergenceLimits& lim) const {
  return check_divergence(state_, model_, reference_mass_, lim);
}

}  // namespace dfb::lbm
