#pragma once
// Closed-form Hertz impact results (undamped) and the time-step recommendation.
// kappa: F_n = kappa xi^{3/2}; m_eff reduced mass; v impact speed (normal).
//   xi_max = (5 m_eff v^2 / (4 kappa))^{2/5},  F_max = kappa xi_max^{3/2},
//   t_c = 2 I xi_max / v, I = int_0^1 (1 - u^{5/2})^{-1/2} du = sqrt(pi) G(7/5)/G(9/10),
// i.e. t_c = 3.2181 (m_eff/kappa)^{2/5} v^{-1/5} ~ (m^2/(R E*^2 v))^{1/5} (Johnson 1985, 11.2).
#include <string>

namespace dfb::dem {

class World;

double hertz_max_overlap(double kappa, double m_eff, double v);
double hertz_max_force(double kappa, double m_eff, double v);
double hertz_contact_time(double kappa, double m_eff, double v);

struct TimeStepLimit {
  double dt = 0.0;
  std::string limit;  ///< which criterion binds, with the numbers that set it
};

/// dt = safety * min over criteria: Hertz contact time (grain-grain for the two lightest
/// grains, grain-wall and grain-node for the lightest grain, at `impact_speed`); the viscous
/// tangential relaxation m_t/gamma (m_t = 2/7 m_eff, factor 10 looser, i.e. dt <= 10 safety
/// m_t/gamma) and the node spring period 2 pi sqrt(m/k). Throws if the world has no grains or
/// impact_speed/safety are not positive. Grain-node criteria are skipped if with_nodes is false
/// (dry scenes without a barrier), grain-wall ones if the world has no walls.
TimeStepLimit recommend_time_step(const World& world, double impact_speed, double safety = 0.02,
                                  bool with_nodes = true);

}  // namespace dfb::dem
