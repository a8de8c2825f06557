// Analytic consistent tangent of the Koiter subdivision-shell element. Per quadrature point,
// with dx_a the variation of patch node a (3-vector), M_a and B_a the 3x3 derivatives of the
// Voigt membrane / bending strains, A_a = d(a1 x a2)/dx_a, Q_a = d a3/dx_a = P A_a / lambda:
//   K_ab = wj [ M_a^T Dm M_b + B_a^T Db B_b                          (material)
//             + (n1 N1a N1b + n2 N2a N2b + n3 (N1a N2b + N2a N1b)) I  (membrane geometric)
//             + Nm_a Q_b + Nm_b Q_a^T + A_a^T H A_b                   (bending geometric)
//             - (N1a N2b - N2a N1b) [G]x ]
// with c = m1 a11 + m2 a22 + 2 m3 a12, Nm_a = m1 N11a + m2 N22a + 2 m3 N12a, G = P c / lambda,
// H = (-c a3^T - a3 c^T - (c.a3) I + 3 (c.a3) a3 a3^T) / lambda^2 (Hessian of c.a3 in a1 x a2).
#include <cmath>
#include <vector>

#include "shell_solver/physics/box_spline.hpp"
#include "shell_solver/physics/element.hpp"
#include "shell_solver/physics/subdivision_basis.hpp"

namespace dfb::shell {

namespace {
using M3 = double[3][3];

inline double dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline void cross(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
// [v]x: [v]x w = v x w
inline void skew(const double* v, M3 S) {
  S[0][0] = 0, S[0][1] = -v[2], S[0][2] = v[1];
  S[1][0] = v[2], S[1][1] = 0, S[1][2] = -v[0];
  S[2][0] = -v[1], S[2][1] = v[0], S[2][2] = 0;
}
inline void sym3(const double* s, M3 D) {
  D[0][0] = s[0], D[0][1] = s[1], D[0][2] = s[2];
  D[1][0] = s[1], D[1][1] = s[3], D[1][2] = s[4];
  D[2][0] = s[2], D[2][1] = s[4], D[2][2] = s[5];
}
// C = A^T B for 3x3
inline void atb(const M3 A, const M3 B, M3 C) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) C[i][j] = A[0][i] * B[0][j] + A[1][i] * B[1][j] + A[2][i] * B[2][j];
  }
}
inline void ab(const M3 A, const M3 B, M3 C) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
  }
}

struct NodeTerms {
  M3 M, B, A, Q;    // strain derivatives (rows: Voigt component), d(a1xa2)/dx, d a3/dx
  M3 DmM, DbB, HA;  // Dm M, Db B, H A
  double n1, n2, n11, n22, n12, nm;
};
}  // namespace

