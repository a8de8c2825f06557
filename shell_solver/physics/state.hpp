#pragma once
// The dynamic state of the shell: plain arrays keyed by node id (3 values per node, node-major:
// u[3*id+k]). Copying a ShellState and continuing gives a bit-identical run.

#include <cstdint>
#include <vector>

namespace dfb::shell {

struct ShellState {
  double time = 0;        ///< [s]
  std::int64_t step = 0;  ///< completed steps
  std::vector<double> u;  ///< displacement of the control nodes from the reference [m]
  std::vector<double> v;  ///< velocity [m/s]
  std::vector<double> a;  ///< acceleration [m/s^2], consistent with u, v at `time`

  static ShellState zeros(int num_nodes) {
    ShellState s;
    s.u.assign(3 * static_cast<std::size_t>(num_nodes), 0.0);
    s.v = s.u;
    s.a = s.u;
    return s;
  }
  bool operator==(const ShellState&) const = default;
};

}  // namespace dfb::shell
