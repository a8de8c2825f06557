// dem_solver: Hertzian grains with friction, walls and barrier contacts (role dem).
#include "common/participant/main.hpp"

#include "common/participant/solver.hpp"
#include "dem_solver/driver/dem_adapter.hpp"

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv,
      {"dem_solver", "dem", "Hertzian grains with friction, walls and barrier contacts"},
      [] { return dfb::dem::make_dem_solver(); });
}
