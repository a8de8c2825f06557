// The shell_solver's participant adapter around the thin-shell physics library.
#pragma once

#include <memory>

namespace dfb::participant {
class Solver;
}

namespace dfb::shell {
std::unique_ptr<participant::Solver> make_shell_solver();
}
