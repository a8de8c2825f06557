// The participant API: a solver is its physics plus one small adapter implementing these verbs.
// The same adapter serves the protocol (`<solver> connect ...`, driven by the orchestrator) and
// the standalone mode (`<solver> run SCENE`), see participant/main.hpp.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/data/bulk.hpp"

namespace dfb::scene {
class Scene;
}

namespace dfb::participant {

struct TimeStep {
  double dt = 0;          // s, largest stable step
  std::string criterion;  // which limit sets it, in words
};

struct ConfigureContext {
  const scene::Scene& scene;
  std::string role;                    // "lbm", "dem" or "shell"
  std::string output_dir;              // where the solver may write its own files
  std::vector<std::string> couplings;  // active couplings: "lbm-dem", "dem-shell"
  bool coupled(const std::string& name) const;
};

// One Advance: exchange interval `exchange` of `exchanges` in window `window`, taken in `steps`
// equal steps. Times derive from these integers (coupling/plan.hpp), never from a running sum.
struct Interval {
  std::uint64_t window = 0;
  std::uint32_t exchange = 0, exchanges = 1;
  double window_dt = 0;
  std::uint32_t steps = 1;
  bool write_fields = false;
  double t_start() const;
  double t_end() const;
  double length() const { return window_dt / exchanges; }
  double dt() const { return length() / steps; }
};

struct Diagnostics {
  TimeStep stable;                        // as seen now
  std::map<std::string, double> figures;  // conservation and state figures, SI
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string program() const = 0;  // executable name, e.g. "rigid_barrier"
  virtual std::string version() const;      // defaults to the project's version
  virtual std::vector<std::string> capabilities() const { return {}; }

  // Validate the role's part of the scene and build the model; fill `initial` with what the
  // other solvers need before the first window. Throws SceneError (naming file:line and key)
  // or SolverError.
  virtual TimeStep configure(const ConfigureContext& context, data::Payload& initial) = 0;
  // Advance over `interval` with `inputs` held constant; put the outputs in `outputs`.
  virtual void advance(const Interval& interval, const data::Payload& inputs,
                       data::Payload& outputs) = 0;
  virtual Diagnostics report() = 0;
  // Write the whole state under `directory`; return the files written (relative paths).
  virtual std::vector<std::string> write_checkpoint(const std::string& directory);
  virtual void read_checkpoint(const std::string& directory, const std::vector<std::string>& files);
  virtual void finalize() {}
};

}  // namespace dfb::participant
