// Unit tests of global assembly: mass, rigid motions, determinism across thread counts.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "shell_solver/physics/model.hpp"
#include "test_meshes.hpp"

namespace dfb::shell {
namespace {

const ShellMaterial kMat = ShellMaterial::make(2.0e9, 0.3, 0.01, 7800);

TEST(shell_Model, LumpedMassSumsToPlateMass) {
  const ShellModel model(make_rectangle(2, 1, 8, 4), kMat);
  double m = 0;
  for (double x : model.lumped_mass()) m += x;
  // rho h A = 7800*0.01*2 = 156 kg; the limit surface of the flat mesh is the rectangle, its
  // area integrated by the 3-point rule on piecewise-polynomial boundary patches: 1e-3.
  EXPECT_NEAR(m, 156.0, 156.0 * 1e-3);
}

TEST(shell_Model, RigidMotionGivesZeroGlobalForce) {
  Mesh mesh = testing::polygon_disc(7, 4);
  for (Vec3& p : mesh.nodes) p[2] = 0.1 * p[0] * p[0];
  const ShellModel model(std::move(mesh), kMat);
  std::vector<double> u(model.num_dofs()), f(model.num_dofs());
  const double c = std::cos(0.4), s = std::sin(0.4);
  for (int i = 0; i < model.num_nodes(); ++i) {
    const Vec3& X = model.mesh().nodes[i];
    u[3 * i] = c * X[0] + s * X[2] - X[0] + 1;
    u[3 * i + 1] = 0.5;
    u[3 * i + 2] = -s * X[0] + c * X[2] - X[2];
  }
  const ElementEnergy e = model.internal_force(u.data(), f.data());
  EXPECT_NEAR(e.membrane + e.bending, 0.0, 1e-10);
  for (double v : f) EXPECT_NEAR(v, 0.0, 1e-3);
}

TEST(shell_Model, AssemblyBitIdenticalForAnyThreadCount) {
  Mesh mesh = make_half_disc(4.0, 0.4);
  ShellModel model(std::move(mesh), kMat);
  model.set_min_parallel_elements(1);  // force the parallel path on this small mesh
  testing::Lcg rng;
  std::vector<double> u(model.num_dofs());
  for (double& x : u) x = 0.01 * rng.next();
  std::vector<double> f1(model.num_dofs()), f2(model.num_dofs());
  BlockSparse k1, k2;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const ElementEnergy e1 = model.internal_force(u.data(), f1.data());
  model.tangent(u.data(), k1);
  omp_set_num_threads(2);
  const ElementEnergy e2 = model.internal_force(u.data(), f2.data());
  model.tangent(u.data(), k2);
  omp_set_num_threads(saved);
  EXPECT_EQ(f1, f2);
  EXPECT_EQ(e1.membrane, e2.membrane);
  EXPECT_EQ(e1.bending, e2.bending);
  EXPECT_EQ(k1.values, k2.values);
}

TEST(shell_Model, InvertedElementIsNamed) {
  const ShellModel model(make_rectangle(1, 1, 4, 4), kMat);
  ShellState s = ShellState::zeros(model.num_nodes());
  EXPECT_FALSE(model.check_state(s).has_value());
  s.u[3 * 12] = -0.6;  // node 12 = (2,2) pushed past its neighbours: elements collapse/invert
  const auto msg = model.check_state(s);
  ASSERT_TRUE(msg.has_value());
  EXPECT_NE(msg->find("element"), std::string::npos) << *msg;
  EXPECT_NE(msg->find("inverted"), std::string::npos) << *msg;
  s.u[3 * 12] = NAN;
  const auto msg2 = model.check_state(s);
  ASSERT_TRUE(msg2.has_value());
  EXPECT_NE(msg2->find("node 12"), std::string::npos) << *msg2;
}

}  // namespace
}  // namespace dfb::shell
