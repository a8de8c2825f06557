// The conformance kit: drives any solver executable through the protocol's life cycle and
// says, item by item, what it does right or wrong. For authors of substitutes:
//
//   conformance PROGRAM --role ROLE --scene SCENE [--windows N] [--expect-refusal]
//
// Checks: Hello with the role; a bad Configure is refused with an Error and the process stays;
// Configure gives Configured; an unexpected message and a message of another run are refused
// and the process stays; N windows advance and each Report echoes its window; with the
// "checkpoint" capability, a checkpoint after N/2 windows restored in a new process continues
// bit for bit like the straight run; Shutdown gives Goodbye and exit status 0.
// --expect-refusal: for a program that must refuse the scene (physics not built): Hello, an
// Error naming the reason, then a clean shutdown.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "common/protocol/envelope.hpp"
#include "common/transport/socket.hpp"
#include "messages.pb.h"
#include "orchestrator/process.hpp"

namespace {
using namespace dfb;
namespace v1 = protocol::v1;
namespace fs = std::filesystem;

int failures = 0;
void check(bool ok, const std::string& what, const std::string& detail = {}) {
  std::cout << (ok ? "PASS  " : "FAIL  ") << what << (detail.empty() ? "" : ": " + detail) << "\n";
  if (!ok) ++failures;
}

struct Session {
  transport::Hub& hub;
  std::string role;
  protocol::Session s;
  std::unique_ptr<orchestrator::Child> child;

  void send(v1::Envelope& e) {
    s.stamp(e);
    hub.send(role, e);
  }
  // The next message, or an empty envelope after 10 s.
  v1::Envelope receive() {
    transport::Received in;
    v1::Envelope e;
    for (int i = 0; i < 200; ++i) {
      if (hub.receive(std::chrono::milliseconds(50), in)) {
        s.open(in.data(), in.size(), e);
        return e;
      }
      if (child->exited()) break;
    }
    return e;
  }
};

std::unique_ptr<Session> launch(transport::Hub& hub, const std::string& program,
                                const std::string& role, const std::string& run_id,
                                const std::string& log) {
  auto s = std::make_unique<Session>(Session{hub, role, protocol::Session(run_id, role), nullptr});
  s->child = std::make_unique<orchestrator::Child>(
      role,
      std::vector<std::string>{program, "connect", "--endpoint", hub.endpoint(), "--role", role,
                               "--run-id", run_id},
      log);
  return s;
}

v1::Envelope configure(Session& s, const std::string& yaml, const std::string& path) {
  v1::Envelope c;
  c.mutable_configure()->set_scene_yaml(yaml);
  c.mutable_configure()->set_scene_path(path);
  c.mutable_configure()->set_role(s.role);
  c.mutable_configure()->set_output_dir(fs::temp_directory_path().string());
  s.send(c);
  return s.receive();
}

std::string advance(Session& s, std::uint64_t w, double dt) {
  v1::Envelope a;
  a.mutable_advance()->set_window(w);
  a.mutable_advance()->set_exchanges(1);
  a.mutable_advance()->set_steps(1);
  a.mutable_advance()->set_window_dt(dt);
  s.send(a);
  v1::Envelope r = s.receive();
  if (!r.has_report() || r.report().window() != w) return {};
  // Canonical text of what must continue bit for bit: the outputs and the figures in name
  // order (protobuf maps serialize in no fixed order; compute time is wall time).
  std::string canonical = r.report().outputs().SerializeAsString();
  std::map<std::string, double> figures(r.report().diagnostics().figures().begin(),
                                        r.report().diagnostics().figures().end());
  for (const auto& [k, v] : figures) canonical += fmt::format("|{}={:a}", k, v);
  return canonical;
}

// Shutdown, Goodbye, and an exit within 5 s (with status 0 unless `any_status`).
bool shutdown(Session& s, bool any_status = false) {
  v1::Envelope bye;
  bye.mutable_shutdown()->set_reason("conformance");
  s.send(bye);
  bool goodbye = s.receive().has_goodbye();
  s.child->stop(5);
  return goodbye && (any_status || s.child->clean_exit());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"conformance: checks that a program speaks the co-simulation protocol"};
  std::string program, role, scene_file;
  int windows = 6;
  bool expect_refusal = false;
  app.add_option("PROGRAM", program, "The executable to check")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--role", role, "lbm, dem or shell")->required();
  app.add_option("--scene", scene_file, "A scene the program can run")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--windows", windows, "Windows to advance (even)")->capture_default_str();
  app.add_flag("--expect-refusal", expect_refusal, "The program must refuse the scene");
  CLI11_PARSE(app, argc, argv);

