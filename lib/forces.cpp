#include "forces.hpp"

#include <algorithm>
#include <cmath>

#include "parallel.hpp"

namespace gr {

ForceConfig ForceConfig::of(const State& s) {
  ForceConfig c;
  c.law = {s.model.hertz_g, s.model.gamma_n, s.model.gamma_s};
  c.surface_velocity = s.model.tangential == TangentialVelocity::surface;
  c.gravity_x = s.model.gravity_x;
  c.gravity_y = s.model.gravity_y;
  return c;
}

ForceConfig ForceConfig::conservative() const {
  ForceConfig c = *this;
  c.law.gamma_n = 0.0;
  c.law.gamma_s = 0.0;
  c.drag = 0.0;
  return c;
}

ForceField::ForceField(const State& s, const ForceConfig& config) : config_(config), radius_(s.size()) {
  for (size_t i = 0; i < s.size(); ++i) radius_[i] = 0.5 * s.diameter[i];
}

namespace {

// One grain against the wall through the point (px, py) with inward normal
// (nx, ny), moving with (wvx, wvy). The image grain is the grain
// point-reflected through the contact point, so the pair has |r| = 2d,
// overlap 2(R - d), reduced mass m/2 and relative velocity twice the slip.
inline void wall_contact(const ContactLaw& law, bool surface, const State& s, double radius, int i, double d,
                         double nx, double ny, double wvx, double wvy, Forces& out, WallForce& on_wall) {
  if (d >= radius) return;
  // A centre on or past the wall only happens in a run already unstable;
  // keep the numbers finite so that the integrator can report it.
  const double r = 2.0 * std::max(d, 1e-9 * radius);
  const double delta = 2.0 * (radius - d);
  const double spin_arm = surface ? 2.0 * radius * s.spin[i] : 0.0;
  const ContactForce c = hertz_contact(law, r * nx, r * ny, r, delta, 0.5 * s.mass[i], 2.0 * (s.vx[i] - wvx),
                                       2.0 * (s.vy[i] - wvy), spin_arm);
  out.fx[i] += c.fx;
  out.fy[i] += c.fy;
  out.torque[i] -= radius * c.ft;
  on_wall.x -= c.fx;
  on_wall.y -= c.fy;
  out.wall_overlap = std::max(out.wall_overlap, delta);
}

// Calls visit(i, d, radius) for each grain near a wall, d the distance of its
// centre from the wall; the same walk serves forces and energies.
template <class Visit>
void for_each_wall(const State& s, const Neighbours& nl, const double* rad, Visit visit) {
  for (int i : nl.near_left) visit(0, i, s.x[i] - s.walls.left, rad[i]);
  for (int i : nl.near_right) visit(1, i, s.walls.right - s.x[i], rad[i]);
  for (int i : nl.near_bottom) visit(2, i, s.y[i] - s.walls.bottom, rad[i]);
  for (int i : nl.near_top) visit(3, i, s.piston.y - s.y[i], rad[i]);
}

// Each pair's separation, relative velocity and spin arm R_i w_i + R_j w_j
// (wr = R w of each grain), into contiguous arrays.
__attribute__((target_clones("avx2", "default"))) void gather_pairs(
    size_t pairs, const int* __restrict pi, const int* __restrict pj, const double* __restrict x,
    const double* __restrict y, const double* __restrict vx, const double* __restrict vy,
    const double* __restrict wr, double* __restrict rx, double* __restrict ry, double* __restrict dvx,
    double* __restrict dvy, double* __restrict arm) {
  for (size_t k = 0; k < pairs; ++k) {
    const int i = pi[k], j = pj[k];
    rx[k] = x[i] - x[j];
    ry[k] = y[i] - y[j];
    dvx[k] = vx[i] - vx[j];
    dvy[k] = vy[i] - vy[j];
    arm[k] = wr[i] + wr[j];
  }
}

// The contact law over contiguous pair arrays, with no branch and no
// indirection, so that the compiler vectorises it (restrict parameters: GCC
// ignores restrict on locals). The two square roots and the division bound
// the cost, and go two or four at a time.
__attribute__((target_clones("avx2", "default"))) void apply_law(size_t pairs, ContactLaw law, const double* __restrict rx, const double* __restrict ry,
               const double* __restrict dvx, const double* __restrict dvy, const double* __restrict arm,
               const double* __restrict reach, const double* __restrict meff, double* __restrict fx,
               double* __restrict fy, double* __restrict ft, double* __restrict overlap) {
  for (size_t k = 0; k < pairs; ++k) {
    const double r = std::sqrt(rx[k] * rx[k] + ry[k] * ry[k]);
    const double gap = reach[k] - r;
    // A factor, not a select: GCC vectorises this form.
    const double touching = gap > 0.0 ? 1.0 : 0.0;
    const double delta = gap * touching;
    const ContactForce c = hertz_contact(law, rx[k], ry[k], r, delta, meff[k], dvx[k], dvy[k], arm[k]);
    fx[k] = c.fx * touching;
    fy[k] = c.fy * touching;
    ft[k] = c.ft * touching;
    overlap[k] = delta;
  }
}

// Each grain's force and torque: the external forces (mass m, velocity v),
// then its pairs as first grain (a contiguous range from first[i]), then as
// second (through jpairs from jstart[i]); first and jstart point at the
// block's grains and run one past them.
void sum_pairs(size_t grains, const int* __restrict first, const int* __restrict jstart,
               const int* __restrict jpairs, const double* __restrict pfx, const double* __restrict pfy,
               const double* __restrict pft, const double* __restrict rad, const double* __restrict m,
               const double* __restrict vx, const double* __restrict vy, double gx, double gy, double drag,
               double* __restrict fx, double* __restrict fy, double* __restrict torque) {
  for (size_t i = 0; i < grains; ++i) {
    double sx = m[i] * (gx - drag * vx[i]);
    double sy = m[i] * (gy - drag * vy[i]);
    double st = 0.0;
    for (int k = first[i]; k < first[i + 1]; ++k) {
      sx += pfx[k];
      sy += pfy[k];
      st += pft[k];
    }
    for (int e = jstart[i]; e < jstart[i + 1]; ++e) {
      const int k = jpairs[e];
      sx -= pfx[k];
      sy -= pfy[k];
      st += pft[k];
    }
    fx[i] = sx;
    fy[i] = sy;
    torque[i] = -rad[i] * st;
  }
}

// The number of positive entries (a max-free integer count: vectorises).
__attribute__((target_clones("avx2", "default"))) long count_positive(size_t count, const double* __restrict v) {
  long positive = 0;
#pragma omp simd reduction(+ : positive)
  for (size_t k = 0; k < count; ++k) positive += v[k] > 0.0 ? 1 : 0;
  return positive;
}

}  // namespace

void ForceField::compute(const State& s, const Neighbours& nl, Forces& out) const {
  const size_t n = s.size();
  const size_t pairs = nl.pair_i.size();
  // Called by every thread of Integrator::step's team, or by one: the shared
  // setup and the walls run once (single), the loops split (split_work).
#pragma omp single
  {
    out.fx.resize(n);
    out.fy.resize(n);
    out.torque.resize(n);
    out.pair_fx.resize(pairs);
    out.pair_fy.resize(pairs);
    out.pair_ft.resize(pairs);
    out.pair_delta.resize(pairs);
    out.surface_speed.resize(n);
    out.wall_overlap = 0.0;
    out.hertz_g = config_.law.g;
    out.on_left = out.on_right = out.on_bottom = out.on_top = WallForce{};
    out.contacts = 0;
  }

  // Pass 1, over the listed pairs, in two loops: gather each pair's
  // separation and relative velocity into contiguous arrays, then apply the
  // contact law to them (vectorised).
  const ContactLaw law = config_.law;
  const double surface = config_.surface_velocity ? 1.0 : 0.0;
  const double* x = s.x.data();
  const double* y = s.y.data();
  const double* vx = s.vx.data();
  const double* vy = s.vy.data();
  const double* spin = s.spin.data();
  const double* rad = radius_.data();
  const int* pi = nl.pair_i.data();
  const int* pj = nl.pair_j.data();
  const double* pfx = out.pair_fx.data();
  const double* pfy = out.pair_fy.data();
  const double* pft = out.pair_ft.data();
  const double* pdelta = out.pair_delta.data();
  const double gx = config_.gravity_x, gy = config_.gravity_y, drag = config_.drag;
  const bool parallel = n >= config_.parallel_min;
  // Each grain's R w once, not twice per pair (2% of a step at N = 700).
  double* wr = out.surface_speed.data();
  split_work(parallel, n, [&](size_t lo, size_t count) {
    for (size_t i = lo; i < lo + count; ++i) wr[i] = surface * rad[i] * spin[i];
  });
  split_work(parallel, pairs, [&](size_t lo, size_t count) {
    // In chunks whose gathered data stay in the L1 cache between the two
    // loops: at 10^5 grains whole-list scratch arrays went to memory and back.
    constexpr size_t chunk = 256;
    double rx[chunk], ry[chunk], dvx[chunk], dvy[chunk], arm[chunk];
    for (size_t a = lo; a < lo + count; a += chunk) {
      const size_t m = std::min(chunk, lo + count - a);
      gather_pairs(m, pi + a, pj + a, x, y, vx, vy, wr, rx, ry, dvx, dvy, arm);
      apply_law(m, law, rx, ry, dvx, dvy, arm, nl.pair_reach.data() + a, nl.pair_meff.data() + a,
                out.pair_fx.data() + a, out.pair_fy.data() + a, out.pair_ft.data() + a, out.pair_delta.data() + a);
    }
    const long touching = count_positive(count, pdelta + lo);
#pragma omp atomic
    out.contacts += touching;
  });

  // Pass 2, over the grains: the external forces, then each grain's pairs,
  // as first grain and then as second, in a fixed order.
  split_work(parallel, n, [&](size_t lo, size_t count) {
    sum_pairs(count, nl.first_pair.data() + lo, nl.j_start.data() + lo, nl.j_pairs.data(), pfx, pfy, pft, rad + lo,
              s.mass.data() + lo, vx + lo, vy + lo, gx, gy, drag, out.fx.data() + lo, out.fy.data() + lo,
              out.torque.data() + lo);
  });

  const bool surf = config_.surface_velocity;
  WallForce* on[4] = {&out.on_left, &out.on_right, &out.on_bottom, &out.on_top};
  const double normal[4][2] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
#pragma omp single
  for_each_wall(s, nl, rad, [&](int w, int i, double d, double radius) {
    const bool top = w == 3;
    wall_contact(law, surf, s, radius, i, d, normal[w][0], normal[w][1], top ? s.piston.vx : 0.0,
                 top ? s.piston.vy : 0.0, out, *on[w]);
  });
}

double Forces::max_overlap() const {
  double m = wall_overlap;
  for (double d : pair_delta) m = std::max(m, d);
  return m;
}

double Forces::mean_contact_force() const {
  double sum = 0.0;
  for (double d : pair_delta) sum += hertz_g * d * std::sqrt(d);
  return contacts ? sum / static_cast<double>(contacts) : 0.0;
}

double ForceField::elastic_energy(const State& s, const Neighbours& nl) const {
  const double g = config_.law.g;
  double e = 0.0;
  for (size_t k = 0; k < nl.pair_i.size(); ++k) {
    const int i = nl.pair_i[k], j = nl.pair_j[k];
    const double rx = s.x[i] - s.x[j], ry = s.y[i] - s.y[j];
    const double r = std::sqrt(rx * rx + ry * ry);
    if (r < nl.pair_reach[k]) e += hertz_energy(g, nl.pair_reach[k] - r);
  }
  // Moving a grain by dd changes its image overlap by 2 dd: half the pair energy.
  for_each_wall(s, nl, radius_.data(), [&](int, int, double d, double radius) {
    if (d < radius) e += 0.5 * hertz_energy(g, 2.0 * (radius - d));
  });
  return e;
}

}  // namespace gr
