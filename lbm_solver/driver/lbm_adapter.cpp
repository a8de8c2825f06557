// The LBM role: the scene's fluid (lbm_scene.cpp) advanced by the physics library, with the
// grains of each window immersed and their loads returned to the DEM.
//
// The load returned per grain is the library's immersed-boundary load minus the weight of the
// fluid in the cells the grain covers: -g sum(rho_cell dx^3). The library relaxes the fluid
// inside a grain to the grain's velocity, so its load contains that fluid's weight (+rho g per
// covered cell and step, see docs/lbm.md section 6) while the grain's real load is the pressure
// and viscous stress on its surface. Subtracting the weight gives exactly that: a grain at rest
// in still fluid gets the buoyancy rho_f V_cells |g| upwards and nothing along a free slope,
// and no DEM needs to know about the fluid. Grains that cover no cell centre (radius below
// about dx/2) are not resolved: they get no load and are counted (figure unresolved_grains).
#include "lbm_solver/driver/lbm_adapter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/error/error.hpp"
#include "common/io/state_file.hpp"
#include "common/log/log.hpp"
#include "common/participant/solver.hpp"
#include "common/scene/scene.hpp"
#include "lbm_solver/driver/lbm_fields.hpp"
#include "lbm_solver/driver/lbm_scene.hpp"
#include "lbm_solver/physics/solver.hpp"

namespace dfb::lbm {
namespace {

using Lattice = lbm::Solver;  // participant::Solver is the base class below

Vec3 at3(const std::vector<double>& v, std::size_t i) {
  return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}

class LbmSolver : public participant::Solver {
 public:
  std::string program() const override { return "lbm_solver"; }
  std::vector<std::string> capabilities() const override { return {"checkpoint"}; }

  participant::TimeStep configure(const participant::ConfigureContext& ctx,
                                  data::Payload&) override {
    SceneFluid sf = build_fluid(ctx.scene.root());
    for (const auto& n : sf.notes) log::info("lbm: " + n);
    gravity_ = sf.spec.gravity;
    try {
      solver_.emplace(std::move(sf.state), sf.spec);
    } catch (const std::invalid_argument& e) {
      throw SceneError(fmt::format("{}: {}", ctx.scene.root().where("fluid"), e.what()));
    }
    const auto fluid = ctx.scene.root().section("fluid");
    step_ = {sf.step.dt, fmt::format("{} (u_max {} m/s, Mach <= {}, dx {} m)", sf.step.limit,
                                     fluid.number("max_speed"), fluid.number("mach_max"),
                                     solver_->units().dx())};
    with_grains_ = ctx.coupled("lbm-dem");
    if (const auto x = scene::retention_x(ctx.scene.root())) {
      // The cells whose centres lie upstream of the plane x = x: centre of cell i at i + 1/2.
      const Grid& g = solver_->grid();
      const double cut = (*x - g.origin.x) / g.dx - 0.5;
      const double c = std::ceil(cut);  // clamped as a double (a NaN or huge x gives 0 or nx)
      retention_cut_ = c >= 0 ? static_cast<int>(std::min(c, double(g.nx))) : 0;
    }
    output_dir_ = ctx.output_dir;
    log::info(fmt::format("lbm: time step {:.6g} s set by {}; kernel {}", step_.dt, step_.criterion,
                          solver_->kernel() == Kernel::kPlainBox ? "plain box" : "general"));
    return step_;
  }

  void advance(const participant::Interval& iv, const data::Payload& in,
               data::Payload& out) override {
    Lattice& s = *solver_;
    const double dt = s.units().dt();
    if (std::abs(iv.dt() - dt) > 1e-9 * dt)
      throw SolverError(fmt::format("asked for steps of {:.9g} s; the LBM step is fixed at "
                                    "{:.9g} s by its units (coupling.window_lbm_steps steps "
                                    "per window)",
                                    iv.dt(), dt),
                        "advance");
    if (in.has_grains) set_grains(in.grains);
    s.advance(static_cast<int>(iv.steps));
    // One pass over the lattice per window: the divergence check and the figures for report().
    Inspection look = s.inspect(limits_, retention_cut_.value_or(0));
    if (look.divergence) throw SolverError(look.divergence->message, look.divergence->criterion);
    last_ = look.diagnostics;
    if (with_grains_) {
      out.has_grain_loads = true;
      fill_loads(out.grain_loads);
    }
    if (iv.write_fields && !output_dir_.empty())
      write_fluid_fields(output_dir_, s, iv.window, iv.t_end());
  }

