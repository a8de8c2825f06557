// prescribed_grains: a substitute for the dem role. The grains of grains.list follow given
// trajectories whatever acts on them (option trajectory: linear, x0 + v t; or ballistic,
// x0 + v t + g t^2 / 2 with the scene's gravity), and load the barrier's contact points with
// the elastic Hertz normal force of the paper (grains.young_modulus, grains.poisson_ratio, a
// grain-point contact has r_eff = r). It reports the hydrodynamic loads it receives, so an LBM
// can be driven by known grain motion. Contact search is brute force (grains x nodes):
// meant for tens of grains, not for production runs.
#include <fmt/format.h>

#include <cmath>

#include "common/error/error.hpp"
#include "common/io/state_file.hpp"
#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/scene/scene.hpp"
#include "substitutes/options.hpp"

namespace {
using namespace dfb;

class PrescribedGrains : public participant::Solver {
 public:
  std::string program() const override { return "prescribed_grains"; }

  participant::TimeStep configure(const participant::ConfigureContext& ctx,
                                  data::Payload& initial) override {
    auto root = ctx.scene.root();
    auto opts = root.section("solvers").section(ctx.role);
    substitutes::Options o(opts.opaque_yaml("options"), opts.where("options"),
                           {{"trajectory", "linear (default) or ballistic"}});
    const std::string traj = o.string("trajectory", "linear");
    if (traj != "linear" && traj != "ballistic")
      throw SceneError(
          fmt::format("{}.trajectory: '{}' is not allowed; allowed: linear, "
                      "ballistic",
                      opts.where("options"), traj));
    auto grains = root.section("grains");
    if (traj == "ballistic") g_ = scene::gravity_vector(root);
    const double density = grains.number("density");
    const auto list = grains.list("list");
    if (list.empty())
      throw SceneError(grains.where() + ": prescribed_grains needs grains.list (no grains given)");
    start_.resize(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto& item = list[i];
      const double r = item.number("radius");
      start_.id[i] = static_cast<std::uint64_t>(item.integer("id"));
      start_.radius[i] = r;
      start_.mass[i] = density * 4.0 / 3.0 * M_PI * r * r * r;
      auto p = item.vec3("position"), v = item.vec3("velocity"), w = item.vec3("angular_velocity");
      for (int d = 0; d < 3; ++d) {
        start_.position[3 * i + d] = p[d];
        start_.velocity[3 * i + d] = v[d];
        start_.angular_velocity[3 * i + d] = w[d];
      }
    }
    const double E = grains.number("young_modulus"), nu = grains.number("poisson_ratio");
    stiffness_ = 2.0 / 3.0 * E / (1 - nu * nu);  // F = stiffness * sqrt(r) * xi^1.5 (paper)
    state_ = start_;
    initial.has_grains = true;
    initial.grains = state_;
    stable_ = contact_step(grains.number("impact_speed"));
    return stable_;
  }

  void advance(const participant::Interval& iv, const data::Payload& in,
               data::Payload& out) override {
    if (iv.exchange == 0) hydro_ = in.has_grain_loads ? sum(in.grain_loads.force) : 0;
    const bool nodes = in.has_nodes;
    std::vector<double> impulse(nodes ? in.nodes.position.size() : 0, 0.0);
    contact_force_ = 0;
    for (std::uint32_t s = 0; s < iv.steps; ++s) {
      // Midpoint of the step: grains and nodes where they are then.
      const double t = iv.t_start() + (s + 0.5) * iv.dt();
      place(t);
      if (nodes) contact_force_ += add_contacts(in.nodes, t - iv.t_start(), iv.dt(), impulse);
    }
    contact_force_ /= iv.length();
    place(iv.t_end());
    if (nodes) {
      out.has_node_loads = true;
      for (std::size_t i = 0; i < in.nodes.size(); ++i) {
        const double* j = &impulse[3 * i];
        if (j[0] == 0 && j[1] == 0 && j[2] == 0) continue;  // only loaded nodes travel
        out.node_loads.id.push_back(in.nodes.id[i]);
        for (int d = 0; d < 3; ++d) out.node_loads.force.push_back(j[d] / iv.length());
      }
    }
    out.has_grains = true;
    out.grains = state_;
  }

