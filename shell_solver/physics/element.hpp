#pragma once
// Kirchhoff-Love (Koiter) subdivision-shell element kernels, total Lagrangian. Pure functions of
// plain arrays: an element is its patch of P control points (positions x, 3P values node-major),
// its shape-function table ([q][d][a], see subdivision_basis.hpp) and its precomputed reference
// data at the quadrature points. The kernels take the patch displacements u (3P, node-major)
// and work with a_i = abar_i + u_,i so that small strains carry no cancellation error.
// Nothing here knows of global assembly.
//
// Energy: U = sum_q w_q jbar_q [ 1/2 alpha.(h C).alpha + 1/2 beta.(h^3/12 C).beta ], with
// alpha_ij = (a_ij - abar_ij)/2, beta_ij = b_ij - bbar_ij and C the curvilinear elasticity
// tensor C^ijkl = E/(1-nu^2) (nu abar^ij abar^kl + (1-nu)/2 (abar^ik abar^jl + abar^il abar^jk)).

#include "shell_solver/physics/material.hpp"

namespace dfb::shell {

/// Reference data at one quadrature point. Voigt order (11, 22, 12) with engineering shear
/// (2 alpha_12); symmetric 3x3 matrices stored as (00, 01, 02, 11, 12, 22).
struct QpReference {
  double dm[6];     ///< h C in Voigt form [N/m]
  double db[6];     ///< h^3/12 C in Voigt form [N m]
  double abar[3];   ///< reference metric (11, 22, 12)
  double bbar[3];   ///< reference curvature (11, 22, 12)
  double g0[5][3];  ///< reference a_1, a_2, a_11, a_22, a_12
  double jbar;      ///< reference area element |abar_1 x abar_2|
  double wj;        ///< quadrature weight * jbar
};

enum EnergyPart : int { kMembrane = 1, kBending = 2, kBothParts = 3 };

struct ElementEnergy {
  double membrane = 0;  ///< stretching energy [J]
  double bending = 0;   ///< bending energy [J]
};

/// Fills ref[kNumQuad] from the reference patch coordinates X (3P); returns the element's
/// reference area. Throws std::invalid_argument if the reference surface is degenerate.
double element_reference(int P, const double* table, const double* X, const ShellMaterial& mat,
                         QpReference* ref);

/// Energy and internal force f = dU/dx (3P, overwritten; may be null).
ElementEnergy element_force(int P, const double* table, const QpReference* ref, const double* u,
                            double* f, int parts = kBothParts);

/// Consistent tangent K = d2U/dx2 (3P x 3P, row-major, overwritten), hand-derived second
/// derivatives of the Koiter energy (element_tangent.cpp).
void element_tangent(int P, const double* table, const QpReference* ref, const double* u, double* K,
                     int parts = kBothParts);

/// Reference twin of the tangent: the exact derivative of element_force by forward-mode dual
/// numbers (3P/4 passes), symmetrised. Slow; the oracle for element_tangent.
void element_tangent_reference(int P, const double* table, const QpReference* ref, const double* u,
                               double* K, int parts = kBothParts);

/// Reference twin of the energy: plain tensor-index loops, own reference geometry from the
/// reference positions X and the current positions x (3P each).
ElementEnergy element_energy_reference(int P, const double* table, const double* X, const double* x,
                                       const ShellMaterial& mat);

/// Inversion / collapse indicators of one element in configuration x.
struct ElementQuality {
  double min_area_ratio;     ///< smallest j/jbar over the quadrature points (NaN if non-finite)
  double min_normal_cosine;  ///< smallest a3(q).a3(q') between its quadrature points; < 0: folded
};
ElementQuality element_quality(int P, const double* table, const QpReference* ref, const double* u);

}  // namespace dfb::shell
