// Reference twin of the element energy: the formulas of the paper written out with tensor
// indices, its own reference geometry, no Voigt packing. Slow; the oracle for element_force.
#include <cmath>

#include "shell_solver/physics/box_spline.hpp"
#include "shell_solver/physics/element.hpp"
#include "shell_solver/physics/subdivision_basis.hpp"

namespace dfb::shell {

namespace {
struct Geometry {
  double a[2][3];      // tangents a_i
  double d2[2][2][3];  // second derivatives a_i,j
  double n[3];         // unit normal
  double j;            // |a_1 x a_2|
};

Geometry geometry(int P, const double* Nt, const double* x) {
  Geometry g{};
  const int slot1[2] = {kNv, kNw};
  const int slot2[2][2] = {{kNvv, kNvw}, {kNvw, kNww}};
  for (int a = 0; a < P; ++a) {
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < 2; ++i) {
        g.a[i][k] += Nt[slot1[i] * P + a] * x[3 * a + k];
        for (int j = 0; j < 2; ++j) g.d2[i][j][k] += Nt[slot2[i][j] * P + a] * x[3 * a + k];
      }
    }
  }
  const double* u = g.a[0];
  const double* v = g.a[1];
  const double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                       u[0] * v[1] - u[1] * v[0]};
  g.j = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  for (int k = 0; k < 3; ++k) g.n[k] = c[k] / g.j;
  return g;
}

double dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
}  // namespace

ElementEnergy element_energy_reference(int P, const double* table, const double* X, const double* x,
                                       const ShellMaterial& mat) {
  ElementEnergy e;
  const double E = mat.youngs_modulus, nu = mat.poisson_ratio, h = mat.thickness;
  for (int q = 0; q < kNumQuad; ++q) {
    const double* Nt = table + q * 6 * P;
    const Geometry G0 = geometry(P, Nt, X), G = geometry(P, Nt, x);
    double A[2][2], Ai[2][2], alpha[2][2], beta[2][2];
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        A[i][j] = dot(G0.a[i], G0.a[j]);
        alpha[i][j] = 0.5 * (dot(G.a[i], G.a[j]) - A[i][j]);
        beta[i][j] = dot(G.d2[i][j], G.n) - dot(G0.d2[i][j], G0.n);
      }
    }
    const double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
    Ai[0][0] = A[1][1] / det;
    Ai[1][1] = A[0][0] / det;
    Ai[0][1] = Ai[1][0] = -A[0][1] / det;
    double wm = 0, wb = 0;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        for (int k = 0; k < 2; ++k) {
          for (int l = 0; l < 2; ++l) {
            const double C = E / (1 - nu * nu) *
                             (nu * Ai[i][j] * Ai[k][l] +
                              0.5 * (1 - nu) * (Ai[i][k] * Ai[j][l] + Ai[i][l] * Ai[j][k]));
            wm += alpha[i][j] * C * alpha[k][l];
            wb += beta[i][j] * C * beta[k][l];
          }
        }
      }
    }
    e.membrane += kQuadWeight * G0.j * 0.5 * h * wm;
    e.bending += kQuadWeight * G0.j * 0.5 * h * h * h / 12.0 * wb;
  }
  return e;
}

}  // namespace dfb::shell
