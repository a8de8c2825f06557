#include "shell_solver/physics/box_spline.hpp"

namespace dfb::shell {

namespace {
// Second-order jet in (v,w): value and all derivatives up to order two.
struct Jet {
  double f, v, w, vv, vw, ww;
};
Jet operator+(const Jet& a, const Jet& b) {
  return {a.f + b.f, a.v + b.v, a.w + b.w, a.vv + b.vv, a.vw + b.vw, a.ww + b.ww};
}
Jet operator*(double s, const Jet& a) {
  return {s * a.f, s * a.v, s * a.w, s * a.vv, s * a.vw, s * a.ww};
}
Jet operator*(const Jet& a, const Jet& b) {
  return {a.f * b.f,
          a.v * b.f + a.f * b.v,
          a.w * b.f + a.f * b.w,
          a.vv * b.f + 2 * a.v * b.v + a.f * b.vv,
          a.vw * b.f + a.v * b.w + a.w * b.v + a.f * b.vw,
          a.ww * b.f + 2 * a.w * b.w + a.f * b.ww};
}
Jet pw(const Jet& a, int n) {
  Jet r{1, 0, 0, 0, 0, 0};
  for (int i = 0; i < n; ++i) r = r * a;
  return r;
}
}  // namespace

void box_spline_basis(double vv, double ww, double out[6][12]) {
  const Jet v{vv, 1, 0, 0, 0, 0}, w{ww, 0, 1, 0, 0, 0}, u{1 - vv - ww, -1, -1, 0, 0, 0};
  const Jet u2 = pw(u, 2), u3 = pw(u, 3), u4 = pw(u, 4);
  const Jet v2 = pw(v, 2), v3 = pw(v, 3), v4 = pw(v, 4);
  const Jet w2 = pw(w, 2), w3 = pw(w, 3), w4 = pw(w, 4);
  Jet n[12] = {
      u4 + 2 * (u3 * v),
      u4 + 2 * (u3 * w),
      u4 + 2 * (u3 * w) + 6 * (u3 * v) + 6 * (u2 * v * w) + 12 * (u2 * v2) + 6 * (u * v2 * w) +
          6 * (u * v3) + 2 * (v3 * w) + v4,
      6 * u4 + 24 * (u3 * w) + 24 * (u2 * w2) + 8 * (u * w3) + w4 + 24 * (u3 * v) +
          60 * (u2 * v * w) + 36 * (u * v * w2) + 6 * (v * w3) + 24 * (u2 * v2) +
          36 * (u * v2 * w) + 12 * (v2 * w2) + 8 * (u * v3) + 6 * (v3 * w) + v4,
      u4 + 6 * (u3 * w) + 12 * (u2 * w2) + 6 * (u * w3) + w4 + 2 * (u3 * v) + 6 * (u2 * v * w) +
          6 * (u * v * w2) + 2 * (v * w3),
      2 * (u * v3) + v4,
      u4 + 6 * (u3 * w) + 12 * (u2 * w2) + 6 * (u * w3) + w4 + 8 * (u3 * v) + 36 * (u2 * v * w) +
          36 * (u * v * w2) + 8 * (v * w3) + 24 * (u2 * v2) + 60 * (u * v2 * w) + 24 * (v2 * w2) +
          24 * (u * v3) + 24 * (v3 * w) + 6 * v4,
      u4 + 8 * (u3 * w) + 24 * (u2 * w2) + 24 * (u * w3) + 6 * w4 + 6 * (u3 * v) +
          36 * (u2 * v * w) + 60 * (u * v * w2) + 24 * (v * w3) + 12 * (u2 * v2) +
          36 * (u * v2 * w) + 24 * (v2 * w2) + 6 * (u * v3) + 8 * (v3 * w) + v4,
      2 * (u * w3) + w4,
      2 * (v3 * w) + v4,
      2 * (u * w3) + w4 + 6 * (u * v * w2) + 6 * (v * w3) + 6 * (u * v2 * w) + 12 * (v2 * w2) +
          2 * (u * v3) + 6 * (v3 * w) + v4,
      w4 + 2 * (v * w3),
  };
  for (int a = 0; a < 12; ++a) {
    const Jet j = (1.0 / 12.0) * n[a];
    out[kN][a] = j.f;
    out[kNv][a] = j.v;
    out[kNw][a] = j.w;
    out[kNvv][a] = j.vv;
    out[kNvw][a] = j.vw;
    out[kNww][a] = j.ww;
  }
}

}  // namespace dfb::shell
