#include "engine/forces.hpp"
#include "engine/clones.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gr {

ForceConfig ForceConfig::of(const State& s) {
  ForceConfig c;
  c.law = s.model.law;
  c.gravity_x = s.model.gravity_x;
  c.gravity_y = s.model.gravity_y;
  return c;
}

ForceConfig ForceConfig::conservative() const {
  ForceConfig c = *this;
  c.law = gr::conservative(law);
  c.drag = 0.0;
  return c;
}

ForceField::ForceField(const State& s, const ForceConfig& config)
    : config_(config),
      spins_(std::visit([](const auto& law) { return law.spins(); }, config.law)),
      history_(history_width(config.law)),
      radius_(s.size()) {
  for (size_t i = 0; i < s.size(); ++i) radius_[i] = 0.5 * s.diameter[i];
}

namespace {

// One grain against the wall with inward normal (nx, ny), moving with
// (wvx, wvy), its centre at distance d from it. The image grain is the grain
// point-reflected through the contact point, so the pair has |r| = 2d,
// overlap 2(R - d), reduced mass m/2 and relative velocity twice the slip.
// Sets delta to that overlap (0 when apart).
inline Contact wall_pair(bool spins, const State& s, double radius, int i, double d, double nx, double ny, double wvx,
                         double wvy) {
  // A centre on or past the wall only happens in a run already unstable;
  // keep the numbers finite so that the integrator can report it.
  const double r = 2.0 * std::max(d, 1e-9 * radius);
  const double spin_arm = spins ? 2.0 * radius * s.spin[i] : 0.0;
  return {r * nx, r * ny, r, 2.0 * (radius - d), 0.5 * s.mass[i], 2.0 * (s.vx[i] - wvx), 2.0 * (s.vy[i] - wvy),
          spin_arm};
}

// The same with the law's history of the contact, advanced (a step: motion
// given, the wall moved by (mx, my)) or read; the image's motion, like its
// velocity, is twice the grain's slip. A history is cleared when apart.
template <class Law, bool advance>
inline ContactForce wall_contact(const Law& law, bool spins, const State& s, double radius, int i, double d,
                                 double nx, double ny, double wvx, double wvy, double& delta, double* history,
                                 const Motion* motion, double mx, double my) {
  if (d >= radius) {
    delta = 0.0;
    if constexpr (advance && Law::history > 0) std::fill_n(history, Law::history, 0.0);
    return {0.0, 0.0, 0.0, 0.0, 0.0};
  }
  Contact c = wall_pair(spins, s, radius, i, d, nx, ny, wvx, wvy);
  if constexpr (advance && Law::history > 0) {
    c.ux = 2.0 * (motion->scale * motion->ux[i] - mx);
    c.uy = 2.0 * (motion->scale * motion->uy[i] - my);
    c.u_arm = 2.0 * radius * motion->scale * motion->turn[i];
  }
  delta = c.delta;
  return law.template evaluate<advance>(c, history);
}

// Each pair's separation, relative velocity and spin arm R_i w_i + R_j w_j
// (wr = R w of each grain), into contiguous arrays. The pairs come ordered by
// their first grain, whose values are loaded once for all its pairs (7% of a
// step at N = 700).
GR_VECTOR_CLONES void gather_pairs(
    size_t pairs, const int* __restrict pi, const int* __restrict pj, const double* __restrict x,
    const double* __restrict y, const double* __restrict vx, const double* __restrict vy,
    const double* __restrict wr, double* __restrict rx, double* __restrict ry, double* __restrict dvx,
    double* __restrict dvy, double* __restrict arm) {
  int i = -1;
  double xi = 0.0, yi = 0.0, vxi = 0.0, vyi = 0.0, wri = 0.0;
  for (size_t k = 0; k < pairs; ++k) {
    if (pi[k] != i) {
      i = pi[k];
      xi = x[i];
      yi = y[i];
      vxi = vx[i];
      vyi = vy[i];
      wri = wr[i];
    }
    const int j = pj[k];
    rx[k] = xi - x[j];
    ry[k] = yi - y[j];
    dvx[k] = vxi - vx[j];
    dvy[k] = vyi - vy[j];
    arm[k] = wri + wr[j];
  }
}

// Each pair's motion since the history last advanced, from the grains'
// (Motion; radius of each grain): u_i - u_j and R_i dtheta_i + R_j dtheta_j.
void gather_motion(size_t pairs, const int* __restrict pi, const int* __restrict pj, const Motion& m,
                   const double* __restrict radius, double* __restrict ux, double* __restrict uy,
                   double* __restrict u_arm) {
  for (size_t k = 0; k < pairs; ++k) {
    const int i = pi[k], j = pj[k];
    ux[k] = m.scale * (m.ux[i] - m.ux[j]);
    uy[k] = m.scale * (m.uy[i] - m.uy[j]);
    u_arm[k] = m.scale * (radius[i] * m.turn[i] + radius[j] * m.turn[j]);
  }
}

// The contact law over contiguous pair arrays, with no branch and no
// indirection, so that the compiler vectorises it (restrict parameters: GCC
// ignores restrict on locals). For the paper's law the two square roots and
// the division bound the cost, and go two or four at a time. Returns the
// number of touching pairs.
// A law with history also reads each pair's motion (ux, uy, u_arm: u_i -
// u_j and R_i dtheta_i + R_j dtheta_j) when a step advances it, and its
// history (Law::history numbers a pair).
template <class Law, bool advance>
GR_VECTOR_CLONES double apply_law(
    size_t pairs, const Law law, const double* __restrict rx, const double* __restrict ry,
    const double* __restrict dvx, const double* __restrict dvy, const double* __restrict arm,
    const double* __restrict ux, const double* __restrict uy, const double* __restrict u_arm,
    const double* __restrict reach, const double* __restrict meff, double* __restrict history,
    double* __restrict fx, double* __restrict fy, double* __restrict ft, double* __restrict overlap) {
  double touching_pairs = 0.0;  // a sum of 0s and 1s: exact in any order
#pragma omp simd reduction(+ : touching_pairs)
  for (size_t k = 0; k < pairs; ++k) {
    const double r = std::sqrt(rx[k] * rx[k] + ry[k] * ry[k]);
    const double gap = reach[k] - r;
    // A factor, not a select: GCC vectorises this form.
    const double touching = gap > 0.0 ? 1.0 : 0.0;
    const double delta = gap * touching;
    Contact contact{rx[k], ry[k], r, delta, meff[k], dvx[k], dvy[k], arm[k]};
    double* h = nullptr;
    if constexpr (Law::history > 0) {
      h = history + k * Law::history;
      if constexpr (advance) {
        contact.ux = ux[k];
        contact.uy = uy[k];
        contact.u_arm = u_arm[k];
      }
    }
    const ContactForce c = law.template evaluate<advance>(contact, h);
    fx[k] = c.fx * touching;
    fy[k] = c.fy * touching;
    ft[k] = c.ft * touching;
    overlap[k] = delta;
    touching_pairs += touching;
  }
  return touching_pairs;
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

}  // namespace

void ForceField::prepare(const State& s, const Neighbours& nl, Forces& out) const {
  const size_t n = s.size();
  const size_t pairs = nl.pair_i.size();
  out.fx.resize(n);
  out.fy.resize(n);
  out.torque.resize(n);
  out.pair_fx.resize(pairs);
  out.pair_fy.resize(pairs);
  out.pair_ft.resize(pairs);
  out.pair_delta.resize(pairs);
  out.surface_speed.resize(n);
  for (int w = 0; w < 4; ++w) {
    const size_t near = nl.near(w).size();
    out.wall[w].fx.resize(near);
    out.wall[w].fy.resize(near);
    out.wall[w].delta.resize(near);
  }
  out.law = config_.law;
}

void ForceField::compute(const State& s, const Neighbours& nl, Forces& out) const {
  prepare(s, nl, out);
  if (keeps_history()) {
    out.history = s.contacts;
    fit_history(out.history, config_.law);
    nl.align(out.history);
  }
  surface_speeds(s, out, 0, s.size());
  const long contacts = pair_forces(s, nl, out, 0, nl.pair_i.size());
  grain_forces(s, nl, out, 0, s.size());
  finish(out, contacts);
}

void ForceField::compute(State& s, const Neighbours& nl, Forces& out, const Motion& motion) const {
  const Advance step{motion, &s.contacts};
  prepare(s, nl, out);
  surface_speeds(s, out, 0, s.size());
  const long contacts = pair_forces(s, nl, out, 0, nl.pair_i.size(), &step);
  grain_forces(s, nl, out, 0, s.size(), &step);
  finish(out, contacts);
}

void ForceField::surface_speeds(const State& s, Forces& out, size_t first, size_t count) const {
  // Each grain's R w once, not twice per pair (2% of a step at N = 700).
  const double surface = spins_ ? 1.0 : 0.0;
  for (size_t i = first; i < first + count; ++i) out.surface_speed[i] = surface * radius_[i] * s.spin[i];
}

long ForceField::pair_forces(const State& s, const Neighbours& nl, Forces& out, size_t first, size_t count,
                             const Advance* advance) const {
  // In chunks whose gathered data stay in the L1 cache between the gather
  // and the (vectorised) law: at 10^5 grains whole-list scratch arrays went
  // to memory and back.
  constexpr size_t chunk = 256;
  double rx[chunk], ry[chunk], dvx[chunk], dvy[chunk], arm[chunk];
  return std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        long touching = 0;
        if constexpr (Law::history == 0) {
          for (size_t a = first; a < first + count; a += chunk) {
            const size_t m = std::min(chunk, first + count - a);
            gather_pairs(m, nl.pair_i.data() + a, nl.pair_j.data() + a, s.x.data(), s.y.data(), s.vx.data(),
                         s.vy.data(), out.surface_speed.data(), rx, ry, dvx, dvy, arm);
            touching += static_cast<long>(apply_law<Law, false>(
                m, law, rx, ry, dvx, dvy, arm, nullptr, nullptr, nullptr, nl.pair_reach.data() + a,
                nl.pair_meff.data() + a, nullptr, out.pair_fx.data() + a, out.pair_fy.data() + a,
                out.pair_ft.data() + a, out.pair_delta.data() + a));
          }
        } else {
          double ux[chunk], uy[chunk], u_arm[chunk];
          std::vector<double>& history = advance ? advance->history->pair : out.history.pair;
          if (history.size() != nl.pair_i.size() * Law::history)
            throw std::logic_error("a contact history not aligned with the neighbour list");
          for (size_t a = first; a < first + count; a += chunk) {
            const size_t m = std::min(chunk, first + count - a);
            gather_pairs(m, nl.pair_i.data() + a, nl.pair_j.data() + a, s.x.data(), s.y.data(), s.vx.data(),
                         s.vy.data(), out.surface_speed.data(), rx, ry, dvx, dvy, arm);
            double* h = history.data() + a * Law::history;
            if (advance) {
              gather_motion(m, nl.pair_i.data() + a, nl.pair_j.data() + a, advance->motion, radius_.data(), ux, uy,
                            u_arm);
              touching += static_cast<long>(apply_law<Law, true>(
                  m, law, rx, ry, dvx, dvy, arm, ux, uy, u_arm, nl.pair_reach.data() + a, nl.pair_meff.data() + a, h,
                  out.pair_fx.data() + a, out.pair_fy.data() + a, out.pair_ft.data() + a, out.pair_delta.data() + a));
            } else {
              touching += static_cast<long>(apply_law<Law, false>(
                  m, law, rx, ry, dvx, dvy, arm, nullptr, nullptr, nullptr, nl.pair_reach.data() + a,
                  nl.pair_meff.data() + a, h, out.pair_fx.data() + a, out.pair_fy.data() + a, out.pair_ft.data() + a,
                  out.pair_delta.data() + a));
            }
          }
        }
        return touching;
      },
      config_.law);
}

