#include "shell_solver/physics/element.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "shell_solver/physics/box_spline.hpp"
#include "shell_solver/physics/dual.hpp"
#include "shell_solver/physics/subdivision_basis.hpp"

namespace dfb::shell {

namespace {

template <class T>
inline T dot3(const T* a, const T* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
// reference (double) vector times a T vector
template <class T>
inline T dotm(const double* a, const T* b) {
  return b[0] * a[0] + b[1] * a[1] + b[2] * a[2];
}
template <class T>
inline void cross3(const T* a, const T* b, T* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
// y = S x for a symmetric 3x3 matrix stored as (00, 01, 02, 11, 12, 22)
template <class T>
inline void symv(const double* s, const T* x, T* y) {
  y[0] = s[0] * x[0] + s[1] * x[1] + s[2] * x[2];
  y[1] = s[1] * x[0] + s[3] * x[1] + s[4] * x[2];
  y[2] = s[2] * x[0] + s[4] * x[1] + s[5] * x[2];
}

// Surface derivatives a_1, a_2, a_11, a_22, a_12 at one quadrature point.
template <class T, int kP>
inline void surface_derivs(int Pr, const double* Nt, const T* x, T g[5][3]) {
  const int P = kP > 0 ? kP : Pr;
  static constexpr int rows[5] = {kNv, kNw, kNvv, kNww, kNvw};
  for (int r = 0; r < 5; ++r) {
    const double* N = Nt + rows[r] * P;
    T s0 = 0, s1 = 0, s2 = 0;
    for (int a = 0; a < P; ++a) {
      s0 = s0 + N[a] * x[3 * a];
      s1 = s1 + N[a] * x[3 * a + 1];
      s2 = s2 + N[a] * x[3 * a + 2];
    }
    g[r][0] = s0;
    g[r][1] = s1;
    g[r][2] = s2;
  }
}

template <class T, int kP>
void kernel(int Pr, const double* table, const QpReference* ref, const T* u, T* f, T& em, T& eb,
            int parts) {
  using std::sqrt;
  const int P = kP > 0 ? kP : Pr;
  em = 0;
  eb = 0;
  if (f) {
    for (int i = 0; i < 3 * P; ++i) f[i] = 0;
  }
  for (int q = 0; q < kNumQuad; ++q) {
    const double* Nt = table + q * 6 * P;
    const QpReference& r = ref[q];
    T du[5][3], g[5][3];
    surface_derivs<T, kP>(P, Nt, u, du);
    for (int i = 0; i < 5; ++i) {
      for (int k = 0; k < 3; ++k) g[i][k] = du[i][k] + r.g0[i][k];
    }
    const T* a1 = g[0];
    const T* a2 = g[1];
    // alpha from displacement gradients: no cancellation for small strains
    T alpha[3] = {dotm(r.g0[0], du[0]) + 0.5 * dot3(du[0], du[0]),
                  dotm(r.g0[1], du[1]) + 0.5 * dot3(du[1], du[1]),
                  dotm(r.g0[0], du[1]) + dotm(r.g0[1], du[0]) + dot3(du[0], du[1])};
    T n[3];
    symv(r.dm, alpha, n);
    T m[3] = {0, 0, 0};
    T a3[3], c[3];
    cross3(a1, a2, c);
    const T lam = sqrt(dot3(c, c));
    const T il = 1.0 / lam;
    for (int k = 0; k < 3; ++k) a3[k] = c[k] * il;
    if (parts & kMembrane) em = em + 0.5 * r.wj * dot3(alpha, n);
    if (parts & kBending) {
      T beta[3] = {dot3(g[2], a3) - r.bbar[0], dot3(g[3], a3) - r.bbar[1],
                   2.0 * (dot3(g[4], a3) - r.bbar[2])};
      symv(r.db, beta, m);
      eb = eb + 0.5 * r.wj * dot3(beta, m);
    }
    if (!f) continue;
    if (!(parts & kMembrane)) n[0] = n[1] = n[2] = 0;
    // membrane: f_a += wj [N1_a (n1 a1 + n3 a2) + N2_a (n2 a2 + n3 a1)]
    T p1[3], p2[3];
    for (int k = 0; k < 3; ++k) {
      p1[k] = r.wj * (n[0] * a1[k] + n[2] * a2[k]);
      p2[k] = r.wj * (n[1] * a2[k] + n[2] * a1[k]);
    }
    // bending: f_a += wj [(m1 N11 + m2 N22 + 2 m3 N12)_a a3 + N1_a (a2 x G) + N2_a (G x a1)],
    // G = sum_ij m_ij (a_ij - (a_ij.a3) a3) / lambda
    T s1[3] = {0, 0, 0}, s2[3] = {0, 0, 0}, wa3[3] = {0, 0, 0};
    T mm[3] = {m[0], m[1], 2.0 * m[2]};
    if (parts & kBending) {
      T G[3];
      for (int k = 0; k < 3; ++k) G[k] = 0;
      for (int ij = 0; ij < 3; ++ij) {
        const T* aij = g[2 + ij];
        const T pr = dot3(aij, a3);
        for (int k = 0; k < 3; ++k) G[k] = G[k] + mm[ij] * (aij[k] - pr * a3[k]) * il;
      }
      cross3(a2, G, s1);
      cross3(G, a1, s2);
      for (int k = 0; k < 3; ++k) {
        s1[k] = r.wj * s1[k];
        s2[k] = r.wj * s2[k];
        wa3[k] = r.wj * a3[k];
      }
    } else {
      mm[0] = mm[1] = mm[2] = 0;
    }
    const double* N1 = Nt + kNv * P;
    const double* N2 = Nt + kNw * P;
    const double* N11 = Nt + kNvv * P;
    const double* N22 = Nt + kNww * P;
    const double* N12 = Nt + kNvw * P;
    for (int a = 0; a < P; ++a) {
      const T cb = mm[0] * N11[a] + mm[1] * N22[a] + mm[2] * N12[a];
      for (int k = 0; k < 3; ++k) {
        f[3 * a + k] =
            f[3 * a + k] + N1[a] * (p1[k] + s1[k]) + N2[a] * (p2[k] + s2[k]) + cb * wa3[k];
      }
    }
  }
}

template <class T>
void dispatch(int P, const double* table, const QpReference* ref, const T* u, T* f, T& em, T& eb,
              int parts) {
  if (P == 12) {
    kernel<T, 12>(P, table, ref, u, f, em, eb, parts);
  } else {
    kernel<T, 0>(P, table, ref, u, f, em, eb, parts);
  }
}

void voigt_elasticity(const double ainv[3], double E, double nu, double out[6]) {
  // ainv: contravariant metric (11, 22, 12)
  auto A = [&](int i, int j) {
    return (i == 0 && j == 0) ? ainv[0] : (i == 1 && j == 1) ? ainv[1] : ainv[2];
  };
  auto C = [&](int i, int j, int k, int l) {
    return E / (1 - nu * nu) *
           (nu * A(i, j) * A(k, l) + 0.5 * (1 - nu) * (A(i, k) * A(j, l) + A(i, l) * A(j, k)));
  };
  out[0] = C(0, 0, 0, 0);
  out[1] = C(0, 0, 1, 1);
  out[2] = C(0, 0, 0, 1);
  out[3] = C(1, 1, 1, 1);
  out[4] = C(1, 1, 0, 1);
  out[5] = C(0, 1, 0, 1);
}

}  // namespace

double element_reference(int P, const double* table, const double* X, const ShellMaterial& mat,
                         QpReference* ref) {
  double area = 0;
  for (int q = 0; q < kNumQuad; ++q) {
    double g[5][3];
    surface_derivs<double, 0>(P, table + q * 6 * P, X, g);
    double c[3];
    cross3(g[0], g[1], c);
    const double j = std::sqrt(dot3(c, c));
    if (!(j > 0) || !std::isfinite(j)) {
      throw std::invalid_argument(
          "shell element: degenerate reference surface at quadrature "
          "point " +
          std::to_string(q));
    }
    QpReference& r = ref[q];
    r.abar[0] = dot3(g[0], g[0]);
    r.abar[1] = dot3(g[1], g[1]);
    r.abar[2] = dot3(g[0], g[1]);
    const double det = r.abar[0] * r.abar[1] - r.abar[2] * r.abar[2];
    const double ainv[3] = {r.abar[1] / det, r.abar[0] / det, -r.abar[2] / det};
    for (int k = 0; k < 3; ++k) c[k] /= j;
    r.bbar[0] = dot3(g[2], c);
    r.bbar[1] = dot3(g[3], c);
    r.bbar[2] = dot3(g[4], c);
    double d[6];
    voigt_elasticity(ainv, mat.youngs_modulus, mat.poisson_ratio, d);
    const double h = mat.thickness;
    for (int k = 0; k < 6; ++k) {
      r.dm[k] = h * d[k];
      r.db[k] = h * h * h / 12.0 * d[k];
    }
    for (int i = 0; i < 5; ++i) {
      for (int k = 0; k < 3; ++k) r.g0[i][k] = g[i][k];
    }
    r.jbar = j;
    r.wj = kQuadWeight * j;
    area += r.wj;
  }
  return area;
}

ElementEnergy element_force(int P, const double* table, const QpReference* ref, const double* u,
                            double* f, int parts) {
  double em = 0, eb = 0;
  dispatch<double>(P, table, ref, u, f, em, eb, parts);
  return {em, eb};
}

void element_tangent_reference(int P, const double* table, const QpReference* ref, const double* u,
                               double* K, int parts) {
  constexpr int L = 4;
  using D = Dual<L>;
  const int n = 3 * P;
  std::vector<D> xd(n), fd(n);
  for (int i = 0; i < n; ++i) xd[i] = D(u[i]);
  for (int c0 = 0; c0 < n; c0 += L) {
    for (int i = 0; i < n; ++i) {
      for (int l = 0; l < L; ++l) xd[i].d[l] = (i == c0 + l) ? 1.0 : 0.0;
    }
    D em, eb;
    dispatch<D>(P, table, ref, xd.data(), fd.data(), em, eb, parts);
    for (int i = 0; i < n; ++i) {
      for (int l = 0; l < L && c0 + l < n; ++l) K[i * n + c0 + l] = fd[i].d[l];
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double s = 0.5 * (K[i * n + j] + K[j * n + i]);
      K[i * n + j] = K[j * n + i] = s;
    }
  }
}

ElementQuality element_quality(int P, const double* table, const QpReference* ref,
                               const double* u) {
  ElementQuality out{INFINITY, 1.0};
  double n[kNumQuad][3];
  for (int q = 0; q < kNumQuad; ++q) {
    double g[5][3];
    surface_derivs<double, 0>(P, table + q * 6 * P, u, g);
    for (int i = 0; i < 2; ++i) {
      for (int k = 0; k < 3; ++k) g[i][k] += ref[q].g0[i][k];
    }
    cross3(g[0], g[1], n[q]);
    const double j = std::sqrt(dot3(n[q], n[q]));
    const double r = j / ref[q].jbar;
    if (std::isnan(r)) return {r, r};
    out.min_area_ratio = std::min(out.min_area_ratio, r);
    for (int k = 0; k < 3; ++k) n[q][k] /= j;
  }
  for (int q = 0; q < kNumQuad; ++q) {
    for (int p = q + 1; p < kNumQuad; ++p) {
      out.min_normal_cosine = std::min(out.min_normal_cosine, dot3(n[q], n[p]));
    }
  }
  return out;
}

}  // namespace dfb::shell
