#include "dem_solver/physics/restitution.hpp"

#include <cmath>
#include <stdexcept>

#include "dem_solver/physics/params.hpp"

namespace dfb::dem {

double damping_number(double damping_a, double kappa, double m_eff, double speed) {
  return damping_a * std::pow(kappa / m_eff, 0.4) * std::pow(speed, 0.2);
}

namespace {
struct Phase {
  double x, u;  // dimensionless overlap and its rate
};
double force(double delta, const Phase& s) {
  const double x = std::max(s.x, 0.0);
  return x * std::sqrt(x) + delta * std::sqrt(x) * s.u;
}
Phase rhs(double delta, const Phase& s) {
  return {s.u, -force(delta, s)};
}
}  // namespace

double restitution_of_damping_number(double delta) {
  if (delta <= 0.0) return 1.0;
  // Classical RK4 from first contact (x = 0, u = 1). The sqrt(x) singularity at x = 0 limits the
  // order locally, hence the small step; the crossing of F = 0 (or x = 0) during restitution is
  // located by linear interpolation of the force between the two bracketing steps.
  const double h = 2.0e-5;
  Phase s{0.0, 1.0};
  for (long k = 0; k < 100000000L; ++k) {
    const Phase k1 = rhs(delta, s);
    const Phase k2 = rhs(delta, {s.x + 0.5 * h * k1.x, s.u + 0.5 * h * k1.u});
    const Phase k3 = rhs(delta, {s.x + 0.5 * h * k2.x, s.u + 0.5 * h * k2.u});
    const Phase k4 = rhs(delta, {s.x + h * k3.x, s.u + h * k3.u});
    Phase n{s.x + h / 6.0 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
            s.u + h / 6.0 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u)};
    if (n.u < 0.0) {
      const double f0 = force(delta, s), f1 = force(delta, n);
      if (n.x <= 0.0 || f1 <= 0.0) {
        // end of contact: interpolate where the force vanishes (or x reaches 0).
        double w = 1.0;
        if (n.x > 0.0 && f0 > f1) w = f0 / (f0 - f1);
        if (n.x <= 0.0 && s.x > n.x) w = std::min(w, s.x / (s.x - n.x));
        return -(s.u + w * (n.u - s.u));
      }
    }
    s = n;
  }
  return 0.0;  // not reached for delta <= 10
}

double restitution(double damping_a, double kappa, double m_eff, double speed) {
  return restitution_of_damping_number(damping_number(damping_a, kappa, m_eff, speed));
}

double damping_for_restitution(double e, double kappa, double m_eff, double speed) {
  if (!(e > 0.0 && e <= 1.0))
    throw std::invalid_argument(range_message("restitution", "e", e, "(0, 1]"));
  if (!(kappa > 0.0))
    throw std::invalid_argument(range_message("restitution", "kappa", kappa, "(0, inf)"));
  if (!(m_eff > 0.0))
    throw std::invalid_argument(range_message("restitution", "m_eff", m_eff, "(0, inf)"));
  if (!(speed > 0.0))
    throw std::invalid_argument(range_message("restitution", "speed", speed, "(0, inf)"));
  if (e == 1.0) return 0.0;
  double lo = 0.0, hi = 0.5;
  while (restitution_of_damping_number(hi) > e) {
    hi *= 2.0;
    if (hi > 1.0e3) throw std::invalid_argument(range_message("restitution", "e", e, "(1e-3, 1]"));
  }
  for (int it = 0; it < 60 && hi - lo > 1e-11 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_of_damping_number(mid) > e ? lo : hi) = mid;
  }
  const double delta = 0.5 * (lo + hi);
  return delta / (std::pow(kappa / m_eff, 0.4) * std::pow(speed, 0.2));
}

}  // namespace dfb::dem
