// The AA-pattern plain-box kernel (sweep_box_aa.hpp): two steps in place on one array must give
// the same bits as two steps of the two-array kernel (same collision code on the same inputs,
// only the memory layout between the two steps differs), and agree with the reference twin to
// 1e-13 (as lbm_KernelsAgree.PlainBoxMatchesReferenceBgkAndTrt: the same formulas in another
// order, a few ulps per step on O(1) distributions). Grid sizes cover every path of the kernel:
// rows shorter than a vector (all staged), whole vectors plus a staged remainder, a single
// column (nx = 1), and a grid above kParallelMin that two threads share.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "lbm_solver/physics/reference.hpp"
#include "lbm_solver/physics/sweep_box.hpp"
#include "lbm_solver/physics/sweep_box_aa.hpp"
#include "scenes.hpp"

using namespace dfb::lbm;
using namespace dfb::lbm::test;

namespace {

struct Size {
  int nx, ny, nz;
};

}  // namespace

TEST(lbm_KernelsAgree, AaPairEqualsTwoArrayBoxAndMatchesReference) {
  const Size sizes[] = {{7, 5, 4}, {29, 6, 5}, {1, 5, 4}, {2, 3, 3}, {40, 24, 20}};
  for (Collision c : {Collision::kBgk, Collision::kTrt}) {
    ModelSpec spec = lattice_spec(0.7, {1e-5, -2e-5, 3e-5});
    spec.collision = c;
    const LatticeModel m = make_lattice_model(spec);
    for (const Size& z : sizes) {
      SCOPED_TRACE(testing::Message() << "grid " << z.nx << "x" << z.ny << "x" << z.nz
                                      << (c == Collision::kTrt ? " TRT" : " BGK"));
      State a = full_state(make_grid(z.nx, z.ny, z.nz, true, true, true), m);
      perturb(a);
      State b = a, r = a;
      std::vector<double> other(a.f.size(), 0.0);
      for (int k = 0; k < 6; ++k) {
        sweep_box_aa_pair(a.grid, m, a.f.data());
        for (int h = 0; h < 2; ++h) {
          sweep_box(b.grid, m, b.f.data(), other.data());
          b.f.swap(other);
          reference_step(r, m);
        }
      }
      EXPECT_TRUE(same_bits(a.f, b.f));  // padding included: it stays zero in both
      EXPECT_LT(max_diff(a.f, r.f), 1e-13);
    }
  }
}

// Through the Solver: the AA pairs for any thread count, and cutting the run into advance()
// calls of odd lengths (pairs plus single two-array steps) gives the same bits as one call.
TEST(lbm_Determinism, AaBoxBitIdenticalForThreadsAndStepSplits) {
  const ModelSpec spec = lattice_spec(0.65, {2e-5, 0, -1e-5});
  const LatticeModel m = make_lattice_model(spec);
  State init = full_state(make_grid(40, 24, 20, true, true, true), m);
  ASSERT_GE(init.grid.cells(), kParallelMin);
  perturb(init);
  State out[3];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    Solver s(init, spec);
    ASSERT_EQ(s.kernel(), Kernel::kPlainBox);
    s.advance(9);
    out[t] = s.state();
  }
  {
    Solver s(init, spec);  // two threads
    for (int k : {1, 3, 2, 1, 1, 1}) s.advance(k);
    out[2] = s.state();
  }
  omp_set_num_threads(2);
  EXPECT_EQ(out[0].step, 9);
  EXPECT_TRUE(same_state(out[0], out[1]));
  EXPECT_TRUE(same_state(out[0], out[2]));
}
