#include "engine/minimise.hpp"
#include "engine/clones.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "engine/neighbours.hpp"
#include "engine/parallel.hpp"

namespace gr {

namespace {

// The mean elastic normal force (the law's, g delta^1.5 for the paper's) of
// the image-grain contacts with the walls.
double mean_wall_force(const Forces& f) {
  double sum = 0.0;
  long count = 0;
  std::visit([&](const auto& law) {
    for (const WallContacts& c : f.wall)
      for (double d : c.delta)
        if (d > 0) {
          sum += law.normal_force(d);
          ++count;
        }
  }, f.law);
  return count ? sum / static_cast<double>(count) : 0.0;
}

// The scale the residuals are measured against: the grain-grain contacts'
// mean force wherever there are any (every packing); without them the walls'.
void set_force_scale(const Forces& f, RelaxResult& result) {
  result.mean_contact_force = f.mean_contact_force();
  result.force_scale = f.contacts > 0 ? result.mean_contact_force : mean_wall_force(f);
}

// Whether the largest grain force is below ftol times a bound on the mean
// contact force: the law's force at the largest overlap, walls' included
// (the law's force grows with the overlap), with a margin for the rounding
// of the mean's sum. Most iterations are far from rest, and the bound, a
// max, costs a fraction of the mean, a sum over all pairs with a root each.
bool may_be_at_rest(const Forces& f, double max_residual, const RelaxSettings& settings) {
  if (f.contacts == 0) return true;
  const double delta = f.max_overlap();
  const double ceiling = std::visit([&](const auto& law) { return law.normal_force(delta); }, f.law);
  return max_residual < settings.grain_limit(1.01 * ceiling);
}

// FIRE's per-grain loops, over one block of grains, each element from its
// own inputs (vectorised: engine/clones.hpp). The terms of the sums over
// grains: |F|^2 and the power F . v.
GR_VECTOR_CLONES void residual_terms(size_t n, const double* __restrict fx, const double* __restrict fy,
                                     const double* __restrict vx, const double* __restrict vy, double* __restrict g2,
                                     double* __restrict power) {
#pragma omp simd
  for (size_t i = 0; i < n; ++i) {
    g2[i] = fx[i] * fx[i] + fy[i] * fy[i];
    power[i] = fx[i] * vx[i] + fy[i] * vy[i];
  }
}

// After an overshoot, half a step back and the grains stopped; then the
// kick of semi-implicit Euler, and each grain's |v|^2.
GR_VECTOR_CLONES void kick_terms(size_t n, bool overshoot, double dt, const double* __restrict fx,
                                 const double* __restrict fy, const double* __restrict mass, double* __restrict x,
                                 double* __restrict y, double* __restrict vx, double* __restrict vy,
                                 double* __restrict v2) {
  if (overshoot) {
#pragma omp simd
    for (size_t i = 0; i < n; ++i) {
      x[i] -= 0.5 * dt * vx[i];
      y[i] -= 0.5 * dt * vy[i];
      vx[i] = vy[i] = 0.0;
    }
  }
#pragma omp simd
  for (size_t i = 0; i < n; ++i) {
    vx[i] += dt * fx[i] / mass[i];
    vy[i] += dt * fy[i] / mass[i];
    v2[i] = vx[i] * vx[i] + vy[i] * vy[i];
  }
}

// FIRE's mixing of v towards F, then the drift.
GR_VECTOR_CLONES void mix_and_drift(size_t n, double alpha, double mix, double dt, const double* __restrict fx,
                                    const double* __restrict fy, double* __restrict x, double* __restrict y,
                                    double* __restrict vx, double* __restrict vy) {
#pragma omp simd
  for (size_t i = 0; i < n; ++i) {
    vx[i] = (1 - alpha) * vx[i] + mix * fx[i];
    vy[i] = (1 - alpha) * vy[i] + mix * fy[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
  }
}

// Where FIRE's iterations run: on the calling thread, or from parallel_min
// grains on a team of OpenMP threads, each over its own block of grains (the
// blocks change no number: see relax). The team is left for a while when
// its iterations took longer than the calling thread's alone (cores taken
// by other programs), as the integrator's are (engine/block_schedule.hpp).
class FireThreads {
 public:
  explicit FireThreads(const ThreadSettings& settings) : settings_(settings) {}

  template <class Iterate>
  void run(size_t n, Iterate& iterate) {
    const int threads = omp_get_max_threads();
    if (n < settings_.parallel_min || threads < 2) return iterate(size_t{0}, n);
    // Every interval iterations, trial iterations of each kind; the faster
    // kind runs until the next trials.
    const long k = settings_.serial_fallback ? count_++ % interval : 2 * trial;
    if (k == 0) team_time_ = alone_time_ = 0.0;
    const bool team = k < trial || (k >= 2 * trial && team_time_ <= alone_time_);
    const double start = k < 2 * trial ? omp_get_wtime() : 0.0;
    if (team) {
#pragma omp parallel num_threads(threads)
      {
        const auto [lo, count] = thread_block(n);
        iterate(lo, count);
      }
    } else {
      iterate(size_t{0}, n);
    }
    if (k < 2 * trial) (team ? team_time_ : alone_time_) += omp_get_wtime() - start;
  }

 private:
  static constexpr long interval = 2000, trial = 20;
  ThreadSettings settings_;
  long count_ = 0;
  double team_time_ = 0.0, alone_time_ = 0.0;  // of this interval's trials
};

}  // namespace

RelaxResult relax(State& s, const ForceConfig& config, double load, bool piston_free, const RelaxSettings& settings) {
  // FIRE's usual constants.
  const double f_inc = 1.1, f_dec = 0.5, alpha_start = 0.1, f_alpha = 0.99;
  const int n_min = 5;
  const double dt_max = 10.0 * s.dt;

  const ForceConfig c = config.conservative();
  ForceField field(s, c);
  Neighbours nl(default_skin);
  Forces f;
  const size_t n = s.size();
  std::fill(s.vx.begin(), s.vx.end(), 0.0);
  std::fill(s.vy.begin(), s.vy.end(), 0.0);
  std::fill(s.spin.begin(), s.spin.end(), 0.0);
  s.piston.vx = s.piston.vy = 0.0;
  // A law with a contact history (a tangential spring) makes tangential
  // forces and torques: then the grains turn as well, each with (R w, tau /
  // R) beside (v, F), and the history advances at every iteration by the
  // grains' motion since the one before (FIRE has no line search: each
  // iteration is a step). Without, no grain turns and nothing is kept.
  const bool turning = field.keeps_history();
  std::vector<double> ux, uy, turn, radius;
  if (turning) {
    fit_history(s.contacts, c.law);
    ux.assign(n, 0.0);
    uy.assign(n, 0.0);
    turn.assign(n, 0.0);
    for (double d : s.diameter) radius.push_back(0.5 * d);
  }
  const Advance advance{Motion{ux.data(), uy.data(), turn.data(), 1.0, 0.0, 0.0}, &s.contacts};
  const Advance* step = turning ? &advance : nullptr;
  // Each grain's terms of the sums, computed by the thread that has the
  // grain and added up by one thread in grain order: the sums, and so every
  // number, are those of a serial loop whatever the threads.
  std::vector<double> g2(n), power_i(n), q2, spin_power;
  if (turning) {
    q2.resize(n);
    spin_power.resize(n);
  }

  double dt = s.dt, alpha = alpha_start, mix = 0.0, fp = 0.0, f2 = 0.0;
  int positive = 0;
  bool at_rest = false, overshoot = false;
  long touching = 0;
  RelaxResult result;
  FireThreads threads(settings.threads);
  for (long it = 0; it < settings.max_iterations && !at_rest; ++it) {
    if (nl.update(s, c.left_wall) && turning) nl.align(s.contacts);
    field.prepare(s, nl, f);
    touching = 0;
    // One iteration over the grains lo .. lo + count - 1, by each thread of a
    // team for its block, or by the calling thread for all; a barrier where
    // a stage reads what others wrote, and the sums and FIRE's decisions by
    // one thread (single, whose end is a barrier).
    auto iterate = [&](size_t lo, size_t count) {
      field.surface_speeds(s, f, lo, count);
#pragma omp barrier
      const size_t first_pair = nl.first_pair[lo], pairs = nl.first_pair[lo + count] - first_pair;
      const long t = field.pair_forces(s, nl, f, first_pair, pairs, step);
#pragma omp atomic
      touching += t;
#pragma omp barrier
      field.grain_forces(s, nl, f, lo, count, step);
      residual_terms(count, f.fx.data() + lo, f.fy.data() + lo, s.vx.data() + lo, s.vy.data() + lo, g2.data() + lo,
                     power_i.data() + lo);
      if (turning)
        for (size_t i = lo; i < lo + count; ++i) {
          // The motion read by this iteration's forces is used up.
          ux[i] = uy[i] = turn[i] = 0.0;
          const double q = f.torque[i] / radius[i];
          q2[i] = q * q;
          spin_power[i] = f.torque[i] * s.spin[i];
        }
#pragma omp barrier
#pragma omp single
      {
        field.finish(f, touching);
        fp = piston_free ? f.on_top.y - load : 0.0;
        double max2 = 0.0, power = fp * s.piston.vy;
        f2 = fp * fp;
        for (size_t i = 0; i < n; ++i) {
          max2 = std::max(max2, g2[i]);
          power += power_i[i];
          f2 += g2[i];
        }
        if (turning)
          for (size_t i = 0; i < n; ++i) {
            max2 = std::max(max2, q2[i]);
            power += spin_power[i];
            f2 += q2[i];
          }
        result.iterations = it;
        result.max_residual = std::sqrt(max2);
        result.piston_residual = std::fabs(fp);
        if (may_be_at_rest(f, result.max_residual, settings)) {
          set_force_scale(f, result);
          const double scale = result.force_scale;
          at_rest = scale > 0 && result.max_residual < settings.grain_limit(scale) &&
                    result.piston_residual <= settings.piston_limit(load, scale);
        }
        overshoot = !(power > 0);
        if (!at_rest) {
          if (!overshoot) {
            if (++positive > n_min) {
              dt = std::min(dt * f_inc, dt_max);
              alpha *= f_alpha;
            }
          } else {
            // Overshoot: step back half a step and stop.
            positive = 0;
            dt *= f_dec;
            alpha = alpha_start;
            s.piston.y -= 0.5 * dt * s.piston.vy;
            s.piston.vy = 0.0;
          }
          // Semi-implicit Euler, then FIRE's mixing of v towards F.
          if (piston_free) s.piston.vy += dt * fp / s.piston.mass;
        }
      }
      if (at_rest) return;
      if (turning && overshoot)
        for (size_t i = lo; i < lo + count; ++i) {
          ux[i] -= 0.5 * dt * s.vx[i];
          uy[i] -= 0.5 * dt * s.vy[i];
          turn[i] -= 0.5 * dt * s.spin[i];
          s.angle[i] -= 0.5 * dt * s.spin[i];
          s.spin[i] = 0.0;
        }
      kick_terms(count, overshoot, dt, f.fx.data() + lo, f.fy.data() + lo, s.mass.data() + lo, s.x.data() + lo,
                 s.y.data() + lo, s.vx.data() + lo, s.vy.data() + lo, g2.data() + lo);
      if (turning)
        for (size_t i = lo; i < lo + count; ++i) {
          s.spin[i] += dt * f.torque[i] / s.inertia[i];
          q2[i] = radius[i] * s.spin[i] * radius[i] * s.spin[i];
        }
#pragma omp barrier
#pragma omp single
      {
        double vnorm2 = s.piston.vy * s.piston.vy;
        for (size_t i = 0; i < n; ++i) vnorm2 += g2[i];
        if (turning)
          for (size_t i = 0; i < n; ++i) vnorm2 += q2[i];
        mix = f2 > 0 ? alpha * std::sqrt(vnorm2 / f2) : 0.0;
        if (piston_free) {
          s.piston.vy = (1 - alpha) * s.piston.vy + mix * fp;
          s.piston.y += dt * s.piston.vy;
        }
      }
      mix_and_drift(count, alpha, mix, dt, f.fx.data() + lo, f.fy.data() + lo, s.x.data() + lo, s.y.data() + lo,
                    s.vx.data() + lo, s.vy.data() + lo);
      if (turning)
        for (size_t i = lo; i < lo + count; ++i) {
          // R w' = (1 - alpha) R w + mix tau / R
          s.spin[i] = (1 - alpha) * s.spin[i] + mix * f.torque[i] / (radius[i] * radius[i]);
          s.angle[i] += dt * s.spin[i];
          ux[i] += dt * s.vx[i];
          uy[i] += dt * s.vy[i];
          turn[i] += dt * s.spin[i];
        }
    };
    threads.run(n, iterate);
  }
  result.converged = at_rest;
  if (!result.converged) set_force_scale(f, result);  // of the last iteration's forces
  std::fill(s.vx.begin(), s.vx.end(), 0.0);
  std::fill(s.vy.begin(), s.vy.end(), 0.0);
  std::fill(s.spin.begin(), s.spin.end(), 0.0);
  s.piston.vy = 0.0;
  return result;
}

std::string RelaxResult::not_at_rest(const RelaxSettings& settings, double load) const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "did not come to rest in %ld FIRE iterations (largest grain force %.3g, piston %.3g; at rest below "
                "%.3g and %.3g, ftol times the %s %.3g and the load)",
                iterations, max_residual, piston_residual, settings.grain_limit(force_scale),
                settings.piston_limit(load, force_scale),
                mean_contact_force > 0 || force_scale == 0 ? "mean contact force" : "mean wall contact force", force_scale);
  return buf;
}

}  // namespace gr
