#pragma once
// Quartic three-direction box spline: the 12 basis functions of a regular Loop patch (Stam 1998,
// Cirak et al. 2000) and the ordering of its control points.
//
// Parameter domain: the triangle (A,B,C) = control points 4,7,8 (1-based), with (v,w) the
// barycentric weights of B and C (u = 1-v-w for A), x(v,w) = sum_a N_a(v,w) P_a. On the
// regular lattice with A=(0,0), B=(1,0), C=(0,1) the points are
//   1:(0,-1) 2:(-1,0) 3:(1,-1) 4:(0,0) 5:(-1,1) 6:(2,-1)
//   7:(1,0)  8:(0,1)  9:(-1,2) 10:(2,0) 11:(1,1) 12:(0,2).

#include <array>

namespace dfb::shell {

/// Derivative slots of a basis table row.
enum Deriv : int { kN = 0, kNv = 1, kNw = 2, kNvv = 3, kNvw = 4, kNww = 5 };

/// out[d][a]: derivative d (see Deriv) of basis function a (0-based) at (v,w).
void box_spline_basis(double v, double w, double out[6][12]);

/// Fills the 12 patch nodes (0-based order above) of the regular triangle (a,b,c) given a
/// function opp(p,q,r) returning the third node of the triangle on edge (p,q) not containing r
/// (or -1). Returns false if a node is missing.
template <class Opp>
bool regular_patch_nodes(int a, int b, int c, Opp&& opp, std::array<int, 12>& out) {
  const int p4 = a, p7 = b, p8 = c;
  const int p3 = opp(p4, p7, p8), p11 = opp(p7, p8, p4), p5 = opp(p8, p4, p7);
  if (p3 < 0 || p11 < 0 || p5 < 0) return false;
  const int p1 = opp(p4, p3, p7), p2 = opp(p4, p5, p8), p6 = opp(p7, p3, p4);
  const int p10 = opp(p7, p11, p8), p12 = opp(p8, p11, p7), p9 = opp(p8, p5, p4);
  out = {p1, p2, p3, p4, p5, p6, p7, p8, p9, p10, p11, p12};
  for (int q : out) {
    if (q < 0) return false;
  }
  return true;
}

}  // namespace dfb::shell
