#include "linear/linearise.hpp"

#include <cmath>
#include <vector>

#include "model/contact_law.hpp"
#include "engine/forces.hpp"
#include "engine/neighbours.hpp"

namespace gr {

namespace {

// A linear functional of q with at most six terms (a contact's two grains,
// or a grain and the piston); coordinates < 0 (held) are left out.
struct Functional {
  int index[6];
  double value[6];
  int n = 0;
  void add(int i, double v) {
    if (i < 0) return;
    index[n] = i;
    value[n++] = v;
  }
};

using Triplets = std::vector<Eigen::Triplet<double>>;

// The generalised force -coefficient a (a . q): adds coefficient a a^T.
void add_outer(Triplets& t, const Functional& a, double coefficient) {
  for (int p = 0; p < a.n; ++p)
    for (int q = 0; q < a.n; ++q) t.emplace_back(a.index[p], a.index[q], coefficient * a.value[p] * a.value[q]);
}

void add_to(Eigen::VectorXd& v, const Functional& a, double coefficient) {
  for (int p = 0; p < a.n; ++p) v[a.index[p]] += coefficient * a.value[p];
}

template <class Law>
void add_contacts(const State& s, const Law& law, Linearised& L, Triplets& k, Triplets& c) {
  const double spins = law.spins() ? 1.0 : 0.0;
  auto gx = [](size_t i) { return static_cast<int>(3 * i); };
  Neighbours nl(0.0);
  nl.build(s, true);

  // A pair: r = R_i - R_j, n = r / |r|, t = (-n_y, n_x). The elastic force
  // f(delta) n has the Hessian k_n n n^T - (f / r) t t^T in the relative
  // displacement (the second term from the turning of n); the damping acts
  // on the normal relative velocity and on the tangential one at the contact
  // point, t . (v_i - v_j) - R_i w_i - R_j w_j (doc/design.md 1).
  for (size_t p = 0; p < nl.pair_i.size(); ++p) {
    const int i = nl.pair_i[p], j = nl.pair_j[p];
    const double rx = s.x[i] - s.x[j], ry = s.y[i] - s.y[j];
    const double r = std::sqrt(rx * rx + ry * ry), delta = nl.pair_reach[p] - r;
    if (!(delta > 0.0)) continue;
    ++L.pair_contacts;
    const double nx = rx / r, ny = ry / r, tx = -ny, ty = nx, meff = nl.pair_meff[p];
    Functional normal, slide, surface;
    normal.add(gx(i), nx), normal.add(gx(i) + 1, ny), normal.add(gx(j), -nx), normal.add(gx(j) + 1, -ny);
    slide.add(gx(i), tx), slide.add(gx(i) + 1, ty), slide.add(gx(j), -tx), slide.add(gx(j) + 1, -ty);
    surface = slide;
    surface.add(gx(i) + 2, -spins * 0.5 * s.diameter[i]);
    surface.add(gx(j) + 2, -spins * 0.5 * s.diameter[j]);
    const LinearContact f = law.linear(Contact{rx, ry, r, delta, meff, 0.0, 0.0, 0.0}, nullptr);
    add_outer(k, normal, f.kn);
    add_outer(k, slide, -f.fn / r);
    if (f.kt != 0.0) add_outer(k, surface, f.kt);
    add_outer(c, normal, f.cn);
    add_outer(c, surface, f.ct);
  }

  // A wall: the image grain gives a pair with r = 2d along the wall's normal
  // n, overlap 2 (R - d), reduced mass m / 2, and twice the grain's slip
  // against the wall, so each of the pair's terms acts on the grain with a
  // factor 2 (the overlap moves twice as fast as the grain). The wall is
  // flat: n does not turn, and there is no pre-stress term.
  for (int w = 0; w < 4; ++w) {
    const double* nw = wall_normal(w);
    const double tx = -nw[1], ty = nw[0];
    const bool top = w == top_wall;
    WallResponse* measured = top ? &L.top : w == bottom_wall ? &L.bottom : nullptr;
    for (int i : nl.near(w)) {
      const double radius = 0.5 * s.diameter[i], d = wall_distance(s, w, i);
      if (d >= radius) continue;
      ++L.wall_contacts;
      const double r = 2.0 * d, delta = 2.0 * (radius - d), meff = 0.5 * s.mass[i];
      Functional normal, surface;
      normal.add(gx(i), nw[0]), normal.add(gx(i) + 1, nw[1]);
      surface.add(gx(i), tx), surface.add(gx(i) + 1, ty), surface.add(gx(i) + 2, -spins * radius);
      if (top) {  // the wall's own motion, where it is free
        normal.add(L.piston_y, -nw[1]);
        surface.add(L.piston_y, -ty);
        surface.add(L.piston_x, -tx);
      }
      const LinearContact f = law.linear(Contact{r * nw[0], r * nw[1], r, delta, meff, 0.0, 0.0, 0.0}, nullptr);
      const double kn = 2.0 * f.kn, kt = 2.0 * f.kt;
      const double cn = 2.0 * f.cn, ct = 2.0 * f.ct;
      add_outer(k, normal, kn);
      if (kt != 0.0) add_outer(k, surface, kt);
      add_outer(c, normal, cn);
      add_outer(c, surface, ct);
      // The force on the wall is minus that on the grain:
      // kn (normal . q) n + cn (normal . q') n + ct (surface . q') t.
      if (measured) {
        const int a = L.component;
        add_to(measured->k, normal, kn * nw[a]);
        if (kt != 0.0) add_to(measured->k, surface, kt * (a == 0 ? tx : ty));
        add_to(measured->c, normal, cn * nw[a]);
        add_to(measured->c, surface, ct * (a == 0 ? tx : ty));
      }
    }
  }
}

}  // namespace

Linearised linearise(const State& s, bool shear) {
  const size_t n = s.size();
  Linearised L;
  L.grains = n;
  L.shear = shear;
  L.piston_y = static_cast<int>(3 * n);
  L.piston_x = shear ? static_cast<int>(3 * n + 1) : -1;
  L.drive = shear ? L.piston_x : L.piston_y;
  L.component = shear ? 0 : 1;
  const Eigen::Index size = static_cast<Eigen::Index>(3 * n) + (shear ? 2 : 1);
  L.mass.resize(size);
  for (size_t i = 0; i < n; ++i) {
    L.mass[3 * i] = L.mass[3 * i + 1] = s.mass[i];
    L.mass[3 * i + 2] = s.inertia[i];
  }
  L.mass[L.piston_y] = s.piston.mass;
  if (shear) L.mass[L.piston_x] = s.piston.mass;
  for (WallResponse* w : {&L.top, &L.bottom}) {
    w->k = Eigen::VectorXd::Zero(size);
    w->c = Eigen::VectorXd::Zero(size);
  }

  Triplets k, c;
  std::visit([&](const auto& law) { add_contacts(s, law, L, k, c); }, s.model.law);
  L.stiffness.resize(size, size);
  L.damping.resize(size, size);
  L.stiffness.setFromTriplets(k.begin(), k.end());
  L.damping.setFromTriplets(c.begin(), c.end());
  return L;
}

long free_angles(const Linearised& L) {
  std::vector<char> held(L.grains, 0);
  for (Eigen::Index c = 0; c < L.stiffness.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L.stiffness, c); it; ++it)
      if (it.value() != 0.0 && it.row() < static_cast<Eigen::Index>(3 * L.grains) && it.row() % 3 == 2)
        held[static_cast<size_t>(it.row() / 3)] = 1;
  long free = 0;
  for (char h : held) free += !h;
  return free;
}

}  // namespace gr