void ForceField::grain_forces(const State& s, const Neighbours& nl, Forces& out, size_t first, size_t count,
                              const Advance* advance) const {
  // The external forces, then each grain's pairs, as first grain and then as
  // second, in a fixed order; then the walls, in the order of gr::Wall.
  sum_pairs(count, nl.first_pair.data() + first, nl.j_start.data() + first, nl.j_pairs.data(), out.pair_fx.data(),
            out.pair_fy.data(), out.pair_ft.data(), radius_.data() + first, s.mass.data() + first,
            s.vx.data() + first, s.vy.data() + first, config_.gravity_x, config_.gravity_y, config_.drag,
            out.fx.data() + first, out.fy.data() + first, out.torque.data() + first);
  const int lo = static_cast<int>(first), hi = static_cast<int>(first + count);
  std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        for (int w = 0; w < 4; ++w) {
          const std::vector<int>& near = nl.near(w);
          const bool top = w == top_wall;
          WallContacts& c = out.wall[w];
          double* history = nullptr;
          if constexpr (Law::history > 0) {
            std::vector<double>& h = advance ? advance->history->wall[w] : out.history.wall[w];
            if (h.size() != near.size() * Law::history)
              throw std::logic_error("a wall's contact history not aligned with its list");
            history = h.data();
          }
          // The lists ascend: this block's grains are one range of each.
          for (size_t k = std::lower_bound(near.begin(), near.end(), lo) - near.begin();
               k < near.size() && near[k] < hi; ++k) {
            const int i = near[k];
            const double radius = radius_[i];
            const double d = wall_distance(s, w, i), wvx = top ? s.piston.vx : 0.0, wvy = top ? s.piston.vy : 0.0;
            double* h = Law::history > 0 ? history + k * Law::history : nullptr;
            ContactForce f;
            if (Law::history > 0 && advance) {
              const Motion& m = advance->motion;
              f = wall_contact<Law, true>(law, spins_, s, radius, i, d, wall_normal(w)[0], wall_normal(w)[1], wvx,
                                          wvy, c.delta[k], h, &m, top ? m.piston_x : 0.0, top ? m.piston_y : 0.0);
            } else {
              f = wall_contact<Law, false>(law, spins_, s, radius, i, d, wall_normal(w)[0], wall_normal(w)[1], wvx,
                                           wvy, c.delta[k], h, nullptr, 0.0, 0.0);
            }
            out.fx[i] += f.fx;
            out.fy[i] += f.fy;
            out.torque[i] -= radius * f.ft;
            c.fx[k] = f.fx;
            c.fy[k] = f.fy;
          }
        }
      },
      config_.law);
}

