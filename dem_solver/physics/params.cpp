#include "dem_solver/physics/params.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace dfb::dem {

std::string range_message(std::string_view which, std::string_view name, double value,
                          std::string_view range) {
  // Shortest representation that round-trips, so 0.7 prints as 0.7.
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  std::ostringstream os;
  os << which << "." << name << " = " << std::string_view(buf, res.ptr)
     << " is outside the allowed range " << range;
  return os.str();
}

namespace {
void require(bool ok, std::string_view which, std::string_view name, double value,
             std::string_view range) {
  if (!ok || std::isnan(value))
    throw std::invalid_argument(range_message(which, name, value, range));
}
}  // namespace

void validate(const ContactParams& p, std::string_view which) {
  require(p.youngs_modulus > 0.0 && std::isfinite(p.youngs_modulus), which, "youngs_modulus",
          p.youngs_modulus, "(0, inf) Pa");
  require(p.poisson_ratio > -1.0 && p.poisson_ratio < 0.5, which, "poisson_ratio", p.poisson_ratio,
          "(-1, 0.5)");
  require(p.damping_a >= 0.0 && std::isfinite(p.damping_a), which, "damping_a", p.damping_a,
          "[0, inf) s");
  require(p.shear_damping >= 0.0 && std::isfinite(p.shear_damping), which, "shear_damping",
          p.shear_damping, "[0, inf) N s/m");
  require(p.friction_angle >= 0.0 && p.friction_angle < 0.5 * std::numbers::pi, which,
          "friction_angle", p.friction_angle, "[0, pi/2) rad");
  require(p.spring_stiffness >= 0.0 && std::isfinite(p.spring_stiffness), which, "spring_stiffness",
          p.spring_stiffness, "[0, inf) N/m");
  require(p.spring_limit > 0.0, which, "spring_limit", p.spring_limit, "(0, inf] m");
  require(p.rolling_damping >= 0.0 && std::isfinite(p.rolling_damping), which, "rolling_damping",
          p.rolling_damping, "[0, inf) N m s");
  require(p.rolling_friction >= 0.0 && std::isfinite(p.rolling_friction), which, "rolling_friction",
          p.rolling_friction, "[0, inf)");
}

ContactLaw make_contact_law(const ContactParams& p, std::string_view which) {
  validate(p, which);
  ContactLaw law;
  law.p = p;
  law.hertz_factor = (2.0 / 3.0) * p.youngs_modulus / (1.0 - p.poisson_ratio * p.poisson_ratio);
  law.mu = std::tan(p.friction_angle);
  return law;
}

}  // namespace dfb::dem
