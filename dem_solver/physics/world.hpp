#pragma once
// The DEM system: grains, walls, contact laws, barrier nodes, and the time step.
// Driver protocol for one coupling window (see docs/dem.md, "API for the driver"):
//   set_external_loads(ids, F, T)          hydrodynamic loads, held for the window
//   repeat per DEM/shell exchange:
//     begin_exchange(nodes)                 shell nodes at the exchange time (move linearly)
//     advance(interval, dt)                 sub-steps
//     node_forces()                         impulse / interval on each node (equal & opposite)
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "dem_solver/physics/contact.hpp"
#include "dem_solver/physics/integrator.hpp"
#include "dem_solver/physics/neighbor.hpp"
#include "dem_solver/physics/state.hpp"
#include "dem_solver/physics/walls.hpp"

namespace dfb::dem {

enum class Interaction { kGrainGrain = 0, kGrainWall = 1, kGrainNode = 2 };

struct WorldConfig {
  Vec3 gravity{0.0, 0.0, -9.81};
  Integrator integrator = Integrator::kGear5;
  double skin_factor = 0.1;  ///< Verlet skin = skin_factor * largest radius.
  /// The reference twin (tests): the O(N^2) pair search, and every wall tried for every grain
  /// (no near-wall flags).
  bool brute_force_neighbours = false;
  /// Rows are sorted in space (slabs of cells of one grain diameter across the longest axis,
  /// world_order.cpp; ties by id) at the
  /// start of every step whose step count is a multiple of this (0: never), in systems of at
  /// least reorder_min_grains grains: list partners are then near in memory and the thread
  /// blocks compact in space. Ids stay the identity; the schedule depends only on the step
  /// count (and the order only on positions and ids), so restarts stay bit-identical.
  std::uint64_t reorder_interval = 1000;
  std::size_t reorder_min_grains = 1024;
  /// Systems of at least this many grains prefetch in the sweep (world_forces.cpp: it pays
  /// once the state leaves the cache). Changes no result: the tests compare both ways.
  std::size_t prefetch_min_grains = 16384;
};

/// Thrown by a step that meets a state it cannot continue from (criterion "nan": a grain
/// position is no longer finite); the message starts with the criterion and names the grain
/// and the step. The other criteria are checked between steps (check_divergence).
struct DivergenceError : std::runtime_error {
  DivergenceError(std::uint64_t grain, std::uint64_t at_step, std::string what_failed,
                  const std::string& message)
      : std::runtime_error(message),
        grain_id(grain),
        step(at_step),
        criterion(std::move(what_failed)) {}
  std::uint64_t grain_id = 0, step = 0;
  std::string criterion;
};

/// Shell contact nodes received at one exchange (structure of arrays, keyed by node id).
struct NodeSet {
  std::vector<std::uint64_t> id;
  std::vector<Vec3> x, v, normal;  ///< normal is carried for the driver; the law uses d.
};

/// Key of a grain-node friction spring.
struct NodeContactKey {
  std::uint64_t grain = 0, node = 0;
  friend bool operator==(const NodeContactKey&, const NodeContactKey&) = default;
};
struct NodeContactKeyHash {
  std::size_t operator()(const NodeContactKey& k) const {
    return std::hash<std::uint64_t>{}(k.grain * 0x9E3779B97F4A7C15ULL ^ k.node);
  }
};
using NodeSprings = std::unordered_map<NodeContactKey, Vec3, NodeContactKeyHash>;

class World {
 public:
  explicit World(const WorldConfig& cfg = {});

  /// Validates (std::invalid_argument naming the interaction, parameter, value and range).
  void set_contact_params(Interaction which, const ContactParams& p);
  const ContactLaw& law(Interaction which) const { return laws_[static_cast<int>(which)]; }
  const WorldConfig& config() const { return cfg_; }

  /// Adds a wall. `velocity`: a rigid translation at constant velocity, the wall's geometry
  /// being its position at t = 0; at time t it is shifted by velocity * t (wall_offset), and
  /// its contacts see the surface moving at `velocity` (damping and friction act on the
  /// velocity of the grain relative to the wall). Walls never rotate (world_walls.cpp).
  void add_wall(const Wall& w, const Vec3& velocity = {});
  /// Removes all walls (e.g. lifting the gate of a column collapse), and their loads.
  void clear_walls() { truncate_walls(0); }
  /// Keeps the first `count` walls (and their loads), removes the others.
  void truncate_walls(std::size_t count);
  const std::vector<Wall>& walls() const { return walls_; }
  const std::vector<Vec3>& wall_velocities() const { return wall_velocity_; }
  /// Displacement of wall i at time t since t = 0: velocity * t (a function of t alone, so a
  /// restarted run sees the walls where the run straight through does, bit for bit).
  Vec3 wall_offset(std::size_t i, double t) const { return wall_velocity_[i] * t; }

