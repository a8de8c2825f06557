#pragma once
// The contact law as composable parts (normal Hertz + viscoelastic damping, tangential, rolling),
// shared by grain-grain, grain-wall and grain-node contacts. Pure functions of plain data.
#include "dem_solver/physics/params.hpp"
#include "dem_solver/physics/vec3.hpp"

namespace dfb::dem {

/// Geometry of one contact seen from grain i: n points from partner j to i, arm_i/arm_j are the
/// distances from the centres to the contact point (arm_j = 0 for walls and nodes).
struct ContactGeometry {
  Vec3 n;
  double overlap = 0.0;  ///< xi > 0
  double r_eff = 0.0;
  double arm_i = 0.0;
  double arm_j = 0.0;
};

/// Velocities of the two bodies (partner j: wall/node velocity, zero spin).
struct ContactKinematics {
  Vec3 v_i, w_i, v_j, w_j;
};

/// Force on i (j gets -force), torques on i and j about their centres.
struct ContactResult {
  Vec3 force;
  Vec3 torque_i;
  Vec3 torque_j;
  double normal_force = 0.0;
};

/// Normal part: F_n = kappa (xi^{3/2} + A sqrt(xi) dxi/dt), clamped at 0 (no adhesion).
double hertz_normal_force(const ContactLaw& law, double r_eff, double overlap, double overlap_rate);
/// Same with kappa given.
double hertz_normal_force_k(const ContactLaw& law, double kappa, double overlap,
                            double overlap_rate);

/// Tangential viscous part (paper eq. tang): -u_t/|u_t| min(gamma|u_t|, mu F_n).
Vec3 viscous_tangential_force(const ContactLaw& law, const Vec3& u_t, double fn);

/// Tangential spring part: rotates `zeta` into the tangent plane of n, adds u_t dt, returns
/// -zeta/|zeta| min(k|zeta|, mu F_n); releases the spring (zeta = 0, force 0) when
/// |zeta| > spring_limit.
Vec3 spring_tangential_force(const ContactLaw& law, const Vec3& n, const Vec3& u_t, double fn,
                             double dt, Vec3& zeta);

/// Rolling resistance torque on i (j gets the opposite): -w_r/|w_r| min(gamma_r|w_r|,
/// mu_r r_eff F_n) with w_r the relative spin perpendicular to n.
Vec3 rolling_torque(const ContactLaw& law, const Vec3& n, const Vec3& w_rel, double r_eff,
                    double fn);

/// Full law. `zeta` is the contact's spring (required iff law.p.tangential == kSpring).
ContactResult evaluate_contact(const ContactLaw& law, const ContactGeometry& g,
                               const ContactKinematics& k, double dt, Vec3* zeta);

/// Elastic energy stored in a Hertz contact: (2/5) kappa xi^{5/2}.
double hertz_elastic_energy(const ContactLaw& law, double r_eff, double overlap);

}  // namespace dfb::dem

#include "dem_solver/physics/contact_impl.hpp"  // IWYU pragma: export