void element_tangent(int P, const double* table, const QpReference* ref, const double* u, double* K,
                     int parts) {
  const int n = 3 * P;
  for (int i = 0; i < n * n; ++i) K[i] = 0;
  std::vector<NodeTerms> t(P);
  const bool mem = parts & kMembrane, ben = parts & kBending;
  for (int q = 0; q < kNumQuad; ++q) {
    const double* Nt = table + q * 6 * P;
    const QpReference& r = ref[q];
    static constexpr int rows[5] = {kNv, kNw, kNvv, kNww, kNvw};
    double g[5][3], du[5][3];
    for (int k = 0; k < 5; ++k) {
      const double* N = Nt + rows[k] * P;
      double s0 = 0, s1 = 0, s2 = 0;
      for (int a = 0; a < P; ++a) {
        s0 += N[a] * u[3 * a];
        s1 += N[a] * u[3 * a + 1];
        s2 += N[a] * u[3 * a + 2];
      }
      du[k][0] = s0, du[k][1] = s1, du[k][2] = s2;
      for (int c = 0; c < 3; ++c) g[k][c] = r.g0[k][c] + du[k][c];
    }
    const double *a1 = g[0], *a2 = g[1];
    const double alpha[3] = {dot(r.g0[0], du[0]) + 0.5 * dot(du[0], du[0]),
                             dot(r.g0[1], du[1]) + 0.5 * dot(du[1], du[1]),
                             dot(r.g0[0], du[1]) + dot(r.g0[1], du[0]) + dot(du[0], du[1])};
    double at[3], a3[3];
    cross(a1, a2, at);
    const double lam = std::sqrt(dot(at, at));
    for (int c = 0; c < 3; ++c) a3[c] = at[c] / lam;
    const double beta[3] = {dot(g[2], a3) - r.bbar[0], dot(g[3], a3) - r.bbar[1],
                            2 * (dot(g[4], a3) - r.bbar[2])};
    M3 Dm, Db;
    sym3(r.dm, Dm);
    sym3(r.db, Db);
    double nv[3] = {0, 0, 0}, mv[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        nv[i] += mem ? Dm[i][j] * alpha[j] : 0.0;
        mv[i] += ben ? Db[i][j] * beta[j] : 0.0;
      }
    }
    // bending geometric quantities
    double c[3], G[3];
    for (int k = 0; k < 3; ++k) c[k] = mv[0] * g[2][k] + mv[1] * g[3][k] + 2 * mv[2] * g[4][k];
    const double ca3 = dot(c, a3);
    for (int k = 0; k < 3; ++k) G[k] = (c[k] - ca3 * a3[k]) / lam;
    M3 H, Pl, S1, S2, SG;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const double d = i == j ? 1.0 : 0.0;
        H[i][j] = (-c[i] * a3[j] - a3[i] * c[j] - ca3 * d + 3 * ca3 * a3[i] * a3[j]) / (lam * lam);
        Pl[i][j] = (d - a3[i] * a3[j]) / lam;
      }
    }
    skew(a2, S2);  // -[a2]x is d(a1 x a2)/d a1
    skew(a1, S1);
    skew(G, SG);
    // per-node terms
    for (int a = 0; a < P; ++a) {
      NodeTerms& T = t[a];
      T.n1 = Nt[kNv * P + a], T.n2 = Nt[kNw * P + a];
      T.n11 = Nt[kNvv * P + a], T.n22 = Nt[kNww * P + a], T.n12 = Nt[kNvw * P + a];
      T.nm = mv[0] * T.n11 + mv[1] * T.n22 + 2 * mv[2] * T.n12;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) T.A[i][j] = -T.n1 * S2[i][j] + T.n2 * S1[i][j];
      }
      ab(Pl, T.A, T.Q);
      for (int k = 0; k < 3; ++k) {
        T.M[0][k] = T.n1 * a1[k];
        T.M[1][k] = T.n2 * a2[k];
        T.M[2][k] = T.n1 * a2[k] + T.n2 * a1[k];
        // d b_c / dx = Nc a3 + Q^T c_vec, rows for c = a11, a22, 2 a12
        double q11 = 0, q22 = 0, q12 = 0;
        for (int m = 0; m < 3; ++m) {
          q11 += T.Q[m][k] * g[2][m];
          q22 += T.Q[m][k] * g[3][m];
          q12 += T.Q[m][k] * g[4][m];
        }
        T.B[0][k] = T.n11 * a3[k] + q11;
        T.B[1][k] = T.n22 * a3[k] + q22;
        T.B[2][k] = 2 * (T.n12 * a3[k] + q12);
      }
      ab(Dm, T.M, T.DmM);
      ab(Db, T.B, T.DbB);
      ab(H, T.A, T.HA);
    }
    const double w = r.wj;
    for (int a = 0; a < P; ++a) {
      const NodeTerms& Ta = t[a];
      for (int b = a; b < P; ++b) {
        const NodeTerms& Tb = t[b];
        M3 Kab = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, tmp;
        if (mem) {
          atb(Ta.M, Tb.DmM, tmp);
          const double geo = nv[0] * Ta.n1 * Tb.n1 + nv[1] * Ta.n2 * Tb.n2 +
                             nv[2] * (Ta.n1 * Tb.n2 + Ta.n2 * Tb.n1);
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) Kab[i][j] += tmp[i][j];
            Kab[i][i] += geo;
          }
        }
        if (ben) {
          atb(Ta.B, Tb.DbB, tmp);
          M3 h;
          atb(Ta.A, Tb.HA, h);
          const double cr = Ta.n1 * Tb.n2 - Ta.n2 * Tb.n1;
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
              Kab[i][j] +=
                  tmp[i][j] + Ta.nm * Tb.Q[i][j] + Tb.nm * Ta.Q[j][i] + h[i][j] - cr * SG[i][j];
            }
          }
        }
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) K[(3 * a + i) * n + 3 * b + j] += w * Kab[i][j];
        }
      }
    }
  }
  // mirror the upper block triangle (K_ba = K_ab^T), diagonal blocks symmetrised
  for (int a = 0; a < P; ++a) {
    for (int b = a; b < P; ++b) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          if (a == b && j <= i) continue;
          const int ij = (3 * a + i) * n + 3 * b + j, ji = (3 * b + j) * n + 3 * a + i;
          if (a == b) {
            const double s = 0.5 * (K[ij] + K[ji]);
            K[ij] = K[ji] = s;
          } else {
            K[ji] = K[ij];
          }
        }
      }
    }
  }
}

}  // namespace dfb::shell
