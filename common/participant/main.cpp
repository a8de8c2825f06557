#include "common/participant/main.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "common/error/error.hpp"
#include "common/log/log.hpp"
#include "common/participant/solver.hpp"
#include "common/run/memory.hpp"
#include "common/scene/scene.hpp"
#include "common/version.hpp"

namespace dfb::participant {

int main(int argc, char** argv, const ProgramInfo& info, const Factory& factory) {
  dfb::run::keep_large_allocations_mapped();
  log::set_program(info.name);
  CLI::App app{fmt::format("{}: {}", info.name, info.summary), info.name};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);

  ServeOptions serve_opts;
  auto* connect = app.add_subcommand("connect",
                                     "Play a role in a run driven by the orchestrator "
                                     "(the orchestrator launches this)");
  connect->add_option("--endpoint", serve_opts.endpoint, "The orchestrator's endpoint")->required();
  connect->add_option("--role", serve_opts.role, "Role in the run: lbm, dem or shell")
      ->required()
      ->check(CLI::IsMember({"lbm", "dem", "shell"}));
  connect->add_option("--run-id", serve_opts.run_id, "The run's id")->required();
  connect
      ->add_option("--keys", serve_opts.keys_file,
                   "CurveZMQ key file of the run (tcp:// endpoints)")
      ->check(CLI::ExistingFile);
  connect
      ->add_option("--idle-timeout", serve_opts.idle_timeout_s,
                   "Exit if the orchestrator is silent this long (s)")
      ->capture_default_str();

  std::string scene_file;
  StandaloneOptions standalone{"", "runs/" + info.name};
  auto* run = app.add_subcommand("run", "Run a scene that needs only this program, standalone");
  run->add_option("SCENE", standalone.scene_file, "Scene file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--out", standalone.out_dir, "Output directory")->capture_default_str();
  run->add_option("--checkpoint-every", standalone.checkpoint_every,
                  "Windows between checkpoints in OUT/checkpoints (overrides "
                  "run.checkpoint_every)");
  run->add_option(
      "--checkpoint-wall", standalone.checkpoint_wall,
      "Seconds of wall time between checkpoints (overrides run.checkpoint_wall_interval)");

  std::string resume_dir;
  auto* resume = app.add_subcommand(
      "resume", "Continue a standalone run (run --out DIR) from its newest complete checkpoint");
  resume->add_option("DIR", resume_dir, "The run's output directory")
      ->required()
      ->check(CLI::ExistingDirectory);

  auto* check = app.add_subcommand("check", "Validate a scene for this program and exit");
  check->add_option("SCENE", scene_file, "Scene file (YAML)")->required()->check(CLI::ExistingFile);

  std::string trace_file;
  std::uint64_t from_window = 0;
  double tolerance = 0;
  auto* replay_cmd = app.add_subcommand(
      "replay",
      "Feed this program the inputs of a recorded run (orchestrator run --record) with "
      "no other process, and compare its outputs with the recording");
  replay_cmd->add_option("TRACE", trace_file, "RUN_DIR/trace/<role>.trace")
      ->required()
      ->check(CLI::ExistingFile);
  replay_cmd->add_option("--from-window", from_window, "Compare from this window on")
      ->capture_default_str();
  replay_cmd->add_option("--tolerance", tolerance, "Relative tolerance; 0 = bit for bit")
      ->capture_default_str();

  CLI11_PARSE(app, argc, argv);
  try {
    auto solver = factory();
    if (*connect) return serve(*solver, serve_opts);
    if (*run) return run_standalone(*solver, info, standalone);
    if (*resume) return resume_standalone(*solver, info, resume_dir);
    if (*replay_cmd) return replay(*solver, trace_file, from_window, tolerance);
    auto scene = scene::Scene::from_file(scene_file);
    data::Payload initial;
    auto step = solver->configure({scene, info.default_role, "", {}}, initial);
    std::cout << fmt::format("{}: {} is valid; stable step {:.6g} s ({})\n", info.name, scene_file,
                             step.dt, step.criterion);
    return 0;
  } catch (const SceneError& e) {
    log::error(e.what());
    return 2;
  } catch (const SolverError& e) {
    log::error(e.where.empty() ? e.what() : fmt::format("{} ({})", e.what(), e.where));
    return 1;
  } catch (const std::exception& e) {
    log::error(e.what());
    return 1;
  }
}

}  // namespace dfb::participant
