#include "dem_solver/physics/integrator.hpp"

#include "dem_solver/physics/parallel.hpp"

namespace dfb::dem {

void GrainState::resize(std::size_t n) {
  id.resize(n);
  radius.resize(n);
  mass.resize(n);
  inertia.resize(n);
  for (auto* f :
       {&x, &v, &a, &x3, &x4, &x5, &phi, &w, &dw, &phi3, &phi4, &phi5, &ext_force, &ext_torque})
    f->resize(n);
}

void GrainState::move_row(std::size_t from, std::size_t to) {
  id[to] = id[from];
  radius[to] = radius[from];
  mass[to] = mass[from];
  inertia[to] = inertia[from];
  for (auto* f :
       {&x, &v, &a, &x3, &x4, &x5, &phi, &w, &dw, &phi3, &phi4, &phi5, &ext_force, &ext_torque})
    (*f)[to] = (*f)[from];
}

namespace {

// Taylor predictor on unscaled derivatives (so dt may change between steps).
inline void gear_predict(Vec3& r0, Vec3& r1, Vec3& r2, Vec3& r3, Vec3& r4, const Vec3& r5,
                         double h) {
  const double h2 = h * h / 2.0, h3 = h2 * h / 3.0, h4 = h3 * h / 4.0, h5 = h4 * h / 5.0;
  r0 += r1 * h + r2 * h2 + r3 * h3 + r4 * h4 + r5 * h5;
  r1 += r2 * h + r3 * h2 + r4 * h3 + r5 * h4;
  r2 += r3 * h + r4 * h2 + r5 * h3;
  r3 += r4 * h + r5 * h2;
  r4 += r5 * h;
}

// Corrector on unscaled derivatives: with r_k = h^k/k! d^k x, delta r_k = c_k delta r_2.
inline void gear_correct(Vec3& r0, Vec3& r1, Vec3& r2, Vec3& r3, Vec3& r4, Vec3& r5,
                         const Vec3& acc, double h) {
  const Vec3 da = acc - r2;
  const double h2 = h * h / 2.0;
  r0 += da * (kGearC[0] * h2);
  r1 += da * (kGearC[1] * h / 2.0);
  r2 = acc;
  r3 += da * (kGearC[3] * 3.0 / h);
  r4 += da * (kGearC[4] * 12.0 / (h * h));
  r5 += da * (kGearC[5] * 60.0 / (h * h * h));
}

}  // namespace

void predict(Integrator kind, GrainState& s, double dt) {
  const long n = static_cast<long>(s.size());
  if (kind == Integrator::kGear5) {
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (long k = 0; k < n; ++k) {
      gear_predict(s.x[k], s.v[k], s.a[k], s.x3[k], s.x4[k], s.x5[k], dt);
      gear_predict(s.phi[k], s.w[k], s.dw[k], s.phi3[k], s.phi4[k], s.phi5[k], dt);
    }
    return;
  }
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
  for (long k = 0; k < n; ++k) {
    s.x[k] += s.v[k] * dt + s.a[k] * (0.5 * dt * dt);
    s.v[k] += s.a[k] * (0.5 * dt);
    s.phi[k] += s.w[k] * dt + s.dw[k] * (0.5 * dt * dt);
    s.w[k] += s.dw[k] * (0.5 * dt);
  }
}

void correct_one(Integrator kind, GrainState& s, std::size_t k, const Vec3& acc,
                 const Vec3& ang_acc, double dt) {
  if (kind == Integrator::kGear5) {
    gear_correct(s.x[k], s.v[k], s.a[k], s.x3[k], s.x4[k], s.x5[k], acc, dt);
    gear_correct(s.phi[k], s.w[k], s.dw[k], s.phi3[k], s.phi4[k], s.phi5[k], ang_acc, dt);
    return;
  }
  s.a[k] = acc;
  s.v[k] += acc * (0.5 * dt);
  s.dw[k] = ang_acc;
  s.w[k] += ang_acc * (0.5 * dt);
}

void correct(Integrator kind, GrainState& s, const std::vector<Vec3>& acc,
             const std::vector<Vec3>& ang_acc, double dt) {
  const long n = static_cast<long>(s.size());
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
  for (long k = 0; k < n; ++k)
    correct_one(kind, s, static_cast<std::size_t>(k), acc[k], ang_acc[k], dt);
}

}  // namespace dfb::dem
