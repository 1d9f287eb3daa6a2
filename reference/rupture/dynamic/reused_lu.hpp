#pragma once
// A sequence of slowly changing sparse systems A_k x = b_k (the grid stretches a little and the
// interface moves a fraction of a cell per step): BiCGSTAB preconditioned by the LU factors of an
// earlier matrix, refactored when it fails or needs more than kStaleIterations iterations. The
// sparsity pattern is fixed, so its fill-reducing ordering is computed once.
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

namespace wp::rupture::dynamic {

class ReusedLU {
public:
  using Matrix = Eigen::SparseMatrix<double>;
  // x holds the initial guess and returns the solution with |b - A x| <= rtol |b|.
  void solve(const Matrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double rtol);

private:
  static constexpr int kStaleIterations = 3;
  void factorize(const Matrix& A);
  bool refine(const Matrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double tol, int sweeps) const;
  Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>> lu_;  // the fill-reducing ordering is computed once
  bool analyzed_ = false, reusable_ = false;  // reusable_: factors worth trying on the next matrix
};

}  // namespace wp::rupture::dynamic