  /// What wall i received from the grains since reset_wall_loads() (or since it was added):
  /// impulse (N s, the sum over steps of -F dt, F the contact force on the grains) and normal
  /// impulse (sum of the contacts' normal force magnitudes F_n dt: the wall is pressed).
  struct WallLoad {
    Vec3 impulse;
    double normal_impulse = 0.0;
  };
  const std::vector<WallLoad>& wall_loads() const { return wall_loads_; }
  /// Zeroes the wall loads and starts their interval at the current time.
  void reset_wall_loads();
  double wall_load_time() const { return wall_load_time_; }
  /// Mean force on each wall since reset_wall_loads(): load / elapsed (zero if none elapsed),
  /// so the momentum the walls received is exact. normal: mean normal force.
  std::vector<WallLoad> wall_forces() const;
  /// Work done on the grains by the moving walls' contact forces since the start: sum over
  /// steps of the trapezoid (P_n + P_{n+1}) dt / 2 of P = sum over walls of v_wall . F (F on
  /// the grains; static walls do no work). For the energy balance.
  double wall_work() const { return wall_work_; }

  /// Adds grains; throws on radius/density <= 0 or a duplicate id.
  void add_grains(std::span<const GrainInit> grains);
  const GrainState& grains() const { return s_; }
  std::optional<std::size_t> index_of(std::uint64_t id) const;
  /// Removes the given grains (e.g. lost through an open boundary); their springs are dropped.
  void remove_grains(std::span<const std::uint64_t> ids);

  /// Hydrodynamic force/torque per grain id, held until the next call. Unknown id: throws.
  void set_external_loads(std::span<const std::uint64_t> ids, std::span<const Vec3> force,
                          std::span<const Vec3> torque);

  /// Starts a DEM/shell exchange interval at the current time with these nodes; positions
  /// evolve as x + v (t - t_exchange). Resets the node impulses.
  void begin_exchange(const NodeSet& nodes);
  const NodeSet& nodes() const { return nodes_; }
  /// Force on each node (order of nodes().id) averaged over the time stepped since
  /// begin_exchange: impulse / elapsed, so the momentum exchanged is exact.
  std::vector<Vec3> node_forces() const;

  void step(double dt);
  /// `count` steps of dt. Same result as calling step(dt) `count` times, bit for bit, but
  /// faster: the predictor of each next step runs in the corrector pass of the step before
  /// (one pass over the grain state per step instead of two).
  void step_n(std::uint64_t count, double dt);
  /// n = ceil(duration / dt_max) equal sub-steps of duration / n.
  void advance(double duration, double dt_max);

  double time() const { return time_; }
  std::uint64_t step_count() const { return steps_; }
  const PairList& pairs() const { return pairs_; }
  std::size_t grain_contact_count() const { return n_grain_contacts_; }
  std::size_t wall_contact_count() const { return n_wall_contacts_; }
  std::size_t node_contact_count() const { return springs_.size(); }
  const NodeSprings& node_springs() const { return springs_; }
  /// Work done on the grains by the barrier nodes' contact forces and torques since the start,
  /// sum over steps of the trapezoid (P_n + P_{n+1}) dt / 2, P = sum F.v + T.w over the node
  /// contacts at the state where the forces are evaluated (for the energy balance).
  double node_work() const { return node_work_; }

  /// Everything for a bit-identical restart (used by checkpoint.cpp).
  struct Internal {
    double time = 0.0;
    std::uint64_t steps = 0;
    bool primed = false;
    double exchange_time = 0.0;
    double node_work = 0.0, node_power = 0.0;  ///< diagnostics (energy balance)
  };
  Internal internal() const {
    return {time_, steps_, primed_, exchange_time_, node_work_, node_power_};
  }
  void restore(const GrainState& s, const NodeSprings& springs, const NodeSet& nodes,
               const std::vector<Vec3>& node_impulse, const Internal& in);
  const std::vector<Vec3>& node_impulse() const { return node_impulse_; }
  /// Wall accumulators (checkpoint): loads (one per wall present), load interval start, work
  /// and the power at the last step. Throws if `loads` does not have one entry per wall.
  struct WallInternal {
    std::vector<WallLoad> loads;
    double load_time = 0.0, work = 0.0, power = 0.0;
  };
  WallInternal wall_internal() const {
    return {wall_loads_, wall_load_time_, wall_work_, wall_power_};
  }
  void restore_walls(const WallInternal& in);

