#include "linear/symmetric_ldlt.hpp"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <stdexcept>

namespace gr {

void ComplexSymmetricLDLT::analyze(const Matrix& a) {
  const int n = static_cast<int>(a.rows());
  Eigen::AMDOrdering<int> amd;
  amd(a, pinv_);
  p_ = pinv_.inverse();
  // P a P^T by hand: Eigen's selfadjointView would conjugate what crosses the
  // diagonal (it means Hermitian). slot_ maps the entries of a's upper
  // triangle to those of upper_, so that factorize copies values only; while
  // building, each entry of upper_ holds the position + 1 of its source in a.
  const int* perm = p_.indices().data();
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  std::vector<Eigen::Triplet<Complex>> t;
  for (int c = 0; c < n; ++c)
    for (int k = outer[c]; k < outer[c + 1]; ++k)
      if (inner[k] <= c) {
        const int r = perm[inner[k]], q = perm[c];
        t.emplace_back(std::min(r, q), std::max(r, q), Complex(static_cast<double>(k + 1), 0.0));
      }
  upper_.resize(n, n);
  upper_.setFromTriplets(t.begin(), t.end());
  upper_.makeCompressed();
  slot_.assign(static_cast<size_t>(outer[n]), -1);
  for (int k = 0; k < upper_.nonZeros(); ++k) slot_[static_cast<size_t>(upper_.valuePtr()[k].real()) - 1] = k;
  // The elimination tree and the column counts of L (LDL's ldl_symbolic).
  parent_.assign(static_cast<size_t>(n), -1);
  lnz_.assign(static_cast<size_t>(n), 0);
  std::vector<int> flag(static_cast<size_t>(n));
  const int* ap = upper_.outerIndexPtr();
  const int* ai = upper_.innerIndexPtr();
  for (int k = 0; k < n; ++k) {
    flag[k] = k;
    for (int p = ap[k]; p < ap[k + 1]; ++p)
      for (int i = ai[p]; i < k && flag[i] != k; i = parent_[i]) {
        if (parent_[i] == -1) parent_[i] = k;
        ++lnz_[i];
        flag[i] = k;
      }
  }
  lp_.assign(static_cast<size_t>(n) + 1, 0);
  for (int k = 0; k < n; ++k) lp_[k + 1] = lp_[k] + lnz_[k];
  li_.resize(static_cast<size_t>(lp_[n]));
  lx_.resize(static_cast<size_t>(lp_[n]));
  d_.resize(static_cast<size_t>(n));
}

bool ComplexSymmetricLDLT::factorize(const Matrix& a) {
  const int n = static_cast<int>(upper_.rows());
  // The same pattern as analysed: only the values change.
  if (!a.isCompressed() || a.nonZeros() != static_cast<Eigen::Index>(slot_.size()))
    throw std::logic_error("ComplexSymmetricLDLT: not the pattern analysed");
  for (size_t k = 0; k < slot_.size(); ++k)
    if (slot_[k] >= 0) upper_.valuePtr()[slot_[k]] = a.valuePtr()[k];
  const int* ap = upper_.outerIndexPtr();
  const int* ai = upper_.innerIndexPtr();
  const Complex* ax = upper_.valuePtr();
  std::vector<Complex> y(static_cast<size_t>(n), Complex(0.0));
  std::vector<int> flag(static_cast<size_t>(n)), pattern(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    // Row k of L from the sparse triangular solve along the elimination tree (ldl_numeric).
    int top = n;
    flag[k] = k;
    lnz_[k] = 0;
    for (int p = ap[k]; p < ap[k + 1]; ++p) {
      int i = ai[p];
      if (i > k) continue;
      y[i] += ax[p];
      int len = 0;
      for (; flag[i] != k; i = parent_[i]) {
        pattern[len++] = i;
        flag[i] = k;
      }
      while (len > 0) pattern[--top] = pattern[--len];
    }
    d_[k] = y[k];
    y[k] = 0.0;
    for (; top < n; ++top) {
      const int i = pattern[top];
      const Complex yi = y[i];
      y[i] = 0.0;
      const int end = lp_[i] + lnz_[i];
      for (int p = lp_[i]; p < end; ++p) y[li_[p]] -= lx_[p] * yi;
      const Complex lki = yi / d_[i];
      d_[k] -= lki * yi;
      li_[end] = k;
      lx_[end] = lki;
      ++lnz_[i];
    }
    if (d_[k] == 0.0) return false;
  }
  return true;
}

Eigen::VectorXcd ComplexSymmetricLDLT::solve(const Eigen::VectorXcd& b) const {
  Eigen::VectorXcd x = p_ * b;
  const int n = static_cast<int>(x.size());
  for (int j = 0; j < n; ++j)
    for (int p = lp_[j]; p < lp_[j + 1]; ++p) x[li_[p]] -= lx_[p] * x[j];
  for (int j = 0; j < n; ++j) x[j] /= d_[j];
  for (int j = n - 1; j >= 0; --j)
    for (int p = lp_[j]; p < lp_[j + 1]; ++p) x[j] -= lx_[p] * x[li_[p]];
  return pinv_ * x;
}

}  // namespace gr
