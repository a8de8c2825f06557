// lbm_solver: the free-surface Bingham Lattice-Boltzmann fluid with immersed grains (role lbm).
#include "common/participant/main.hpp"

#include "common/participant/solver.hpp"
#include "lbm_solver/driver/lbm_adapter.hpp"

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv,
      {"lbm_solver", "lbm", "free-surface Bingham Lattice-Boltzmann fluid with immersed grains"},
      [] { return dfb::lbm::make_lbm_solver(); });
}
