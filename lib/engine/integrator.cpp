#include "engine/integrator.hpp"
#include "engine/clones.hpp"

#include <cmath>

namespace gr {

Integrator::Integrator(State& s, const ForceConfig& config, const PistonLoad& load, PistonFreedom freedom,
                       double skin, ThreadSettings threads)
    : s_(s), field_(s, config), nl_(skin), load_(load), freedom_(freedom), schedule_(threads) {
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
GR_VECTOR_CLONES void kick_drift_predict(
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
GR_VECTOR_CLONES void half_kick(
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

double Integrator::drift(size_t lo, size_t count) {
  const double dt = s_.dt, h = 0.5 * dt;
  kick_drift_predict(count, h, dt, forces_.fx.data() + lo, forces_.fy.data() + lo, forces_.torque.data() + lo,
                     inv_mass_.data() + lo, inv_inertia_.data() + lo, s_.vx.data() + lo, s_.vy.data() + lo,
                     s_.spin.data() + lo, s_.x.data() + lo, s_.y.data() + lo, s_.angle.data() + lo,
                     half_vx_.data() + lo, half_vy_.data() + lo, half_spin_.data() + lo);
  field_.surface_speeds(s_, forces_, lo, count);
  return nl_.displacement2(s_, lo, count);
}

bool Integrator::stale(double max2) { return nl_.stale(s_, field_.config().left_wall, max2); }

void Integrator::rebuild() {
  nl_.build(s_, field_.config().left_wall);
  if (field_.keeps_history()) nl_.align(s_.contacts);
  field_.prepare(s_, nl_, forces_);
}

// A law with history advances it in the pair and grain forces, once a step,
// by the step's motion.
Advance Integrator::step_advance() {
  const double dt = s_.dt;
  return {{half_vx_.data(), half_vy_.data(), half_spin_.data(), dt, freedom_.x ? dt * half_piston_vx_ : 0.0,
           freedom_.y ? dt * half_piston_vy_ : 0.0},
          &s_.contacts};
}

long Integrator::pair_forces(size_t first, size_t count) {
  const Advance step = step_advance();
  return field_.pair_forces(s_, nl_, forces_, first, count, field_.keeps_history() ? &step : nullptr);
}

void Integrator::kick(size_t lo, size_t count) {
  const Advance step = step_advance();
  field_.grain_forces(s_, nl_, forces_, lo, count, field_.keeps_history() ? &step : nullptr);
  const double h = 0.5 * s_.dt;
  half_kick(count, h, forces_.fx.data() + lo, forces_.fy.data() + lo, forces_.torque.data() + lo,
            inv_mass_.data() + lo, inv_inertia_.data() + lo, half_vx_.data() + lo, half_vy_.data() + lo,
            half_spin_.data() + lo, s_.vx.data() + lo, s_.vy.data() + lo, s_.spin.data() + lo);
}

void Integrator::drift_piston() {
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
  const long contacts = schedule_.step(s_.size(), nl_, *this);
  field_.finish(forces_, contacts);
  piston_force();
  const double h = 0.5 * s_.dt;
  Piston& p = s_.piston;
  if (freedom_.x) p.vx = half_piston_vx_ + h * piston_fx_ / p.mass;
  if (freedom_.y) p.vy = half_piston_vy_ + h * piston_fy_ / p.mass;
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

}  // namespace gr
