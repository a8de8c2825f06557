// shell_solver: Loop-subdivision Kirchhoff-Love thin shell (role shell).
// The physics library is issue #6's; until it is integrated this program refuses every scene
// with a message that says so, rather than pretending to simulate.
#include "common/participant/main.hpp"

#include "common/participant/solver.hpp"
#include "common/participant/unavailable.hpp"

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv, {"shell_solver", "shell", "Loop-subdivision Kirchhoff-Love thin-shell barrier"},
      [] {
        return dfb::participant::unavailable("shell_solver", "shell",
                                             "the shell physics (issue #6)");
      });
}
