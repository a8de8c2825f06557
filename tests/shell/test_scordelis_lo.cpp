// Verification: Scordelis-Lo roof (MacNeal & Harder 1985 benchmark). Cylindrical roof R = 25,
// L = 50, opening 2 x 40 degrees, t = 0.25, E = 4.32e8, nu = 0, self weight 90 per unit area,
// ends on rigid diaphragms (u_y = u_z = 0), longitudinal edges free. Reference vertical
// displacement at the midpoint of the free edge: 0.3024 (the value used by Belytschko et al.
// 1985 and Cirak et al. 2000; MacNeal-Harder quote 0.3086 for the deep-shell solution).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "shell_solver/physics/implicit_solver.hpp"
#include "shell_solver/physics/observables.hpp"

namespace dfb::shell {
namespace {

double scordelis_lo(int n) {
  const double R = 25, L = 50, phi = 40.0 * std::numbers::pi / 180.0;
  Mesh mesh = make_rectangle(L, 1.0, n, n);
  wrap_on_cylinder(mesh, R, 0.0, 1.0, -phi, phi);
  ShellModel model(std::move(mesh), ShellMaterial::make(4.32e8, 0.0, 0.25, 1.0));
  for (int i = 0; i < model.num_nodes(); ++i) {
    const double x = model.mesh().nodes[i][0];
    if (std::abs(x) < 1e-9 || std::abs(x - L) < 1e-9) {
      model.fix_dof(i, 1);
      model.fix_dof(i, 2);
    }
  }
  model.fix_dof(0, 0);  // axial rigid translation (the load has no axial component)
  // self weight 90 per unit area = density * thickness * g with rho = 1, t = 0.25
  model.set_gravity({0, 0, -90.0 / 0.25});
  ShellState s = ShellState::zeros(model.num_nodes());
  StaticParams sp;
  sp.linear = true;  // the benchmark is geometrically linear (w ~ t: the nonlinear answer is 0.25)
  const StaticReport rep = solve_static(model, s, sp);
  EXPECT_TRUE(rep.converged) << rep.message;
  const int mid = n * (n + 1) + n / 2;  // node (i = n/2, j = n): x = L/2 on the free edge phi
  return -limit_displacement_at_node(model, s.u.data(), mid)[2];
}

TEST(shell_ScordelisLo, MidsideDisplacementConverges) {
  const double ref = 0.3024;
  const double w8 = scordelis_lo(8), w16 = scordelis_lo(16);
  std::printf("Scordelis-Lo: n=8 %.5f, n=16 %.5f (ref %.4f)\n", w8, w16, ref);
  // Measured: 0.2774 (8x8), 0.2942 (16x16), 0.2969 (32x32). The crease rules flatten the
  // reference surface in a strip of width ~h along the free edges, so the result converges
  // from below and slowly; 16x16 (512 triangles) must be within 3.5 % and closer than 8x8.
  EXPECT_LT(std::abs(w16 - ref), std::abs(w8 - ref));
  EXPECT_NEAR(w16, ref, 0.035 * ref);
}

}  // namespace
}  // namespace dfb::shell