 private:
  void rebuild_neighbours();
  /// Whether the list must be rebuilt before the force evaluation (measures the displacements
  /// when their bound cannot decide).
  bool needs_rebuild();
  /// Adds a step's largest |component| of a position increment to the displacement bound.
  void note_displacement(double dmax);
  /// Predictor over all grains; adds the step's largest increment to the displacement bound.
  void predict_all(double dt);
  double max_displacement2() const;
  /// Forces at the current (predicted) state, then the corrector (or, when priming, only the
  /// accelerations). dt advances the springs. predict_next > 0: also predicts each grain for
  /// the next step of that length right after its corrector.
  void forces_and_correct(double dt, bool apply_corrector, double predict_next);
  void node_forces_step(double dt);
  /// Wall bookkeeping around the grain sweep (world_walls.cpp): the walls' offsets at the time
  /// of the force evaluation, per-block load sums; then the loads and the work of the step.
  void begin_wall_step(double dt, int blocks);
  void end_wall_step(double dt);
  /// Sets near_wall_ from the positions at the list build and the walls' offsets of this step,
  /// unless the flags still hold (world_walls.cpp).
  void refresh_wall_flags();
  void build_partition(int threads);
  /// Pair forces and per-grain pass over grains [b0, b1) (see world_forces.cpp).
  struct SweepCounts {
    std::size_t grain = 0, wall = 0;
    double dmax = 0.0;  ///< largest |component| of a predicted position increment
  };
  /// corrector null: priming (accelerations only); next non-null: predict each grain after it.
  SweepCounts sweep(int block, double dt, const StepFactors* corrector, const StepFactors* next);
  /// Evaluates cross pairs [c_begin, c_end); returns the touching count.
  std::size_t cross_pairs(std::uint32_t c_begin, std::uint32_t c_end);
  void rebuild_index();
  bool reorder_due() const;
  void reorder_rows();  ///< see WorldConfig::reorder_interval (world_order.cpp)

  WorldConfig cfg_;
  ContactLaw laws_[3];
  std::vector<Wall> walls_;
  std::vector<Vec3> wall_velocity_;
  std::vector<WallLoad> wall_loads_;
  double wall_load_time_ = 0.0, wall_work_ = 0.0, wall_power_ = 0.0;
  // per step: offsets at the evaluation time; the wall contacts of each thread block in grain
  // order (wall, force on the grain, normal force), summed in block order after the sweep, so
  // every wall's sum runs over its contacts in grain order whatever the blocks
  struct WallHit {
    std::uint32_t wall = 0;
    Vec3 force;
    double normal = 0.0;
  };
  std::vector<Vec3> wall_shift_;
  std::vector<std::vector<WallHit>> wall_hits_;
  // Per grain: whether it may touch a wall before the list is rebuilt (refresh_wall_flags);
  // the walls' offsets when the flags were set. The sweep skips the walls of the others.
  std::vector<unsigned char> near_wall_;
  std::vector<Vec3> flag_shift_;
  bool wall_flags_valid_ = false;
  GrainState s_;
  std::unordered_map<std::uint64_t, std::size_t> index_;

  // neighbour list (rebuilt from the state; not part of a checkpoint): pairs sorted by (i, j),
  // row_start_[k] the first pair with i = k
  PairList pairs_;
  std::vector<std::uint32_t> row_start_;
  std::vector<Vec3> x_at_build_;
  double skin_ = 0.0;
  // Upper bound on the largest |x - x_at_build| (sum of the steps' largest increments since the
  // build or the last measurement; needs_rebuild), and the rounding slack added per step.
  double disp_bound_ = 0.0, disp_slack_ = 0.0;
  bool list_valid_ = false;
  std::vector<double> inv_mass_, inv_inertia_;  // per grain, at rebuild
  // Force and torque sums of the grains in play in the pass in progress, grain q in slot
  // q & (size - 1) of its thread block's ring (a power of two that spans the block's longest
  // reach from a grain to its partners, build_partition): the sums stay in cache instead of
  // making a round trip to memory per grain and step.
  struct SumSlot {
    Vec3 f, t;
  };
  std::vector<std::vector<SumSlot>> ring_;
  // Thread partition: block b = grains [block_[b], block_[b+1]). Pairs whose j lies in a later
  // block ("cross" pairs, c = 0..) are evaluated first and stored; cross_in_ lists, per grain
  // (CSR cross_in_start_), the cross pairs arriving at it, in increasing partner order.
  int part_threads_ = 0;
  bool part_valid_ = false;
  std::vector<std::size_t> block_;
  std::vector<std::uint32_t> cross_pair_, cross_block_start_, cross_in_start_, cross_in_;
  std::vector<Vec3> cross_f_, cross_ti_, cross_tj_;
  std::vector<unsigned char> cross_touch_;

  // nodes and their springs
  NodeSet nodes_;
  std::vector<Vec3> node_impulse_;
  double exchange_time_ = 0.0;
  NodeSprings springs_;

  std::vector<Vec3> nf_, nt_;  // node contact force/torque per grain (if any nodes)
  bool has_node_forces_ = false;
  // Whether any grain has a nonzero external load (set_external_loads, restore): the sweep
  // reads the loads only then (a zero load adds nothing).
  bool has_ext_loads_ = false;
  void note_external_loads();
  double node_work_ = 0.0, node_power_ = 0.0;  // see node_work(); power at the last step
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  bool primed_ = false;
  std::size_t n_grain_contacts_ = 0, n_wall_contacts_ = 0;
};

}  // namespace dfb::dem
