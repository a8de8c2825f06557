#include "lbm_solver/physics/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dfb::lbm {
namespace {

bool fluid(Cell c) {
  return c == Cell::kLiquid || c == Cell::kInterface;
}

struct CellMoments {
  double rho, u[3];
};

CellMoments cell_moments(const double f[kQ], const LatticeModel& m) {
  double j[3];
  CellMoments c{};
  moments(f, c.rho, j);
  // f is post-collision: j_post = j_pre + F, and u = (j_pre + F/2)/rho = (j_post - F/2)/rho.
  for (int a = 0; a < 3; ++a) c.u[a] = (j[a] - 0.5 * c.rho * m.g[a]) / c.rho;
  return c;
}

}  // namespace

// Liquid cells carry their density, interface cells their tracked mass.
double lattice_mass(const State& s, bool pushed) {
  const Grid& g = s.grid;
  double mass = 0, f[kQ];
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t i = g.index(x, y, z);
        if (s.flag[i] == Cell::kInterface) {
          mass += s.mass[i];
        } else if (s.flag[i] == Cell::kLiquid) {
          load_cell(s, pushed, x, y, z, f);
          double r = 0;
          for (int q = 0; q < kQ; ++q) r += f[q];
          mass += r;
        }
      }
  return mass;
}

Inspection inspect(const State& s, const LatticeModel& m, const Units& un, double reference_mass,
                   const DivergenceLimits& lim, bool pushed) {
  Inspection out;
  Diagnostics& d = out.diagnostics;
  d.step = s.step;
  const Grid& g = s.grid;
  const std::size_t n = g.cells();
  auto report = [&](const std::string& crit, std::size_t i, const std::string& detail) {
    Divergence v;
    v.criterion = crit;
    v.step = s.step;
    if (i < n) {
      v.x = int(i % g.nx);
      v.y = int((i / g.nx) % g.ny);
      v.z = int(i / (std::size_t(g.nx) * g.ny));
    }
    std::ostringstream os;
    os << "LBM divergence at step " << s.step << ": " << crit;
    if (i < n) os << " in cell (" << v.x << ", " << v.y << ", " << v.z << ")";
    os << ": " << detail;
    v.message = os.str();
    out.divergence = v;
    return out;
  };
  double mass = 0, p[3] = {0, 0, 0}, ke = 0, umax = 0;
  double f[kQ];
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t i = g.index(x, y, z);
        if (!fluid(s.flag[i])) continue;
        load_cell(s, pushed, x, y, z, f);
        for (int q = 0; q < kQ; ++q)
          if (!std::isfinite(f[q])) return report("NaN", i, "non-finite distribution");
        if (!std::isfinite(s.mass[i])) return report("NaN", i, "non-finite mass");
        const CellMoments c = cell_moments(f, m);
        if (!(c.rho > 0)) {
          std::ostringstream os;
          os << "density " << c.rho << " <= 0";
          return report("negative density", i, os.str());
        }
        const double u2 = c.u[0] * c.u[0] + c.u[1] * c.u[1] + c.u[2] * c.u[2];
        const double sp = std::sqrt(u2);
        if (sp > lim.max_lattice_speed) {
          std::ostringstream os;
          os << "lattice speed " << sp << " above the bound " << lim.max_lattice_speed
             << " (reduce dt or the inflow speed)";
          return report("lattice speed", i, os.str());
        }
        const double cm = s.flag[i] == Cell::kInterface ? s.mass[i] : c.rho;
        mass += cm;
        for (int a = 0; a < 3; ++a) p[a] += cm * c.u[a];
        ke += 0.5 * cm * u2;
        umax = std::max(umax, sp);
        (s.flag[i] == Cell::kLiquid ? d.liquid_cells : d.interface_cells) += 1;
      }
  d.fluid_mass = un.mass_to_si(mass);
  const double vs = un.dx() / un.dt();
  d.momentum = {un.mass_to_si(p[0]) * vs, un.mass_to_si(p[1]) * vs, un.mass_to_si(p[2]) * vs};
  d.kinetic_energy = un.mass_to_si(ke) * vs * vs;
  d.max_lattice_speed = umax;
  d.outflow_mass = un.mass_to_si(s.outflow_mass);
  d.clamp_low = s.clamp_low;
  d.clamp_high = s.clamp_high;
  const double total = mass + s.outflow_mass;
  const double drift = std::abs(total - reference_mass) / std::max(reference_mass, 1e-300);
  if (drift > lim.max_relative_mass_drift) {
    std::ostringstream os;
    os << "relative mass drift " << drift << " above " << lim.max_relative_mass_drift;
    return report("mass drift", n, os.str());
  }
  return out;
}

Diagnostics diagnose(const State& s, const LatticeModel& m, const Units& un, bool pushed) {
  DivergenceLimits none;
  none.max_lattice_speed = std::numeric_limits<double>::infinity();
  none.max_relative_mass_drift = std::numeric_limits<double>::infinity();
  // (No drift check, so the reference mass is not needed: 1 avoids a second pass.)
  return inspect(s, m, un, 1.0, none, pushed).diagnostics;
}

std::optional<Divergence> check_divergence(const State& s, const LatticeModel& m,
                                           double reference_mass, const DivergenceLimits& lim,
                                           bool pushed) {
  return inspect(s, m, Units(1, 1, 1), reference_mass, lim, pushed).divergence;
}

}  // namespace dfb::lbm
