// Unit tests of the element kernels: exact gradient and tangent against finite differences,
// fast kernel against the reference twin, patch tests.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shell_solver/physics/element.hpp"
#include "shell_solver/physics/subdivision_basis.hpp"
#include "test_meshes.hpp"

namespace dfb::shell {
namespace {

struct Patch {
  ElementBasis eb;
  std::vector<double> X, u;
  std::vector<double> x() const {
    std::vector<double> r(X.size());
    for (std::size_t i = 0; i < X.size(); ++i) r[i] = X[i] + u[i];
    return r;
  }
  std::vector<QpReference> ref = std::vector<QpReference>(kNumQuad);
  int P() const { return static_cast<int>(eb.patch.size()); }
};

const ShellMaterial kMat = ShellMaterial::make(2.0e9, 0.3, 0.01, 7800);

// Element `tri` of a curved mesh, deformed by a random smooth-ish displacement of size `amp`.
Patch make_patch(const Mesh& m, int tri, double amp) {
  const Topology topo(m);
  Patch p;
  p.eb = element_basis(topo, tri);
  testing::Lcg rng;
  for (int a : p.eb.patch) {
    for (int k = 0; k < 3; ++k) {
      p.X.push_back(m.nodes[a][k]);
      p.u.push_back(amp * rng.next());
    }
  }
  element_reference(p.P(), p.eb.table.data(), p.X.data(), kMat, p.ref.data());
  return p;
}

Mesh curved_plate() {
  Mesh m = make_rectangle(1, 1, 6, 6);
  for (Vec3& q : m.nodes) q[2] = 0.2 * q[0] * q[0] - 0.1 * q[0] * q[1];
  return m;
}

std::vector<Patch> patches() {
  std::vector<Patch> out;
  out.push_back(make_patch(curved_plate(), 2 * (6 * 2 + 2), 0.02));  // regular
  out.push_back(make_patch(curved_plate(), 0, 0.02));                // corner, boundary rules
  Mesh d = testing::polygon_disc(5, 3);
  for (Vec3& q : d.nodes) q[2] = 0.1 * q[0] * q[1];
  out.push_back(make_patch(d, 0, 0.02));  // valence-5 node
  return out;
}

double total(const ElementEnergy& e) {
  return e.membrane + e.bending;
}

TEST(shell_Element, EnergyMatchesReferenceTwin) {
  for (const Patch& p : patches()) {
    const ElementEnergy fast =
        element_force(p.P(), p.eb.table.data(), p.ref.data(), p.u.data(), nullptr);
    const ElementEnergy slow =
        element_energy_reference(p.P(), p.eb.table.data(), p.X.data(), p.x().data(), kMat);
    EXPECT_NEAR(fast.membrane, slow.membrane, 1e-11 * std::abs(slow.membrane));
    EXPECT_NEAR(fast.bending, slow.bending, 1e-10 * std::abs(slow.bending));
    EXPECT_GT(slow.bending, 0);
  }
}

TEST(shell_Element, ForceIsGradientOfEnergy) {
  // Central differences of the reference-twin energy: truncation O(h^2 U''') and rounding
  // O(eps U / h); with h = 1e-6 (lengths ~0.2) both are ~1e-7 relative to the force scale.
  for (Patch p : patches()) {
    const int n = 3 * p.P();
    std::vector<double> f(n);
    element_force(p.P(), p.eb.table.data(), p.ref.data(), p.u.data(), f.data());
    double fmax = 0;
    for (double v : f) fmax = std::max(fmax, std::abs(v));
    const double h = 1e-6;
    for (int i = 0; i < n; ++i) {
      const double x0 = p.u[i];
      p.u[i] = x0 + h;
      const double ep =
          total(element_energy_reference(p.P(), p.eb.table.data(), p.X.data(), p.x().data(), kMat));
      p.u[i] = x0 - h;
      const double em =
          total(element_energy_reference(p.P(), p.eb.table.data(), p.X.data(), p.x().data(), kMat));
      p.u[i] = x0;
      EXPECT_NEAR(f[i], (ep - em) / (2 * h), 1e-6 * fmax) << "dof " << i;
    }
  }
}

TEST(shell_Element, TangentIsJacobianOfForce) {
  for (Patch p : patches()) {
    const int n = 3 * p.P();
    std::vector<double> K(n * n), fp(n), fm(n);
    element_tangent(p.P(), p.eb.table.data(), p.ref.data(), p.u.data(), K.data());
    double kmax = 0;
    for (double v : K) kmax = std::max(kmax, std::abs(v));
    const double h = 1e-7;
    for (int j = 0; j < n; ++j) {
      const double x0 = p.u[j];
      p.u[j] = x0 + h;
      element_force(p.P(), p.eb.table.data(), p.ref.data(), p.u.data(), fp.data());
      p.u[j] = x0 - h;
      element_force(p.P(), p.eb.table.data(), p.ref.data(), p.u.data(), fm.data());
      p.u[j] = x0;
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(K[i * n + j], (fp[i] - fm[i]) / (2 * h), 1e-6 * kmax) << i << "," << j;
      }
    }
  }
}

TEST(shell_Element, AnalyticTangentMatchesDualNumberTwin) {
  // Both are exact: agreement to rounding (1e-10 of the largest entry), for each part.
  for (Patch p : patches()) {
    const int n = 3 * p.P();
    for (int parts : {kMembrane, kBending, kBothParts}) {
      std::vector<double> Ka(n * n), Kd(n * n);
      element_tangent(p.P(), p.eb.table.data(), p.ref.data(), p.u.data(), Ka.data(), parts);
      element_tangent_reference(p.P(), p.eb.table.data(), p.ref.data(), p.u.data(), Kd.data(),
                                parts);
      double kmax = 0;
      for (double v : Kd) kmax = std::max(kmax, std::abs(v));
      for (int i = 0; i < n * n; ++i) {
        ASSERT_NEAR(Ka[i], Kd[i], 1e-10 * kmax) << "parts " << parts << " entry " << i;
      }
    }
  }
}

TEST(shell_Element, RigidMotionGivesZeroEnergyAndForce) {
  for (Patch p : patches()) {
    // rotation by 0.7 rad about an oblique axis plus a translation
    const double c = std::cos(0.7), s = std::sin(0.7);
    for (int a = 0; a < p.P(); ++a) {
      const double* X = &p.X[3 * a];
      p.u[3 * a] = c * X[0] - s * X[1] + 0.3 - X[0];
      p.u[3 * a + 1] = s * X[0] + c * X[1] - 1.0 - X[1];
      p.u[3 * a + 2] = 2.0;
    }
    std::vector<double> f(3 * p.P());
    const ElementEnergy e =
        element_force(p.P(), p.eb.table.data(), p.ref.data(), p.u.data(), f.data());
    // energy scale of a unit strain: E h area ~ 2e7 J; rounding ~1e-16 relative in strain^2
    EXPECT_NEAR(e.membrane, 0.0, 1e-12);
    EXPECT_NEAR(e.bending, 0.0, 1e-12);
    for (double v : f) EXPECT_NEAR(v, 0.0, 1e-3);  // force scale E h ~ 2e7 N: 5e-11 relative
  }
}

TEST(shell_Element, UniformStretchGivesExactMembraneEnergy) {
  // Flat plate stretched by x -> (1+ex) x, y -> (1+ey) y: Green-Lagrange strain
  // E_xx = ex + ex^2/2, E_yy likewise; energy = area h E/(1-nu^2)/2 (Exx^2 + Eyy^2 + 2 nu Exx Eyy)
  // exactly (constant strain is integrated exactly), no bending.
  const Mesh m = make_rectangle(1, 1, 6, 6);
  for (int tri : {2 * (6 * 2 + 2), 0, 11}) {
    Patch p = make_patch(m, tri, 0.0);
    const double ex = 0.01, ey = -0.004;
    for (int a = 0; a < p.P(); ++a) {
      p.u[3 * a] = ex * p.X[3 * a];
      p.u[3 * a + 1] = ey * p.X[3 * a + 1];
    }
    double area = 0;
    for (const QpReference& r : p.ref) area += r.wj;
    const double Exx = ex + 0.5 * ex * ex, Eyy = ey + 0.5 * ey * ey, nu = kMat.poisson_ratio;
    const double expect = area * 0.5 * kMat.thickness * kMat.youngs_modulus / (1 - nu * nu) *
                          (Exx * Exx + Eyy * Eyy + 2 * nu * Exx * Eyy);
    const ElementEnergy e =
        element_force(p.P(), p.eb.table.data(), p.ref.data(), p.u.data(), nullptr);
    EXPECT_NEAR(e.membrane, expect, 1e-12 * expect) << "triangle " << tri;
    EXPECT_NEAR(e.bending, 0.0, 1e-20);
  }
}

}  // namespace
}  // namespace dfb::shell
