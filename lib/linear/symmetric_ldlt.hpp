// Sparse A = L D L^T for complex symmetric (not Hermitian) matrices, such as
// K - omega^2 M + i omega C: Eigen's SimplicialLDLT conjugates (it is for
// Hermitian matrices) and its SparseLU pivots, five times slower here. An
// up-looking factorisation without pivoting (T. Davis' LDL), in the fill-
// reducing AMD order: one symbolic analysis for a fixed pattern, then a
// numeric factorisation per matrix. With no pivoting a small pivot can spoil
// it: callers check the residual of what they solve.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <vector>

namespace gr {

class ComplexSymmetricLDLT {
 public:
  using Complex = std::complex<double>;
  using Matrix = Eigen::SparseMatrix<Complex>;
  // The pattern of a (symmetric, both triangles stored, compressed) for
  // every later factorize, which must be given the same pattern.
  void analyze(const Matrix& a);
  // False when a pivot is exactly zero.
  bool factorize(const Matrix& a);
  Eigen::VectorXcd solve(const Eigen::VectorXcd& b) const;

 private:
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p_, pinv_;
  Matrix upper_;  // P a P^T, upper triangle: the matrix factorised
  std::vector<int> slot_;  // per stored entry of a: its place in upper_, -1 below the diagonal
  std::vector<int> parent_, lp_, li_, lnz_;
  std::vector<Complex> lx_, d_;
};

}  // namespace gr
