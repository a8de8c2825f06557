// Integration of the pieces on the paper's barrier: half disc pinned along the arc, free top
// edge, top rim 10x stiffer, equivalent-net material; static equilibrium, coupling interface.
#include <gtest/gtest.h>

#include <cmath>

#include "shell_solver/physics/explicit_solver.hpp"
#include "shell_solver/physics/implicit_solver.hpp"
#include "shell_solver/physics/observables.hpp"

namespace dfb::shell {
namespace {

struct Barrier {
  std::unique_ptr<ShellModel> model;
  std::vector<int> arc, rim_elements;
};

Barrier make_barrier(double spacing) {
  const double R = 4.0, h = 0.01;
  const double Es = equivalent_net_modulus(1.1e-3, 0.3, 200e9, h);
  Barrier b;
  b.model = std::make_unique<ShellModel>(make_half_disc(R, spacing),
                                         ShellMaterial::make(Es, 0.3, h, 7850));
  const Mesh& m = b.model->mesh();
  b.arc = nodes_on_arc(m, {0, 0, R}, {1, 0, 0}, R, 1e-9);
  b.model->pin_nodes(b.arc);
  // top rim: elements with all nodes within one spacing of the top edge
  b.rim_elements = triangles_with_all_nodes_in(
      m, nodes_in_box(m, {-1, -R - 1, R - 1.01 * spacing}, {1, R + 1, R + 1}));
  b.model->set_stiffness_factor(b.rim_elements, 10.0);
  return b;
}

TEST(shell_Barrier, StaticPressureReactionsBalanceTheLoad) {
  Barrier b = make_barrier(0.5);
  EXPECT_FALSE(b.rim_elements.empty());
  ShellModel& m = *b.model;
  m.add_pressure(1000.0);  // 1 kPa along +x: bulges ~0.3 m, membrane-dominated, nonlinear
  ShellState s = ShellState::zeros(m.num_nodes());
  StaticParams sp;
  sp.load_steps = 10;
  sp.max_iterations = 40;
  const StaticReport rep = solve_static(m, s, sp);
  ASSERT_TRUE(rep.converged) << rep.message;
  const std::vector<double> r = support_reactions(m, s);
  std::vector<double> fe(m.num_dofs());
  m.external_force(1.0, fe.data());
  double load[3] = {}, react[3] = {};
  for (int i = 0; i < m.num_nodes(); ++i) {
    for (int k = 0; k < 3; ++k) {
      load[k] += fe[3 * i + k];
      react[k] += r[3 * i + k];
    }
  }
  // total load = p * (area of the half disc) = 1000 * pi * 16 / 2 (limit surface of the
  // control polygon: 1 % smaller at this spacing)
  EXPECT_NEAR(load[0], 1000 * M_PI * 8, 0.02 * 1000 * M_PI * 8);
  // equilibrium: the supports push back with the applied load, to the Newton tolerance
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(react[k], -load[k], 1e-6 * std::abs(load[0]));
  const EnergySummary e = energy_summary(m, s);
  EXPECT_GT(e.max_displacement, 0.0);
  EXPECT_GT(e.membrane, e.bending);  // a net: membrane action dominates
  const auto dens = m.energy_density(s.u.data());
  EXPECT_EQ(static_cast<int>(dens.size()), m.num_elements());
}

TEST(shell_Barrier, CouplingForcesAndContactNodes) {
  Barrier b = make_barrier(0.5);
  ShellModel& m = *b.model;
  ShellState s = ShellState::zeros(m.num_nodes());
  const ContactNodes cn = contact_nodes(m, s);
  ASSERT_EQ(static_cast<int>(cn.ids.size()), m.num_nodes());
  for (const Vec3& n : cn.normal) EXPECT_NEAR(std::abs(n[0]), 1.0, 1e-12);  // flat in x = 0
  // DEM forces on a few nodes, held over the exchange interval
  std::vector<int> ids = {5, 17, 40};
  std::vector<Vec3> f = {{100, 0, 0}, {50, 0, -10}, {20, 0, 0}};
  m.set_coupling_forces(ids, f);
  const CouplingForceSummary cf = coupling_force_summary(m, s);
  EXPECT_DOUBLE_EQ(cf.total[0], 170.0);
  EXPECT_DOUBLE_EQ(cf.total[2], -10.0);
  EXPECT_NEAR(std::abs(cf.normal), 170.0, 1e-9);  // normals are +-x on the flat barrier
  const TimeStepLimit lim = stable_time_step(m, s.u.data());
  ExplicitSolver ex(m, {lim.dt, 0.0}, lim);
  ex.initialize(s);
  for (int k = 0; k < 20; ++k) ASSERT_FALSE(ex.step(s).has_value());
  const ContactNodes sub = contact_nodes(m, s, {17, 5});
  EXPECT_EQ(sub.ids, (std::vector<int>{17, 5}));
  EXPECT_GT(sub.velocity[1][0], 0.0);  // node 5 pushed along +x
  EXPECT_THROW(m.set_coupling_forces({1, 2}, {{0, 0, 0}}), std::invalid_argument);
}

TEST(shell_Barrier, StiffBarrierStepIsReportedForSteel) {
  // E = 200 GPa: the membrane-bound explicit step scales with 1/sqrt(E) (to the 1 % of the
  // power iteration) and the run at that step stays stable.
  ShellModel m(make_half_disc(4.0, 0.5), ShellMaterial::make(200e9, 0.3, 0.01, 7850));
  m.pin_nodes(nodes_on_arc(m.mesh(), {0, 0, 4.0}, {1, 0, 0}, 4.0, 1e-9));
  ShellState s = ShellState::zeros(m.num_nodes());
  const TimeStepLimit lim = stable_time_step(m, s.u.data());
  Barrier net = make_barrier(0.5);
  net.model->set_stiffness_factor(net.rim_elements, 1.0);
  const TimeStepLimit lim_net = stable_time_step(*net.model, s.u.data());
  const double E_net = equivalent_net_modulus(1.1e-3, 0.3, 200e9, 0.01);
  EXPECT_NEAR(lim.dt / lim_net.dt, std::sqrt(E_net / 200e9), 0.01 * std::sqrt(E_net / 200e9));
  EXPECT_NE(lim.limit.find("membrane"), std::string::npos) << lim.limit;
  m.add_pressure(1e4);
  ExplicitSolver ex(m, {lim.dt, 0.0}, lim);
  ex.initialize(s);
  for (int k = 0; k < 500; ++k) ASSERT_FALSE(ex.step(s, 50).has_value()) << k;
}

}  // namespace
}  // namespace dfb::shell
