#pragma once
// The one place where SI quantities become lattice quantities and back. Lattice units:
// dx = dt = 1 and the reference density rho_SI maps to 1.

#include <string>

namespace dfb::lbm {

class Units {
 public:
  // dx [m], dt [s], rho [kg/m^3]; all must be positive (std::invalid_argument otherwise).
  Units(double dx, double dt, double rho);

  double dx() const { return dx_; }
  double dt() const { return dt_; }
  double rho() const { return rho_; }

  double velocity_to_lattice(double u) const { return u * dt_ / dx_; }
  double velocity_to_si(double u) const { return u * dx_ / dt_; }
  double acceleration_to_lattice(double a) const { return a * dt_ * dt_ / dx_; }
  double kinematic_viscosity_to_lattice(double nu) const { return nu * dt_ / (dx_ * dx_); }
  // Stress or pressure [Pa] to lattice (density 1 <-> rho).
  double stress_to_lattice(double s) const { return s * dt_ * dt_ / (rho_ * dx_ * dx_); }
  double stress_to_si(double s) const { return s * rho_ * dx_ * dx_ / (dt_ * dt_); }
  double mass_to_si(double m) const { return m * rho_ * dx_ * dx_ * dx_; }
  double force_to_si(double f) const { return f * rho_ * dx_ * dx_ * dx_ * dx_ / (dt_ * dt_); }
  double torque_to_si(double t) const { return force_to_si(t) * dx_; }
  double length_to_lattice(double l) const { return l / dx_; }
  // Herschel-Bulkley consistency K [Pa s^n] -> lattice, for flow index n.
  double consistency_to_lattice(double k, double n) const;

 private:
  double dx_, dt_, rho_;
};

struct TimeStepInputs {
  double dx = 0;                // lattice spacing [m]
  double top_speed = 0;         // largest expected fluid or grain speed [m/s]
  double mach_max = 0.1;        // bound on u_lattice / c_s
  double gravity = 9.81;        // |g| [m/s^2]
  double g_lattice_max = 1e-3;  // bound on |g| dt^2 / dx
  double nu_max = 0;            // largest kinematic viscosity that must stay below tau_max [m^2/s]
  double tau_max = 10.0;        // upper relaxation-time bound
};

struct TimeStepChoice {
  double dt = 0;
  std::string limit;  // which bound set dt: "lattice Mach", "gravity", "tau_max"
};

// Largest dt that respects every bound; std::invalid_argument on bad inputs.
TimeStepChoice choose_time_step(const TimeStepInputs& in);

}  // namespace dfb::lbm
