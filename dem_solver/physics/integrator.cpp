#include "dem_solver/physics/integrator.hpp"

#include <algorithm>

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
template <class T>
void permute_vector(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
}  // namespace

void GrainState::permute(const std::vector<std::uint32_t>& order) {
  permute_vector(id, order);
  for (auto* f : {&radius, &mass, &inertia}) permute_vector(*f, order);
  for (auto* f :
       {&x, &v, &a, &x3, &x4, &x5, &phi, &w, &dw, &phi3, &phi4, &phi5, &ext_force, &ext_torque})
    permute_vector(*f, order);
}

StepFactors::StepFactors(double dt) : h(dt) {
  // Written as the per-grain formulas were, so the factors (and results) keep their bits.
  p2 = h * h / 2.0;
  p3 = p2 * h / 3.0;
  p4 = p3 * h / 4.0;
  p5 = p4 * h / 5.0;
  c0 = kGearC[0] * p2;
  c1 = kGearC[1] * h / 2.0;
  c3 = kGearC[3] * 3.0 / h;
  c4 = kGearC[4] * 12.0 / (h * h);
  c5 = kGearC[5] * 60.0 / (h * h * h);
  half_h2 = 0.5 * h * h;
  half_h = 0.5 * h;
}

void predict(Integrator kind, GrainState& s, double dt) {
  const StepFactors f(dt);
  const long n = static_cast<long>(s.size());
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
  for (long k = 0; k < n; k += kRangeGrains)
    predict_range(kind, s, static_cast<std::size_t>(k),
                  static_cast<std::size_t>(std::min(kRangeGrains, n - k)), f);
}

void correct(Integrator kind, GrainState& s, const std::vector<Vec3>& acc,
             const std::vector<Vec3>& ang_acc, double dt) {
  const StepFactors f(dt);
  const long n = static_cast<long>(s.size());
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
  for (long k = 0; k < n; k += kRangeGrains)
    correct_range(kind, s, static_cast<std::size_t>(k),
                  static_cast<std::size_t>(std::min(kRangeGrains, n - k)), acc.data() + k,
                  ang_acc.data() + k, f);
}

}  // namespace dfb::dem
