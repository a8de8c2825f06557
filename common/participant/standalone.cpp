#include <fmt/format.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/coupling/plan.hpp"
#include "common/io/series.hpp"
#include "common/log/log.hpp"
#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/run/progress.hpp"
#include "common/scene/scene.hpp"

namespace dfb::participant {

int run_standalone(Solver& solver, const ProgramInfo& info, const std::string& scene_file,
                   const std::string& out_dir) {
  auto scene = scene::Scene::from_file(scene_file);
  std::filesystem::create_directories(out_dir);
  ::chmod(out_dir.c_str(), 0700);
  ConfigureContext ctx{scene, info.default_role, out_dir, {}};
  data::Payload initial;
  TimeStep step = solver.configure(ctx, initial);

  coupling::PlanInput in;
  auto root = scene.root();
  in.duration = root.section("run").number("duration");
  in.window = root.section("coupling").number("window");
  in.dem_steps_per_exchange =
      static_cast<std::uint32_t>(root.section("coupling").integer("dem_steps_per_exchange"));
  coupling::StableStep stable{step.dt, step.criterion};
  if (info.default_role == "lbm") in.lbm = stable;
  if (info.default_role == "dem") in.dem = stable;
  if (info.default_role == "shell") in.shell = stable;
  coupling::Plan plan = coupling::make_plan(in);
  const coupling::RolePlan& role = info.default_role == "lbm"   ? plan.lbm
                                   : info.default_role == "dem" ? plan.dem
                                                                : plan.shell;
  log::info(
      fmt::format("{} windows of {:.6g} s ({}); {} step(s) of {:.6g} s each, stable step "
                  "{:.6g} s set by {}",
                  plan.windows, plan.window_dt, plan.window_reason, role.steps_per_interval,
                  role.dt, step.dt, step.criterion));

  io::Series series;
  run::Progress progress(info.name, plan.windows, plan.end_time());
  const double output_interval = root.section("run").number("output_interval");
  // The same output windows as the orchestrator's (coordinator.cpp): the first at
  // t >= output_interval, then one per interval reached, so a standalone run and a coupled one
  // write the same field frames.
  std::uint64_t next_output = 1;
  auto t0 = std::chrono::steady_clock::now();
  data::Payload inputs, outputs;
  for (std::uint64_t w = 0; w < plan.windows; ++w) {
    Interval iv{w, 0, 1, plan.window_dt, role.steps_per_interval, false};
    if (output_interval > 0 && iv.t_end() >= next_output * output_interval * (1 - 1e-12)) {
      iv.write_fields = true;
      while (next_output * output_interval <= iv.t_end() * (1 + 1e-12)) ++next_output;
    }
    if (w + 1 == plan.windows) iv.write_fields = true;
    outputs = data::Payload{};
    solver.advance(iv, inputs, outputs);
    Diagnostics d = solver.report();
    series.append(info.default_role, iv.t_end(), d.figures);
    progress.update(w + 1, iv.t_end());
  }
  progress.finish(plan.windows, plan.end_time());
  solver.finalize();
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  series.write_hdf5(out_dir + "/series.h5");

  nlohmann::json report = {
      {"program", info.name},
      {"scene", scene_file},
      {"mode", "standalone"},
      {"windows", plan.windows},
      {"window_dt", plan.window_dt},
      {"window_reason", plan.window_reason},
      {"steps_per_window", role.steps_per_interval},
      {"dt", role.dt},
      {"stable_dt", step.dt},
      {"dt_criterion", step.criterion},
      {"wall_seconds", wall},
  };
  std::ofstream(out_dir + "/report.json") << report.dump(2) << "\n";
  log::info(
      fmt::format("done: {} windows in {:.3g} s; outputs in {}", plan.windows, wall, out_dir));
  return 0;
}

}  // namespace dfb::participant
