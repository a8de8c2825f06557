#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <optional>

#include "common/error/error.hpp"
#include "common/log/log.hpp"
#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/participant/steps.hpp"
#include "common/protocol/envelope.hpp"
#include "common/protocol/payload.hpp"
#include "common/scene/scene.hpp"
#include "common/transport/socket.hpp"
#include "messages.pb.h"

namespace dfb::participant {
namespace v1 = protocol::v1;
namespace {

class Server {
 public:
  Server(Solver& solver, const ServeOptions& o)
      : solver_(solver),
        options_(o),
        keys_(o.keys_file.empty() ? std::nullopt
                                  : std::optional(transport::read_client_keys(o.keys_file))),
        link_(o.endpoint, o.role, keys_ ? &*keys_ : nullptr),
        session_(o.run_id, "orchestrator") {}

  int run() {
    v1::Envelope hello;
    auto* h = hello.mutable_hello();
    h->set_role(options_.role);
    h->set_program(solver_.program());
    h->set_program_version(solver_.version());
    for (const auto& c : solver_.capabilities()) h->add_capabilities(c);
    h->set_pid(static_cast<std::uint32_t>(getpid()));
    send(hello);
    const auto idle = std::chrono::milliseconds(static_cast<long>(options_.idle_timeout_s * 1e3));
    transport::Received in;
    while (true) {
      if (!link_.receive(idle, in)) {
        log::error(fmt::format("no message from the orchestrator for {} s; giving up",
                               options_.idle_timeout_s));
        return 3;
      }
      v1::Envelope& env = incoming_;  // reused: its arrays keep their capacity between windows
      try {
        session_.open(in.data(), in.size(), env);
      } catch (const ProtocolError& e) {
        log::error(e.what());
        reply_error(e.what(), "envelope");
        continue;  // refused, never fatal
      }
      if (env.has_shutdown()) {
        solver_.finalize();
        v1::Envelope bye;
        bye.mutable_goodbye();
        send(bye);
        return failed_ ? 1 : 0;
      }
      handle(env);
    }
  }

 private:
  void send(v1::Envelope& env) {
    session_.stamp(env);
    link_.send(env);
  }

  void reply_error(const std::string& reason, const std::string& where) {
    v1::Envelope err;
    err.mutable_error()->set_reason(reason);
    err.mutable_error()->set_where(where);
    send(err);
  }

  void handle(const v1::Envelope& env) {
    try {
      switch (env.body_case()) {
        case v1::Envelope::kConfigure:
          return configure(env.configure());
        case v1::Envelope::kAdvance:
          return advance(env.advance());
        case v1::Envelope::kCheckpoint:
          return checkpoint(env.checkpoint());
        case v1::Envelope::kRestore:
          return restore(env.restore());
        default:
          reply_error(fmt::format("unexpected {}; a solver accepts Configure, Advance, "
                                  "Checkpoint, Restore or Shutdown",
                                  protocol::body_name(env)),
                      "message type");
      }
    } catch (const SolverError& e) {
      fail(e.what(), e.where);
    } catch (const SceneError& e) {
      fail(e.what(), "scene");
    } catch (const ProtocolError& e) {
      reply_error(e.what(), "payload");  // refused, not fatal
    } catch (const std::exception& e) {
      fail(e.what(), "");
    }
  }

  void fail(const std::string& reason, const std::string& where) {
    failed_ = true;
    log::error(where.empty() ? reason : fmt::format("{} ({})", reason, where));
    reply_error(reason, where);
  }

  void configure(const v1::Configure& c) {
    if (configured_) throw SolverError("Configure received twice", "life cycle");
    scene_.emplace(scene::Scene::from_text(c.scene_yaml(), c.scene_path()));
    ConfigureContext ctx{*scene_, c.role(), c.output_dir(), {}};
    for (const auto& name : c.couplings()) ctx.couplings.push_back(name);
    data::Payload initial;
    TimeStep step = solver_.configure(ctx, initial);
    configured_ = true;
    failed_ = false;  // a refused Configure followed by a good one is not a failure
    v1::Envelope reply;
    auto* r = reply.mutable_configured();
    r->set_stable_dt(step.dt);
    r->set_dt_criterion(step.criterion);
    protocol::to_proto(initial, *r->mutable_initial());
    send(reply);
  }

  void advance(const v1::Advance& a) {
    if (!configured_) throw SolverError("Advance before Configure", "life cycle");
    outgoing_.Clear();
    run_advance(solver_, a, inputs_, outputs_, outgoing_);
    send(outgoing_);
  }

  void checkpoint(const v1::Checkpoint& c) {
    auto files = solver_.write_checkpoint(c.directory());
    v1::Envelope reply;
    for (const auto& f : files) reply.mutable_checkpoint_done()->add_files()->set_path(f);
    reply.mutable_checkpoint_done();
    send(reply);
  }

  void restore(const v1::Restore& r) {
    std::vector<std::string> files;
    for (const auto& f : r.files()) files.push_back(f.path());
    solver_.read_checkpoint(r.directory(), files);
    v1::Envelope reply;
    reply.mutable_restore_done();
    send(reply);
  }

  Solver& solver_;
  ServeOptions options_;
  std::optional<transport::CurveKeys> keys_;
  transport::Link link_;
  protocol::Session session_;
  std::optional<scene::Scene> scene_;
  data::Payload inputs_, outputs_;
  v1::Envelope incoming_, outgoing_;
  bool failed_ = false, configured_ = false;
};

}  // namespace

int serve(Solver& solver, const ServeOptions& options) {
  Server server(solver, options);
  return server.run();
}

}  // namespace dfb::participant
