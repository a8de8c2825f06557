// coupled_mass: a test solver with a known exact solution, playing any role. Each process
// owns one point mass on the x axis; the masses of the dem role and of its partner (shell or
// lbm role) are joined by a linear spring. It drives the real protocol paths of the coupling:
//   dem <-> shell: the partner is a "contact node"; the dem side computes the spring force from
//     the node's position at the interval start, moved linearly with its velocity (as the DEM
//     does with shell nodes), and returns the equal and opposite impulse / interval as the node
//     load, which the shell side applies held constant over the interval;
//   lbm <-> dem: the lbm side receives the grain state at the window start, computes the spring
//     force on its own mass, returns the opposite mean force as the grain's hydrodynamic load,
//     which the dem side applies held constant over the window.
// Options (solvers.<role>.options): mass, position, velocity, stiffness, rest_length, dt, and
// fault injection for tests: fail_at_window (send Error), crash_at_window (abort),
// hang_at_window (stop answering), exit_at_window (exit 0 mid-run), kill_at_window (SIGKILL);
// and from the environment (so that a resumed run goes on without the fault)
// DFB_TEST_KILL_AT_WINDOW=N and DFB_TEST_FILE_SIZE_LIMIT_AT_WINDOW=N (a disk that fills up).
#include <fmt/format.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <thread>
#include <utility>

#include "common/error/error.hpp"
#include "common/io/state_file.hpp"
#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/scene/scene.hpp"
#include "substitutes/options.hpp"

namespace {
using namespace dfb;
using participant::Interval;

class CoupledMass : public participant::Solver {
 public:
  std::string program() const override { return "coupled_mass"; }

  participant::TimeStep configure(const participant::ConfigureContext& ctx,
                                  data::Payload& initial) override {
    role_ = ctx.role;
    auto node = ctx.scene.root().section("solvers").section(role_);
    substitutes::Options o(node.opaque_yaml("options"), node.where("options"),
                           {{"mass", "kg"},
                            {"position", "m, initial x"},
                            {"velocity", "m/s, initial"},
                            {"stiffness", "N/m of the spring"},
                            {"rest_length", "m, spring length at rest"},
                            {"dt", "s, own stable step"},
                            {"fail_at_window", "send Error"},
                            {"crash_at_window", "abort()"},
                            {"hang_at_window", "stop answering"},
                            {"exit_at_window", "exit(0) mid-run"},
                            {"kill_at_window", "raise SIGKILL"}});
    mass_ = o.required_number("mass");
    x_ = o.required_number("position");
    v_ = o.number("velocity", 0);
    k_ = o.number("stiffness", 0);
    rest_ = o.number("rest_length", 0);
    dt_ = o.required_number("dt");
    fail_at_ = o.number("fail_at_window", -1);
    crash_at_ = o.number("crash_at_window", -1);
    hang_at_ = o.number("hang_at_window", -1);
    exit_at_ = o.number("exit_at_window", -1);
    kill_at_ = o.number("kill_at_window", -1);
    if (!(mass_ > 0)) throw SceneError(node.where("options") + ".mass: must be positive");
    if (role_ == "dem") {
      initial.has_grains = true;
      fill_grain(initial.grains);
    } else if (role_ == "shell") {
      initial.has_nodes = true;
      fill_node(initial.nodes);
    }
    return {dt_, "coupled_mass option dt"};
  }

  void advance(const Interval& iv, const data::Payload& in, data::Payload& out) override {
    inject_faults(iv.window);
    if (role_ == "dem") return advance_dem(iv, in, out);
    if (role_ == "shell") return advance_shell(iv, in, out);
    return advance_lbm(iv, in, out);
  }

  std::vector<std::string> capabilities() const override { return {"checkpoint"}; }

  std::vector<std::string> write_checkpoint(const std::string& dir) override {
    io::State s;
    s.reals["state"] = {x_, v_, hydro_};
    s.attributes["role"] = role_;
    io::write_state(dir + "/coupled_mass.h5", s);
    return {"coupled_mass.h5"};
  }

  void read_checkpoint(const std::string& dir, const std::vector<std::string>&) override {
    io::State s = io::read_state(dir + "/coupled_mass.h5");
    if (s.attributes["role"] != role_)
      throw SolverError("checkpoint of role " + s.attributes["role"] + " given to role " + role_);
    const auto& v = s.reals.at("state");
    x_ = v.at(0);
    v_ = v.at(1);
    hydro_ = v.at(2);
  }

  participant::Diagnostics report() override {
    return {{dt_, "coupled_mass option dt"},
            {{"position", x_}, {"velocity", v_}, {"kinetic_energy", 0.5 * mass_ * v_ * v_}}};
  }

