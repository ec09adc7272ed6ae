#include "linear/modes.hpp"

#include <Spectra/MatOp/SparseSymShiftSolve.h>
#include <Spectra/SymEigsShiftSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "base/error.hpp"

namespace gr {

namespace {

// The coordinates some stiffness acts on, in order.
std::vector<Eigen::Index> coupled_coordinates(const Linearised& L) {
  std::vector<char> touched(static_cast<size_t>(L.size()), 0);
  const Eigen::SparseMatrix<double>& K = L.stiffness;
  for (Eigen::Index c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (it.value() != 0.0) touched[static_cast<size_t>(it.row())] = 1;
  std::vector<Eigen::Index> out;
  for (Eigen::Index a = 0; a < L.size(); ++a)
    if (touched[static_cast<size_t>(a)]) out.push_back(a);
  return out;
}

// M^-1/2 K M^-1/2 over the coupled coordinates: symmetric, the same omega^2.
Eigen::SparseMatrix<double> dynamical_matrix(const Linearised& L, const std::vector<Eigen::Index>& coupled) {
  std::vector<Eigen::Index> slot(static_cast<size_t>(L.size()), -1);
  for (size_t a = 0; a < coupled.size(); ++a) slot[static_cast<size_t>(coupled[a])] = static_cast<Eigen::Index>(a);
  std::vector<Eigen::Triplet<double>> t;
  const Eigen::SparseMatrix<double>& K = L.stiffness;
  for (Eigen::Index c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it) {
      const Eigen::Index a = slot[static_cast<size_t>(it.row())], b = slot[static_cast<size_t>(it.col())];
      if (a >= 0 && b >= 0) t.emplace_back(a, b, it.value() / std::sqrt(L.mass[it.row()] * L.mass[it.col()]));
    }
  const Eigen::Index n = static_cast<Eigen::Index>(coupled.size());
  Eigen::SparseMatrix<double> D(n, n);
  D.setFromTriplets(t.begin(), t.end());
  return D;
}

// Mass-normalised shapes over all coordinates from eigenvectors e of the
// dynamical matrix: v = M^-1/2 e.
Eigen::MatrixXd shapes_of(const Linearised& L, const std::vector<Eigen::Index>& coupled, const Eigen::MatrixXd& e) {
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(L.size(), e.cols());
  for (size_t a = 0; a < coupled.size(); ++a) {
    const Eigen::Index row = coupled[a];
    v.row(row) = e.row(static_cast<Eigen::Index>(a)) / std::sqrt(L.mass[row]);
  }
  return v;
}

}  // namespace

Modes all_modes(const Linearised& L) {
  const std::vector<Eigen::Index> coupled = coupled_coordinates(L);
  const Eigen::MatrixXd D(dynamical_matrix(L, coupled));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(D);
  if (solver.info() != Eigen::Success) throw simulation_error("the dense eigensolver did not converge");
  const Eigen::Index nc = static_cast<Eigen::Index>(coupled.size()), nd = L.size() - nc;
  Modes m;
  m.decoupled = nd;
  // The decoupled coordinates first (omega^2 = 0 exactly), then the solver's
  // modes, merged so that omega^2 ascends.
  Eigen::VectorXd w2(L.size());
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(L.size(), L.size());
  std::vector<char> is_coupled(static_cast<size_t>(L.size()), 0);
  for (Eigen::Index a : coupled) is_coupled[static_cast<size_t>(a)] = 1;
  Eigen::Index col = 0;
  for (Eigen::Index a = 0; a < L.size(); ++a)
    if (!is_coupled[static_cast<size_t>(a)]) {
      w2[col] = 0.0;
      v(a, col++) = 1.0 / std::sqrt(L.mass[a]);
    }
  w2.tail(nc) = solver.eigenvalues();
  v.rightCols(nc) = shapes_of(L, coupled, solver.eigenvectors());
  std::vector<Eigen::Index> order(static_cast<size_t>(L.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return w2[a] < w2[b]; });
  m.omega2.resize(L.size());
  m.shapes.resize(L.size(), L.size());
  for (Eigen::Index k = 0; k < L.size(); ++k) {
    m.omega2[k] = w2[order[static_cast<size_t>(k)]];
    m.shapes.col(k) = v.col(order[static_cast<size_t>(k)]);
  }
  return m;
}

Modes nearest_modes(const Linearised& L, long count, double near) {
  const std::vector<Eigen::Index> coupled = coupled_coordinates(L);
  const Eigen::SparseMatrix<double> D = dynamical_matrix(L, coupled);
  const Eigen::Index n = D.rows();
  if (count >= n) throw usage_error("--count", "must be below the " + std::to_string(n) + " coupled coordinates");
  // Just below zero for the lowest modes: zero itself is an eigenvalue (a
  // free piston in x, a grain held by one contact) and would not factorise.
  const double scale = D.diagonal().cwiseAbs().maxCoeff();
  const double sigma = near > 0 ? near * near : -1e-6 * scale;
  const Eigen::Index nev = static_cast<Eigen::Index>(count), ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  Eigen::SparseMatrix<double> lower = D.triangularView<Eigen::Lower>();
  Spectra::SparseSymShiftSolve<double> op(lower);
  try {
    Spectra::SymEigsShiftSolver<Spectra::SparseSymShiftSolve<double>> eigs(op, nev, ncv, sigma);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
    if (eigs.info() != Spectra::CompInfo::Successful)
      throw simulation_error("the shift-invert Lanczos solver did not converge");
    const Eigen::VectorXd w2 = eigs.eigenvalues();
    const Eigen::MatrixXd e = eigs.eigenvectors();
    std::vector<Eigen::Index> order(static_cast<size_t>(w2.size()));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return w2[a] < w2[b]; });
    Modes m;
    m.decoupled = L.size() - n;
    m.omega2.resize(w2.size());
    Eigen::MatrixXd sorted(n, w2.size());
    for (Eigen::Index k = 0; k < w2.size(); ++k) {
      m.omega2[k] = w2[order[static_cast<size_t>(k)]];
      sorted.col(k) = e.col(order[static_cast<size_t>(k)]);
    }
    m.shapes = shapes_of(L, coupled, sorted);
    return m;
  } catch (const std::invalid_argument& e) {  // Spectra's failed factorisation
    throw simulation_error(std::string("shift-invert: ") + e.what());
  }
}

