#include "integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "error.hpp"
#include "parallel.hpp"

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
  nl_.build(s_, config.left_wall);
  evaluate();
}

void Integrator::evaluate() {
  field_.compute(s_, nl_, forces_);
  // nowait: only the piston's last half-kick, after the team, reads these.
#pragma omp single nowait
  {
    piston_fx_ = load_.fx(s_.time) + forces_.on_top.x;
    piston_fy_ = load_.fy(s_.time) + forces_.on_top.y;
  }
}

namespace {

// Half a kick: v += (dt/2) F / m, w += (dt/2) T / I; then, if dt > 0, a drift
// by dt at the kicked velocities.
__attribute__((target_clones("avx2", "default"))) void kick_drift(
    size_t n, double h, double dt, const double* __restrict fx, const double* __restrict fy,
    const double* __restrict tq, const double* __restrict inv_m, const double* __restrict inv_i,
    double* __restrict vx, double* __restrict vy, double* __restrict spin, double* __restrict x,
    double* __restrict y, double* __restrict angle) {
#pragma omp simd
  for (size_t i = 0; i < n; ++i) {
    vx[i] += h * fx[i] * inv_m[i];
    vy[i] += h * fy[i] * inv_m[i];
    spin[i] += h * tq[i] * inv_i[i];
  }
  if (dt == 0.0) return;
#pragma omp simd
  for (size_t i = 0; i < n; ++i) {
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    angle[i] += dt * spin[i];
  }
}

}  // namespace

void Integrator::step() {
  const double dt = s_.dt, h = 0.5 * dt;
  const size_t n = s_.size();
  auto kick = [&](size_t lo, size_t count, double drift) {
    kick_drift(count, h, drift, forces_.fx.data() + lo, forces_.fy.data() + lo, forces_.torque.data() + lo,
               inv_mass_.data() + lo, inv_inertia_.data() + lo, s_.vx.data() + lo, s_.vy.data() + lo,
               s_.spin.data() + lo, s_.x.data() + lo, s_.y.data() + lo, s_.angle.data() + lo);
  };
  Piston& p = s_.piston;
  auto move_piston = [&] {
    if (freedom_.x) {
      p.vx += h * piston_fx_ / p.mass;
      p.x += dt * p.vx;
    }
    if (freedom_.y) {
      p.vy += h * piston_fy_ / p.mass;
      p.y += dt * p.vy;
    }
    s_.time += dt;
  };
  if (n < field_.config().parallel_min) {
    kick(0, n, dt);
    move_piston();
    nl_.update(s_, field_.config().left_wall, field_.config().parallel_min);
    evaluate();
    kick(0, n, 0.0);
  } else {
    // One team for the whole step: forking per loop cost more than the
    // loops at 10^4 grains. The shared steps run once (single), and an
    // exception leaves the team first.
    double max2 = 0.0;
    std::exception_ptr failure;
#pragma omp parallel
    {
      const auto [lo, count] = thread_block(n);
      kick(lo, count, dt);
      const double m = nl_.displacement2(s_, lo, count);
#pragma omp critical
      max2 = std::max(max2, m);
#pragma omp barrier
#pragma omp single
      {
        move_piston();
        try {
          nl_.update_given(s_, field_.config().left_wall, max2);
        } catch (...) {
          failure = std::current_exception();
        }
      }
      if (!failure) {
        evaluate();
        kick(lo, count, 0.0);
      }
    }
    if (failure) std::rethrow_exception(failure);
  }
  if (freedom_.x) p.vx += h * piston_fx_ / p.mass;
  if (freedom_.y) p.vy += h * piston_fy_ / p.mass;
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
  const double stiffness = 1.5 * s.model.hertz_g * std::sqrt(delta);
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
