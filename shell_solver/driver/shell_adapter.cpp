// The shell_solver's participant adapter: the Loop-subdivision Kirchhoff-Love shell library
// (explicit central differences) behind the five verbs. The barrier is the scene's half disc,
// pinned along its arc, with a stiffened top rim; its contact points are the control nodes.
#include "shell_solver/driver/shell_adapter.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "common/error/error.hpp"
#include "common/io/state_file.hpp"
#include "common/participant/solver.hpp"
#include "common/scene/scene.hpp"
#include "shell_solver/physics/explicit_solver.hpp"
#include "shell_solver/physics/mesh.hpp"
#include "shell_solver/physics/model.hpp"
#include "shell_solver/physics/observables.hpp"
#include "shell_solver/physics/time_step.hpp"

namespace dfb::shell {
namespace {

// The scene's half disc: centre of the free top edge at barrier.mesh.center, the disc below
// it in the plane x = center.x (the library builds it with the top edge at z = radius).
Mesh scene_mesh(const scene::Node& barrier, Vec3& arc_centre) {
  auto m = barrier.section("mesh");
  if (m.string("type") != "half_disc")
    throw SceneError(m.where("type") +
                     ": shell_solver supports only the half_disc barrier so "
                     "far (its supports are the arc); use rigid_barrier for OBJ meshes");
  const double r = m.number("radius");
  const auto c = m.vec3("center");
  Mesh mesh = make_half_disc(r, m.number("spacing"));
  for (auto& p : mesh.nodes) p = {p[0] + c[0], p[1] + c[1], p[2] + c[2] - r};
  arc_centre = {c[0], c[1], c[2]};
  return mesh;
}

class ShellSolver : public participant::Solver {
 public:
  std::string program() const override { return "shell_solver"; }
  std::vector<std::string> capabilities() const override { return {"checkpoint"}; }

  participant::TimeStep configure(const participant::ConfigureContext& ctx,
                                  data::Payload& initial) override {
    auto root = ctx.scene.root();
    auto barrier = root.section("barrier");
    auto mat = barrier.section("material");
    Vec3 arc{};
    try {
      Mesh mesh = scene_mesh(barrier, arc);
      model_.emplace(std::move(mesh),
                     ShellMaterial::make(mat.number("young_modulus"), mat.number("poisson_ratio"),
                                         mat.number("thickness"), mat.number("density")));
      const double r = barrier.section("mesh").number("radius");
      const double tol = 1e-6 * r;
      model_->pin_nodes(nodes_on_arc(model_->mesh(), arc, {1, 0, 0}, r, tol));
      const double h = barrier.number("stiffened_height");
      if (h > 0) {
        const auto rim =
            nodes_in_box(model_->mesh(), {arc[0] - tol, arc[1] - r - tol, arc[2] - h - tol},
                         {arc[0] + tol, arc[1] + r + tol, arc[2] + tol});
        model_->set_stiffness_factor(triangles_with_all_nodes_in(model_->mesh(), rim),
                                     barrier.number("stiffening_factor"));
      }
      model_->set_gravity(scene::gravity_vector(root));
      mass_damping_ = barrier.number("mass_damping");
    } catch (const std::invalid_argument& e) {
      throw SceneError(fmt::format("{}: {}", barrier.where(), e.what()));
    }
    state_ = ShellState::zeros(model_->num_nodes());
    const TimeStepLimit lim = stable_time_step(*model_, state_.u.data());
    stable_ = {lim.dt, lim.limit};
    limit_ = lim;
    initial.has_nodes = true;
    fill_nodes(initial.nodes);
    return stable_;
  }

  void advance(const participant::Interval& iv, const data::Payload& in,
               data::Payload& out) override {
    if (in.has_node_loads) {
      std::vector<int> ids;
      std::vector<Vec3> forces;
      for (std::size_t i = 0; i < in.node_loads.size(); ++i) {
        if (in.node_loads.id[i] >= static_cast<std::uint64_t>(model_->num_nodes()))
          throw ProtocolError(fmt::format("node load for node {}, the barrier has {} nodes",
                                          in.node_loads.id[i], model_->num_nodes()));
        ids.push_back(static_cast<int>(in.node_loads.id[i]));
        const double* f = &in.node_loads.force[3 * i];
        forces.push_back({f[0], f[1], f[2]});
      }
      model_->set_coupling_forces(ids, forces);
    }
    if (!solver_ || solver_dt_ != iv.dt()) {
      try {
        solver_.emplace(*model_, ExplicitParams{iv.dt(), mass_damping_}, limit_);
      } catch (const std::invalid_argument& e) {
        throw SolverError(e.what(), "shell time step");
      }
      solver_dt_ = iv.dt();
    }
    if (!initialized_) {
      solver_->initialize(state_);
      initialized_ = true;
    }
    for (std::uint32_t s = 0; s < iv.steps; ++s)
      if (auto err = solver_->step(state_, 10))
        throw SolverError(*err, fmt::format("shell step {}", state_.step));
    out.has_nodes = true;
    fill_nodes(out.nodes);
  }

