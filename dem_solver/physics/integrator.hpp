#pragma once
// Time integrators, split into predict (before the force evaluation) and correct (after).
// Gear: 5th-order (6-value) predictor-corrector for 2nd-order ODEs, corrector coefficients of
// Allen & Tildesley (1987), Table E.1 / Gear (1966): 3/16, 251/360, 1, 11/18, 1/6, 1/60.
// Velocity Verlet is the reference twin: predict = drift + half kick, correct = half kick.
// Forces are evaluated with the predicted positions and velocities in both cases.
#include "dem_solver/physics/state.hpp"

namespace dfb::dem {

enum class Integrator { kGear5, kVelocityVerlet };

/// Gear corrector coefficients c0..c5 (A&T Table E.1, q = 5, second-order equation).
inline constexpr double kGearC[6] = {3.0 / 16.0,  251.0 / 360.0, 1.0,
                                     11.0 / 18.0, 1.0 / 6.0,     1.0 / 60.0};

/// Advances x, v (and phi, w) to t + dt with the predictor; for Gear also the higher
/// derivatives. OpenMP-parallel per grain (no reductions: thread-count independent).
void predict(Integrator kind, GrainState& s, double dt);

/// Corrector for one grain (the kernel of correct(); World fuses it into its force loop).
void correct_one(Integrator kind, GrainState& s, std::size_t k, const Vec3& acc,
                 const Vec3& ang_acc, double dt);

/// Applies the corrector with the new accelerations acc/ang_acc (per grain, from the forces at
/// the predicted state).
void correct(Integrator kind, GrainState& s, const std::vector<Vec3>& acc,
             const std::vector<Vec3>& ang_acc, double dt);

}  // namespace dfb::dem
