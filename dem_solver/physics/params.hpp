#pragma once
// Contact-law parameters (plain struct) and the validated, precomputed law built from them.
// Parameters are validated when a law is made (make_contact_law); per-contact state (friction
// springs) lives elsewhere (World), never here.
#include <cmath>
#include <string>
#include <string_view>

namespace dfb::dem {

/// Tangential part of the contact law.
enum class TangentialModel {
  kViscous,  ///< paper eq. (tang): -u_t/|u_t| min(gamma |u_t|, tan(psi) F_n); no history.
  kSpring,   ///< paper DEM-FEM: spring of elongation zeta = int u_t dt, min(k|zeta|, tan(psi) F_n),
             ///< released (zeta := 0) when |zeta| exceeds spring_limit. Needs contact history.
};

/// SI units throughout. Defaults are documented in docs/dem.md (section "Default constants").
struct ContactParams {
  double youngs_modulus = 5.0e10;  ///< E_g [Pa], granite-like rock (50 GPa).
  double poisson_ratio = 0.25;     ///< nu_g [-], rock.
  double damping_a = 0.0;          ///< A [s], Brilliantov viscoelastic constant (0 = elastic).
  double shear_damping = 1.0e5;    ///< gamma [N s/m], viscous tangential coefficient.
  double friction_angle = 0.46364760900080611;  ///< psi [rad], atan(0.5): tan(psi) = 0.5.
  TangentialModel tangential = TangentialModel::kViscous;
  double spring_stiffness = 1.0e6;  ///< k [N/m], static-friction spring (kSpring).
  double spring_limit = 0.1;        ///< [m], elongation at which the spring is released.
  double rolling_damping = 0.0;     ///< gamma_r [N m s], viscous rolling resistance (0 = off).
  double rolling_friction = 0.0;    ///< mu_r [-], cap of the rolling torque mu_r r_eff F_n.
};

/// Validated law with the constants the kernels need precomputed.
struct ContactLaw {
  ContactParams p;
  double hertz_factor = 0.0;  ///< (2/3) E / (1 - nu^2): times sqrt(r_eff) gives kappa.
  double mu = 0.0;            ///< tan(psi).

  /// kappa in F_n = kappa (xi^{3/2} + A sqrt(xi) dxi/dt) for an effective radius r_eff.
  double kappa(double r_eff) const { return hertz_factor * std::sqrt(r_eff); }
};

/// Throws std::invalid_argument naming `which`, the parameter, its value and the allowed range.
void validate(const ContactParams& p, std::string_view which);

/// Validates and precomputes. `which` names the interaction in error messages.
ContactLaw make_contact_law(const ContactParams& p, std::string_view which);

/// Helper for messages: "<which>.<name> = <value> is outside the allowed range <range>".
std::string range_message(std::string_view which, std::string_view name, double value,
                          std::string_view range);

}  // namespace dfb::dem
