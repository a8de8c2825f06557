// Unit tests of mesh generators, OBJ import, node sets and topology.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "shell_solver/physics/material.hpp"
#include "shell_solver/physics/mesh.hpp"
#include "shell_solver/physics/topology.hpp"

namespace dfb::shell {
namespace {

TEST(shell_Mesh, RectangleHasRegularInterior) {
  const Mesh m = make_rectangle(2, 1, 4, 2);
  EXPECT_EQ(m.num_nodes(), 15);
  EXPECT_EQ(m.num_triangles(), 16);
  const Topology topo(m);
  EXPECT_EQ(topo.valence(6), 6);  // interior node (1,1)
  EXPECT_TRUE(topo.is_boundary_node(0));
  EXPECT_TRUE(topo.is_corner_node(0));
  EXPECT_TRUE(topo.is_corner_node(4));
  EXPECT_FALSE(topo.is_corner_node(2));
}

TEST(shell_Mesh, HalfDiscBarrier) {
  const double R = 4.0, s = 0.5;
  const Mesh m = make_half_disc(R, s);
  const int K = 8;
  EXPECT_EQ(m.num_triangles(), 3 * K * K);
  const Topology topo(m);
  int corners = 0;
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vec3& p = m.nodes[i];
    EXPECT_NEAR(p[0], 0.0, 1e-15);
    EXPECT_LE(std::hypot(p[1], p[2] - R), R + 1e-12);
    EXPECT_LE(p[2], R + 1e-12);
    if (!topo.is_boundary_node(i)) {
      EXPECT_EQ(topo.valence(i), 6) << "node " << i;
    }
    corners += topo.is_corner_node(i);
  }
  EXPECT_EQ(corners, 2);  // where the arc meets the top edge
  const auto arc = nodes_on_arc(m, {0, 0, R}, {1, 0, 0}, R, 1e-9);
  EXPECT_EQ(static_cast<int>(arc.size()), 3 * K + 1);
  const auto top = nodes_on_plane(m, {0, 0, R}, {0, 0, 1}, 1e-9);
  EXPECT_EQ(static_cast<int>(top.size()), 2 * K + 1);
}

TEST(shell_Mesh, ObjImportAndErrors) {
  std::istringstream in("# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1 2/2 3/3 4/4\n");
  const Mesh m = read_obj(in);
  EXPECT_EQ(m.num_nodes(), 4);
  ASSERT_EQ(m.num_triangles(), 2);
  EXPECT_EQ(m.triangles[1], (Tri{0, 2, 3}));
  std::istringstream bad("v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  try {
    read_obj(bad);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

TEST(shell_Mesh, NodeSets) {
  const Mesh m = make_rectangle(1, 1, 2, 2);
  EXPECT_EQ(nodes_in_box(m, {-0.1, -0.1, -1}, {0.6, 0.1, 1}), (std::vector<int>{0, 1}));
  EXPECT_EQ(nodes_by_index(m, {3, 1, 3}), (std::vector<int>{1, 3}));
  EXPECT_THROW(nodes_by_index(m, {9}), std::invalid_argument);
  EXPECT_EQ(triangles_with_all_nodes_in(m, {0, 1, 3, 4}).size(), 2u);
}

TEST(shell_Material, ValidationNamesParameterAndRange) {
  try {
    ShellMaterial::make(2e11, 0.6, 0.01, 7800);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("poisson_ratio"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[0, 0.5)"), std::string::npos);
  }
  EXPECT_THROW(ShellMaterial::make(-1, 0.3, 0.01, 7800), std::invalid_argument);
}

TEST(shell_Material, EquivalentNetOfThePaper) {
  // s = 0.3 m, r_c = 1.1 mm, E_c = 200 GPa, h_s = 0.01 m: pi*200e9*1.21e-6/0.3/0.01 = 0.253 GPa,
  // the paper rounds to 0.26 GPa.
  const double Es = equivalent_net_modulus(1.1e-3, 0.3, 200e9, 0.01);
  EXPECT_NEAR(Es, 2.534e8, 1e5);
}

}  // namespace
}  // namespace dfb::shell

namespace dfb::shell {
namespace {

TEST(shell_Mesh, GmshImportV2AndV4) {
  std::istringstream v2(
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
      "9 5 5 5\n$EndNodes\n$Elements\n4\n1 15 2 0 1 9\n2 1 2 0 1 1 2\n3 2 2 0 1 1 2 3\n"
      "4 2 2 0 1 1 3 4\n$EndElements\n");
  const Mesh a = read_gmsh(v2);
  EXPECT_EQ(a.num_nodes(), 4);  // node 9 (a point) dropped
  EXPECT_EQ(a.num_triangles(), 2);
  std::istringstream v4(
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n"
      "1 0 0\n1 1 0\n0 1 0\n$EndNodes\n$Elements\n1 2 1 2\n2 1 2 2\n1 1 2 3\n2 1 3 4\n"
      "$EndElements\n");
  const Mesh b = read_gmsh(v4);
  EXPECT_EQ(b.num_nodes(), 4);
  ASSERT_EQ(b.num_triangles(), 2);
  EXPECT_EQ(b.triangles[1], (Tri{0, 2, 3}));
  std::istringstream bin("$MeshFormat\n4.1 1 8\n$EndMeshFormat\n");
  EXPECT_THROW(read_gmsh(bin), std::runtime_error);
}

}  // namespace
}  // namespace dfb::shell
