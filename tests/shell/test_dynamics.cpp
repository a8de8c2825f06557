// Verification of time integration: explicit energy conservation, stable step, restart
// bit-identity, explicit vs implicit agreement, damping.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plate_fixture.hpp"
#include "shell_solver/physics/explicit_solver.hpp"
#include "shell_solver/physics/implicit_solver.hpp"
#include "shell_solver/physics/observables.hpp"

namespace dfb::shell {
namespace {

using testing::PlateSetup;
using testing::Support;

// Pinned 8x8 plate with a (1,1)-mode initial velocity plus a little (2,1) content.
ShellState initial_velocity_state(const ShellModel& model, double amp) {
  ShellState s = ShellState::zeros(model.num_nodes());
  for (int i = 0; i < model.num_nodes(); ++i) {
    if (model.is_fixed(3 * i + 2)) continue;
    const Vec3& X = model.mesh().nodes[i];
    const double pi = std::numbers::pi;
    s.v[3 * i + 2] = amp * (std::sin(pi * X[0]) * std::sin(pi * X[1]) +
                            0.3 * std::sin(2 * pi * X[0]) * std::sin(pi * X[1]));
  }
  return s;
}

TEST(shell_Explicit, ConservesEnergyWithoutDamping) {
  const PlateSetup p;
  auto model = testing::square_plate(p, 8, Support::kPinned);
  ShellState s = initial_velocity_state(*model, 0.05);  // w ~ 0.01 = h: mildly nonlinear
  const TimeStepLimit lim = stable_time_step(*model, s.u.data());
  ExplicitSolver ex(*model, {lim.dt, 0.0}, lim);
  ex.initialize(s);
  const double e0 = energy_summary(*model, s).total();
  double max_dev = 0, max_elastic = 0;
  for (int k = 0; k < 1500; ++k) {  // ~1.5 periods of the first mode
    ASSERT_FALSE(ex.step(s, 100).has_value());
    const EnergySummary e = energy_summary(*model, s);
    max_dev = std::max(max_dev, std::abs(e.total() - e0));
    max_elastic = std::max(max_elastic, e.membrane + e.bending);
  }
  std::printf("dt = %.3e s (%s), max |E - E0| / E0 = %.2e\n", lim.dt, lim.limit.c_str(),
              max_dev / e0);
  // Velocity Verlet: no secular drift, bounded O((omega dt)^2) oscillation of the discrete
  // energy; the energy mostly sits in the slow first mode (omega dt ~ 1e-2) -> 1e-3.
  EXPECT_GT(max_elastic, 0.5 * e0);  // the energy really was exchanged
  EXPECT_LT(max_dev / e0, 1e-3);
}

TEST(shell_Explicit, StableStepIsNamedAndEnforced) {
  const PlateSetup p;
  auto model = testing::square_plate(p, 8, Support::kPinned);
  ShellState s = initial_velocity_state(*model, 0.05);
  const TimeStepLimit lim = stable_time_step(*model, s.u.data(), 1.0);
  EXPECT_NE(lim.limit.find("membrane"), std::string::npos) << lim.limit;
  try {
    ExplicitSolver bad(*model, {1.5 * lim.dt, 0.0}, lim);
    FAIL() << "a step above the limit must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the stable step"), std::string::npos);
  }
  // Forced past the limit (1.3 x 2/omega_max) the scheme diverges and the check names it.
  TimeStepLimit loose{1e9, "none"};
  ExplicitSolver ex(*model, {1.3 * lim.dt, 0.0}, loose);
  ex.initialize(s);
  std::optional<std::string> msg;
  for (int k = 0; k < 3000 && !msg; ++k) msg = ex.step(s, 10);
  ASSERT_TRUE(msg.has_value()) << "expected divergence above the stable step";
  EXPECT_TRUE(msg->find("element") != std::string::npos || msg->find("node") != std::string::npos)
      << *msg;
  // at the reported step (safety 0.8) it stays bounded
  ShellState s2 = initial_velocity_state(*model, 0.05);
  const TimeStepLimit safe = stable_time_step(*model, s2.u.data());
  ExplicitSolver ok(*model, {safe.dt, 0.0}, safe);
  ok.initialize(s2);
  for (int k = 0; k < 3000; ++k) ASSERT_FALSE(ok.step(s2, 100).has_value()) << "step " << k;
}

TEST(shell_Explicit, StableStepNamesBendingForAThickPlate) {
  // omega_b / omega_m ~ (h / sqrt(12)) (pi / spacing): h = 0.3 on spacing 1/8 -> ~2, bending binds.
  PlateSetup p;
  p.h = 0.3;
  auto model = testing::square_plate(p, 8, Support::kPinned);
  std::vector<double> u(model->num_dofs(), 0.0);
  const TimeStepLimit lim = stable_time_step(*model, u.data());
  EXPECT_EQ(lim.limit.rfind("bending", 0), 0u) << lim.limit;
}

