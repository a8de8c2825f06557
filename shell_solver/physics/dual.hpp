#pragma once
// Forward-mode dual number with L derivative lanes, used to differentiate the element internal
// force exactly (consistent tangent = Jacobian of the analytic gradient).

#include <cmath>

namespace dfb::shell {

template <int L>
struct Dual {
  double v = 0;
  double d[L] = {};
  Dual() = default;
  Dual(double x) : v(x) {}  // NOLINT: implicit from constants by design
};

template <int L>
inline Dual<L> operator+(const Dual<L>& a, const Dual<L>& b) {
  Dual<L> r(a.v + b.v);
  for (int i = 0; i < L; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}
template <int L>
inline Dual<L> operator-(const Dual<L>& a, const Dual<L>& b) {
  Dual<L> r(a.v - b.v);
  for (int i = 0; i < L; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}
template <int L>
inline Dual<L> operator-(const Dual<L>& a) {
  Dual<L> r(-a.v);
  for (int i = 0; i < L; ++i) r.d[i] = -a.d[i];
  return r;
}
template <int L>
inline Dual<L> operator*(const Dual<L>& a, const Dual<L>& b) {
  Dual<L> r(a.v * b.v);
  for (int i = 0; i < L; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
template <int L>
inline Dual<L> operator*(double s, const Dual<L>& a) {
  Dual<L> r(s * a.v);
  for (int i = 0; i < L; ++i) r.d[i] = s * a.d[i];
  return r;
}
template <int L>
inline Dual<L> operator*(const Dual<L>& a, double s) {
  return s * a;
}
template <int L>
inline Dual<L> operator/(const Dual<L>& a, const Dual<L>& b) {
  const double ib = 1.0 / b.v;
  Dual<L> r(a.v * ib);
  for (int i = 0; i < L; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) * ib;
  return r;
}
template <int L>
inline Dual<L> operator+(const Dual<L>& a, double b) {
  Dual<L> r = a;
  r.v += b;
  return r;
}
template <int L>
inline Dual<L> operator+(double b, const Dual<L>& a) {
  return a + b;
}
template <int L>
inline Dual<L> operator-(const Dual<L>& a, double b) {
  Dual<L> r = a;
  r.v -= b;
  return r;
}
template <int L>
inline Dual<L> operator-(double b, const Dual<L>& a) {
  return -a + b;
}
template <int L>
inline Dual<L> operator/(const Dual<L>& a, double b) {
  return (1.0 / b) * a;
}
template <int L>
inline Dual<L> operator/(double a, const Dual<L>& b) {
  const double ib = 1.0 / b.v;
  Dual<L> r(a * ib);
  for (int i = 0; i < L; ++i) r.d[i] = -r.v * b.d[i] * ib;
  return r;
}
template <int L>
inline Dual<L>& operator+=(Dual<L>& a, const Dual<L>& b) {
  a = a + b;
  return a;
}
template <int L>
inline Dual<L> sqrt(const Dual<L>& a) {
  const double s = std::sqrt(a.v);
  Dual<L> r(s);
  for (int i = 0; i < L; ++i) r.d[i] = 0.5 * a.d[i] / s;
  return r;
}

inline double value_of(double x) {
  return x;
}
template <int L>
inline double value_of(const Dual<L>& x) {
  return x.v;
}

}  // namespace dfb::shell
