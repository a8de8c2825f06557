#include "shell_solver/physics/sparse_system.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace dfb::shell {

struct SparseSystem::Impl {
  const ShellModel* model;
  std::vector<int> free_of_dof;  // -1 for fixed dofs
  int nfree = 0;
  Eigen::SparseMatrix<double> A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  LinearSolver kind = LinearSolver::kDirectLdlt;
  bool use_lu = false;
  bool analysed = false;
};

SparseSystem::SparseSystem(const ShellModel& model, LinearSolver kind, double cg_tolerance)
    : impl_(std::make_unique<Impl>()) {
  impl_->model = &model;
  impl_->kind = kind;
  impl_->cg.setTolerance(cg_tolerance);
  impl_->free_of_dof.assign(model.num_dofs(), -1);
  for (int i = 0; i < model.num_dofs(); ++i) {
    if (!model.is_fixed(i)) impl_->free_of_dof[i] = impl_->nfree++;
  }
}

SparseSystem::~SparseSystem() = default;

int SparseSystem::num_free() const {
  return impl_->nfree;
}

void SparseSystem::assemble(const BlockSparse& K, double k_coeff, double mass_coeff) {
  const ShellModel& m = *impl_->model;
  const auto& fd = impl_->free_of_dof;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(K.values.size() + m.num_dofs());
  for (int i = 0; i < m.num_nodes(); ++i) {
    for (int b = K.row_ptr[i]; b < K.row_ptr[i + 1]; ++b) {
      const int j = K.col[b];
      const double* blk = K.values.data() + 9 * static_cast<std::size_t>(b);
      for (int r = 0; r < 3; ++r) {
        const int fr = fd[3 * i + r];
        if (fr < 0) continue;
        for (int c = 0; c < 3; ++c) {
          const int fc = fd[3 * j + c];
          if (fc >= 0) trip.emplace_back(fr, fc, k_coeff * blk[3 * r + c]);
        }
      }
    }
  }
  for (int d = 0; d < m.num_dofs(); ++d) {
    if (fd[d] >= 0 && mass_coeff != 0) {
      trip.emplace_back(fd[d], fd[d], mass_coeff * m.lumped_mass()[d / 3]);
    }
  }
  impl_->A.resize(impl_->nfree, impl_->nfree);
  impl_->A.setFromTriplets(trip.begin(), trip.end());
}

void SparseSystem::factorize() {
  Impl& s = *impl_;
  if (s.kind == LinearSolver::kConjugateGradient) {
    s.cg.compute(s.A);
    if (s.cg.info() != Eigen::Success) {
      throw std::runtime_error("shell sparse system: CG preconditioner setup failed");
    }
    return;
  }
  if (!s.use_lu) {
    if (!s.analysed) {
      s.ldlt.analyzePattern(s.A);
      s.analysed = true;
    }
    s.ldlt.factorize(s.A);
    if (s.ldlt.info() == Eigen::Success) return;
    s.use_lu = true;  // indefinite with a zero pivot: try LU once
  }
  s.lu.analyzePattern(s.A);
  s.lu.factorize(s.A);
  if (s.lu.info() != Eigen::Success) {
    throw std::runtime_error("shell sparse system: factorisation of the " +
                             std::to_string(s.nfree) +
                             "-dof tangent failed (singular: are rigid-body modes constrained?)");
  }
}

void SparseSystem::solve(const double* rhs, double* x) const {
  const Impl& s = *impl_;
  Eigen::VectorXd b(s.nfree);
  const int nd = static_cast<int>(s.free_of_dof.size());
  for (int d = 0; d < nd; ++d) {
    if (s.free_of_dof[d] >= 0) b[s.free_of_dof[d]] = rhs[d];
  }
  Eigen::VectorXd y;
  if (s.kind == LinearSolver::kConjugateGradient) {
    const double bn = b.norm();
    if (!(bn > 0)) {
      std::fill(x, x + nd, 0.0);
      return;
    }
    y = s.cg.solve(b / bn) * bn;  // scaled: Eigen's CG squares norms, tiny rhs would underflow
    if (s.cg.info() != Eigen::Success) {
      throw std::runtime_error("shell sparse system: CG did not converge in " +
                               std::to_string(s.cg.iterations()) + " iterations (error " +
                               std::to_string(s.cg.error()) + "); use the direct solver");
    }
  } else {
    y = s.use_lu ? Eigen::VectorXd(s.lu.solve(b)) : Eigen::VectorXd(s.ldlt.solve(b));
  }
  for (int d = 0; d < nd; ++d) x[d] = s.free_of_dof[d] >= 0 ? y[s.free_of_dof[d]] : 0.0;
}

}  // namespace dfb::shell