  participant::Diagnostics report() override {
    const Lattice& s = *solver_;
    if (!last_) last_ = s.diagnostics(retention_cut_.value_or(0));  // before the first window
    const Diagnostics& d = *last_;
    const double ref = s.units().mass_to_si(s.reference_mass());
    const double v = s.units().dx() / s.units().dt();
    std::map<std::string, double> f = {{"fluid_mass", d.fluid_mass},
                                       {"mass_error", (d.fluid_mass + d.outflow_mass - ref) / ref},
                                       {"momentum_x", d.momentum.x},
                                       {"momentum_y", d.momentum.y},
                                       {"momentum_z", d.momentum.z},
                                       {"kinetic_energy", d.kinetic_energy},
                                       {"max_speed", d.max_lattice_speed * v},
                                       {"max_lattice_speed", d.max_lattice_speed},
                                       {"outflow_mass", d.outflow_mass},
                                       {"tau_clamps_low", static_cast<double>(d.clamp_low)},
                                       {"tau_clamps_high", static_cast<double>(d.clamp_high)},
                                       {"liquid_cells", static_cast<double>(d.liquid_cells)},
                                       {"interface_cells", static_cast<double>(d.interface_cells)}};
    if (with_grains_) f["unresolved_grains"] = static_cast<double>(unresolved_);
    // The fluid upstream of the retention plane (scene::retention_x), summed by inspect().
    if (retention_cut_) f["retained_fluid_mass"] = d.mass_upstream;
    return {step_, f};
  }

  std::vector<std::string> write_checkpoint(const std::string& dir) override {
    const State& st = solver_->state();
    io::State s;
    s.reals["f"] = st.f;
    s.reals["mass"] = st.mass;
    s.reals["fill"] = st.fill;
    for (const Vec3& w : st.wall_velocity)
      s.reals["wall_velocity"].insert(s.reals["wall_velocity"].end(), {w.x, w.y, w.z});
    s.reals["outflow_mass"] = {st.outflow_mass};
    s.integers["grid"] = {std::uint64_t(st.grid.nx), std::uint64_t(st.grid.ny),
                          std::uint64_t(st.grid.nz)};
    s.integers["counters"] = {std::uint64_t(st.step), st.clamp_low, st.clamp_high};
    s.bytes["flag"].assign(reinterpret_cast<const char*>(st.flag.data()), st.flag.size());
    s.bytes["wall_tag"].assign(reinterpret_cast<const char*>(st.wall_tag.data()),
                               st.wall_tag.size());
    s.attributes["program"] = "lbm_solver";
    io::write_state(dir + "/lbm.h5", s);
    return {"lbm.h5"};
  }

  void read_checkpoint(const std::string& dir, const std::vector<std::string>&) override {
    const std::string file = dir + "/lbm.h5";
    io::State s = io::read_state(file);
    State st = solver_->state();  // grid and sizes from the scene
    try {
      const auto& grid = s.integers.at("grid");
      if (grid != std::vector<std::uint64_t>{std::uint64_t(st.grid.nx), std::uint64_t(st.grid.ny),
                                             std::uint64_t(st.grid.nz)})
        throw std::runtime_error("its lattice differs from the scene's");
      auto take = [&](const char* name, std::vector<double>& dst) {
        const auto& src = s.reals.at(name);
        if (src.size() != dst.size())
          throw std::runtime_error(
              fmt::format("dataset {} has {} values, expected {}", name, src.size(), dst.size()));
        dst = src;
      };
      take("f", st.f);
      take("mass", st.mass);
      take("fill", st.fill);
      const auto& wv = s.reals.at("wall_velocity");
      st.wall_velocity.resize(wv.size() / 3);
      for (std::size_t i = 0; i < st.wall_velocity.size(); ++i) st.wall_velocity[i] = at3(wv, i);
      st.outflow_mass = s.reals.at("outflow_mass").at(0);
      const auto& c = s.integers.at("counters");
      st.step = static_cast<std::int64_t>(c.at(0));
      st.clamp_low = c.at(1);
      st.clamp_high = c.at(2);
      const std::string& flag = s.bytes.at("flag");
      const std::string& tag = s.bytes.at("wall_tag");
      if (flag.size() != st.flag.size() || tag.size() != st.wall_tag.size())
        throw std::runtime_error("cell flags do not match the lattice");
      std::copy(flag.begin(), flag.end(), reinterpret_cast<char*>(st.flag.data()));
      std::copy(tag.begin(), tag.end(), reinterpret_cast<char*>(st.wall_tag.data()));
      solver_->restore(st);
      last_.reset();
    } catch (const std::exception& e) {
      throw SolverError(std::string("unusable LBM checkpoint: ") + e.what(), file);
    }
  }