  std::stringstream text;
  text << std::ifstream(scene_file).rdbuf();
  const std::string yaml = text.str();
  const fs::path dir = fs::temp_directory_path() / fmt::format("dfb-conformance-{}", ::getpid());
  fs::create_directories(dir);
  transport::Hub hub("ipc://" + (dir / "hub.sock").string());
  const std::string run_id = "conformance";

  auto a = launch(hub, program, role, run_id, (dir / "a.log").string());
  v1::Envelope hello = a->receive();
  check(hello.has_hello() && hello.hello().role() == role, "Hello with the role",
        hello.has_hello() ? hello.hello().program() : "no Hello within 10 s");
  if (!hello.has_hello()) return 1;
  const bool can_checkpoint =
      std::find(hello.hello().capabilities().begin(), hello.hello().capabilities().end(),
                "checkpoint") != hello.hello().capabilities().end();

  v1::Envelope bad = configure(*a, "run: [unclosed", "bad.yaml");
  check(bad.has_error() && !a->child->exited(), "a bad Configure is refused with an Error",
        bad.has_error() ? bad.error().reason().substr(0, 80) : "no Error");

  v1::Envelope conf = configure(*a, yaml, scene_file);
  if (expect_refusal) {
    check(conf.has_error() && !conf.error().reason().empty(), "the scene is refused with a reason",
          conf.has_error() ? conf.error().reason().substr(0, 100) : protocol::body_name(conf));
    check(shutdown(*a, true), "Shutdown gives Goodbye and the process exits",
          a->child->status_text());
    fs::remove_all(dir);
    return failures ? 1 : 0;
  }
  check(conf.has_configured() && conf.configured().stable_dt() > 0, "Configure gives Configured",
        conf.has_error() ? conf.error().reason() : "");
  if (!conf.has_configured()) return 1;
  const double dt = conf.configured().stable_dt();

  v1::Envelope odd;
  odd.mutable_hello()->set_role("intruder");
  a->send(odd);
  v1::Envelope refused = a->receive();
  check(refused.has_error() && !a->child->exited(), "an unexpected message is refused");

  v1::Envelope stranger;
  stranger.mutable_shutdown();
  stranger.set_protocol_version(v1::VERSION_CURRENT);
  stranger.set_run_id("another-run");
  stranger.set_sequence(a->s.next_incoming());  // only the run id is wrong
  hub.send(role, stranger);
  v1::Envelope refused2 = a->receive();
  check(refused2.has_error() && !a->child->exited(), "a message of another run is refused",
        refused2.has_error() ? refused2.error().reason().substr(0, 80) : "");

  std::vector<std::string> straight;
  for (int w = 0; w < windows; ++w) straight.push_back(advance(*a, w, dt));
  check(std::all_of(straight.begin(), straight.end(), [](auto& r) { return !r.empty(); }),
        fmt::format("{} windows advance, each Report echoing its window", windows));
  check(shutdown(*a), "Shutdown gives Goodbye and exit status 0");

  if (can_checkpoint) {
    const int half = windows / 2;
    auto b = launch(hub, program, role, run_id + "b", (dir / "b.log").string());
    b->receive();
    configure(*b, yaml, scene_file);
    for (int w = 0; w < half; ++w) advance(*b, w, dt);
    fs::create_directories(dir / "ckpt");
    v1::Envelope ck;
    ck.mutable_checkpoint()->set_directory((dir / "ckpt").string());
    ck.mutable_checkpoint()->set_window(half);
    b->send(ck);
    v1::Envelope done = b->receive();
    check(done.has_checkpoint_done() && done.checkpoint_done().files_size() > 0,
          "Checkpoint writes files");
    shutdown(*b);
    auto c = launch(hub, program, role, run_id + "c", (dir / "c.log").string());
    c->receive();
    configure(*c, yaml, scene_file);
    v1::Envelope rs;
    rs.mutable_restore()->set_directory((dir / "ckpt").string());
    rs.mutable_restore()->set_window(half);
    for (const auto& f : done.checkpoint_done().files()) *rs.mutable_restore()->add_files() = f;
    c->send(rs);
    check(c->receive().has_restore_done(), "Restore in a new process");
    bool same = true;
    for (int w = half; w < windows; ++w) same = same && advance(*c, w, dt) == straight[w];
    check(same, "restored run continues bit for bit like the straight run");
    shutdown(*c);
  } else {
    std::cout << "SKIP  checkpoint and restore (no 'checkpoint' capability)\n";
  }
  fs::remove_all(dir);
  std::cout << (failures ? fmt::format("{} check(s) failed\n", failures) : "all checks passed\n");
  return failures ? 1 : 0;
}
