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
  long checkpoint_every = -1;    // windows; -1: the scene's run.checkpoint_every
  double checkpoint_wall = -1;   // s of wall time; -1: the scene's run.checkpoint_wall_interval
  double duration = -1;          // simulated s; -1: the scene's run.duration
  std::string resume_dir;        // set by resume_run: continue this run
  bool record = false;           // write RUN_DIR/trace/<role>.trace
  bool record_compress = false;  // with record: deflate each message (trace/trace.hpp)
};

// Returns the process exit code: 0 completed, 1 failed (the report says why), 2 bad scene,
// 130/143 interrupted.
int run_scene(const RunOptions& options);

// `orchestrator resume RUN_DIR`: relaunches the solvers of the run in RUN_DIR from its newest
// complete and valid checkpoint (falling back to older ones, saying why each was refused) and
// continues to the end. The outputs equal the uninterrupted run's, bit for bit.
int resume_run(RunOptions options);

// Which roles a scene needs and which couplings are active (also used by `check`).
struct Roles {
  bool lbm = false, dem = false, shell = false;
  std::vector<std::string> couplings;  // "lbm-dem", "dem-shell"
  std::vector<std::string> list() const;
};

}  // namespace dfb::orchestrator
