// Unit tests: unit conversion, time-step choice, parameter validation messages, and the
// per-cell algebra (equilibrium moments, forcing, relaxation conserve what they must).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "lbm_solver/physics/model.hpp"
#include "lbm_solver/physics/rheology.hpp"
#include "lbm_solver/physics/units.hpp"

using namespace dfb::lbm;
using ::testing::HasSubstr;

TEST(lbm_Units, ConvertsBackAndForth) {
  const Units u(0.1, 1e-3, 1500.0);
  EXPECT_DOUBLE_EQ(u.velocity_to_lattice(10.0), 0.1);
  EXPECT_DOUBLE_EQ(u.velocity_to_si(0.1), 10.0);
  EXPECT_DOUBLE_EQ(u.kinematic_viscosity_to_lattice(0.01), 1e-3);
  EXPECT_DOUBLE_EQ(u.acceleration_to_lattice(10.0), 1e-4);
  EXPECT_NEAR(u.stress_to_si(u.stress_to_lattice(500.0)), 500.0, 1e-9);
  EXPECT_DOUBLE_EQ(u.mass_to_si(1.0), 1.5);  // 1500 kg/m^3 * 1e-3 m^3
  EXPECT_DOUBLE_EQ(u.force_to_si(1.0), 1500.0 * 1e-4 / 1e-6);
}

TEST(lbm_Units, RejectsNonPositiveWithName) {
  try {
    Units(0.1, -1.0, 1000.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'dt'"));
    EXPECT_THAT(e.what(), HasSubstr("-1"));
  }
}

TEST(lbm_TimeStep, MachBoundBindsByDefault) {
  TimeStepInputs in;
  in.dx = 0.1;
  in.top_speed = 10.0;
  const TimeStepChoice c = choose_time_step(in);
  EXPECT_EQ(c.limit, "lattice Mach");
  EXPECT_NEAR(c.dt * 10.0 / 0.1, 0.1 * std::sqrt(1.0 / 3.0), 1e-12);  // u_lat = Ma c_s
}

TEST(lbm_TimeStep, ReportsGravityAndTauLimits) {
  TimeStepInputs in;
  in.dx = 0.1;
  in.top_speed = 0.01;  // slow: Mach bound is loose
  EXPECT_EQ(choose_time_step(in).limit, "gravity");
  in.nu_max = 100.0;
  EXPECT_EQ(choose_time_step(in).limit, "tau_max");
}

TEST(lbm_Model, NewtonianTauOutOfRangeIsRefusedWithAdvice) {
  ModelSpec s;
  s.units = Units(0.1, 1e-4, 1000.0);
  s.fluid.viscosity = 1e-3;  // water: tau = 0.5 + 3e-8, too close to 1/2
  try {
    make_lattice_model(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("fluid.viscosity"));
    EXPECT_THAT(e.what(), HasSubstr("tau"));
  }
}

TEST(lbm_Model, GravityTooLargeIsNamed) {
  ModelSpec s;
  s.units = Units(0.01, 0.01, 1000.0);
  s.fluid.viscosity = 1000.0 * 0.1 * 0.01 * 0.01 / 0.01;
  s.gravity = {0, 0, -9.81};
  EXPECT_THROW(
      {
        try {
          make_lattice_model(s);
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr("gravity"));
          throw;
        }
      },
      std::invalid_argument);
}

TEST(lbm_Lattice, EquilibriumHasTheRightMoments) {
  const double u[3] = {0.05, -0.02, 0.01};
  double feq[kQ], rho, j[3];
  equilibrium(1.3, u, feq);
  moments(feq, rho, j);
  EXPECT_NEAR(rho, 1.3, 1e-14);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], 1.3 * u[a], 1e-14);
  // Second moment: rho (c_s^2 delta + u u).
  double pxy = 0, pxx = 0;
  for (int q = 0; q < kQ; ++q) {
    pxy += feq[q] * kC[q][0] * kC[q][1];
    pxx += feq[q] * kC[q][0] * kC[q][0];
  }
  EXPECT_NEAR(pxy, 1.3 * u[0] * u[1], 1e-14);
  EXPECT_NEAR(pxx, 1.3 * (kCs2 + u[0] * u[0]), 1e-14);
}

TEST(lbm_Lattice, GuoSourceAddsForceMomentumOnly) {
  const double u[3] = {0.03, 0.0, -0.01}, F[3] = {1e-4, -2e-4, 3e-4};
  double s[kQ], rho, j[3];
  guo_source(u, F, s);
  moments(s, rho, j);
  EXPECT_NEAR(rho, 0.0, 1e-18);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], F[a], 1e-18);
}

TEST(lbm_Lattice, BgkAndTrtConserveMassAndGainForceMomentum) {
  double f[kQ], g[kQ], feq[kQ], s[kQ];
  for (int q = 0; q < kQ; ++q) f[q] = g[q] = kW[q] * (1.0 + 0.01 * q);
  double rho, j[3];
  moments(f, rho, j);
  const double F[3] = {1e-4, 0, -1e-4};
  const double u[3] = {(j[0] + 0.5 * F[0]) / rho, (j[1] + 0.5 * F[1]) / rho,
                       (j[2] + 0.5 * F[2]) / rho};
  equilibrium(rho, u, feq);
  guo_source(u, F, s);
  relax_bgk(f, feq, s, 1.0 / 0.7);
  relax_trt(g, feq, s, 1.0 / 0.7, trt_omega_minus(1.0 / 0.7, 3.0 / 16.0));
  for (double* h : {f, g}) {
    double r2, j2[3];
    moments(h, r2, j2);
    EXPECT_NEAR(r2, rho, 1e-14);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(j2[a], j[a] + F[a], 1e-14);
  }
}

TEST(lbm_Rheology, BinghamTauSolvesTheBiViscousLawExactly) {
  Rheology r;
  r.kind = RheologyKind::kBingham;
  r.nu = 0.05;
  r.sigma_y = 1e-4;
  r.nu_max = 5.0;
  // Build the flux of a simple shear with rate gamma at the tau the law implies.
  for (double gamma : {1e-7, 1e-5, 1e-3, 1e-2}) {
    const double nu = std::min(r.nu + r.sigma_y / gamma, r.nu_max);
    const double tau = 0.5 + nu / kCs2;
    std::array<double, 6> p{};
    p[3] = -2.0 * kCs2 * tau * 0.5 * gamma;  // S_xy = gamma / 2, rho = 1
    EXPECT_NEAR(rheology_tau(r, p, 1.0), tau, 1e-9 * tau) << "gamma " << gamma;
  }
}

TEST(lbm_Rheology, HerschelBulkleyWithUnitIndexMatchesBingham) {
  Rheology b;
  b.kind = RheologyKind::kBingham;
  b.nu = 0.05;
  b.sigma_y = 1e-4;
  b.nu_max = 5.0;
  Rheology h = b;
  h.kind = RheologyKind::kHerschelBulkley;
  h.k = 0.05;
  h.n = 1.0;
  for (double pxy : {-1e-6, -1e-4, -3e-3}) {
    std::array<double, 6> p{};
    p[3] = pxy;
    EXPECT_NEAR(rheology_tau(h, p, 1.0), rheology_tau(b, p, 1.0), 1e-8);
  }
}
