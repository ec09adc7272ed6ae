#include "linear/response.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/error.hpp"
#include "linear/symmetric_ldlt.hpp"

namespace gr {

std::vector<ResponsePoint> linear_response(const Linearised& L, double force, const std::vector<double>& omegas) {
  using Complex = std::complex<double>;
  using Matrix = Eigen::SparseMatrix<Complex>;
  const Eigen::Index n = L.size();
  Matrix mass(n, n);
  {
    std::vector<Eigen::Triplet<Complex>> t;
    for (Eigen::Index a = 0; a < n; ++a) t.emplace_back(a, a, L.mass[a]);
    mass.setFromTriplets(t.begin(), t.end());
  }
  const Matrix K = L.stiffness.cast<Complex>(), C = L.damping.cast<Complex>();
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
  f[L.drive] = force;
  // The sum's pattern is that of K, C and M whatever omega is, so one
  // ordering and symbolic analysis serves every frequency. LDL^T first (the
  // matrix is complex symmetric); sparse LU with pivoting when its residual
  // says that an unpivoted step went wrong.
  ComplexSymmetricLDLT ldlt;
  Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>> lu;
  bool lu_analysed = false;
  std::vector<ResponsePoint> out;
  for (size_t k = 0; k < omegas.size(); ++k) {
    const double w = omegas[k];
    const Matrix A = K + Complex(0.0, w) * C - Complex(w * w, 0.0) * mass;
    if (k == 0) ldlt.analyze(A);
    Eigen::VectorXcd q;
    if (ldlt.factorize(A)) q = ldlt.solve(f);
    double norm = 0.0;  // the largest column sum of |A|
    for (Eigen::Index c = 0; c < A.outerSize(); ++c) {
      double sum = 0.0;
      for (Matrix::InnerIterator it(A, c); it; ++it) sum += std::abs(it.value());
      norm = std::max(norm, sum);
    }
    auto accurate = [&] { return q.size() == n && (A * q - f).norm() <= 1e-10 * (f.norm() + norm * q.norm()); };
    if (!accurate()) {
      if (!lu_analysed) lu.analyzePattern(A);
      lu_analysed = true;
      lu.factorize(A);
      if (lu.info() != Eigen::Success) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "the linear system at omega = %.6g does not factorise (%s)", w,
                      lu.lastErrorMessage().c_str());
        throw simulation_error(buf);
      }
      q = lu.solve(f);
    }
    const Complex iw(0.0, w);
    ResponsePoint p;
    p.omega = w;
    p.top = L.top.k.cast<Complex>().dot(q) + iw * L.top.c.cast<Complex>().dot(q);
    p.bottom = L.bottom.k.cast<Complex>().dot(q) + iw * L.bottom.c.cast<Complex>().dot(q);
    p.piston = q[L.drive];
    out.push_back(p);
  }
  return out;
}

}  // namespace gr