TEST(shell_Explicit, RestartIsBitIdentical) {
  const PlateSetup p;
  auto model = testing::square_plate(p, 8, Support::kPinned);
  model->add_pressure(0.05);
  ShellState s = initial_velocity_state(*model, 0.02);
  const TimeStepLimit lim = stable_time_step(*model, s.u.data());
  ExplicitSolver ex(*model, {lim.dt, 0.01}, lim);
  ex.initialize(s);
  for (int k = 0; k < 50; ++k) ex.step(s);
  const ShellState saved = s;  // checkpoint = plain copy of the arrays
  for (int k = 0; k < 50; ++k) ex.step(s);
  ExplicitSolver ex2(*model, {lim.dt, 0.01}, lim);
  ShellState r = saved;  // restore, no re-initialisation
  for (int k = 0; k < 50; ++k) ex2.step(r);
  EXPECT_TRUE(r == s);
}

TEST(shell_Implicit, RestartIsBitIdentical) {
  const PlateSetup p;
  auto model = testing::square_plate(p, 6, Support::kPinned);
  model->add_pressure(0.05);
  ShellState s = initial_velocity_state(*model, 0.02);
  ImplicitParams ip;
  ip.dt = 0.01;
  ip.stiffness_damping = 1e-4;
  ImplicitSolver im(*model, ip);
  im.initialize(s);
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(im.step(s).converged);
  const ShellState saved = s;
  for (int k = 0; k < 5; ++k) im.step(s);
  ImplicitSolver im2(*model, ip);
  ShellState r = saved;
  for (int k = 0; k < 5; ++k) im2.step(r);
  EXPECT_TRUE(r == s);
}

TEST(shell_Dynamics, ExplicitAndImplicitAgree) {
  // Pinned plate, uniform pressure suddenly applied: the centre oscillates about the static
  // deflection with the first period T1 = 2 pi / omega_11 ~ 1.05 s. Implicit dt = T1/200
  // (period error (omega dt)^2/12 ~ 1e-4) against explicit at its stable step; over 0.6 s the
  // histories agree to 2 % of the peak (the residual difference is the higher modes that the
  // implicit step resolves less well).
  const PlateSetup p;
  auto model = testing::square_plate(p, 8, Support::kPinned);
  model->add_pressure(0.01);
  const int c = testing::centre_node(8);
  const double t_end = 0.6, dt_i = 0.005;
  ShellState se = ShellState::zeros(model->num_nodes());
  const TimeStepLimit lim = stable_time_step(*model, se.u.data());
  const int sub = static_cast<int>(std::ceil(dt_i / lim.dt));
  ExplicitSolver ex(*model, {dt_i / sub, 0.0}, lim);
  ex.initialize(se);
  ShellState si = ShellState::zeros(model->num_nodes());
  ImplicitParams ip;
  ip.dt = dt_i;
  ImplicitSolver im(*model, ip);
  im.initialize(si);
  double max_diff = 0, peak = 0;
  for (int k = 0; k < static_cast<int>(std::lround(t_end / dt_i)); ++k) {
    for (int j = 0; j < sub; ++j) ASSERT_FALSE(ex.step(se, 0).has_value());
    const NewtonReport rep = im.step(si);
    ASSERT_TRUE(rep.converged) << rep.message;
    const double we = limit_displacement_at_node(*model, se.u.data(), c)[2];
    const double wi = limit_displacement_at_node(*model, si.u.data(), c)[2];
    max_diff = std::max(max_diff, std::abs(we - wi));
    peak = std::max(peak, std::abs(we));
  }
  std::printf("explicit vs implicit: peak %.4e, max diff %.2e (%.2f %%)\n", peak, max_diff,
              100 * max_diff / peak);
  EXPECT_LT(max_diff, 0.02 * peak);
}

TEST(shell_Implicit, ConjugateGradientMatchesDirectSolver) {
  // Same implicit steps with the iterative solver: agree to the Newton tolerance.
  const PlateSetup p;
  auto model = testing::square_plate(p, 8, Support::kPinned);
  model->add_pressure(0.01);
  ImplicitParams ip;
  ip.dt = 0.005;
  ShellState a = ShellState::zeros(model->num_nodes()), b = a;
  ImplicitSolver direct(*model, ip);
  ip.linear_solver = LinearSolver::kConjugateGradient;
  ImplicitSolver cg(*model, ip);
  direct.initialize(a);
  cg.initialize(b);
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(direct.step(a).converged);
    const NewtonReport rc = cg.step(b);
    ASSERT_TRUE(rc.converged) << rc.message;
  }
  const int c = testing::centre_node(8);
  EXPECT_NEAR(a.u[3 * c + 2], b.u[3 * c + 2], 1e-6 * std::abs(a.u[3 * c + 2]));
}

TEST(shell_Dynamics, MassDampingDissipates) {
  const PlateSetup p;
  auto model = testing::square_plate(p, 6, Support::kPinned);
  ShellState s = initial_velocity_state(*model, 0.02);
  const TimeStepLimit lim = stable_time_step(*model, s.u.data());
  ExplicitSolver ex(*model, {lim.dt, 2.0}, lim);
  ex.initialize(s);
  const double e0 = energy_summary(*model, s).total();
  for (int k = 0; k < 1000; ++k) ex.step(s, 0);
  const double e1 = energy_summary(*model, s).total();
  // alpha = 2/s over t = 1000 dt: energy decays ~ exp(-alpha t)
  const double t = 1000 * lim.dt;
  EXPECT_LT(e1, e0 * std::exp(-2.0 * t) * 1.2);
  EXPECT_GT(e1, e0 * std::exp(-2.0 * t) * 0.8);
}

}  // namespace
}  // namespace dfb::shell
