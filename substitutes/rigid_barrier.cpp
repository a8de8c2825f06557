// rigid_barrier: a substitute for the shell role. Its contact points (the barrier section's
// generated half disc, or the nodes of an OBJ or Gmsh mesh) never move; it reports the loads they
// receive: total force, the largest nodal force, how many nodes are loaded, and the impulse.
#include <cmath>
#include <filesystem>
#include <limits>

#include "common/error/error.hpp"
#include "common/io/state_file.hpp"
#include "common/log/log.hpp"
#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/scene/scene.hpp"
#include "shell_solver/physics/mesh.hpp"
#include "substitutes/geometry.hpp"
#include "substitutes/options.hpp"

namespace {
using namespace dfb;

// The nodes of a Gmsh mesh, read as shell_solver reads it (same nodes, same order).
data::ContactNodes gmsh_nodes(const std::string& path, const std::string& where) {
  shell::Mesh m;
  try {
    m = shell::read_gmsh_file(path);
  } catch (const std::exception& e) {
    throw SceneError(where + ": " + e.what());
  }
  std::vector<double> xyz;
  for (const auto& p : m.nodes) xyz.insert(xyz.end(), p.begin(), p.end());
  std::vector<std::array<std::size_t, 3>> tris;
  for (const auto& t : m.triangles)
    tris.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  return substitutes::mesh_nodes(xyz, tris);
}

class RigidBarrier : public participant::Solver {
 public:
  std::string program() const override { return "rigid_barrier"; }

  participant::TimeStep configure(const participant::ConfigureContext& ctx,
                                  data::Payload& initial) override {
    auto root = ctx.scene.root();
    auto opts = root.section("solvers").section(ctx.role);
    substitutes::Options no_options(opts.opaque_yaml("options"), opts.where("options"), {});
    auto mesh = root.section("barrier").section("mesh");
    if (mesh.string("type") == "half_disc") {
      nodes_ = substitutes::half_disc(mesh.vec3("center"), mesh.number("radius"),
                                      mesh.number("spacing"));
    } else {
      const std::string type = mesh.string("type");
      if (mesh.string("file").empty())
        throw SceneError(mesh.where("file") + ": a mesh file is needed for type " + type);
      const std::string file = mesh.file_path("file");
      nodes_ = type == "gmsh" ? gmsh_nodes(file, mesh.where("file")) : substitutes::obj_nodes(file);
    }
    log::info("rigid_barrier: " + std::to_string(nodes_.size()) + " contact points (" +
              mesh.string("type") + ")");
    initial.has_nodes = true;
    initial.nodes = nodes_;
    // A rigid body has no stability limit of its own: one step per interval is exact.
    stable_ = {root.section("run").number("duration"), "rigid: no stability limit (run.duration)"};
    return stable_;
  }

  void advance(const participant::Interval& iv, const data::Payload& in,
               data::Payload& out) override {
    double f[3] = {0, 0, 0}, largest = 0;
    std::size_t loaded = 0;
    if (in.has_node_loads) {
      for (std::size_t i = 0; i < in.node_loads.size(); ++i) {
        const double* n = &in.node_loads.force[3 * i];
        const double mag = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int d = 0; d < 3; ++d) f[d] += n[d];
        largest = std::max(largest, mag);
        loaded += mag > 0;
      }
    }
    for (int d = 0; d < 3; ++d) impulse_[d] += f[d] * iv.length();
    figures_ = {{"force_x", f[0]},
                {"force_y", f[1]},
                {"force_z", f[2]},
                {"force", std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2])},
                {"largest_node_force", largest},
                {"loaded_nodes", static_cast<double>(loaded)},
                {"impulse_x", impulse_[0]},
                {"nodes", static_cast<double>(nodes_.size())}};
    out.has_nodes = true;
    out.nodes = nodes_;
  }

  participant::Diagnostics report() override { return {stable_, figures_}; }

  std::vector<std::string> capabilities() const override { return {"checkpoint"}; }

  // The nodes come from the scene; the state is the impulse received so far.
  std::vector<std::string> write_checkpoint(const std::string& dir) override {
    io::State s;
    s.reals["impulse"] = {impulse_[0], impulse_[1], impulse_[2]};
    io::write_state(dir + "/rigid_barrier.h5", s);
    return {"rigid_barrier.h5"};
  }

  void read_checkpoint(const std::string& dir, const std::vector<std::string>&) override {
    auto v = io::read_state(dir + "/rigid_barrier.h5").reals.at("impulse");
    for (int d = 0; d < 3; ++d) impulse_[d] = v.at(d);
  }

 private:
  data::ContactNodes nodes_;
  participant::TimeStep stable_;
  double impulse_[3] = {0, 0, 0};
  std::map<std::string, double> figures_;
};

}  // namespace

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv,
      {"rigid_barrier", "shell",
       "substitute for the shell role: fixed contact points, reports the loads they receive"},
      [] { return std::make_unique<RigidBarrier>(); });
}
