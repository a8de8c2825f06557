#pragma once
// Linear isotropic shell material and the equivalent-net helper of the paper.

namespace dfb::shell {

/// Isotropic linear elastic shell (Koiter energy with the curvilinear elasticity tensor).
struct ShellMaterial {
  double youngs_modulus = 0;  ///< E_s [Pa], > 0
  double poisson_ratio = 0;   ///< nu_s, in [0, 0.5)
  double thickness = 0;       ///< h_s [m], > 0
  double density = 0;         ///< rho_s [kg/m^3], > 0

  /// Builds and validates; throws std::invalid_argument naming parameter, value and range.
  static ShellMaterial make(double youngs_modulus, double poisson_ratio, double thickness,
                            double density);
  void validate() const;
};

/// Paper eq. (membraneStiffness): a unit strip of a net of cables (radius r_c, modulus E_c,
/// spacing s) and a shell of thickness h_s have the same stretching stiffness when
/// pi E_c r_c^2 / s = h_s E_s. Returns E_s for the chosen h_s; all arguments > 0.
double equivalent_net_modulus(double cable_radius, double cable_spacing, double cable_modulus,
                              double shell_thickness);

}  // namespace dfb::shell
