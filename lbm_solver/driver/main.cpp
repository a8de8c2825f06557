// lbm_solver: the free-surface Bingham Lattice-Boltzmann fluid (role lbm).
// The physics library is issue #4's; until it is integrated this program refuses every scene
// with a message that says so, rather than pretending to simulate.
#include "common/participant/main.hpp"

#include "common/participant/solver.hpp"
#include "common/participant/unavailable.hpp"

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv, {"lbm_solver", "lbm", "free-surface Bingham Lattice-Boltzmann fluid"}, [] {
        return dfb::participant::unavailable("lbm_solver", "lbm", "the LBM physics (issue #4)");
      });
}
