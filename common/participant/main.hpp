// The command line every solver and substitute shares:
//   <program> connect --endpoint E --role R --run-id ID   (launched by the orchestrator)
//   <program> run SCENE [--out DIR] [--checkpoint-every N] [--checkpoint-wall S]
//                                                          (standalone, scenes needing only it)
//   <program> resume DIR                                   (continue a standalone run)
//   <program> check SCENE                                  (validate the scene for this program)
//   <program> replay TRACE [--from-window N] [--tolerance X]  (re-run recorded inputs alone)
// so a solver's main() is one call: return participant::main(argc, argv, info, factory).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace dfb::participant {

class Solver;

struct ProgramInfo {
  std::string name;          // "rigid_barrier"
  std::string default_role;  // the role it plays standalone: "lbm", "dem" or "shell"
  std::string summary;       // one line for --help
};

using Factory = std::function<std::unique_ptr<Solver>()>;

int main(int argc, char** argv, const ProgramInfo& info, const Factory& factory);

struct ServeOptions {
  std::string endpoint, role, run_id;
  std::string keys_file;        // CurveZMQ client keys, for tcp:// endpoints
  double idle_timeout_s = 600;  // exit if the orchestrator says nothing for this long
};

// The protocol loop (serve.cpp): Hello, then answer Configure, Advance, Checkpoint, Restore
// until Shutdown. Returns the process exit code.
int serve(Solver& solver, const ServeOptions& options);

struct StandaloneOptions {
  std::string scene_file, out_dir;
  long checkpoint_every = -1;   // windows; -1: the scene's run.checkpoint_every
  double checkpoint_wall = -1;  // s of wall time; -1: the scene's run.checkpoint_wall_interval
};

// The standalone loop (standalone.cpp): configure from the scene, plan the windows as the
// orchestrator would for this role alone, advance to the end taking checkpoints as asked
// (DIR/checkpoints, standalone_checkpoint.hpp), write series.h5 and report.json.
int run_standalone(Solver& solver, const ProgramInfo& info, const StandaloneOptions& options);
// `<solver> resume DIR`: continues the standalone run in DIR from its newest complete and valid
// checkpoint; its outputs equal those of the run straight through, byte for byte.
int resume_standalone(Solver& solver, const ProgramInfo& info, const std::string& dir);

// The replay driver (replay.cpp): feeds the solver the inputs of a trace written by
// `orchestrator run --record` and compares each reply with the recorded one from window
// `from_window` on (relative tolerance `tolerance`, 0 = bit for bit). Prints the first
// difference (window, interval, field, values) and returns 1, or returns 0.
int replay(Solver& solver, const std::string& trace_path, std::uint64_t from_window,
           double tolerance);

}  // namespace dfb::participant
