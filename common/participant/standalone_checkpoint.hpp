// Checkpoints of a standalone run (`<solver> run SCENE --out DIR` with run.checkpoint_every,
// run.checkpoint_wall_interval, --checkpoint-every or --checkpoint-wall), in the layout and with
// the manifest of the orchestrator's (common/checkpoint/manifest.hpp):
// DIR/checkpoints/wNNNNNNNNNNNN/{<role>/..., standalone.h5, manifest.json}, so that
// `<solver> resume DIR` continues bit for bit. DIR/run.json says what `resume` needs.
#pragma once

#include <cstdint>
#include <string>

#include "common/checkpoint/manifest.hpp"
#include "common/io/state_file.hpp"

namespace dfb::participant {

class Solver;

// DIR/run.json of a standalone run: what `<solver> resume DIR` needs to continue it.
struct StandaloneRun {
  std::string program, scene_file, run_id, scene_sha256;
  long checkpoint_every = -1;   // the command line's override; -1: the scene's
  double checkpoint_wall = -1;  // the command line's override; -1: the scene's
};

void write_run_file(const std::string& dir, const StandaloneRun& run);
// Throws std::runtime_error naming the file and what is wrong.
StandaloneRun read_run_file(const std::string& dir);

// Asks the solver for its state at window boundary `window` and writes the checkpoint with the
// driver's own state `own` (standalone.h5) and the manifest; keeps the newest `keep`. Throws
// std::runtime_error saying that the previous checkpoints are intact.
void take_standalone_checkpoint(Solver& solver, const std::string& role, const StandaloneRun& run,
                                const std::string& dir, std::uint64_t window, const io::State& own,
                                std::size_t keep);

struct ResumePoint {
  std::string folder;  // the checkpoint's folder
  checkpoint::Manifest manifest;
  io::State own;  // standalone.h5
};

// The newest complete checkpoint in `dir` whose files match their checksums, taken with this
// scene and by `program_version` for `role`; each refused one is logged with the reason. Throws
// std::runtime_error if there is none.
ResumePoint pick_standalone_checkpoint(const std::string& dir, const StandaloneRun& run,
                                       const std::string& role, const std::string& program_version);

// Restores the solver (configured already) from the checkpoint.
void restore_standalone(Solver& solver, const std::string& role, const ResumePoint& point);

}  // namespace dfb::participant
