#include "common/participant/solver.hpp"

#include <algorithm>

#include "common/coupling/plan.hpp"
#include "common/error/error.hpp"
#include "common/version.hpp"

namespace dfb::participant {

bool ConfigureContext::coupled(const std::string& name) const {
  return std::find(couplings.begin(), couplings.end(), name) != couplings.end();
}

double Interval::t_start() const {
  return coupling::interval_start(window, exchange, exchanges, window_dt);
}

double Interval::t_end() const {
  // The end of the last interval of window w is the start of window w + 1, exactly.
  return exchange + 1 == exchanges
             ? coupling::interval_start(window + 1, 0, exchanges, window_dt)
             : coupling::interval_start(window, exchange + 1, exchanges, window_dt);
}

std::string Solver::version() const {
  return kVersion;
}

std::vector<std::string> Solver::write_checkpoint(const std::string&) {
  throw SolverError(program() + " cannot write checkpoints yet (capability 'checkpoint' missing)");
}

void Solver::read_checkpoint(const std::string&, const std::vector<std::string>&) {
  throw SolverError(program() + " cannot read checkpoints yet (capability 'checkpoint' missing)");
}

}  // namespace dfb::participant
