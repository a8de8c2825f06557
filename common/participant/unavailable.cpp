#include "common/participant/unavailable.hpp"

#include <fmt/format.h>

#include "common/error/error.hpp"
#include "common/participant/solver.hpp"

namespace dfb::participant {
namespace {

class Unavailable : public Solver {
 public:
  Unavailable(std::string program, std::string role, std::string missing)
      : program_(std::move(program)), role_(std::move(role)), missing_(std::move(missing)) {}
  std::string program() const override { return program_; }
  TimeStep configure(const ConfigureContext&, data::Payload&) override {
    const char* substitute = role_ == "shell" ? "rigid_barrier"
                             : role_ == "dem" ? "prescribed_grains"
                                              : "a protocol-speaking substitute";
    throw SolverError(fmt::format("{} cannot run this scene: {} is not implemented in this "
                                  "build yet. To run the scene now, set solvers.{}.command to {} "
                                  "(see README, 'Swapping a solver')",
                                  program_, missing_, role_, substitute),
                      "solvers." + role_ + ".command");
  }
  void advance(const Interval&, const data::Payload&, data::Payload&) override {
    throw SolverError(program_ + ": Advance before a successful Configure", "life cycle");
  }
  Diagnostics report() override { return {}; }

 private:
  std::string program_, role_, missing_;
};

}  // namespace

std::unique_ptr<Solver> unavailable(const std::string& program, const std::string& role,
                                    const std::string& missing) {
  return std::make_unique<Unavailable>(program, role, missing);
}

}  // namespace dfb::participant
