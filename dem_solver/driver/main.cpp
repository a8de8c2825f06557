// dem_solver: Hertzian grains with friction and barrier contacts (role dem).
// The physics library is issue #5's; until it is integrated this program refuses every scene
// with a message that says so, rather than pretending to simulate.
#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/participant/unavailable.hpp"

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv, {"dem_solver", "dem", "Hertzian grains with friction, walls and barrier contacts"},
      [] { return dfb::participant::unavailable("dem_solver", "dem", "the DEM physics (issue #5)"); });
}
