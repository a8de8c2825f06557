#pragma once
// Inline definitions of the contact-law parts (included by contact.hpp): the force loops in
// world_forces.cpp call them per contact, so they must DFB_DEM_INLINE there.
#include <algorithm>
#include <cmath>

// Forced: GCC otherwise keeps evaluate_contact out of line (a call per contact, its
// arguments through memory); inlined, the loops fold the law's branches.
#define DFB_DEM_INLINE [[gnu::always_inline]] inline

namespace dfb::dem {

DFB_DEM_INLINE double hertz_normal_force_k(const ContactLaw& law, double kappa, double overlap,
                                           double overlap_rate) {
  const double s = std::sqrt(overlap);
  return std::max(kappa * (overlap * s + law.p.damping_a * s * overlap_rate), 0.0);
}

DFB_DEM_INLINE double hertz_normal_force(const ContactLaw& law, double r_eff, double overlap,
                                         double overlap_rate) {
  return hertz_normal_force_k(law, law.kappa(r_eff), overlap, overlap_rate);
}

DFB_DEM_INLINE Vec3 viscous_tangential_force(const ContactLaw& law, const Vec3& u_t, double fn) {
  const double ut = norm(u_t);
  if (ut <= 0.0) return {};
  const double f = std::min(law.p.shear_damping * ut, law.mu * fn);
  return u_t * (-f / ut);
}

DFB_DEM_INLINE Vec3 spring_tangential_force(const ContactLaw& law, const Vec3& n, const Vec3& u_t,
                                            double fn, double dt, Vec3& zeta) {
  // Keep the spring in the current tangent plane, conserving its length (the contact frame
  // rotates with the grain-node direction d).
  const double len = norm(zeta);
  Vec3 z = zeta - n * dot(zeta, n);
  const double lz = norm(z);
  if (lz > 0.0) z *= len / lz;
  z += u_t * dt;
  const double lz2 = norm(z);
  if (lz2 > law.p.spring_limit) {
    zeta = {};
    return {};
  }
  zeta = z;
  if (lz2 <= 0.0) return {};
  const double f = std::min(law.p.spring_stiffness * lz2, law.mu * fn);
  return z * (-f / lz2);
}

DFB_DEM_INLINE Vec3 rolling_torque(const ContactLaw& law, const Vec3& n, const Vec3& w_rel,
                                   double r_eff, double fn) {
  const Vec3 w = w_rel - n * dot(w_rel, n);
  const double lw = norm(w);
  if (lw <= 0.0) return {};
  const double m = std::min(law.p.rolling_damping * lw, law.p.rolling_friction * r_eff * fn);
  return w * (-m / lw);
}

DFB_DEM_INLINE ContactResult evaluate_contact(const ContactLaw& law, const ContactGeometry& g,
                                              const ContactKinematics& k, double dt, Vec3* zeta) {
  const Vec3& n = g.n;
  // Velocity of i's surface point relative to j's at the contact point.
  const Vec3 v_rel = (k.v_i + cross(k.w_i, n * (-g.arm_i))) - (k.v_j + cross(k.w_j, n * g.arm_j));
  const double vn = dot(v_rel, n);
  const double fn = hertz_normal_force(law, g.r_eff, g.overlap, -vn);
  const Vec3 u_t = v_rel - n * vn;
  Vec3 ft;
  if (law.p.tangential == TangentialModel::kSpring && zeta != nullptr) {
    ft = spring_tangential_force(law, n, u_t, fn, dt, *zeta);
  } else {
    ft = viscous_tangential_force(law, u_t, fn);
  }
  ContactResult r;
  r.normal_force = fn;
  r.force = n * fn + ft;
  // (-arm_i n) x ft and (arm_j n) x (-ft): both are -arm (n x ft), one cross product.
  const Vec3 nxf = cross(n, ft);
  r.torque_i = nxf * (-g.arm_i);
  r.torque_j = nxf * (-g.arm_j);
  if (law.p.rolling_damping > 0.0 && law.p.rolling_friction > 0.0) {
    const Vec3 m = rolling_torque(law, n, k.w_i - k.w_j, g.r_eff, fn);
    r.torque_i += m;
    r.torque_j -= m;
  }
  return r;
}

}  // namespace dfb::dem
