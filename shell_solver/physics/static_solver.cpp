#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "shell_solver/physics/implicit_solver.hpp"

namespace dfb::shell {

void StaticParams::validate() const {
  auto bad = [](const char* name, double v, const char* range) {
    std::ostringstream os;
    os << "static: " << name << " = " << v << " is outside the allowed range " << range;
    throw std::invalid_argument(os.str());
  };
  if (load_steps < 1) bad("load_steps", load_steps, "[1, inf)");
  if (!(tolerance > 0 && tolerance < 1)) bad("tolerance", tolerance, "(0, 1)");
  if (max_iterations < 1) bad("max_iterations", max_iterations, "[1, inf)");
}

StaticReport solve_static(const ShellModel& model, ShellState& s, const StaticParams& p) {
  p.validate();
  const int nd = model.num_dofs();
  SparseSystem sys(model);
  BlockSparse K;
  std::vector<double> fi(nd), fe(nd), r(nd), du(nd);
  StaticReport rep;
  std::fill(s.v.begin(), s.v.end(), 0.0);
  std::fill(s.a.begin(), s.a.end(), 0.0);
  for (int step = 1; step <= p.load_steps; ++step) {
    const double lf = static_cast<double>(step) / p.load_steps;
    model.external_force(lf, fe.data());
    for (int i = 0; i < nd; ++i) {
      if (model.is_fixed(i)) s.u[i] = lf * model.fixed_value(i);
    }
    bool ok = false;
    int it = 0;
    for (;; ++it) {
      model.internal_force(s.u.data(), fi.data());
      double scale = 0;
      for (int i = 0; i < nd; ++i) {
        r[i] = fe[i] - fi[i];
        scale = std::max({scale, std::abs(fe[i]), std::abs(fi[i])});
      }
      rep.residual = free_norm(model, r) / std::max(scale, 1e-300);
      if (!std::isfinite(rep.residual)) break;
      if (rep.residual <= p.tolerance || scale == 0 || (p.linear && it == 1)) {
        ok = true;
        break;
      }
      if (it == p.max_iterations) break;
      model.tangent(s.u.data(), K);
      sys.assemble(K, 1.0, 0.0);
      sys.factorize();
      sys.solve(r.data(), du.data());
      for (int i = 0; i < nd; ++i) s.u[i] += du[i];
    }
    rep.iterations.push_back(it);
    if (!ok) {
      std::ostringstream os;
      os << "static: load step " << step << "/" << p.load_steps << " (load factor " << lf
         << ") did not converge in " << p.max_iterations << " Newton iterations (relative "
         << "residual " << rep.residual << "); use more load_steps";
      rep.message = os.str();
      return rep;
    }
  }
  rep.converged = true;
  return rep;
}

}  // namespace dfb::shell
