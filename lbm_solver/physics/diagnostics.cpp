#include "lbm_solver/physics/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#include "lbm_solver/physics/bulk_mask.hpp"

namespace dfb::lbm {
namespace {

// The cells [lo, hi) of the next row in memory (row + nx of f), which is most often the next
// one with fluid (rows are short runs of 19 streams each, too short for the hardware
// prefetcher: measured ~10 % off an inspection of the dam break of lbm_bench); none past the
// end of f.
void prefetch_next_row(const std::vector<double>& f, std::size_t row, int nx, int lo, int hi) {
  const std::size_t next = row + std::size_t(nx);
  if (next + std::size_t(hi) > f.size()) return;
  for (int x = lo; x < hi; x += 8) __builtin_prefetch(f.data() + next + x);
}

// Cells [lo, hi) of row (y, z): their post-collision values in either layout into
// buf[q * nx + x] (the mapping of f_index, state.hpp, per row: linear in x but for the row
// ends).
void gather_row(const State& s, bool pushed, int y, int z, int lo, int hi, double* buf) {
  const Grid& g = s.grid;
  const int nx = g.nx;
  const std::size_t fs = g.stride(), row = g.index(0, y, z);
  const double* f = s.f.data();
  for (int q = 0; q < kQ; ++q) {
    double* out = buf + std::size_t(q) * nx;
    const double* own = f + std::size_t(q) * fs + row;
    int yy = y + kC[q][1], zz = z + kC[q][2];
    const bool inside_y = yy >= 0 && yy < g.ny, inside_z = zz >= 0 && zz < g.nz;
    if (!pushed || q == 0 || (!inside_y && !g.periodic[1]) || (!inside_z && !g.periodic[2])) {
      // The usual layout, or beyond a closed y or z face.
      prefetch_next_row(s.f, std::size_t(q) * fs + row, nx, lo, hi);
      std::memcpy(out + lo, own + lo, sizeof(double) * std::size_t(hi - lo));
      continue;
    }
    yy = wrap(yy, g.ny);
    zz = wrap(zz, g.nz);
    const std::size_t src_row = std::size_t(opposite(q)) * fs + g.index(0, yy, zz);
    const double* src = f + src_row;
    const int cx = kC[q][0];
    prefetch_next_row(s.f, src_row, nx, lo, hi);
    const int a = std::max(lo, cx < 0 ? 1 : 0), b = std::min(hi, cx > 0 ? nx - 1 : nx);
    for (int x = a; x < b; ++x) out[x] = src[x + cx];
    const int end = cx < 0 ? 0 : nx - 1;  // the row end whose neighbour lies across the x face
    if (cx != 0 && end >= lo && end < hi)
      out[end] = g.periodic[0] ? src[wrap(end + cx, nx)] : own[end];
  }
}

// Per cell of a row: density, velocity u = (sum f c - rho g / 2) / rho and |u|^2.
struct RowMoments {
  explicit RowMoments(int nx) : v(std::size_t(8) * nx), n(nx) {}
  std::vector<double> v;
  int n;
  double* at(int k) { return v.data() + std::size_t(k) * n; }
  double* rho() { return at(0); }
  double* u(int a) { return at(4 + a); }
  double* u2() { return at(7); }
};

// Direction by direction over the row, so that the loops over x vectorize (one inspection per
// coupling window: a scalar pass cell by cell cost about as much as the sweep itself).
void row_moments(const double* buf, int lo, int hi, const LatticeModel& m, RowMoments& r) {
  const int nx = r.n;
  double* __restrict rho = r.rho();
  double* __restrict j0 = r.at(1);
  double* __restrict j1 = r.at(2);
  double* __restrict j2 = r.at(3);
  std::fill(rho + lo, rho + hi, 0.0);
  std::fill(j0 + lo, j0 + hi, 0.0);
  std::fill(j1 + lo, j1 + hi, 0.0);
  std::fill(j2 + lo, j2 + hi, 0.0);
  for (int q = 0; q < kQ; ++q) {
    const double* __restrict b = buf + std::size_t(q) * nx;
    const double c0 = kC[q][0], c1 = kC[q][1], c2 = kC[q][2];
    for (int x = lo; x < hi; ++x) {
      rho[x] += b[x];
      j0[x] += b[x] * c0;
      j1[x] += b[x] * c1;
      j2[x] += b[x] * c2;
    }
  }
  // f is post-collision: j_post = j_pre + F, and u = (j_pre + F/2)/rho = (j_post - F/2)/rho.
  const double h0 = 0.5 * m.g[0], h1 = 0.5 * m.g[1], h2 = 0.5 * m.g[2];
  double* __restrict u0 = r.u(0);
  double* __restrict u1 = r.u(1);
  double* __restrict uz = r.u(2);
  double* __restrict u2 = r.u2();
  for (int x = lo; x < hi; ++x) {
    u0[x] = (j0[x] - h0 * rho[x]) / rho[x];
    u1[x] = (j1[x] - h1 * rho[x]) / rho[x];
    uz[x] = (j2[x] - h2 * rho[x]) / rho[x];
    u2[x] = u0[x] * u0[x] + u1[x] * u1[x] + uz[x] * uz[x];
  }
}

}  // namespace

// Liquid cells carry their density, interface cells their tracked mass.
double lattice_mass(const State& s) {
  const std::size_t fs = s.grid.stride();
  double mass = 0;
  for (std::size_t i = 0; i < s.grid.cells(); ++i) {
    if (s.flag[i] == Cell::kInterface) {
      mass += s.mass[i];
    } else if (s.flag[i] == Cell::kLiquid) {
      double r = 0;
      for (int q = 0; q < kQ; ++q) r += s.f[q * fs + i];
      mass += r;
    }
  }
  return mass;
}

Inspection inspect(const State& s, const LatticeModel& m, const Units& un, double reference_mass,
                   const DivergenceLimits& lim, bool pushed, int x_cut) {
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
  // Plane by plane (in parallel), each summed in cell order, the planes then in order: the
  // same figures for any thread count.
  struct Sums {
    double mass = 0, p[3] = {0, 0, 0}, ke = 0, umax2 = 0, upstream = 0;
    std::int64_t liquid = 0, interface = 0;
  };
  struct Plane : Sums {
    std::size_t bad = ~std::size_t(0);  // the first diverged cell, with its criterion
    std::string criterion, detail;
  };
  std::vector<Plane> planes(std::size_t(g.nz));
  const double near_bound = 0.99 * lim.max_lattice_speed * lim.max_lattice_speed;
#pragma omp parallel if (n >= kParallelMin)
  {
    std::vector<double> buf(std::size_t(kQ) * g.nx);
    RowMoments r(g.nx);
#pragma omp for schedule(static)
    for (int z = 0; z < g.nz; ++z) {
      Plane& pl = planes[std::size_t(z)];
      Sums sum;  // locally: the compiler keeps it in registers
      auto fail = [&](std::size_t i, const char* crit, std::string detail) {
        pl.bad = i;
        pl.criterion = crit;
        pl.detail = std::move(detail);
      };
      for (int y = 0; y < g.ny && pl.bad > n; ++y) {
        const std::size_t row = g.index(0, y, z);
        const Cell* fl = s.flag.data() + row;
        int lo, hi;
        fluid_extent(fl, g.nx, lo, hi);
        if (lo == hi) continue;
        gather_row(s, pushed, y, z, lo, hi, buf.data());
        row_moments(buf.data(), lo, hi, m, r);
        const double *rho = r.rho(), *u0 = r.u(0), *u1 = r.u(1), *uz = r.u(2), *usq = r.u2();
        for (int x = lo; x < hi; ++x) {
          if (!is_fluid(fl[x])) continue;
          const std::size_t i = row + x;
          // A NaN or an infinity among the 19 values makes their sum, the density, NaN or
          // infinite (so does an overflow of finite values near 1e308: reported alike).
          if (!std::isfinite(rho[x])) {
            fail(i, "NaN", "non-finite distribution");
            break;
          }
          if (!std::isfinite(s.mass[i])) {
            fail(i, "NaN", "non-finite mass");
            break;
          }
          if (!(rho[x] > 0)) {
            std::ostringstream os;
            os << "density " << rho[x] << " <= 0";
            fail(i, "negative density", os.str());
            break;
          }
          // |u| itself only near the bound (sqrt is monotonic and correctly rounded: the
          // largest |u| is the root of the largest |u|^2, taken once at the end).
          if (usq[x] > near_bound && std::sqrt(usq[x]) > lim.max_lattice_speed) {
            std::ostringstream os;
            os << "lattice speed " << std::sqrt(usq[x]) << " above the bound "
               << lim.max_lattice_speed << " (reduce dt or the inflow speed)";
            fail(i, "lattice speed", os.str());
            break;
          }
          const double cm = fl[x] == Cell::kInterface ? s.mass[i] : rho[x];
          sum.mass += cm;
          if (x < x_cut) sum.upstream += cm;
          sum.p[0] += cm * u0[x];
          sum.p[1] += cm * u1[x];
          sum.p[2] += cm * uz[x];
          sum.ke += 0.5 * cm * usq[x];
          sum.umax2 = std::max(sum.umax2, usq[x]);
          (fl[x] == Cell::kLiquid ? sum.liquid : sum.interface) += 1;
        }
      }
      pl.mass = sum.mass;
      pl.upstream = sum.upstream;
      for (int a = 0; a < 3; ++a) pl.p[a] = sum.p[a];
      pl.ke = sum.ke;
      pl.umax2 = sum.umax2;
      pl.liquid = sum.liquid;
      pl.interface = sum.interface;
    }
  }
  double mass = 0, p[3] = {0, 0, 0}, ke = 0, umax2 = 0, upstream = 0;
  for (const Plane& pl : planes) {
    if (pl.bad < n) return report(pl.criterion, pl.bad, pl.detail);
    mass += pl.mass;
    upstream += pl.upstream;
    for (int a = 0; a < 3; ++a) p[a] += pl.p[a];
    ke += pl.ke;
    umax2 = std::max(umax2, pl.umax2);
    d.liquid_cells += pl.liquid;
    d.interface_cells += pl.interface;
  }
  d.fluid_mass = un.mass_to_si(mass);
  d.mass_upstream = un.mass_to_si(upstream);
  const double vs = un.dx() / un.dt();
  d.momentum = {un.mass_to_si(p[0]) * vs, un.mass_to_si(p[1]) * vs, un.mass_to_si(p[2]) * vs};
  d.kinetic_energy = un.mass_to_si(ke) * vs * vs;
  d.max_lattice_speed = std::sqrt(umax2);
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

Diagnostics diagnose(const State& s, const LatticeModel& m, const Units& un, bool pushed,
                     int x_cut) {
  DivergenceLimits none;
  none.max_lattice_speed = std::numeric_limits<double>::infinity();
  none.max_relative_mass_drift = std::numeric_limits<double>::infinity();
  // (No drift check, so the reference mass is not needed: 1 avoids a second pass.)
  return inspect(s, m, un, 1.0, none, pushed, x_cut).diagnostics;
}

std::optional<Divergence> check_divergence(const State& s, const LatticeModel& m,
                                           double reference_mass, const DivergenceLimits& lim,
                                           bool pushed) {
  return inspect(s, m, Units(1, 1, 1), reference_mass, lim, pushed).divergence;
}

}  // namespace dfb::lbm