void ForceField::finish(Forces& out, long contacts) const {
  out.contacts = contacts;
  WallForce* on[4] = {&out.on_left, &out.on_right, &out.on_bottom, &out.on_top};
  for (int w = 0; w < 4; ++w) {
    WallForce f;
    for (size_t k = 0; k < out.wall[w].fx.size(); ++k) {
      f.x -= out.wall[w].fx[k];
      f.y -= out.wall[w].fy[k];
    }
    *on[w] = f;
  }
}

namespace {

// The largest of v and 0, vectorised (GCC does not vectorise std::max).
GR_VECTOR_CLONES double largest(size_t n, const double* __restrict v) {
  double m = 0.0;
#pragma omp simd reduction(max : m)
  for (size_t k = 0; k < n; ++k) m = v[k] > m ? v[k] : m;
  return m;
}

}  // namespace

double Forces::max_overlap() const {
  double m = largest(pair_delta.size(), pair_delta.data());
  for (const WallContacts& c : wall) m = std::max(m, largest(c.delta.size(), c.delta.data()));
  return m;
}

double Forces::mean_contact_force() const {
  double sum = 0.0;
  std::visit([&](const auto& l) {
    for (double d : pair_delta) sum += l.normal_force(d);
  }, law);
  return contacts ? sum / static_cast<double>(contacts) : 0.0;
}