ModeTraits traits(const Linearised& L, const Modes& m, Eigen::Index k) {
  const Eigen::VectorXd v = m.shapes.col(k);
  ModeTraits t;
  t.omega2 = m.omega2[k];
  t.omega = std::copysign(std::sqrt(std::fabs(t.omega2)), t.omega2);
  double sum = 0.0, sum2 = 0.0, total = 0.0, rotation = 0.0;
  for (size_t i = 0; i < L.grains; ++i) {
    const Eigen::Index a = static_cast<Eigen::Index>(3 * i);
    const double angle = L.mass[a + 2] * v[a + 2] * v[a + 2];
    const double w = L.mass[a] * (v[a] * v[a] + v[a + 1] * v[a + 1]) + angle;
    sum += w;
    sum2 += w * w;
    rotation += angle;
  }
  total = sum;
  double piston = 0.0;
  for (Eigen::Index a = static_cast<Eigen::Index>(3 * L.grains); a < L.size(); ++a) piston += L.mass[a] * v[a] * v[a];
  total += piston;
  t.participation = sum2 > 0 ? sum * sum / (static_cast<double>(L.grains) * sum2) : 0.0;
  t.piston = piston / total;
  t.rotation = rotation / total;
  t.drive = v[L.drive];
  t.top = L.top.k.dot(v);
  t.bottom = L.bottom.k.dot(v);
  return t;
}

std::vector<DensityBin> density_of_states(const Eigen::VectorXd& omega2, long bins) {
  const double largest = omega2.size() ? omega2.cwiseAbs().maxCoeff() : 0.0;
  std::vector<double> omega;
  for (Eigen::Index k = 0; k < omega2.size(); ++k)
    if (omega2[k] > zero_mode_tolerance * largest) omega.push_back(std::sqrt(omega2[k]));
  std::vector<DensityBin> out;
  if (omega.empty() || bins < 1) return out;
  const double top = *std::max_element(omega.begin(), omega.end()), width = top / static_cast<double>(bins);
  std::vector<double> count(static_cast<size_t>(bins), 0.0);
  for (double w : omega) count[std::min(static_cast<size_t>(w / width), static_cast<size_t>(bins - 1))] += 1.0;
  for (long b = 0; b < bins; ++b)
    out.push_back({(static_cast<double>(b) + 0.5) * width, count[static_cast<size_t>(b)],
                   count[static_cast<size_t>(b)] / (static_cast<double>(omega.size()) * width)});
  return out;
}

