#include "engine/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "base/error.hpp"
#include "engine/parallel.hpp"

namespace gr {

Integrator::Integrator(State& s, const ForceConfig& config, const PistonLoad& load, PistonFreedom freedom,
                       double skin)
    : s_(s), field_(s, config), nl_(skin), load_(load), freedom_(freedom) {
  if (!freedom_.x) s_.piston.vx = 0.0;
  if (!freedom_.y) s_.piston.vy = 0.0;
  // Multiplying by inverses, not dividing, keeps the divider out of the
  // per-grain loops.
  for (size_t i = 0; i < s_.size(); ++i) {
    inv_mass_.push_back(1.0 / s_.mass[i]);
    inv_inertia_.push_back(1.0 / s_.inertia[i]);
  }
  half_vx_.resize(s_.size());
  half_vy_.resize(s_.size());
  half_spin_.resize(s_.size());
  nl_.build(s_, config.left_wall);
  if (field_.keeps_history()) {
    fit_history(s_.contacts, config.law);
    nl_.align(s_.contacts);
  }
  evaluate();
}

void Integrator::evaluate() {
  field_.compute(s_, nl_, forces_);
  piston_force();
}

void Integrator::piston_force() {
  piston_fx_ = load_.fx(s_.time) + forces_.on_top.x;
  piston_fy_ = load_.fy(s_.time) + forces_.on_top.y;
}

namespace {

// The first half of a step: the half-kicked velocities vh = v + (dt/2) F / m
// (and w), kept in (hvx, hvy, hspin); the drift by dt at vh; and into v the
// forward prediction vh + (dt/2) F / m of the velocity at the end of the step,
// which the velocity-dependent forces of the new positions read.
__attribute__((target_clones("avx2", "default"))) void kick_drift_predict(
    size_t n, double h, double dt, const double* __restrict fx, const double* __restrict fy,
    const double* __restrict tq, const double* __restrict inv_m, const double* __restrict inv_i,
    double* __restrict vx, double* __restrict vy, double* __restrict spin, double* __restrict x,
    double* __restrict y, double* __restrict angle, double* __restrict hvx, double* __restrict hvy,
    double* __restrict hspin) {
#pragma omp simd
  for (size_t i = 0; i < n; ++i) {
    const double ax = h * fx[i] * inv_m[i], ay = h * fy[i] * inv_m[i], at = h * tq[i] * inv_i[i];
    hvx[i] = vx[i] + ax;
    hvy[i] = vy[i] + ay;
    hspin[i] = spin[i] + at;
    x[i] += dt * hvx[i];
    y[i] += dt * hvy[i];
    angle[i] += dt * hspin[i];
    vx[i] = hvx[i] + ax;
    vy[i] = hvy[i] + ay;
    spin[i] = hspin[i] + at;
  }
}

// The second half kick, from the kept half-step velocities: v = vh + (dt/2) F / m.
__attribute__((target_clones("avx2", "default"))) void kick(
    size_t n, double h, const double* __restrict fx, const double* __restrict fy, const double* __restrict tq,
    const double* __restrict inv_m, const double* __restrict inv_i, const double* __restrict hvx,
    const double* __restrict hvy, const double* __restrict hspin, double* __restrict vx, double* __restrict vy,
    double* __restrict spin) {
#pragma omp simd
  for (size_t i = 0; i < n; ++i) {
    vx[i] = hvx[i] + h * fx[i] * inv_m[i];
    vy[i] = hvy[i] + h * fy[i] * inv_m[i];
    spin[i] = hspin[i] + h * tq[i] * inv_i[i];
  }
}

}  // namespace

// Advances the grains lo .. lo + count - 1 by one step. Called by the calling
// thread alone for all grains (barrier, single and master then bind to no
// team and cost nothing), or by every thread of a team for its block, with a
// barrier only where a stage reads what other threads wrote: the drifted
// positions and surface speeds, then the pair forces. The rare rebuild runs
// on one thread; an exception is kept in totals, not thrown out of a team.
void Integrator::advance_block(size_t lo, size_t count, StepTotals& totals, double* busy) {
  // The time this thread works, waits left out, when a team balances its
  // blocks (busy non-null).
  double mark = busy ? omp_get_wtime() : 0.0, worked = 0.0;
  auto work_done = [&] {
    if (busy) worked += omp_get_wtime() - mark;
  };
  auto work_starts = [&] {
    if (busy) mark = omp_get_wtime();
  };
  const double dt = s_.dt, h = 0.5 * dt;
  kick_drift_predict(count, h, dt, forces_.fx.data() + lo, forces_.fy.data() + lo, forces_.torque.data() + lo,
                     inv_mass_.data() + lo, inv_inertia_.data() + lo, s_.vx.data() + lo, s_.vy.data() + lo,
                     s_.spin.data() + lo, s_.x.data() + lo, s_.y.data() + lo, s_.angle.data() + lo,
                     half_vx_.data() + lo, half_vy_.data() + lo, half_spin_.data() + lo);
  field_.surface_speeds(s_, forces_, lo, count);
  const double m = nl_.displacement2(s_, lo, count);
#pragma omp critical
  totals.max2 = std::max(totals.max2, m);
#pragma omp master
  move_piston();
  work_done();
#pragma omp barrier
  work_starts();
  // Every thread takes the same decision, and all have taken it (the
  // barrier) before the rebuild changes what it reads.
  const bool left_wall = field_.config().left_wall;
  if (nl_.stale(s_, left_wall, totals.max2)) {
#pragma omp barrier
#pragma omp single
    try {
      nl_.build(s_, left_wall);
      if (field_.keeps_history()) nl_.align(s_.contacts);
      field_.prepare(s_, nl_, forces_);
    } catch (...) {
      totals.failure = std::current_exception();
    }
  }
  if (totals.failure) return;
  // The pairs whose first grain is in this block: their forces are summed
  // mostly by this thread, from its own cache.
  const size_t first_pair = nl_.first_pair[lo], pairs = nl_.first_pair[lo + count] - first_pair;
  // A law with history advances it here, once a step, by the step's motion:
  // the half-step velocities that drifted the grains (and the piston).
  const Advance step{{half_vx_.data(), half_vy_.data(), half_spin_.data(), dt, freedom_.x ? dt * half_piston_vx_ : 0.0,
                      freedom_.y ? dt * half_piston_vy_ : 0.0},
                     &s_.contacts};
  const Advance* advance = field_.keeps_history() ? &step : nullptr;
  const long touching = field_.pair_forces(s_, nl_, forces_, first_pair, pairs, advance);
#pragma omp atomic
  totals.contacts += touching;
  work_done();
#pragma omp barrier
  work_starts();
  field_.grain_forces(s_, nl_, forces_, lo, count, advance);
  kick(count, h, forces_.fx.data() + lo, forces_.fy.data() + lo, forces_.torque.data() + lo, inv_mass_.data() + lo,
       inv_inertia_.data() + lo, half_vx_.data() + lo, half_vy_.data() + lo, half_spin_.data() + lo,
       s_.vx.data() + lo, s_.vy.data() + lo, s_.spin.data() + lo);
  work_done();
  if (busy) *busy += worked;  // once: the threads' entries share a cache line
}

void Integrator::move_piston() {
  const double dt = s_.dt, h = 0.5 * dt;
  Piston& p = s_.piston;
  // As the grains': half kick, drift, and the predicted end-of-step velocity.
  if (freedom_.x) {
    half_piston_vx_ = p.vx + h * piston_fx_ / p.mass;
    p.x += dt * half_piston_vx_;
    p.vx = half_piston_vx_ + h * piston_fx_ / p.mass;
  }
  if (freedom_.y) {
    half_piston_vy_ = p.vy + h * piston_fy_ / p.mass;
    p.y += dt * half_piston_vy_;
    p.vy = half_piston_vy_ + h * piston_fy_ / p.mass;
  }
  s_.time += dt;
}

void Integrator::step() {
  const size_t n = s_.size();
  StepTotals totals;
  // One team for the whole step from parallel_min grains: forking per loop
  // cost more than the loops at 10^4. Else, and with one thread, no OpenMP
  // region at all (even a team of one costs ~2 us to fork here, a fifth of a
  // step at N = 700).
  const size_t threads = static_cast<size_t>(omp_get_max_threads());
  if (n >= field_.config().parallel_min && threads > 1 && serial_steps_ == 0) {
    if (block_start_.size() != threads + 1) {
      block_start_.resize(threads + 1);
      for (size_t t = 0; t <= threads; ++t) block_start_[t] = n * t / threads;
      block_busy_.assign(threads, 0.0);
      balance_countdown_ = balance_interval;
    }
    if (balance_countdown_ == balance_interval) interval_start_ = omp_get_wtime();
#pragma omp parallel num_threads(threads)
    {
      const size_t t = static_cast<size_t>(omp_get_thread_num());
      if (static_cast<size_t>(omp_get_num_threads()) == threads) {
        advance_block(block_start_[t], block_start_[t + 1] - block_start_[t], totals, &block_busy_[t]);
      } else {  // a smaller team than asked for: equal blocks, this step
        const auto [lo, count] = thread_block(n);
        advance_block(lo, count, totals, nullptr);
      }
    }
    if (--balance_countdown_ == 0) balance_blocks();
  } else {
    if (serial_steps_ > 0) --serial_steps_;
    advance_block(0, n, totals, nullptr);
  }
  if (totals.failure) std::rethrow_exception(totals.failure);
  field_.finish(forces_, totals.contacts);
  piston_force();
  const double h = 0.5 * s_.dt;
  Piston& p = s_.piston;
  if (freedom_.x) p.vx = half_piston_vx_ + h * piston_fx_ / p.mass;
  if (freedom_.y) p.vy = half_piston_vy_ + h * piston_fy_ / p.mass;
}

void Integrator::balance_blocks() {
  balance_countdown_ = balance_interval;
  const size_t threads = block_busy_.size(), n = s_.size();
  // A team that took twice as long as its threads worked in all was beaten
  // by one thread, by far: the cores are taken by others (two sweeps side by
  // side, each with a thread per core, ran 30x slower than serial here, the
  // threads waiting at barriers for ones the system had put aside). Then go
  // on alone for a while, twice as long at each failed try. (Twice: a
  // thread held up for a few ms made one interval in six 1.5x slower.)
  double worked = 0.0;
  for (double b : block_busy_) worked += b;
  if (field_.config().serial_fallback && omp_get_wtime() - interval_start_ > 2.0 * worked) {
    serial_steps_ = serial_backoff_;
    serial_backoff_ = std::min(2 * serial_backoff_, max_serial_backoff);
    return block_busy_.assign(threads, 0.0);
  }
  serial_backoff_ = min_serial_backoff;
  // Each thread's share of the grains in proportion to its speed (grains per
  // second of work), none below a quarter of an equal share, so that a thread
  // held up for a while does not lose its block for good.
  std::vector<double> share(threads);
  double total = 0.0;
  for (size_t t = 0; t < threads; ++t) {
    if (block_busy_[t] <= 0.0) return block_busy_.assign(threads, 0.0);
    share[t] = static_cast<double>(block_start_[t + 1] - block_start_[t]) / block_busy_[t];
    total += share[t];
  }
  double sum = 0.0;
  for (double& v : share) sum += v = std::max(v / total, 0.25 / static_cast<double>(threads));
  // Blocks halfway from the present ones to those shares: the speeds are noisy.
  double target = 0.0;
  for (size_t t = 1; t < threads; ++t) {
    target += static_cast<double>(n) * share[t - 1] / sum;
    const double start = 0.5 * (static_cast<double>(block_start_[t]) + target);
    block_start_[t] = std::clamp(static_cast<size_t>(start), block_start_[t - 1], n);
  }
  block_busy_.assign(threads, 0.0);
}

double Integrator::kinetic_energy() const {
  double e = 0.0;
  for (size_t i = 0; i < s_.size(); ++i)
    e += 0.5 * (s_.mass[i] * (s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i]) + s_.inertia[i] * s_.spin[i] * s_.spin[i]);
  return e + 0.5 * s_.piston.mass * (s_.piston.vx * s_.piston.vx + s_.piston.vy * s_.piston.vy);
}

