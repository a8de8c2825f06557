// `<solver> run SCENE --out DIR` and `<solver> resume DIR`: the role alone, windows planned as
// the orchestrator would for it, with the same output windows and checkpoints.
#include <fmt/format.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>

#include "common/coupling/plan.hpp"
#include "common/io/series.hpp"
#include "common/log/log.hpp"
#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/participant/standalone_checkpoint.hpp"
#include "common/run/progress.hpp"
#include "common/run/run_dir.hpp"
#include "common/scene/scene.hpp"

namespace dfb::participant {
namespace {
using Clock = std::chrono::steady_clock;

std::string make_run_id() {
  std::random_device rd;
  std::uint64_t v = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return fmt::format("{:016x}", v);
}

coupling::Plan plan_for(const scene::Scene& scene, const std::string& role, const TimeStep& step) {
  coupling::PlanInput in;
  auto root = scene.root();
  in.duration = root.section("run").number("duration");
  in.window = root.section("coupling").number("window");
  in.dem_steps_per_exchange =
      static_cast<std::uint32_t>(root.section("coupling").integer("dem_steps_per_exchange"));
  coupling::StableStep stable{step.dt, step.criterion};
  if (role == "lbm") in.lbm = stable;
  if (role == "dem") in.dem = stable;
  if (role == "shell") in.shell = stable;
  return coupling::make_plan(in);
}

// The whole standalone run, fresh (`resume` empty) or from a checkpoint.
int drive(Solver& solver, const ProgramInfo& info, const StandaloneRun& run,
          const std::string& out_dir, const std::optional<ResumePoint>& resume) {
  auto scene = scene::Scene::from_file(run.scene_file);
  const std::string& role_name = info.default_role;
  ConfigureContext ctx{scene, role_name, out_dir, {}};
  data::Payload initial;
  TimeStep step = solver.configure(ctx, initial);
  const coupling::Plan plan = plan_for(scene, role_name, step);
  const coupling::RolePlan& role = role_name == "lbm"   ? plan.lbm
                                   : role_name == "dem" ? plan.dem
                                                        : plan.shell;
  // Alone, the window is this solver's steps unless the scene sets coupling.window: then its
  // reason already names the stable step's limit, said once.
  if (plan.window_reason != "coupling.window" && role.dt == step.dt)
    log::info(fmt::format(
        "{} windows of {:.6g} s, each {} step(s) of {:.6g} s: the stable step, "
        "set by {}",
        plan.windows, plan.window_dt, role.steps_per_interval, role.dt, step.criterion));
  else
    log::info(
        fmt::format("{} windows of {:.6g} s ({}); {} step(s) of {:.6g} s each, stable step "
                    "{:.6g} s set by {}",
                    plan.windows, plan.window_dt, plan.window_reason, role.steps_per_interval,
                    role.dt, step.dt, step.criterion));

  auto root = scene.root();
  const auto every = static_cast<std::uint64_t>(
      run.checkpoint_every >= 0 ? run.checkpoint_every
                                : root.section("run").integer("checkpoint_every"));
  const double wall_interval = run.checkpoint_wall >= 0
                                   ? run.checkpoint_wall
                                   : root.section("run").number("checkpoint_wall_interval");
  const auto keep = static_cast<std::size_t>(root.section("run").integer("checkpoint_keep"));
  const double output_interval = root.section("run").number("output_interval");

  io::Series series;
  // The same output windows as the orchestrator's (coordinator.cpp): the first at
  // t >= output_interval, then one per interval reached, so a standalone run and a coupled one
  // write the same field frames.
  std::uint64_t next_output = 1, first = 0;
  if (resume) {
    restore_standalone(solver, role_name, *resume);
    series.load(resume->own);
    first = resume->manifest.window;
    next_output = resume->own.integers.at("next_output").at(0);
  }
  run::Progress progress(info.name, plan.windows, plan.end_time(), true, first);
  auto t0 = Clock::now(), last_checkpoint = t0;
  data::Payload inputs, outputs;
  for (std::uint64_t w = first; w < plan.windows; ++w) {
    Interval iv{w, 0, 1, plan.window_dt, role.steps_per_interval, false};
    if (output_interval > 0 && iv.t_end() >= next_output * output_interval * (1 - 1e-12)) {
      iv.write_fields = true;
      while (next_output * output_interval <= iv.t_end() * (1 + 1e-12)) ++next_output;
    }
    if (w + 1 == plan.windows) iv.write_fields = true;
    outputs = data::Payload{};
    solver.advance(iv, inputs, outputs);
    Diagnostics d = solver.report();
    series.append(role_name, iv.t_end(), d.figures);
    progress.update(w + 1, iv.t_end());
    // As in the orchestrator: checkpoints never change the state, so taking them by wall time
    // keeps the run deterministic.
    const bool by_windows = every > 0 && (w + 1) % every == 0;
    const bool by_wall =
        wall_interval > 0 &&
        std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= wall_interval;
    if ((by_windows || by_wall) && w + 1 < plan.windows) {
      io::State own;
      series.save(own);
      own.integers["window"] = {w + 1};
      own.integers["next_output"] = {next_output};
      take_standalone_checkpoint(solver, role_name, run, out_dir, w + 1, own, keep);
      last_checkpoint = Clock::now();
    }
  }
  progress.finish(plan.windows, plan.end_time());
  solver.finalize();
  double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  series.write_hdf5(out_dir + "/series.h5");

  nlohmann::json report = {
      {"program", info.name},
      {"scene", run.scene_file},
      {"mode", "standalone"},
      {"windows", plan.windows},
      {"window_dt", plan.window_dt},
      {"window_reason", plan.window_reason},
      {"steps_per_window", role.steps_per_interval},
      {"dt", role.dt},
      {"stable_dt", step.dt},
      {"dt_criterion", step.criterion},
      {"wall_seconds", wall},
      {"resumed_from_window", resume ? static_cast<long>(first) : -1L},
  };
  std::ofstream(out_dir + "/report.json") << report.dump(2) << "\n";
  log::info(fmt::format("done: {} windows in {:.3g} s{}; outputs in {}", plan.windows - first, wall,
                        resume ? fmt::format(" (from window {})", first) : "", out_dir));
  return 0;
}

}  // namespace

int run_standalone(Solver& solver, const ProgramInfo& info, const StandaloneOptions& options) {
  StandaloneRun run;
  run.program = info.name;
  run.scene_file = options.scene_file;
  run.run_id = make_run_id();
  run.scene_sha256 = io::sha256_text(scene::Scene::from_file(options.scene_file).text());
  run.checkpoint_every = options.checkpoint_every;
  run.checkpoint_wall = options.checkpoint_wall;
  run::prepare_run_dir(options.out_dir, info.name + " run");
  write_run_file(options.out_dir, run);
  return drive(solver, info, run, options.out_dir, std::nullopt);
}

int resume_standalone(Solver& solver, const ProgramInfo& info, const std::string& dir) {
  StandaloneRun run = read_run_file(dir);
  if (run.program != info.name)
    throw std::runtime_error(fmt::format("{}/run.json: a run of {}; resume it with {} resume {}",
                                         dir, run.program, run.program, dir));
  // Checkpoints are checked against the scene file as it is now: an edited scene is refused.
  StandaloneRun now = run;
  now.scene_sha256 = io::sha256_text(scene::Scene::from_file(run.scene_file).text());
  auto point = pick_standalone_checkpoint(dir, now, info.default_role,
                                          solver.program() + " " + solver.version());
  return drive(solver, info, run, dir, point);
}

}  // namespace dfb::participant