const Columns& modes_columns() {
  static const Columns c = {
      {"mode", "1", "the mode's number, from the lowest omega^2"},
      {"omega", "rad/t0", "sign(omega^2) |omega^2|^(1/2): negative for an unstable mode"},
      {"omega2", "rad^2/t0^2", "the eigenvalue of K v = omega^2 M v"},
      {"participation", "1",
       "(sum_i w_i)^2 / (N sum_i w_i^2), w_i grain i's share of the kinetic energy: 1 all alike, 1/N one grain"},
      {"piston", "1", "the share of the mode's kinetic energy in the piston"},
      {"rotation", "1", "the share of the mode's kinetic energy in the grains' angles"},
      {"drive", "a0/m0^(1/2)", "the mode's displacement of the driven piston coordinate (v^T M v = 1)"},
      {"top", "f0/m0^(1/2)", "the elastic force of the grains on the piston, measured component, per unit amplitude"},
      {"bottom", "f0/m0^(1/2)", "the same on the bottom wall"},
  };
  return c;
}

const Columns& shapes_columns() {
  static const Columns c = {
      {"mode", "1", "the mode's row in the modes table"},
      {"omega", "rad/t0", "its frequency"},
      {"i", "1", "the grain"},
      {"x", "a0", "the grain's position"},
      {"y", "a0", "the grain's position"},
      {"diameter", "a0", "the grain's diameter"},
      {"dx", "a0/m0^(1/2)", "its displacement in the mode (v^T M v = 1), along x"},
      {"dy", "a0/m0^(1/2)", "the same along y"},
  };
  return c;
}

const Columns& density_columns() {
  static const Columns c = {
      {"omega", "rad/t0", "the bin's centre"},
      {"count", "1", "modes in the bin"},
      {"dos", "t0/rad", "count over the modes above zero and the bin width: it integrates to 1"},
  };
  return c;
}

Table modes_table(const Linearised& L, const Modes& m) {
  Table t(modes_columns());
  for (Eigen::Index k = 0; k < m.omega2.size(); ++k) {
    const ModeTraits r = traits(L, m, k);
    t.add({{"mode", static_cast<double>(k)}, {"omega", r.omega}, {"omega2", r.omega2},
           {"participation", r.participation}, {"piston", r.piston}, {"rotation", r.rotation}, {"drive", r.drive},
           {"top", r.top}, {"bottom", r.bottom}});
  }
  return t;
}

Table shapes_table(const State& s, const Linearised& L, const Modes& m, long count) {
  Table t(shapes_columns());
  const double largest = m.omega2.size() ? m.omega2.cwiseAbs().maxCoeff() : 0.0;
  long listed = 0;
  for (Eigen::Index k = 0; k < m.omega2.size() && listed < count; ++k) {
    if (m.omega2[k] <= zero_mode_tolerance * largest) continue;
    ++listed;
    for (size_t i = 0; i < L.grains; ++i)
      t.add({{"mode", static_cast<double>(k)}, {"omega", std::sqrt(m.omega2[k])}, {"i", static_cast<double>(i)},
             {"x", s.x[i]}, {"y", s.y[i]}, {"diameter", s.diameter[i]},
             {"dx", m.shapes(static_cast<Eigen::Index>(3 * i), k)},
             {"dy", m.shapes(static_cast<Eigen::Index>(3 * i + 1), k)}});
  }
  return t;
}

Table density_table(const std::vector<DensityBin>& bins) {
  Table t(density_columns());
  for (const DensityBin& b : bins) t.add({{"omega", b.omega}, {"count", b.count}, {"dos", b.density}});
  return t;
}

ZeroModes count_zero_modes(const Eigen::VectorXd& omega2, double largest) {
  ZeroModes z;
  for (Eigen::Index k = 0; k < omega2.size(); ++k) {
    if (std::fabs(omega2[k]) <= zero_mode_tolerance * largest) ++z.zero;
    else if (omega2[k] < 0) ++z.unstable;
  }
  return z;
}

}  // namespace gr
