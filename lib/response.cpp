#include "response.hpp"

#include <Eigen/SparseLU>
#include <cmath>
#include <cstdio>

#include "error.hpp"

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
  // ordering and symbolic analysis serves every frequency.
  Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>> lu;
  std::vector<ResponsePoint> out;
  for (size_t k = 0; k < omegas.size(); ++k) {
    const double w = omegas[k];
    const Matrix A = K + Complex(0.0, w) * C - Complex(w * w, 0.0) * mass;
    if (k == 0) lu.analyzePattern(A);
    lu.factorize(A);
    if (lu.info() != Eigen::Success) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "the linear system at omega = %.6g does not factorise (%s)", w,
                    lu.lastErrorMessage().c_str());
      throw simulation_error(buf);
    }
    const Eigen::VectorXcd q = lu.solve(f);
    const Complex iw(0.0, w);
    ResponsePoint p;
    p.omega = w;
    p.top = L.top.k.cast<Complex>().dot(q) + iw * L.top.c.cast<Complex>().dot(q);
    p.bottom = L.bottom.k.cast<Complex>().dot(q) + iw * L.bottom.c.cast<Complex>().dot(q);
    out.push_back(p);
  }
  return out;
}

Table transmission_table(const std::vector<ResponsePoint>& points, double amplitude, double static_load) {
  Table t;
  t.columns = {"omega", "nu", "eta", "S_t", "S_b", "phase", "amplitude", "p"};
  for (const ResponsePoint& p : points) {
    const double st = 0.5 * std::norm(p.top), sb = 0.5 * std::norm(p.bottom);
    t.rows.push_back({p.omega, p.omega / (2 * M_PI), sb / st, st, sb, std::arg(p.bottom / p.top), amplitude,
                      static_load});
  }
  t.sort_by(0);
  return t;
}

}  // namespace gr
