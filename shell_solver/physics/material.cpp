#include "shell_solver/physics/material.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dfb::shell {

namespace {
void require(bool ok, const char* name, double value, const char* range) {
  if (!ok) {
    throw std::invalid_argument(std::string("shell material: ") + name + " = " +
                                std::to_string(value) + " is outside the allowed range " + range);
  }
}
}  // namespace

ShellMaterial ShellMaterial::make(double youngs_modulus, double poisson_ratio, double thickness,
                                  double density) {
  ShellMaterial m{youngs_modulus, poisson_ratio, thickness, density};
  m.validate();
  return m;
}

void ShellMaterial::validate() const {
  require(std::isfinite(youngs_modulus) && youngs_modulus > 0, "youngs_modulus", youngs_modulus,
          "(0, inf) Pa");
  require(poisson_ratio >= 0 && poisson_ratio < 0.5, "poisson_ratio", poisson_ratio, "[0, 0.5)");
  require(std::isfinite(thickness) && thickness > 0, "thickness", thickness, "(0, inf) m");
  require(std::isfinite(density) && density > 0, "density", density, "(0, inf) kg/m^3");
}

double equivalent_net_modulus(double cable_radius, double cable_spacing, double cable_modulus,
                              double shell_thickness) {
  require(cable_radius > 0, "cable_radius", cable_radius, "(0, inf) m");
  require(cable_spacing > 0, "cable_spacing", cable_spacing, "(0, inf) m");
  require(cable_modulus > 0, "cable_modulus", cable_modulus, "(0, inf) Pa");
  require(shell_thickness > 0, "shell_thickness", shell_thickness, "(0, inf) m");
  return std::numbers::pi * cable_modulus * cable_radius * cable_radius /
         (cable_spacing * shell_thickness);
}

}  // namespace dfb::shell
