#include "shell_solver/physics/time_step.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace dfb::shell {

void block_matvec_free(const ShellModel& model, const BlockSparse& K, const double* x, double* y) {
  const int n = model.num_nodes();
  const auto& fixed = model.fixed_mask();
#pragma omp parallel for schedule(static) if (n >= 4096)
  for (int i = 0; i < n; ++i) {
    double s[3] = {0, 0, 0};
    for (int b = K.row_ptr[i]; b < K.row_ptr[i + 1]; ++b) {
      const int j = K.col[b];
      const double* blk = K.values.data() + 9 * static_cast<std::size_t>(b);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          if (!fixed[3 * j + c]) s[r] += blk[3 * r + c] * x[3 * j + c];
        }
      }
    }
    for (int r = 0; r < 3; ++r) y[3 * i + r] = fixed[3 * i + r] ? 0.0 : s[r];
  }
}

double max_eigenvalue_mass_stiffness(const ShellModel& model, const BlockSparse& K,
                                     int iterations) {
  // Symmetric form: A = M^-1/2 K M^-1/2 has the eigenvalues of M^-1 K.
  const int nd = model.num_dofs();
  const auto& m = model.lumped_mass();
  std::vector<double> x(nd), y(nd), t(nd);
  unsigned long long seed = 88172645463325252ULL;
  for (int i = 0; i < nd; ++i) {
    seed ^= seed << 13;
    seed ^= seed >> 7;
    seed ^= seed << 17;
    x[i] = model.is_fixed(i) ? 0.0 : static_cast<double>(seed % 2001) / 1000.0 - 1.0;
  }
  double lambda = 0;
  for (int it = 0; it < iterations; ++it) {
    double nrm = 0;
    for (double v : x) nrm += v * v;
    nrm = std::sqrt(nrm);
    if (!(nrm > 0)) return 0;
    for (int i = 0; i < nd; ++i) t[i] = x[i] / nrm / std::sqrt(m[i / 3]);
    block_matvec_free(model, K, t.data(), y.data());
    double rq = 0;
    for (int i = 0; i < nd; ++i) {
      y[i] /= std::sqrt(m[i / 3]);
      rq += y[i] * x[i] / nrm;
    }
    lambda = rq;
    x.swap(y);
  }
  return lambda;
}

TimeStepLimit stable_time_step(const ShellModel& model, const double* u, double safety,
                               int iterations) {
  if (!(safety > 0 && safety <= 1)) {
    std::ostringstream os;
    os << "stable_time_step: safety = " << safety << " is outside the allowed range (0, 1]";
    throw std::invalid_argument(os.str());
  }
  if (iterations < 10) {
    throw std::invalid_argument("stable_time_step: iterations = " + std::to_string(iterations) +
                                " is outside the allowed range [10, inf)");
  }
  BlockSparse K;
  model.tangent(u, K, kBothParts);
  const double lam = max_eigenvalue_mass_stiffness(model, K, iterations);
  model.tangent(u, K, kMembrane);
  const double lam_m = max_eigenvalue_mass_stiffness(model, K, iterations);
  model.tangent(u, K, kBending);
  const double lam_b = max_eigenvalue_mass_stiffness(model, K, iterations);
  TimeStepLimit out;
  const double omega = std::sqrt(std::max(lam, std::max(lam_m, lam_b)));
  out.dt = safety * 2.0 / omega;
  std::ostringstream os;
  os << (lam_b >= lam_m ? "bending" : "membrane") << " stiffness (omega_max = " << omega
     << " rad/s; membrane alone " << std::sqrt(lam_m) << ", bending alone " << std::sqrt(lam_b)
     << "; safety " << safety << ")";
  out.limit = os.str();
  return out;
}

}  // namespace dfb::shell