double ForceField::elastic_energy(const State& s, const Neighbours& nl) const {
  // The law's energy at rest: velocities do not enter it.
  const ContactLaw at_rest = gr::conservative(config_.law);
  ContactHistory history;
  if (keeps_history()) {
    history = s.contacts;
    fit_history(history, config_.law);
    nl.align(history);
  }
  double e = 0.0;
  std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        for (size_t k = 0; k < nl.pair_i.size(); ++k) {
          const int i = nl.pair_i[k], j = nl.pair_j[k];
          const double rx = s.x[i] - s.x[j], ry = s.y[i] - s.y[j];
          const double r = std::sqrt(rx * rx + ry * ry);
          double* h = Law::history > 0 ? history.pair.data() + k * Law::history : nullptr;
          if (r < nl.pair_reach[k])
            e += law.template evaluate<false>(Contact{rx, ry, r, nl.pair_reach[k] - r, nl.pair_meff[k], 0.0, 0.0, 0.0},
                                              h)
                     .energy;
        }
        // Moving a grain by dd changes its image overlap (and slip) by 2 dd:
        // half the pair energy.
        for (int w = 0; w < 4; ++w)
          for (size_t k = 0; k < nl.near(w).size(); ++k) {
            const int i = nl.near(w)[k];
            const double d = wall_distance(s, w, i);
            double* h = Law::history > 0 ? history.wall[w].data() + k * Law::history : nullptr;
            if (d < radius_[i])
              e += 0.5 * law.template evaluate<false>(
                                wall_pair(false, s, radius_[i], i, d, wall_normal(w)[0], wall_normal(w)[1], 0.0, 0.0),
                                h)
                             .energy;
          }
      },
      at_rest);
  return e;
}

}  // namespace gr
