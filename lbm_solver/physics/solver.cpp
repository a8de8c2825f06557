#include "lbm_solver/physics/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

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
  check_surface();
  reference_mass_ = lattice_mass(state_) + state_.outflow_mass;
}

void Solver::check_surface() {
  const Grid& g = state_.grid;
  in_place_ok_ = true;
  near_outflow_.clear();
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t i = g.index(x, y, z);
        const Cell c = state_.flag[i];
        if (c == Cell::kWall || c == Cell::kOutflow) continue;
        bool gas = false, outflow = false;
        for_each_neighbour(g, x, y, z, [&](int, std::size_t nb) {
          gas = gas || state_.flag[nb] == Cell::kGas;
          outflow = outflow || state_.flag[nb] == Cell::kOutflow;
        });
        if (c == Cell::kLiquid && gas) in_place_ok_ = false;
        if (outflow) near_outflow_.push_back(i);
      }
  snap_of_cell_.assign(in_place_ok_ ? g.cells() : 0, -1);
  snap_cells_.clear();
  carry_ = false;
}

void Solver::take_snapshot(bool pushed) {
  // The cells: the interface cells in index order, then the liquid cells next to outflow cells.
  const Grid& g = state_.grid;
  const Cell* fl = state_.flag.data();
  std::vector<std::size_t>& cells = snap_scratch_;
  cells.clear();
  if (features_.free_surface) {
    collect_interface(state_, snap_sites_);
    for (const ConversionScratch::Site& c : snap_sites_) cells.push_back(c.idx);
  }
  for (std::size_t c : near_outflow_)
    if (fl[c] == Cell::kLiquid) cells.push_back(c);
  // Most of them had a snapshot in the last step, which kept their new values (snap_next_):
  // those the conversions did not change are copied from there. The others (new interface
  // cells) are gathered from the distributions.
  // (Also when the scene has no free surface any more: the last conversions may have changed
  // cells next to outflow cells. Entries of an older call only cost a gather.)
  if (carry_)
    for (std::size_t c : conversion_.changed) snap_of_cell_[c] = -1;
  const std::size_t count = cells.size();
  snap_old_.resize(count);
  for (std::size_t k = 0; k < count; ++k) snap_old_[k] = carry_ ? snap_of_cell_[cells[k]] : -1;
  for (std::size_t c : snap_cells_) snap_of_cell_[c] = -1;
  snap_cells_.swap(cells);
  snap_.resize(count * kQ);
  snap_gather_.clear();
  for (std::size_t k = 0; k < count; ++k) {
    snap_of_cell_[snap_cells_[k]] = std::int32_t(k);
    if (snap_old_[k] < 0) snap_gather_.push_back(k);
  }
  // (Cell-major, snap_[k * kQ + q]: the sweep reads and writes a cell's 19 values together.)
  for (std::size_t k = 0; k < count; ++k)
    if (snap_old_[k] >= 0)
      std::memcpy(snap_.data() + k * kQ, snap_next_.data() + std::size_t(snap_old_[k]) * kQ,
                  sizeof(double) * kQ);
  snap_next_.resize(count * kQ);
  // Gathered direction by direction (cell by cell, the 19 arrays made it latency-bound), the
  // cells prefetched ahead so that their misses overlap.
  const double* f = state_.f.data();
  for (int q = 0; q < kQ; ++q) {
    double* out = snap_.data() + q;
    auto at = [&](std::size_t k) { return f_index(g, pushed, q, snap_cells_[k]); };
    constexpr std::size_t kAhead = 8;
    const std::size_t m = snap_gather_.size();
    for (std::size_t j = 0; j < m; ++j) {
      if (j + kAhead < m) __builtin_prefetch(f + at(snap_gather_[j + kAhead]));
      out[snap_gather_[j] * kQ] = f[at(snap_gather_[j])];
    }
  }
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

void Solver::settle() const {
  if (!pushed_) return;
  unpush(state_);
  pushed_ = false;
}

void Solver::allow_in_place(bool on) {
  settle();
  allow_in_place_ = on;
}

double Solver::density(std::size_t i) const {
  const Grid& g = state_.grid;
  const std::size_t nx = std::size_t(g.nx), ny = std::size_t(g.ny);
  double f[kQ];
  distributions(int(i % nx), int(i / nx % ny), int(i / (nx * ny)), f);
  double r = 0;
  for (int q = 0; q < kQ; ++q) r += f[q];
  return r;
}

void Solver::restore(const State& s) {
  if (s.grid.nx != state_.grid.nx || s.grid.ny != state_.grid.ny || s.grid.nz != state_.grid.nz)
    throw std::invalid_argument("restore: state grid differs from the solver grid");
  if (s.f.size() != kQ * s.grid.stride() || s.flag.size() != s.grid.cells())
    throw std::invalid_argument("restore: state arrays do not match the grid size");
  state_ = s;
  pushed_ = false;
  other_ = state_.f;
  map_valid_ = false;  // the wall flags may differ
  refresh_features();
  check_surface();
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
  if (!in_place()) settle();  // the other sweeps read the usual layout
  if (plain_box_) {
    // AA pattern: two steps in place on one array per call (sweep_box_aa.hpp), which leaves
    // state_.f in the usual layout. An odd last step takes the two-array kernel; both give the
    // same bits, so how a run is cut into advance() calls changes no result.
    for (; i + 2 <= steps; i += 2) {
      sweep_box_aa_pair(state_.grid, model_, state_.f.data());
      state_.step += 2;
    }
  } else if (in_place()) {
    // The same for the general sweep (sweep_general.hpp, SweepMode), every step in place: a
    // kPush step sends the values on in place, the conversions run on that layout, the kLocal
    // step brings them back. A pair may span two calls (pushed_): one step per coupling window
    // runs in place too. Bit for bit the two-array steps.
    for (; i < steps; ++i) step(pushed_ ? SweepMode::kLocal : SweepMode::kPush);
  }
  for (; i < steps; ++i) step();
}

void Solver::step(SweepMode mode) {
  if (plain_box_) {
    sweep_box(state_.grid, model_, state_.f.data(), other_.data());
    state_.f.swap(other_);
    ++state_.step;
    return;
  }
  std::fill(slot_force_.begin(), slot_force_.end(), Vec3{});
  const bool in_place = mode != SweepMode::kTwoArrays;
  if (in_place) take_snapshot(mode == SweepMode::kLocal);
  SweepInput in;
  in.mode = mode;
  in.grid = &state_.grid;
  in.model = &model_;
  in.fin = state_.f.data();
  in.fout = in_place ? state_.f.data() : other_.data();
  in.snap_of_cell = snap_of_cell_.data();
  in.snap = snap_.data();
  in.snap_next = snap_next_.data();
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
  if (in_place) pushed_ = mode == SweepMode::kPush;
  if (in.in_place_violations > 0)
    throw std::logic_error("LBM: " + std::to_string(in.in_place_violations) +
                           " liquid cells touch gas cells at step " + std::to_string(state_.step) +
                           "; the in-place sweep requires interface cells between them "
                           "(internal error of the free-surface conversions)");
  carry_ = in_place;  // snap_next_ holds the new values of the snapshot cells
  if (!in_place) state_.f.swap(other_);
  for (double r : row_outflow_) state_.outflow_mass += r;
  state_.clamp_low += in.clamp_low;
  state_.clamp_high += in.clamp_high;
  if (features_.free_surface)
    convert_cells(state_, other_, rho_, model_, conversion_, mode == SweepMode::kPush);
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
  return check_divergence(state_, model_, reference_mass_, lim, pushed_);
}

}  // namespace dfb::lbm