double Integrator::total_energy() const {
  const ForceConfig& c = field_.config();
  double e = kinetic_energy() + field_.elastic_energy(s_, nl_);
  for (size_t i = 0; i < s_.size(); ++i) e -= s_.mass[i] * (c.gravity_x * s_.x[i] + c.gravity_y * s_.y[i]);
  if (freedom_.y) e += load_.p * s_.piston.y;
  return e;
}

double contact_period(const State& s, double min_overlap) {
  Neighbours nl(0.0);
  nl.build(s, true);
  Forces f;
  ForceField(s, ForceConfig::of(s).conservative()).compute(s, nl, f);
  // The floor keeps the step finite for a state with no contact at all.
  const double delta = std::max({f.max_overlap(), min_overlap, 1e-6});
  const double m_small = *std::min_element(s.mass.begin(), s.mass.end());
  const double stiffness = std::visit([&](const auto& law) { return law.step_stiffness(delta); }, s.model.law);
  return 2.0 * M_PI * std::sqrt(0.5 * m_small / stiffness);
}

double stable_dt(const State& s, double min_overlap) { return contact_period(s, min_overlap) / 40.0; }

double drive_dt(const State& s) { return contact_period(s, 0.0) / drive_steps_per_period; }

}  // namespace gr

namespace gr {

void check_bounded(const State& s, bool left_wall) {
  auto fail = [&](size_t i, const char* what) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "unstable run: grain %zu %s at t = %.6g (dt = %.3g); try a smaller --dt", i, what,
                  s.time, s.dt);
    throw simulation_error(buf);
  };
  for (size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s.x[i] + s.y[i] + s.vx[i] + s.vy[i] + s.spin[i])) fail(i, "is not finite");
    const double d = s.diameter[i];
    if ((left_wall && s.x[i] < s.walls.left - d) || s.x[i] > s.walls.right + d || s.y[i] < s.walls.bottom - d ||
        s.y[i] > s.piston.y + d)
      fail(i, "left the box");
  }
  if (!std::isfinite(s.piston.y + s.piston.vy + s.piston.x + s.piston.vx)) fail(0, "(the piston) is not finite");
}

}  // namespace gr
