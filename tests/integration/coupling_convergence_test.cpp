// Verification of the lockstep itself: two spring-coupled masses in two processes, against the
// exact solution, converge at the order the coupling scheme predicts as the exchange interval
// shrinks. Each solver's own integration error (Verlet at 1e-4 s, omega = 7.75 rad/s: relative
// error ~ (omega dt)^2 / 24 ~ 3e-8) is far below the coupling errors measured here (> 1e-5), so
// the observed order is the coupling's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/integration/harness.hpp"

namespace {
using namespace dfb::testing;

struct Exact {
  double m1, m2, k, rest, x1, v1, x2, v2;
  // Positions of both masses at time t.
  std::pair<double, double> at(double t) const {
    const double M = m1 + m2, mu = m1 * m2 / M, w = std::sqrt(k / mu);
    const double X0 = (m1 * x1 + m2 * x2) / M, V = (m1 * v1 + m2 * v2) / M;
    const double r0 = x2 - x1 - rest, dr0 = v2 - v1;
    const double r = r0 * std::cos(w * t) + dr0 / w * std::sin(w * t);
    const double X = X0 + V * t;
    return {X - m2 / M * (r + rest), X + m1 / M * (r + rest)};
  }
};

// Runs the scene with one edit and returns the error of both final positions.
double coupling_error(const std::string& scene, const std::string& from, const std::string& to,
                      const std::string& tag, const Exact& exact, const std::string& a,
                      const std::string& b) {
  std::string dir = fresh_dir(tag);
  std::string file = scene_variant(scene, dir + "/scene.yaml", {{from, to}});
  EXPECT_EQ(orchestrate(file, dir + "/out"), 0) << read_file(dir + "/out.log");
  auto r = report(dir + "/out");
  const double t_end = r["plan"]["windows"].get<double>() * r["plan"]["window_dt"].get<double>();
  auto [x1, x2] = exact.at(t_end);
  double e1 = r["final_figures"][a + ".position"].get<double>() - x1;
  double e2 = r["final_figures"][b + ".position"].get<double>() - x2;
  return std::hypot(e1, e2);
}

double order(double coarse, double fine, double ratio) {
  return std::log(coarse / fine) / std::log(ratio);
}

// DEM/shell: the node moves linearly over the interval in the DEM and the shell applies the
// mean force: both errors are O(h^2) per unit time, so second order in the interval h.
TEST(CouplingConvergence, DemShellExchangeIsSecondOrder) {
  const Exact exact{1.0, 2.0, 40.0, 1.0, 0.0, 0.0, 1.2, 0.5};
  std::vector<double> err;
  for (int s : {25, 50, 100}) {
    err.push_back(coupling_error("two_masses_dem_shell.yaml", "dem_steps_per_exchange: 20",
                                 "dem_steps_per_exchange: " + std::to_string(s),
                                 "ds" + std::to_string(s), exact, "dem", "shell"));
  }
  for (std::size_t i = 0; i < err.size(); ++i)
    std::printf("exchange interval %.4f s: error %.3e\n", 25e-4 * (1 << i), err[i]);
  for (std::size_t i = 0; i + 1 < err.size(); ++i) {
    double p = order(err[i + 1], err[i], 2.0);  // err[i] at h, err[i+1] at 2h
    // Asymptotic order 2; +-0.3 allows the pre-asymptotic drift at the coarsest h (omega h =
    // 0.12). A first-order scheme (p ~ 1) fails this.
    EXPECT_NEAR(p, 2.0, 0.3) << "h ratio 2, errors " << err[i] << " -> " << err[i + 1];
  }
  // Absolute size at the finest interval (omega h = 0.019): a second-order scheme's error is
  // at most about (omega h)^2 x amplitude (0.2 m) = 7.5e-5 m (measured: 7e-6 m); a first-order
  // one would be about omega h x amplitude = 4e-3 m. So 1e-4 m separates the two.
  EXPECT_LT(err[0], 1e-4);
}

// LBM/DEM, sequential: the LBM sees the grain at the window start moved linearly, the DEM
// applies the window's mean load: second order. Concurrent: the load acts one window late, an
// O(h) lag: first order, and larger errors at the same h.
TEST(CouplingConvergence, LbmDemSequentialSecondOrderConcurrentFirstOrder) {
  const Exact exact{1.0, 2.0, 40.0, 1.0, 0.0, 0.0, 1.2, 0.5};
  std::vector<double> seq, con;
  for (int k : {5, 10, 20}) {
    std::string steps = "window_lbm_steps: " + std::to_string(k);
    seq.push_back(coupling_error("two_masses_lbm_dem.yaml", "window_lbm_steps: 4", steps,
                                 "ls" + std::to_string(k), exact, "dem", "lbm"));
    std::string dir = fresh_dir("lc" + std::to_string(k));
    std::string base = dir + "/base.yaml";
    scene_variant(
        "two_masses_lbm_dem.yaml", base,
        {{"schedule: sequential", "schedule: concurrent"}, {"window_lbm_steps: 4", steps}});
    auto out = dir + "/out";
    ASSERT_EQ(orchestrate(base, out), 0) << read_file(out + ".log");
    auto r = report(out);
    auto [x1, x2] =
        exact.at(r["plan"]["windows"].get<double>() * r["plan"]["window_dt"].get<double>());
    con.push_back(std::hypot(r["final_figures"]["dem.position"].get<double>() - x1,
                             r["final_figures"]["lbm.position"].get<double>() - x2));
  }
  for (std::size_t i = 0; i < seq.size(); ++i)
    std::printf("window %d ms: sequential error %.3e, concurrent error %.3e\n", 5 << i, seq[i],
                con[i]);
  for (std::size_t i = 0; i + 1 < seq.size(); ++i) {
    EXPECT_NEAR(order(seq[i + 1], seq[i], 2.0), 2.0, 0.3);
    EXPECT_NEAR(order(con[i + 1], con[i], 2.0), 1.0, 0.3);
    EXPECT_GT(con[i], seq[i]);
  }
}

}  // namespace
