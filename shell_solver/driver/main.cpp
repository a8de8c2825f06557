// shell_solver: Loop-subdivision Kirchhoff-Love thin shell (role shell).
#include "common/participant/main.hpp"

#include "common/participant/solver.hpp"
#include "shell_solver/driver/shell_adapter.hpp"

int main(int argc, char** argv) {
  return dfb::participant::main(
      argc, argv, {"shell_solver", "shell", "Loop-subdivision Kirchhoff-Love thin-shell barrier"},
      [] { return dfb::shell::make_shell_solver(); });
}
