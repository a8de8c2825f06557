// Unit tests of the Loop-subdivision shape functions.
#include <gtest/gtest.h>

#include <cmath>

#include "shell_solver/physics/box_spline.hpp"
#include "shell_solver/physics/subdivision_basis.hpp"
#include "test_meshes.hpp"

namespace dfb::shell {
namespace {

TEST(shell_BoxSpline, PartitionOfUnityAndLinearPrecision) {
  // lattice coordinates of the 12 control points (see box_spline.hpp)
  const double P[12][2] = {{0, -1}, {-1, 0}, {1, -1}, {0, 0}, {-1, 1}, {2, -1},
                           {1, 0},  {0, 1},  {-1, 2}, {2, 0}, {1, 1},  {0, 2}};
  for (double v : {0.0, 0.1, 0.3, 0.7}) {
    for (double w : {0.0, 0.2, 0.3}) {
      if (v + w > 1) continue;
      double b[6][12];
      box_spline_basis(v, w, b);
      double s[6] = {}, x = 0, y = 0, xv = 0, yw = 0;
      for (int a = 0; a < 12; ++a) {
        for (int d = 0; d < 6; ++d) s[d] += b[d][a];
        x += b[kN][a] * P[a][0];
        y += b[kN][a] * P[a][1];
        xv += b[kNv][a] * P[a][0];
        yw += b[kNw][a] * P[a][1];
        EXPECT_GE(b[kN][a], -1e-15);  // box spline basis functions are non-negative
      }
      EXPECT_NEAR(s[0], 1.0, 1e-14);
      for (int d = 1; d < 6; ++d) EXPECT_NEAR(s[d], 0.0, 1e-13);
      EXPECT_NEAR(x, v, 1e-14);
      EXPECT_NEAR(y, w, 1e-14);
      EXPECT_NEAR(xv, 1.0, 1e-13);
      EXPECT_NEAR(yw, 1.0, 1e-13);
    }
  }
}

TEST(shell_SubdivisionBasis, GeneralPathReproducesBoxSplineOnRegularElement) {
  const Mesh m = make_rectangle(1, 1, 8, 8);
  const Topology topo(m);
  const int tri = 2 * (3 * 8 + 3);  // interior cell (3,3)
  ASSERT_TRUE(topo.is_regular(tri));
  const ElementBasis fast = element_basis(topo, tri);
  const ElementBasis slow = element_basis_by_subdivision(topo, tri);
  ASSERT_TRUE(fast.regular);
  ASSERT_EQ(slow.patch.size(), 12u);
  for (int q = 0; q < kNumQuad; ++q) {
    for (int d = 0; d < 6; ++d) {
      for (int a = 0; a < 12; ++a) {
        // find fast's node a in slow's patch
        int b = 0;
        while (slow.patch[b] != fast.patch[a]) ++b;
        EXPECT_NEAR(fast.table[(q * 6 + d) * 12 + a], slow.table[(q * 6 + d) * 12 + b], 1e-12)
            << "q=" << q << " d=" << d << " a=" << a;
      }
    }
  }
}

// Limit surface position and unit normal of triangle t at (v, w).
void limit_point(const Mesh& m, const Topology& topo, int t, double v, double w, double x[3],
                 double n[3]) {
  const ElementBasis eb = element_basis_at(topo, t, v, w);
  const int P = static_cast<int>(eb.patch.size());
  double a1[3] = {}, a2[3] = {};
  for (int k = 0; k < 3; ++k) x[k] = 0;
  for (int a = 0; a < P; ++a) {
    for (int k = 0; k < 3; ++k) {
      const double X = m.nodes[eb.patch[a]][k];
      x[k] += eb.table[kN * P + a] * X;
      a1[k] += eb.table[kNv * P + a] * X;
      a2[k] += eb.table[kNw * P + a] * X;
    }
  }
  n[0] = a1[1] * a2[2] - a1[2] * a2[1];
  n[1] = a1[2] * a2[0] - a1[0] * a2[2];
  n[2] = a1[0] * a2[1] - a1[1] * a2[0];
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int k = 0; k < 3; ++k) n[k] /= l;
}

class shell_ExtraordinaryDisc : public ::testing::TestWithParam<int> {};

TEST_P(shell_ExtraordinaryDisc, PartitionOfUnityAndC1AcrossEdges) {
  Mesh m = testing::polygon_disc(GetParam(), 4);
  testing::Lcg rng;
  for (Vec3& p : m.nodes) p[2] = 0.1 * rng.next();  // curved, non-symmetric surface
  const Topology topo(m);
  for (int t = 0; t < m.num_triangles(); ++t) {
    const ElementBasis eb = element_basis(topo, t);
    const int P = static_cast<int>(eb.patch.size());
    for (int q = 0; q < kNumQuad; ++q) {
      double s[6] = {};
      for (int d = 0; d < 6; ++d) {
        for (int a = 0; a < P; ++a) s[d] += eb.table[(q * 6 + d) * P + a];
      }
      EXPECT_NEAR(s[0], 1.0, 1e-12) << "triangle " << t;
      for (int d = 1; d < 6; ++d) EXPECT_NEAR(s[d], 0.0, 1e-10) << "triangle " << t;
    }
  }
  // C1: position and normal agree from both triangles at a point of each interior edge of the
  // triangles around the extraordinary centre node 0.
  for (int t : topo.node_triangles(0)) {
    const Tri& tr = m.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tr[k], b = tr[(k + 1) % 3];
      const int c = tr[(k + 2) % 3];
      const int d = topo.opposite(a, b, c);
      if (d < 0) continue;
      int t2 = -1;
      for (int s : topo.node_triangles(a)) {
        const Tri& q = m.triangles[s];
        if ((q[0] == d || q[1] == d || q[2] == d) && (q[0] == b || q[1] == b || q[2] == b)) t2 = s;
      }
      ASSERT_GE(t2, 0);
      const double s = 0.3;  // point a + s (b - a)
      auto bary = [&](int tri, double out[2]) {
        const Tri& q = m.triangles[tri];
        double wts[3] = {};
        for (int i = 0; i < 3; ++i) wts[i] = q[i] == a ? 1 - s : q[i] == b ? s : 0.0;
        out[0] = wts[1];
        out[1] = wts[2];
      };
      double p1[2], p2[2], x1[3], x2[3], n1[3], n2[3];
      bary(t, p1);
      bary(t2, p2);
      limit_point(m, topo, t, p1[0], p1[1], x1, n1);
      limit_point(m, topo, t2, p2[0], p2[1], x2, n2);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(x1[i], x2[i], 1e-12);
        EXPECT_NEAR(n1[i], n2[i], 1e-10);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Valence, shell_ExtraordinaryDisc, ::testing::Values(5, 7, 6));

TEST(shell_SubdivisionBasis, BoundaryCurveOfFlatPlateIsTheEdge) {
  // Crease rules: the limit boundary of a flat rectangle is the rectangle's edge itself.
  const Mesh m = make_rectangle(2, 1, 4, 2);
  const Topology topo(m);
  // A point 1e-4 (parametric) inside edge y = 0 of the first triangle (triangle (0,1,6) with
  // x = 0.5 v + 0.5 w... ), evaluated through ~14 levels of subdivision: the limit surface
  // reaches the edge y = 0 and stays flat. Tolerance: first-order distance 1e-4 * h.
  double x[3], n[3];
  limit_point(m, topo, 0, 0.5, 1e-4, x, n);
  EXPECT_GE(x[1], 0.0);
  EXPECT_LT(x[1], 2e-4);
  EXPECT_NEAR(x[0], 0.25, 2e-4);
  EXPECT_NEAR(x[2], 0.0, 1e-14);
  EXPECT_NEAR(std::abs(n[2]), 1.0, 1e-12);
}

}  // namespace
}  // namespace dfb::shell
