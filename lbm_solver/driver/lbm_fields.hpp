// Field output of the fluid: one uniform-grid frame (RUN_DIR/fields/fluid.xdmf + fluid/*.h5)
// with fill level, velocity, pressure, apparent viscosity and cell type, for ParaView and h5py.
#pragma once

#include <cstdint>
#include <string>

namespace dfb::lbm {

class Solver;

void write_fluid_fields(const std::string& output_dir, const Solver& solver, std::uint64_t window,
                        double time);

}  // namespace dfb::lbm
