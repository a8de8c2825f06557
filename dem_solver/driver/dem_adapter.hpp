// The dem_solver's participant adapter: the DEM physics library behind the five verbs.
#pragma once

#include <memory>

namespace dfb::participant {
class Solver;
}

namespace dfb::dem {
std::unique_ptr<participant::Solver> make_dem_solver();
}
