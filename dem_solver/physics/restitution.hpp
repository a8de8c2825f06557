#pragma once
// Coefficient of normal restitution of the viscoelastic Hertz law
//   m_eff xi'' = -max(0, kappa (xi^{3/2} + A sqrt(xi) xi'))        (Brilliantov et al. 1996)
// Scaling xi = x (m_eff v^2/kappa)^{2/5}, t = tau xi_0/v gives x'' = -max(0, x^{3/2} +
// delta sqrt(x) x') with the single dimensionless damping
//   delta = A (kappa/m_eff)^{2/5} v^{1/5},
// so e = e(delta) only (Ramirez et al. 1999; Schwager & Poeschel 2008, who also point out that
// the grains separate when the force, not the overlap, reaches zero: "delayed recovery").
// e(delta) is computed here by integrating the dimensionless equation to high accuracy; its
// small-delta expansion e = 1 - C1 delta + C2 delta^2 (C1 = 1.1534, C2 = 0.7982, Ramirez et al.
// 1999) is checked in tests/dem/test_restitution.cpp.

namespace dfb::dem {

inline constexpr double kRestitutionC1 = 1.1534;  // Brilliantov 1996 / Ramirez 1999
inline constexpr double kRestitutionC2 = 0.7982;  // Ramirez 1999

/// delta = A (kappa/m_eff)^{2/5} v^{1/5}.
double damping_number(double damping_a, double kappa, double m_eff, double speed);

/// Restitution of the dimensionless model; accurate to ~1e-9 for delta in [0, 10].
double restitution_of_damping_number(double delta);

/// e at impact speed `speed` for a pair with stiffness kappa and reduced mass m_eff.
double restitution(double damping_a, double kappa, double m_eff, double speed);

/// Inverse: the A giving restitution e at impact speed `speed`. Throws std::invalid_argument
/// unless 0 < e <= 1, kappa, m_eff, speed > 0.
double damping_for_restitution(double e, double kappa, double m_eff, double speed);

}  // namespace dfb::dem
