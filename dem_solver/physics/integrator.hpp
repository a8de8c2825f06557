#pragma once
// Time integrators, split into predict (before the force evaluation) and correct (after).
// Gear: 5th-order (6-value) predictor-corrector for 2nd-order ODEs, corrector coefficients of
// Allen & Tildesley (1987), Table E.1 / Gear (1966): 3/16, 251/360, 1, 11/18, 1/6, 1/60.
// Velocity Verlet is the reference twin: predict = drift + half kick, correct = half kick.
// Forces are evaluated with the predicted positions and velocities in both cases.
#include <algorithm>
#include <cmath>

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

// Per-range kernels of predict() and correct(), inline because World fuses them into its force
// pass (the corrector of one step and the predictor of the next). They run over the grains
// [k0, k0 + count) as flat loops over the components (3 count doubles per array, contiguous:
// Vec3 is three doubles), which vectorize; every component gets the same operations wherever
// a range starts or ends, so fused and separate steps give the same bits.
/// Grains per range of the parallel predictor/corrector loops over all grains.
inline constexpr long kRangeGrains = 256;

namespace detail {
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are read as flat doubles");
[[gnu::always_inline]] inline double* flat(std::vector<Vec3>& v, std::size_t k0) {
  return &v[k0].x;
}
// Taylor predictor on unscaled derivatives (so dt may change between steps).
// Returns the largest |increment| of r0 over the n components.
[[gnu::always_inline]] inline double gear_predict(double* r0, double* r1, double* r2, double* r3,
                                                  double* r4, const double* r5, int n,
                                                  const StepFactors& f) {
  const double h = f.h, h2 = f.p2, h3 = f.p3, h4 = f.p4, h5 = f.p5;
  double dmax = 0.0;
#pragma omp simd reduction(max : dmax)
  for (int i = 0; i < n; ++i) {
    const double d0 = r1[i] * h + r2[i] * h2 + r3[i] * h3 + r4[i] * h4 + r5[i] * h5;
    r0[i] += d0;
    dmax = std::max(dmax, std::abs(d0));
    r1[i] += r2[i] * h + r3[i] * h2 + r4[i] * h3 + r5[i] * h4;
    r2[i] += r3[i] * h + r4[i] * h2 + r5[i] * h3;
    r3[i] += r4[i] * h + r5[i] * h2;
    r4[i] += r5[i] * h;
  }
  return dmax;
}
// Corrector on unscaled derivatives: with r_k = h^k/k! d^k x, delta r_k = c_k delta r_2.
[[gnu::always_inline]] inline void gear_correct(double* r0, double* r1, double* r2, double* r3,
                                                double* r4, double* r5, const double* acc, int n,
                                                const StepFactors& f) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const double da = acc[i] - r2[i];
    r0[i] += da * f.c0;
    r1[i] += da * f.c1;
    r2[i] = acc[i];
    r3[i] += da * f.c3;
    r4[i] += da * f.c4;
    r5[i] += da * f.c5;
  }
}
// Returns the largest |increment| of r0 over the n components.
[[gnu::always_inline]] inline double verlet_predict(double* r0, double* r1, const double* r2, int n,
                                                    const StepFactors& f) {
  double dmax = 0.0;
#pragma omp simd reduction(max : dmax)
  for (int i = 0; i < n; ++i) {
    const double d0 = r1[i] * f.h + r2[i] * f.half_h2;
    r0[i] += d0;
    dmax = std::max(dmax, std::abs(d0));
    r1[i] += r2[i] * f.half_h;
  }
  return dmax;
}
[[gnu::always_inline]] inline void verlet_correct(double* r1, double* r2, const double* acc, int n,
                                                  const StepFactors& f) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    r2[i] = acc[i];
    r1[i] += acc[i] * f.half_h;
  }
}
// Corrector of one step (factors c) and predictor of the next (factors p) in one pass, the
// acceleration taken from acc rather than stored in r2 and read back: the operations of
// verlet_correct then verlet_predict, so the same bits, without r2's traffic (the caller stores
// r2 after the last step). Returns the largest |increment| of r0.
[[gnu::always_inline]] inline double verlet_correct_predict(double* r0, double* r1,
                                                            const double* acc, int n,
                                                            const StepFactors& c,
                                                            const StepFactors& p) {
  double dmax = 0.0;
#pragma omp simd reduction(max : dmax)
  for (int i = 0; i < n; ++i) {
    const double v = r1[i] + acc[i] * c.half_h;
    const double d0 = v * p.h + acc[i] * p.half_h2;
    r0[i] += d0;
    dmax = std::max(dmax, std::abs(d0));
    r1[i] = v + acc[i] * p.half_h;
  }
  return dmax;
}
}  // namespace detail