  std::vector<std::string> capabilities() const override { return {"checkpoint"}; }

  // Positions are a function of time; the state is the load held for the current window.
  std::vector<std::string> write_checkpoint(const std::string& dir) override {
    io::State s;
    s.reals["held"] = {hydro_};
    io::write_state(dir + "/prescribed_grains.h5", s);
    return {"prescribed_grains.h5"};
  }

  void read_checkpoint(const std::string& dir, const std::vector<std::string>&) override {
    hydro_ = io::read_state(dir + "/prescribed_grains.h5").reals.at("held").at(0);
  }

  participant::Diagnostics report() override {
    return {stable_,
            {{"grains", static_cast<double>(state_.size())},
             {"barrier_contact_force", contact_force_},
             {"hydrodynamic_force_sum", hydro_}}};
  }

 private:
  static double sum(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += std::abs(x);
    return s;
  }

  // Hertz contact duration of the heaviest grain on a rigid point at the impact speed,
  // t_c = 2.94 (m^2 / (k^2 r v))^(1/5) for F = k sqrt(r) xi^1.5 (Johnson, Contact Mechanics),
  // resolved with 20 steps.
  participant::TimeStep contact_step(double v) const {
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < start_.size(); ++i) {
      const double m = start_.mass[i], r = start_.radius[i];
      const double k = stiffness_ * std::sqrt(r);
      // From (1/2) m v^2 = (2/5) k xi^2.5 and t_c = 2.94 xi_max / v.
      const double xi = std::pow(5.0 * m * v * v / (4.0 * k), 0.4);
      dt = std::min(dt, 2.94 * xi / v / 20);
    }
    return {dt, "Hertz contact time at grains.impact_speed / 20"};
  }

  void place(double t) {
    for (std::size_t i = 0; i < state_.size(); ++i)
      for (int d = 0; d < 3; ++d) {
        const std::size_t k = 3 * i + d;
        state_.position[k] = start_.position[k] + start_.velocity[k] * t + 0.5 * g_[d] * t * t;
        state_.velocity[k] = start_.velocity[k] + g_[d] * t;
      }
  }

  // Adds dt * (force on each node) to `impulse`; returns dt * total force magnitude.
  double add_contacts(const data::ContactNodes& n, double tau, double dt,
                      std::vector<double>& impulse) const {
    double total = 0;
    for (std::size_t g = 0; g < state_.size(); ++g) {
      const double r = state_.radius[g];
      for (std::size_t i = 0; i < n.size(); ++i) {
        double d[3], dist2 = 0;
        for (int k = 0; k < 3; ++k) {
          d[k] = n.position[3 * i + k] + n.velocity[3 * i + k] * tau - state_.position[3 * g + k];
          dist2 += d[k] * d[k];
        }
        if (dist2 >= r * r) continue;
        const double dist = std::sqrt(dist2), xi = r - dist;
        const double f = stiffness_ * std::sqrt(r) * xi * std::sqrt(xi);
        for (int k = 0; k < 3; ++k) impulse[3 * i + k] += dt * f * d[k] / dist;  // pushed away
        total += dt * f;
      }
    }
    return total;
  }

  data::GrainStates start_, state_;
  std::array<double, 3> g_{0, 0, 0};
  double stiffness_ = 0, hydro_ = 0, contact_force_ = 0;
  participant::TimeStep stable_;
};

}  // namespace

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv,
      {"prescribed_grains", "dem",
       "substitute for the dem role: grains on prescribed trajectories loading the barrier"},
      [] { return std::make_unique<PrescribedGrains>(); });
}
