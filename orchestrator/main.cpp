// orchestrator: runs a scene as a co-simulation of separate solver processes.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "common/error/error.hpp"
#include "common/log/log.hpp"
#include "common/run/memory.hpp"
#include "common/scene/reference.hpp"
#include "common/scene/scene.hpp"
#include "common/scene/schema.hpp"
#include "common/version.hpp"
#include "orchestrator/coordinator.hpp"

namespace dfb::orchestrator {
Roles roles_of(const scene::Scene& scene);
}

int main(int argc, char** argv) {
  using namespace dfb;
  dfb::run::keep_large_allocations_mapped();
  log::set_program("orchestrator");
  CLI::App app{
      "orchestrator: runs a debris-flow / flexible-barrier scene as a co-simulation of "
      "separate solver processes (lbm_solver, dem_solver, shell_solver or substitutes) "
      "kept in lockstep",
      "orchestrator"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);

  orchestrator::RunOptions opts;
  auto* run = app.add_subcommand("run", "Run a scene");
  run->add_option("SCENE", opts.scene_file, "Scene file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--out", opts.out_dir, "Run directory (default runs/<run.name>-<date-time>)");
  bool quiet = false;
  run->add_flag("--quiet", quiet, "No progress line and no report on stderr");
  run->add_flag("--record", opts.record,
                "Record every message to and from each solver in RUN_DIR/trace/<role>.trace");
  run->add_flag("--record-compress", opts.record_compress,
                "As --record, each message deflated (zlib); replay reads both forms");
  run->add_option(
      "--checkpoint-wall", opts.checkpoint_wall,
      "Seconds of wall time between checkpoints (overrides run.checkpoint_wall_interval)");
  run->add_option("--checkpoint-every", opts.checkpoint_every,
                  "Windows between checkpoints (overrides run.checkpoint_every)");
  run->add_option("--duration", opts.duration,
                  "Simulated seconds to run (overrides run.duration), e.g. for a quick look")
      ->check(CLI::PositiveNumber);

  orchestrator::RunOptions resume_opts;
  auto* resume = app.add_subcommand("resume", "Continue a run from its newest complete checkpoint");
  resume->add_option("RUN_DIR", resume_opts.resume_dir, "The run's directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  resume->add_flag("--quiet", quiet, "No progress line and no report on stderr");

  std::string check_file;
  auto* check = app.add_subcommand("check", "Validate a scene and say which solvers it needs");
  check->add_option("SCENE", check_file, "Scene file (YAML)")->required()->check(CLI::ExistingFile);

  app.add_subcommand("schema", "Print the scene reference (docs/scene-reference.md)");
  CLI11_PARSE(app, argc, argv);

  if (*resume) {
    resume_opts.progress = !quiet;
    return orchestrator::resume_run(resume_opts);
  }
  if (*run) {
    opts.progress = !quiet;
    opts.record = opts.record || opts.record_compress;
    return orchestrator::run_scene(opts);
  }
  if (*check) {
    try {
      auto scene = scene::Scene::from_file(check_file);
      auto roles = orchestrator::roles_of(scene);
      std::string list;
      for (const auto& r : roles.list()) list += " " + r;
      std::string couplings;
      for (const auto& c : roles.couplings) couplings += " " + c;
      std::cout << fmt::format("{}: valid; solvers:{}; couplings:{}\n", check_file,
                               list.empty() ? " none" : list,
                               couplings.empty() ? " none" : couplings);
      return 0;
    } catch (const SceneError& e) {
      log::error(e.what());
      return 2;
    }
  }
  std::cout << scene::reference_markdown(scene::scene_schema());
  return 0;
}