/// Predictor of grains [k0, k0 + count). Returns the largest |component| of a grain's
/// position increment (so sqrt(3) times it bounds each grain's displacement).
[[gnu::always_inline]] inline double predict_range(Integrator kind, GrainState& s, std::size_t k0,
                                                   std::size_t count, const StepFactors& f) {
  using detail::flat;
  const int n = static_cast<int>(3 * count);
  if (kind == Integrator::kGear5) {
    const double dmax = detail::gear_predict(flat(s.x, k0), flat(s.v, k0), flat(s.a, k0),
                                             flat(s.x3, k0), flat(s.x4, k0), flat(s.x5, k0), n, f);
    detail::gear_predict(flat(s.phi, k0), flat(s.w, k0), flat(s.dw, k0), flat(s.phi3, k0),
                         flat(s.phi4, k0), flat(s.phi5, k0), n, f);
    return dmax;
  }
  const double dmax = detail::verlet_predict(flat(s.x, k0), flat(s.v, k0), flat(s.a, k0), n, f);
  detail::verlet_predict(flat(s.phi, k0), flat(s.w, k0), flat(s.dw, k0), n, f);
  return dmax;
}

/// Corrector of grains [k0, k0 + count) with their accelerations acc/ang_acc[0, count).
[[gnu::always_inline]] inline void correct_range(Integrator kind, GrainState& s, std::size_t k0,
                                                 std::size_t count, const Vec3* acc,
                                                 const Vec3* ang_acc, const StepFactors& f) {
  using detail::flat;
  const int n = static_cast<int>(3 * count);
  if (kind == Integrator::kGear5) {
    detail::gear_correct(flat(s.x, k0), flat(s.v, k0), flat(s.a, k0), flat(s.x3, k0),
                         flat(s.x4, k0), flat(s.x5, k0), &acc->x, n, f);
    detail::gear_correct(flat(s.phi, k0), flat(s.w, k0), flat(s.dw, k0), flat(s.phi3, k0),
                         flat(s.phi4, k0), flat(s.phi5, k0), &ang_acc->x, n, f);
    return;
  }
  detail::verlet_correct(flat(s.v, k0), flat(s.a, k0), &acc->x, n, f);
  detail::verlet_correct(flat(s.w, k0), flat(s.dw, k0), &ang_acc->x, n, f);
}

/// Corrector of one step and predictor of the next for grains [k0, k0 + count): the bits of
/// correct_range then predict_range. Velocity Verlet leaves a and dw as they were (they are not
/// read again before the last step of a step_n, whose corrector runs alone and stores them);
/// Gear needs every derivative and runs the two. Returns what predict_range returns.
[[gnu::always_inline]] inline double correct_predict_range(Integrator kind, GrainState& s,
                                                           std::size_t k0, std::size_t count,
                                                           const Vec3* acc, const Vec3* ang_acc,
                                                           const StepFactors& c,
                                                           const StepFactors& p) {
  if (kind == Integrator::kGear5) {
    correct_range(kind, s, k0, count, acc, ang_acc, c);
    return predict_range(kind, s, k0, count, p);
  }
  using detail::flat;
  const int n = static_cast<int>(3 * count);
  const double dmax =
      detail::verlet_correct_predict(flat(s.x, k0), flat(s.v, k0), &acc->x, n, c, p);
  detail::verlet_correct_predict(flat(s.phi, k0), flat(s.w, k0), &ang_acc->x, n, c, p);
  return dmax;
}

}  // namespace dfb::dem
