// replay_solver: plays a recorded solver back in a live run. Given the trace of a role
// (options: {trace: RUN_DIR/trace/<role>.trace}) it answers Configure and every Advance with
// the recorded replies, so one solver can be changed and re-run against the others' recorded
// behaviour. It reports how far the live inputs are from the recorded ones
// (figure input_deviation: the largest absolute difference of any input value).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "common/error/error.hpp"
#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/protocol/payload.hpp"
#include "common/scene/scene.hpp"
#include "common/trace/trace.hpp"
#include "messages.pb.h"
#include "substitutes/options.hpp"

namespace {
using namespace dfb;
namespace v1 = protocol::v1;

double deviation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return INFINITY;
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

class ReplaySolver : public participant::Solver {
 public:
  std::string program() const override { return "replay_solver"; }

  participant::TimeStep configure(const participant::ConfigureContext& ctx,
                                  data::Payload& initial) override {
    auto opts = ctx.scene.root().section("solvers").section(ctx.role);
    substitutes::Options o(opts.opaque_yaml("options"), opts.where("options"),
                           {{"trace", "the recorded trace of this role (required)"}});
    std::filesystem::path path = o.string("trace", "");
    if (path.empty()) throw SceneError(opts.where("options") + ".trace: required option missing");
    if (path.is_relative()) path = std::filesystem::path(ctx.scene.file()).parent_path() / path;
    path_ = path.string();
    try {
      records_ = trace::read(path_);
    } catch (const std::runtime_error& e) {
      throw SceneError(e.what());
    }
    auto reply = next(v1::Envelope::kConfigured, "Configured");
    protocol::from_proto(reply.configured().initial(), initial);
    stable_ = {reply.configured().stable_dt(), "recorded: " + reply.configured().dt_criterion()};
    return stable_;
  }

  void advance(const participant::Interval& iv, const data::Payload& in,
               data::Payload& out) override {
    auto recorded_in = next_to_solver();
    const auto& a = recorded_in.advance();
    if (a.window() != iv.window || a.exchange() != iv.exchange)
      throw SolverError(fmt::format("the live run asks for window {} interval {}, the trace has "
                                    "window {} interval {} next",
                                    iv.window, iv.exchange, a.window(), a.exchange()),
                        path_);
    data::Payload rec;
    protocol::from_proto(a.inputs(), rec);
    double dev = std::max({deviation(in.grains.position, rec.grains.position),
                           deviation(in.grain_loads.force, rec.grain_loads.force),
                           deviation(in.nodes.position, rec.nodes.position),
                           deviation(in.node_loads.force, rec.node_loads.force)});
    auto reply = next(v1::Envelope::kReport, "Report");
    protocol::from_proto(reply.report().outputs(), out);
    diagnostics_ = {{reply.report().diagnostics().stable_dt(), stable_.criterion}, {}};
    for (const auto& [k, v] : reply.report().diagnostics().figures()) diagnostics_.figures[k] = v;
    diagnostics_.figures["input_deviation"] = dev;
  }

  participant::Diagnostics report() override { return diagnostics_; }

 private:
  v1::Envelope parse(const trace::Record& r) {
    v1::Envelope e;
    if (!e.ParseFromString(r.bytes)) throw SolverError("damaged record in the trace", path_);
    return e;
  }

  v1::Envelope next_to_solver() {
    while (at_ < records_.size()) {
      const auto& r = records_[at_++];
      if (r.direction != trace::Direction::to_solver) continue;
      auto e = parse(r);
      if (e.has_advance()) return e;
    }
    throw SolverError("the trace ends before the live run", path_);
  }

  v1::Envelope next(int body, const char* name) {
    while (at_ < records_.size()) {
      const auto& r = records_[at_++];
      if (r.direction != trace::Direction::from_solver) continue;
      auto e = parse(r);
      if (e.body_case() == body) return e;
    }
    throw SolverError(fmt::format("no recorded {} left in the trace", name), path_);
  }

  std::string path_;
  std::vector<trace::Record> records_;
  std::size_t at_ = 0;
  participant::TimeStep stable_;
  participant::Diagnostics diagnostics_;
};

}  // namespace

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv,
      {"replay_solver", "dem", "substitute that plays a recorded solver back in a live run"},
      [] { return std::make_unique<ReplaySolver>(); });
}
