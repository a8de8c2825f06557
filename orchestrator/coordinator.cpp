#include "orchestrator/coordinator.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>

#include <csignal>
#include <ctime>
#include <filesystem>
#include <random>
#include <sstream>

#include "common/coupling/plan.hpp"
#include "common/error/error.hpp"
#include "common/io/series.hpp"
#include "common/log/log.hpp"
#include "common/protocol/envelope.hpp"
#include "common/run/progress.hpp"
#include "common/scene/scene.hpp"
#include "common/transport/socket.hpp"
#include "messages.pb.h"
#include "orchestrator/peers.hpp"
#include "orchestrator/report.hpp"
#include "orchestrator/window_loop.hpp"

namespace dfb::orchestrator {
namespace fs = std::filesystem;
namespace v1 = protocol::v1;

namespace {

volatile int g_stop_signal = 0;
extern "C" void on_signal(int sig) { g_stop_signal = sig; }

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
}

std::string make_run_id() {
  std::random_device rd;
  std::uint64_t v = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return fmt::format("{:016x}", v);
}

std::string default_out_dir(const std::string& name) {
  std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return fmt::format("runs/{}-{}", name, stamp);
}

std::vector<std::string> split_command(const std::string& command) {
  std::istringstream in(command);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

std::vector<std::string> Roles::list() const {
  std::vector<std::string> out;
  if (lbm) out.push_back("lbm");
  if (dem) out.push_back("dem");
  if (shell) out.push_back("shell");
  return out;
}

Roles roles_of(const scene::Scene& scene) {
  Roles r;
  r.lbm = scene.has_section("fluid");
  r.dem = scene.has_section("grains");
  r.shell = scene.has_section("barrier");
  if (r.lbm && r.dem) r.couplings.push_back("lbm-dem");
  if (r.dem && r.shell) r.couplings.push_back("dem-shell");
  return r;
}

namespace {

class Run {
 public:
  Run(const RunOptions& o, scene::Scene scene) : options_(o), scene_(std::move(scene)) {}

  int execute() {
    auto t0 = Clock::now();
    auto root = scene_.root();
    report_.run_name = root.section("run").string("name");
    report_.scene_file = scene_.file();
    report_.run_id = make_run_id();
    report_.out_dir = options_.out_dir.empty() ? default_out_dir(report_.run_name) : options_.out_dir;
    fs::create_directories(report_.out_dir);
    ::chmod(report_.out_dir.c_str(), 0700);  // the ipc socket inside is the user's alone
    int code = 0;
    try {
      start();
      loop();
      report_.completed = true;
      peers_->shutdown_all("run completed");
    } catch (const RunFailure& e) {
      code = g_stop_signal ? 128 + g_stop_signal : 1;
      report_.status = e.what();
      log::error(e.what());
      if (peers_) peers_->shutdown_all("run stopped: another solver failed");
    }
    report_.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    finish();
    return code;
  }

 private:
  void start() {
    roles_ = roles_of(scene_);
    if (roles_.list().empty())
      throw RunFailure(fmt::format("{}: the scene has none of the sections fluid, grains, "
                                   "barrier: nothing to simulate",
                                   scene_.file()));
    std::string socket = fs::absolute(report_.out_dir + "/orchestrator.sock").string();
    if (socket.size() > 100) throw RunFailure("run directory path too long for an ipc socket: " +
                                              report_.out_dir + " (use a shorter --out)");
    hub_ = std::make_unique<transport::Hub>("ipc://" + socket);
    peers_ = std::make_unique<Peers>(*hub_, report_.run_id);
    auto solvers = scene_.root().section("solvers");
    const std::string base = fs::absolute(scene_.file()).parent_path().string();
    for (const auto& role : roles_.list()) {
      auto words = split_command(solvers.section(role).string("command"));
      if (words.empty()) throw RunFailure(solvers.where(role) + ".command is empty");
      words[0] = resolve_program(words[0], base);
      const std::string endpoint = hub_->endpoint();
      for (const std::string& a : {std::string("connect"), std::string("--endpoint"), endpoint,
                                   std::string("--role"), role, std::string("--run-id"),
                                   report_.run_id})
        words.push_back(a);
      Peer& p = peers_->add(role);
      commands_[role] = solvers.section(role).string("command");
      try {
        p.child = std::make_unique<Child>(role, words, report_.out_dir + "/" + role + ".log");
      } catch (const std::runtime_error& e) {
        throw RunFailure(fmt::format("{}: {} (solvers.{}.command)", solvers.where(role),
                                     e.what(), role));
      }
    }
    timeout_ = solvers.number("timeout");
    peers_->await_hellos(solvers.number("startup_timeout"), g_stop_signal);
    configure();
  }

  void configure() {
    for (const auto& role : roles_.list()) {
      v1::Envelope env;
      auto* c = env.mutable_configure();
      c->set_scene_yaml(scene_.text());
      c->set_scene_path(scene_.file());
      c->set_role(role);
      c->set_output_dir(fs::absolute(report_.out_dir).string());
      for (const auto& name : roles_.couplings) c->add_couplings(name);
      peers_->send(role, env, "Configured");
    }
    coupling::PlanInput in;
    auto root = scene_.root();
    auto cp = root.section("coupling");
    in.duration = root.section("run").number("duration");
    in.window_lbm_steps = static_cast<std::uint32_t>(cp.integer("window_lbm_steps"));
    in.dem_steps_per_exchange = static_cast<std::uint32_t>(cp.integer("dem_steps_per_exchange"));
    in.window = cp.number("window");
    in.schedule = cp.string("schedule") == "concurrent" ? coupling::Schedule::concurrent
                                                        : coupling::Schedule::sequential;
    for (const auto& role : roles_.list()) {
      auto env = peers_->await(role, v1::Envelope::kConfigured, timeout_, g_stop_signal);
      coupling::StableStep s{env->configured().stable_dt(), env->configured().dt_criterion()};
      (role == "lbm" ? in.lbm : role == "dem" ? in.dem : in.shell) = s;
      state_.initial[role] = env->configured().initial();
    }
    try {
      plan_ = coupling::make_plan(in);
    } catch (const std::invalid_argument& e) {
      throw RunFailure(fmt::format("{}: cannot plan the coupling windows: {}", scene_.file(),
                                   e.what()));
    }
    report_.plan = &plan_;
    log::info(fmt::format("{} windows of {:.6g} s ({}), schedule {}, {} exchange(s) per window",
                          plan_.windows, plan_.window_dt, plan_.window_reason,
                          coupling::schedule_name(plan_.schedule), plan_.exchanges));
  }

  void loop() {
    // Wall-time accounting covers the window loop only (start-up is reported as wall time).
    for (const auto& role : peers_->roles()) peers_->at(role).timing = Timing{};
    for (const char* f : {"barrier_force", "barrier_force_x", "barrier_force_y", "barrier_force_z"})
      series_.set_unit(f, "N");
    series_.set_unit("stable_dt", "s");
    series_.set_unit("compute_seconds", "s");
    auto t0 = Clock::now();
    WindowLoop wl(*peers_, plan_, roles_.lbm, roles_.dem, roles_.shell, timeout_, g_stop_signal);
    wl.set_initial(state_.initial);
    run::Progress progress("orchestrator", plan_.windows, plan_.end_time(), options_.progress);
    const double output_interval = scene_.root().section("run").number("output_interval");
    std::uint64_t next_output = 1;
    for (std::uint64_t w = 0; w < plan_.windows; ++w) {
      peers_->current_window = w;
      const double t_end = plan_.time(w + 1);
      bool fields = w + 1 == plan_.windows;
      if (output_interval > 0 && t_end >= next_output * output_interval * (1 - 1e-12)) {
        fields = true;
        while (next_output * output_interval <= t_end * (1 + 1e-12)) ++next_output;
      }
      wl.advance_window(w, fields, series_);
      report_.windows_done = w + 1;
      progress.update(w + 1, t_end);
    }
    progress.finish(plan_.windows, plan_.end_time());
    report_.loop_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    report_.final_figures = wl.last_figures();
  }

  void finish() {
    if (peers_) {
      for (const auto& role : peers_->roles()) {
        Peer& p = peers_->at(role);
        SolverSummary s;
        s.role = role;
        s.program = p.program.empty() ? "(no Hello)" : p.program;
        s.version = p.program_version;
        s.command = commands_[role];
        s.exit = p.child ? p.child->status_text() : "not started";
        s.pid = p.child ? p.child->pid() : 0;
        s.timing = p.timing;
        s.waiting = std::max(0.0, report_.loop_seconds - p.timing.busy);
        s.plan = !report_.plan ? nullptr : role == "lbm" ? &plan_.lbm
                                       : role == "dem" ? &plan_.dem : &plan_.shell;
        report_.solvers.push_back(s);
      }
    }
    try {
      series_.write_hdf5(report_.out_dir + "/series.h5");
      write_report(report_);
    } catch (const std::exception& e) {
      log::error(fmt::format("could not write the run's outputs: {}", e.what()));
    }
    if (options_.progress) std::fprintf(stderr, "%s", report_text(report_).c_str());
  }

  RunOptions options_;
  scene::Scene scene_;
  Roles roles_;
  std::unique_ptr<transport::Hub> hub_;
  std::unique_ptr<Peers> peers_;
  std::map<std::string, std::string> commands_;
  double timeout_ = 60;
  coupling::Plan plan_;
  struct {
    std::map<std::string, v1::Payload> initial;
  } state_;
  io::Series series_;
  ReportData report_;
};

}  // namespace

int run_scene(const RunOptions& options) {
  install_signal_handlers();
  std::optional<scene::Scene> scene;
  try {
    scene.emplace(scene::Scene::from_file(options.scene_file));
  } catch (const SceneError& e) {
    log::error(e.what());
    return 2;
  }
  Run run(options, std::move(*scene));
  return run.execute();
}

}  // namespace dfb::orchestrator
