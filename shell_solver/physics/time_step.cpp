#include "shell_solver/physics/time_step.hpp"

#include <algorithm>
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

double max_eigenvalue_mass_stiffness(const ShellModel& model, const BlockSparse& K, int iterations,
                                     std::vector<double>* mode, double rel_tol) {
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
  double lambda = 0, lambda_old = 0;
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
    if (it % 10 == 9) {
      if (std::abs(lambda - lambda_old) <= rel_tol * std::abs(lambda)) break;
      lambda_old = lambda;
    }
  }
  if (mode) {
    mode->assign(nd, 0.0);
    for (int i = 0; i < nd; ++i) (*mode)[i] = x[i] / std::sqrt(m[i / 3]);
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
  std::vector<double> phi;
  const double lam = max_eigenvalue_mass_stiffness(model, K, iterations, &phi, 1e-6);
  // membrane / bending shares of phi.K.phi by central differences of the two force parts
  const int nd = model.num_dofs();
  double pmax = 0;
  for (double v : phi) pmax = std::max(pmax, std::abs(v));
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Vec3& p : model.mesh().nodes) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  const double size = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const double eps = 1e-7 * size / std::max(pmax, 1e-300);
  std::vector<double> up(u, u + nd), um(u, u + nd), fp(nd), fm(nd);
  for (int i = 0; i < nd; ++i) {
    up[i] += eps * phi[i];
    um[i] -= eps * phi[i];
  }
  double share[2] = {0, 0};
  const int part[2] = {kMembrane, kBending};
  for (int k = 0; k < 2; ++k) {
    model.internal_force(up.data(), fp.data(), nullptr, part[k]);
    model.internal_force(um.data(), fm.data(), nullptr, part[k]);
    for (int i = 0; i < nd; ++i) {
      if (!model.is_fixed(i)) share[k] += phi[i] * (fp[i] - fm[i]) / (2 * eps);
    }
  }
  const double tot = std::abs(share[0]) + std::abs(share[1]);
  const double membrane_share = tot > 0 ? std::abs(share[0]) / tot : 0.5;
  TimeStepLimit out;
  const double omega = std::sqrt(lam);
  out.dt = safety * 2.0 / omega;
  std::ostringstream os;
  os << (membrane_share >= 0.5 ? "membrane" : "bending") << " stiffness (omega_max = " << omega
     << " rad/s, top mode " << std::lround(100 * membrane_share) << " % membrane energy; safety "
     << safety << ")";
  out.limit = os.str();
  return out;
}

}  // namespace dfb::shell