 private:
  void inject_faults(std::uint64_t w) {
    const double window = static_cast<double>(w);
    // A full disk, simulated with a file-size limit from a given window on. Taken from the
    // environment (not the scene) so that the run can be resumed without the fault.
    if (const char* at = std::getenv("DFB_TEST_KILL_AT_WINDOW"); at && window == std::atof(at))
      ::raise(SIGKILL);
    if (const char* at = std::getenv("DFB_TEST_FILE_SIZE_LIMIT_AT_WINDOW");
        at && window == std::atof(at)) {
      ::signal(SIGXFSZ, SIG_IGN);  // writes then fail with EFBIG instead of killing us
      rlimit limit{64, 64};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    if (window == fail_at_) throw SolverError("injected failure (fail_at_window)", "window");
    if (window == crash_at_) std::abort();
    if (window == kill_at_) ::raise(SIGKILL);
    if (window == exit_at_) std::exit(0);
    if (window == hang_at_)
      while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
  }

  void fill_grain(data::GrainStates& g) const {
    g.resize(1);
    g.id[0] = 1;
    g.radius[0] = 0.1;
    g.mass[0] = mass_;
    g.position = {x_, 0, 0};
    g.velocity = {v_, 0, 0};
    g.angular_velocity = {0, 0, 0};
  }

  void fill_node(data::ContactNodes& n) const {
    n.resize(1);
    n.id[0] = 1;
    n.position = {x_, 0, 0};
    n.velocity = {v_, 0, 0};
    n.normal = {-1, 0, 0};
  }

  // Velocity Verlet of the own mass; `force(t, x)` returns {force on the own mass, force on
  // the partner}. Returns the impulse given to the partner over the interval, as the trapezoid
  // of its force, which is the force average that Verlet itself uses.
  template <class Force>
  double verlet(const Interval& iv, Force force) {
    const double h = iv.dt();
    auto [f, p] = force(iv.t_start(), x_);
    double impulse = 0;
    for (std::uint32_t s = 0; s < iv.steps; ++s) {
      x_ += v_ * h + 0.5 * f / mass_ * h * h;
      auto [f_new, p_new] = force(iv.t_start() + (s + 1) * h, x_);
      v_ += 0.5 * (f + f_new) / mass_ * h;
      impulse += 0.5 * (p + p_new) * h;
      f = f_new;
      p = p_new;
    }
    return impulse;
  }

  void advance_dem(const Interval& iv, const data::Payload& in, data::Payload& out) {
    if (iv.exchange == 0)  // hydrodynamic loads come with the first interval, held for a window
      hydro_ = in.has_grain_loads && in.grain_loads.size() ? in.grain_loads.force[0] : 0;
    const bool node = in.has_nodes && in.nodes.size() == 1;
    const double x2 = node ? in.nodes.position[0] : 0, v2 = node ? in.nodes.velocity[0] : 0;
    const double t0 = iv.t_start();
    double impulse = verlet(iv, [&](double t, double x1) {
      double spring = node ? k_ * (x2 + v2 * (t - t0) - x1 - rest_) : 0;
      return std::pair{spring + hydro_, -spring};
    });
    if (node) {
      out.has_node_loads = true;
      out.node_loads.resize(1);
      out.node_loads.id[0] = in.nodes.id[0];
      out.node_loads.force = {impulse / iv.length(), 0, 0};
    }
    out.has_grains = true;
    fill_grain(out.grains);
  }

  void advance_shell(const Interval& iv, const data::Payload& in, data::Payload& out) {
    const double f = in.has_node_loads && in.node_loads.size() ? in.node_loads.force[0] : 0;
    const double h = iv.length();  // constant force: integrate exactly over the interval
    x_ += v_ * h + 0.5 * f / mass_ * h * h;
    v_ += f / mass_ * h;
    out.has_nodes = true;
    fill_node(out.nodes);
  }

  void advance_lbm(const Interval& iv, const data::Payload& in, data::Payload& out) {
    const bool grain = in.has_grains && in.grains.size() == 1;
    const double x1 = grain ? in.grains.position[0] : 0, v1 = grain ? in.grains.velocity[0] : 0;
    const double t0 = iv.t_start();
    double impulse = verlet(iv, [&](double t, double x3) {
      double stretch = grain ? x3 - (x1 + v1 * (t - t0)) - rest_ : 0;
      return std::pair{-k_ * stretch, k_ * stretch};
    });
    if (grain) {
      out.has_grain_loads = true;
      out.grain_loads.resize(1);
      out.grain_loads.id[0] = in.grains.id[0];
      out.grain_loads.force = {impulse / iv.length(), 0, 0};
      out.grain_loads.torque = {0, 0, 0};
    }
  }

  std::string role_;
  double mass_ = 1, x_ = 0, v_ = 0, k_ = 0, rest_ = 0, dt_ = 1e-3, hydro_ = 0;
  double fail_at_ = -1, crash_at_ = -1, hang_at_ = -1, exit_at_ = -1, kill_at_ = -1;
};

}  // namespace

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv,
      {"coupled_mass", "dem",
       "test solver: one point mass of a spring-coupled pair (exact solution known)"},
      [] { return std::make_unique<CoupledMass>(); });
}