 private:
  void set_grains(const data::GrainStates& g) {
    grains_.resize(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) {
      GrainState& o = grains_[i];
      o.id = static_cast<std::int64_t>(g.id[i]);
      o.radius = g.radius[i];
      o.position = at3(g.position, i);
      o.velocity = at3(g.velocity, i);
      o.angular_velocity = at3(g.angular_velocity, i);
    }
    try {
      solver_->set_grains(grains_);
    } catch (const std::invalid_argument& e) {
      throw SolverError(std::string("grains refused: ") + e.what(), "grains");
    }
    // The weight of the fluid each grain covers, subtracted from its load (see the top).
    // (Through the solver's per-cell reads, not state(), which may change the layout of f.)
    const std::vector<Cell>& flag = solver_->flags();
    const GrainMap& map = solver_->grain_map();
    covered_mass_.assign(grains_.size(), 0.0);
    std::vector<int> slots(grains_.size(), 0);
    for (std::size_t k = 0; k < map.cell.size(); ++k) {
      const std::size_t c = map.cell[k];
      ++slots[map.grain[k]];
      if (flag[c] != Cell::kLiquid && flag[c] != Cell::kInterface) continue;
      covered_mass_[map.grain[k]] += solver_->density(c);
    }
    unresolved_ = 0;
    for (std::size_t i = 0; i < grains_.size(); ++i) {
      covered_mass_[i] = solver_->units().mass_to_si(covered_mass_[i]);
      if (slots[i] == 0) ++unresolved_;
    }
    if (unresolved_ > 0 && !warned_unresolved_) {
      log::warn(
          fmt::format("lbm: {} of {} grains cover no lattice cell centre (dx = {} m): they "
                      "feel no fluid; use fluid.lattice_spacing below the grain diameter",
                      unresolved_, grains_.size(), solver_->units().dx()));
      warned_unresolved_ = true;
    }
  }

  void fill_loads(data::GrainLoads& out) const {
    const std::vector<GrainLoad> loads = solver_->window_loads();
    out.resize(loads.size());
    for (std::size_t i = 0; i < loads.size(); ++i) {
      const GrainLoad& l = loads[i];
      const double m = i < covered_mass_.size() ? covered_mass_[i] : 0.0;
      out.id[i] = static_cast<std::uint64_t>(l.id);
      const double f[3] = {l.force.x - m * gravity_.x, l.force.y - m * gravity_.y,
                           l.force.z - m * gravity_.z};
      const double t[3] = {l.torque.x, l.torque.y, l.torque.z};
      for (int k = 0; k < 3; ++k) {
        out.force[3 * i + k] = f[k];
        out.torque[3 * i + k] = t[k];
      }
    }
  }

  std::optional<Lattice> solver_;
  std::optional<Diagnostics> last_;  // of the last window (inspect), for report()
  participant::TimeStep step_;
  DivergenceLimits limits_;
  Vec3 gravity_;
  bool with_grains_ = false, warned_unresolved_ = false;
  // The cells x < *retention_cut_ lie upstream of the retention plane (none without one).
  std::optional<int> retention_cut_;
  std::string output_dir_;
  std::vector<GrainState> grains_;
  std::vector<double> covered_mass_;
  std::size_t unresolved_ = 0;
};

}  // namespace

std::unique_ptr<participant::Solver> make_lbm_solver() {
  return std::make_unique<LbmSolver>();
}

}  // namespace dfb::lbm
