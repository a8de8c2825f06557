#pragma once
// Time integrators, split into predict (before the force evaluation) and correct (after).
// Gear: 5th-order (6-value) predictor-corrector for 2nd-order ODEs, corrector coefficients of
// Allen & Tildesley (1987), Table E.1 / Gear (1966): 3/16, 251/360, 1, 11/18, 1/6, 1/60.
// Velocity Verlet is the reference twin: predict = drift + half kick, correct = half kick.
// Forces are evaluated with the predicted positions and velocities in both cases.
#include "dem_solver/physics/state.hpp"

namespace dfb::dem {

enum class Integrator { kGear5, kVelocityVerlet };

/// Gear corrector coefficients c0..c5 (A&T Table E.1, q = 5, second-order equation).
inline constexpr double kGearC[6] = {3.0 / 16.0,  251.0 / 360.0, 1.0,
                                     11.0 / 18.0, 1.0 / 6.0,     1.0 / 60.0};

/// The step-size factors of predictor and corrector, computed once per step (not per grain:
/// they hold divisions). Same expressions as the textbook form, so the same bits.
struct StepFactors {
  double h = 0.0;
  double p2 = 0.0, p3 = 0.0, p4 = 0.0, p5 = 0.0;            ///< Gear predictor h^k/k!
  double c0 = 0.0, c1 = 0.0, c3 = 0.0, c4 = 0.0, c5 = 0.0;  ///< Gear corrector
  double half_h2 = 0.0, half_h = 0.0;                       ///< Verlet
  explicit StepFactors(double dt);
};

/// Advances x, v (and phi, w) to t + dt with the predictor; for Gear also the higher
/// derivatives. OpenMP-parallel per grain (no reductions: thread-count independent).
void predict(Integrator kind, GrainState& s, double dt);

/// Applies the corrector with the new accelerations acc/ang_acc (per grain, from the forces at
/// the predicted state).
void correct(Integrator kind, GrainState& s, const std::vector<Vec3>& acc,
             const std::vector<Vec3>& ang_acc, double dt);

// Per-grain kernels of predict() and correct(), inline because World fuses them into its
// force pass (the corrector of one step and the predictor of the next); forced inline, as GCC
// keeps them out of line otherwise (a call per grain, arguments through memory).

// Taylor predictor on unscaled derivatives (so dt may change between steps).
[[gnu::always_inline]] inline void gear_predict(Vec3& r0, Vec3& r1, Vec3& r2, Vec3& r3, Vec3& r4,
                                                const Vec3& r5, const StepFactors& f) {
  const double h = f.h, h2 = f.p2, h3 = f.p3, h4 = f.p4, h5 = f.p5;
  r0 += r1 * h + r2 * h2 + r3 * h3 + r4 * h4 + r5 * h5;
  r1 += r2 * h + r3 * h2 + r4 * h3 + r5 * h4;
  r2 += r3 * h + r4 * h2 + r5 * h3;
  r3 += r4 * h + r5 * h2;
  r4 += r5 * h;
}

// Corrector on unscaled derivatives: with r_k = h^k/k! d^k x, delta r_k = c_k delta r_2.
[[gnu::always_inline]] inline void gear_correct(Vec3& r0, Vec3& r1, Vec3& r2, Vec3& r3, Vec3& r4,
                                                Vec3& r5, const Vec3& acc, const StepFactors& f) {
  const Vec3 da = acc - r2;
  r0 += da * f.c0;
  r1 += da * f.c1;
  r2 = acc;
  r3 += da * f.c3;
  r4 += da * f.c4;
  r5 += da * f.c5;
}

[[gnu::always_inline]] inline void predict_one(Integrator kind, GrainState& s, std::size_t k,
                                               const StepFactors& f) {
  if (kind == Integrator::kGear5) {
    gear_predict(s.x[k], s.v[k], s.a[k], s.x3[k], s.x4[k], s.x5[k], f);
    gear_predict(s.phi[k], s.w[k], s.dw[k], s.phi3[k], s.phi4[k], s.phi5[k], f);
    return;
  }
  s.x[k] += s.v[k] * f.h + s.a[k] * f.half_h2;
  s.v[k] += s.a[k] * f.half_h;
  s.phi[k] += s.w[k] * f.h + s.dw[k] * f.half_h2;
  s.w[k] += s.dw[k] * f.half_h;
}

[[gnu::always_inline]] inline void correct_one(Integrator kind, GrainState& s, std::size_t k,
                                               const Vec3& acc, const Vec3& ang_acc,
                                               const StepFactors& f) {
  if (kind == Integrator::kGear5) {
    gear_correct(s.x[k], s.v[k], s.a[k], s.x3[k], s.x4[k], s.x5[k], acc, f);
    gear_correct(s.phi[k], s.w[k], s.dw[k], s.phi3[k], s.phi4[k], s.phi5[k], ang_acc, f);
    return;
  }
  s.a[k] = acc;
  s.v[k] += acc * f.half_h;
  s.dw[k] = ang_acc;
  s.w[k] += ang_acc * f.half_h;
}

}  // namespace dfb::dem