  participant::Diagnostics report() override {
    const EnergySummary e = energy_summary(*model_, state_);
    const CouplingForceSummary c = coupling_force_summary(*model_, state_);
    const auto r = support_reactions(*model_, state_);
    double rx = 0, ry = 0, rz = 0;
    for (std::size_t i = 0; i + 2 < r.size(); i += 3) rx += r[i], ry += r[i + 1], rz += r[i + 2];
    return {stable_,
            {{"membrane_energy", e.membrane},
             {"bending_energy", e.bending},
             {"kinetic_energy", e.kinetic},
             {"max_displacement", e.max_displacement},
             {"contact_force_x", c.total[0]},
             {"contact_force_y", c.total[1]},
             {"contact_force_z", c.total[2]},
             {"contact_force_normal", c.normal},
             {"support_reaction_x", rx},
             {"support_reaction_y", ry},
             {"support_reaction_z", rz}}};
  }

  std::vector<std::string> write_checkpoint(const std::string& dir) override {
    io::State s;
    s.reals["u"] = state_.u;
    s.reals["v"] = state_.v;
    s.reals["a"] = state_.a;
    s.reals["time"] = {state_.time};
    s.integers["step"] = {static_cast<std::uint64_t>(state_.step), initialized_ ? 1u : 0u};
    s.reals["coupling_forces"] = model_->coupling_forces();
    io::write_state(dir + "/shell.h5", s);
    return {"shell.h5"};
  }

  void read_checkpoint(const std::string& dir, const std::vector<std::string>&) override {
    try {
      io::State s = io::read_state(dir + "/shell.h5");
      state_.u = s.reals.at("u");
      state_.v = s.reals.at("v");
      state_.a = s.reals.at("a");
      state_.time = s.reals.at("time").at(0);
      state_.step = static_cast<std::int64_t>(s.integers.at("step").at(0));
      initialized_ = s.integers.at("step").at(1) != 0;
      const auto& f = s.reals.at("coupling_forces");
      std::vector<int> ids;
      std::vector<Vec3> forces;
      for (std::size_t n = 0; 3 * n + 2 < f.size(); ++n)
        if (f[3 * n] != 0 || f[3 * n + 1] != 0 || f[3 * n + 2] != 0) {
          ids.push_back(static_cast<int>(n));
          forces.push_back({f[3 * n], f[3 * n + 1], f[3 * n + 2]});
        }
      model_->set_coupling_forces(ids, forces);
      if (state_.u.size() != static_cast<std::size_t>(model_->num_dofs()))
        throw std::runtime_error("the checkpoint's mesh has another size");
    } catch (const std::exception& e) {
      throw SolverError(std::string("unusable shell checkpoint: ") + e.what(), dir + "/shell.h5");
    }
  }

 private:
  void fill_nodes(data::ContactNodes& out) const {
    const ContactNodes cn = contact_nodes(*model_, state_);
    out.resize(cn.ids.size());
    for (std::size_t i = 0; i < cn.ids.size(); ++i) {
      out.id[i] = static_cast<std::uint64_t>(cn.ids[i]);
      for (int k = 0; k < 3; ++k) {
        out.position[3 * i + k] = cn.position[i][k];
        out.velocity[3 * i + k] = cn.velocity[i][k];
        out.normal[3 * i + k] = cn.normal[i][k];
      }
    }
  }

  std::optional<ShellModel> model_;
  ShellState state_;
  TimeStepLimit limit_;
  participant::TimeStep stable_;
  std::optional<ExplicitSolver> solver_;
  double solver_dt_ = 0, mass_damping_ = 0;
  bool initialized_ = false;
};

}  // namespace

std::unique_ptr<participant::Solver> make_shell_solver() {
  return std::make_unique<ShellSolver>();
}

}  // namespace dfb::shell
