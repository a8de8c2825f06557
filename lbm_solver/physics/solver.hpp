#pragma once
// The time loop of the LBM physics: owns a State, the lattice model and scratch buffers, picks
// the cheapest kernel the scene allows and accumulates the grain loads of a coupling window.
// No I/O, no clock: a driver calls set_grains() at a window start, advance(steps), then reads
// window_loads() and diagnostics().

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "lbm_solver/physics/diagnostics.hpp"
#include "lbm_solver/physics/free_surface.hpp"
#include "lbm_solver/physics/grains.hpp"
#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/state.hpp"
#include "lbm_solver/physics/sweep_general.hpp"

namespace dfb::lbm {

enum class Kernel { kPlainBox, kGeneral };

class Solver {
 public:
  // initial: fluid set up with the functions of geometry.hpp (finalize_fluid called).
  // Throws std::invalid_argument for invalid parameters or a grid/units mismatch.
  Solver(State initial, const ModelSpec& spec);

  // The state in the usual layout of f. An advance() with an odd number of in-place steps
  // leaves f in the pushed layout (state.hpp, f_index) for the next call to finish the pair;
  // state() then first brings it back (unpush: one pass over f, no physics changes, the next
  // step just starts a new pair). Per-window readers use grid(), flags(), masses(),
  // distributions() and density(), which leave the layout as it is. Take state() anew after
  // every advance() (a reference kept across one may see the pushed layout), and not from two
  // threads at once with other calls (it may rewrite f).
  const State& state() const {
    settle();
    return state_;
  }
  const Grid& grid() const { return state_.grid; }
  const std::vector<Cell>& flags() const { return state_.flag; }
  const std::vector<double>& masses() const { return state_.mass; }
  // The post-collision distributions of cell (x, y, z), wherever they lie.
  void distributions(int x, int y, int z, double f[kQ]) const {
    load_cell(state_, pushed_, x, y, z, f);
  }
  // Their sum, the cell's density; of cell index i (decoded: for the few cells of a list).
  double density(std::size_t i) const;
  // Replace the whole state (restart). The continuation is bit-identical to the run that
  // produced `s`, provided the same grains are set for the current window.
  void restore(const State& s);

  const LatticeModel& model() const { return model_; }
  const Units& units() const { return units_; }
  Kernel kernel() const;
  // The general kernel runs its steps in place in pairs (SweepMode::kPush then kLocal) rather
  // than between two arrays (same results, fewer bytes moved).
  // An odd number of them leaves the pair half done until the next advance() or state().
  bool in_place() const { return !plain_box_ && in_place_ok_ && allow_in_place_; }
  // Off: the general kernel steps between two arrays (the reference of the in-place tests, and
  // a same-process comparison for benchmarks). On by default.
  void allow_in_place(bool on);
  SweepFeatures features() const { return features_; }

  // Grains for the next window (SI); replaces the previous set and resets the load averages.
  // Positions stay fixed within the window; the rigid-body velocity field v + w x r is imposed.
  void set_grains(std::span<const GrainState> grains);
  void advance(int steps);
  // Per grain (in set_grains order): force and torque on the grain [N, N m], averaged over the
  // steps advanced since set_grains (zero if none).
  std::vector<GrainLoad> window_loads() const;
  std::int64_t steps_in_window() const { return window_steps_; }
  // The cells the current grains cover (set by set_grains).
  const GrainMap& grain_map() const { return map_; }

  // x_cut: Diagnostics::mass_upstream sums the cells x < x_cut (lattice index).
  Diagnostics diagnostics(int x_cut = 0) const {
    return diagnose(state_, model_, units_, pushed_, x_cut);
  }
  std::optional<Divergence> check(const DivergenceLimits& lim = {}) const;
  // diagnostics() and check() in one pass (the drivers' per-window call).
  Inspection inspect(const DivergenceLimits& lim = {}, int x_cut = 0) const {
    return lbm::inspect(state_, model_, units_, reference_mass_, lim, pushed_, x_cut);
  }
  double reference_mass() const { return reference_mass_; }

 private:
  void step(SweepMode mode = SweepMode::kTwoArrays);
  void refresh_features();
  void check_surface();
  void take_snapshot(bool pushed);
  // Brings f back to the usual layout if it is pushed.
  void settle() const;

  // mutable: state() const may change the layout of f (settle), never the values it stands for.
  mutable State state_;
  mutable bool pushed_ = false;  // f is in the pushed layout: the next in-place step is kLocal
  bool allow_in_place_ = true;
  Units units_;
  LatticeModel model_;
  SweepFeatures features_;
  bool plain_box_ = false;
  // No liquid cell touches a gas cell (what the in-place general sweep requires; convert_cells
  // keeps it), checked for the initial and every restored state.
  bool in_place_ok_ = false;
  // In-place sweeps: the cells whose own distributions are snapshotted (interface cells and
  // fluid cells next to outflow cells), per cell the snapshot index or -1, and the values.
  std::vector<std::size_t> near_outflow_, snap_cells_;
  std::vector<std::int32_t> snap_of_cell_;
  std::vector<double> snap_;  // snap_[k * kQ + q]
  // snap_next_: the cells' post-collision values from the last in-place sweep (valid if carry_).
  std::vector<double> snap_next_;
  std::vector<std::int32_t> snap_old_;
  std::vector<std::size_t> snap_scratch_, snap_gather_;
  std::vector<ConversionScratch::Site> snap_sites_;
  bool carry_ = false;
  bool map_valid_ = false;  // map_ was built for grains_' radii and positions
  std::vector<double> other_, rho_, row_outflow_;
  std::vector<int> axis_[3];
  ConversionScratch conversion_;
  std::vector<GrainState> grains_;
  GrainMap map_;
  std::vector<Vec3> slot_force_;
  std::vector<Vec3> force_sum_, torque_sum_;
  std::int64_t window_steps_ = 0;
  double reference_mass_ = 0;
};

}  // namespace dfb::lbm
