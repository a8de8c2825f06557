#pragma once
// Sparse linear system A = K + c_m M over the free dofs, factorised by Eigen's SimplicialLDLT
// (falls back to SparseLU if LDLT meets a zero pivot). Eigen stays behind this pimpl.

#include <memory>

#include "shell_solver/physics/model.hpp"

namespace dfb::shell {

class SparseSystem {
 public:
  explicit SparseSystem(const ShellModel& model);
  ~SparseSystem();
  SparseSystem(const SparseSystem&) = delete;
  SparseSystem& operator=(const SparseSystem&) = delete;

  /// A = k_coeff * K + mass_coeff * diag(M), rows/columns of fixed dofs removed.
  void assemble(const BlockSparse& K, double k_coeff, double mass_coeff);
  /// Throws std::runtime_error naming the failure (singular: unsupported rigid mode?).
  void factorize();
  /// x = A^-1 rhs over all dofs (rhs of fixed dofs ignored, x of fixed dofs = 0).
  void solve(const double* rhs, double* x) const;
  int num_free() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dfb::shell
