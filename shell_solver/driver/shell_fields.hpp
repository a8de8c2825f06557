// Field output of the barrier: the deformed control mesh (RUN_DIR/fields/barrier.xdmf +
// barrier/*.h5) with displacement and velocity per node and the elastic energy per unit area
// per element, stretching and bending apart (the paper's figure of where the net is stressed).
#pragma once

#include <cstdint>
#include <string>

namespace dfb::shell {

class ShellModel;
struct ShellState;

void write_barrier_fields(const std::string& output_dir, const ShellModel& model,
                          const ShellState& state, std::uint64_t window, double time);

}  // namespace dfb::shell
