// One run of a scene: launch the solvers the scene needs, keep them in lockstep window by
// window, record the time series, shut everything down, and write the run report.
#pragma once

#include <string>
#include <vector>

namespace dfb::orchestrator {

struct RunOptions {
  std::string scene_file;
  std::string out_dir;  // empty: runs/<run.name>-<date-time>
  bool progress = true;
};

// Returns the process exit code: 0 completed, 1 failed (the report says why), 2 bad scene,
// 130/143 interrupted.
int run_scene(const RunOptions& options);

// Which roles a scene needs and which couplings are active (also used by `check`).
struct Roles {
  bool lbm = false, dem = false, shell = false;
  std::vector<std::string> couplings;  // "lbm-dem", "dem-shell"
  std::vector<std::string> list() const;
};

}  // namespace dfb::orchestrator
