// `<solver> replay TRACE`: feeds one solver the inputs it received in a recorded run, with no
// other process, and compares each of its replies with the recorded one.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "common/data/bulk.hpp"
#include "common/error/error.hpp"
#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/participant/steps.hpp"
#include "common/protocol/envelope.hpp"
#include "common/protocol/payload.hpp"
#include "common/scene/scene.hpp"
#include "common/trace/trace.hpp"
#include "messages.pb.h"

namespace dfb::participant {
namespace v1 = protocol::v1;
namespace {

bool close(double a, double b, double tol) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return true;
  return std::abs(a - b) <= tol * std::max(std::abs(a), std::abs(b));
}

// First difference between two arrays, as "name[i] = got, recorded want".
template <class T>
std::optional<std::string> differ(const std::string& name, const std::vector<T>& got,
                                  const std::vector<T>& want, double tol) {
  if (got.size() != want.size())
    return fmt::format("{} has {} values, recorded {}", name, got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    if (!close(static_cast<double>(got[i]), static_cast<double>(want[i]), tol))
      return fmt::format("{}[{}] = {:.17g}, recorded {:.17g}", name, i, static_cast<double>(got[i]),
                         static_cast<double>(want[i]));
  return std::nullopt;
}

std::optional<std::string> compare(const v1::Report& got, const v1::Report& want, double tol) {
  data::Payload g, w;
  protocol::from_proto(got.outputs(), g);
  protocol::from_proto(want.outputs(), w);
  std::optional<std::string> d;
  if ((d = differ("grains.id", g.grains.id, w.grains.id, 0))) return d;
  if ((d = differ("grains.position", g.grains.position, w.grains.position, tol))) return d;
  if ((d = differ("grains.velocity", g.grains.velocity, w.grains.velocity, tol))) return d;
  if ((d = differ("grains.angular_velocity", g.grains.angular_velocity, w.grains.angular_velocity,
                  tol)))
    return d;
  if ((d = differ("grain_loads.id", g.grain_loads.id, w.grain_loads.id, 0))) return d;
  if ((d = differ("grain_loads.force", g.grain_loads.force, w.grain_loads.force, tol))) return d;
  if ((d = differ("grain_loads.torque", g.grain_loads.torque, w.grain_loads.torque, tol))) return d;
  if ((d = differ("nodes.id", g.nodes.id, w.nodes.id, 0))) return d;
  if ((d = differ("nodes.position", g.nodes.position, w.nodes.position, tol))) return d;
  if ((d = differ("nodes.velocity", g.nodes.velocity, w.nodes.velocity, tol))) return d;
  if ((d = differ("node_loads.id", g.node_loads.id, w.node_loads.id, 0))) return d;
  if ((d = differ("node_loads.force", g.node_loads.force, w.node_loads.force, tol))) return d;
  for (const auto& [name, value] : want.diagnostics().figures()) {
    auto it = got.diagnostics().figures().find(name);
    if (it == got.diagnostics().figures().end())
      return fmt::format("figure {} missing (recorded {:.17g})", name, value);
    if (!close(it->second, value, tol))
      return fmt::format("figure {} = {:.17g}, recorded {:.17g}", name, it->second, value);
  }
  return std::nullopt;
}

v1::Envelope parse(const trace::Record& r, const std::string& path) {
  v1::Envelope e;
  if (!e.ParseFromString(r.bytes))
    throw std::runtime_error(
        fmt::format("{}: a record of window {} is not an Envelope", path, r.window));
  return e;
}

}  // namespace

int replay(Solver& solver, const std::string& path, std::uint64_t from_window, double tol) {
  const auto records = trace::read(path);
  std::optional<scene::Scene> scene;
  data::Payload inputs, outputs;
  std::uint64_t compared = 0, windows = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].direction != trace::Direction::to_solver) continue;
    v1::Envelope in = parse(records[i], path);
    // The recorded reply is the next message from the solver.
    std::optional<v1::Envelope> recorded;
    for (std::size_t j = i + 1; j < records.size(); ++j)
      if (records[j].direction == trace::Direction::from_solver) {
        recorded = parse(records[j], path);
        break;
      }
    if (in.has_configure()) {
      const auto& c = in.configure();
      scene.emplace(scene::Scene::from_text(c.scene_yaml(), c.scene_path()));
      // No output folder: a replay must not overwrite the recorded run's field files (nor put
      // them in a shared temporary folder); solvers write no fields without one.
      ConfigureContext ctx{*scene, c.role(), "", {}};
      for (const auto& name : c.couplings()) ctx.couplings.push_back(name);
      data::Payload initial;
      TimeStep step = solver.configure(ctx, initial);
      if (recorded && recorded->has_configured() &&
          !close(step.dt, recorded->configured().stable_dt(), tol)) {
        std::cout << fmt::format("{}: Configured differs: stable_dt = {:.17g}, recorded {:.17g}\n",
                                 path, step.dt, recorded->configured().stable_dt());
        return 1;
      }
    } else if (in.has_advance()) {
      v1::Envelope reply;
      run_advance(solver, in.advance(), inputs, outputs, reply);
      windows = in.advance().window() + 1;
      if (in.advance().window() < from_window || !recorded || !recorded->has_report()) continue;
      if (auto d = compare(reply.report(), recorded->report(), tol)) {
        std::cout << fmt::format(
            "{}: first difference at window {} interval {}: {} (tolerance "
            "{:g})\n",
            path, in.advance().window(), in.advance().exchange() + 1, *d, tol);
        return 1;
      }
      ++compared;
    } else if (in.has_restore()) {
      std::vector<std::string> files;
      for (const auto& f : in.restore().files()) files.push_back(f.path());
      solver.read_checkpoint(in.restore().directory(), files);
    } else if (in.has_shutdown()) {
      solver.finalize();
      break;
    }  // Checkpoint requests are not replayed: they would overwrite the recorded run's files.
  }
  std::cout << fmt::format(
      "{}: replayed {} windows; {} replies compared from window {}, all "
      "equal to the recording (tolerance {:g})\n",
      path, windows, compared, from_window, tol);
  return 0;
}

}  // namespace dfb::participant
