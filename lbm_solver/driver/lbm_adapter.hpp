// The lbm_solver's participant adapter: the LBM physics library behind the five verbs.
#pragma once

#include <memory>

namespace dfb::participant {
class Solver;
}

namespace dfb::lbm {
std::unique_ptr<participant::Solver> make_lbm_solver();
}
