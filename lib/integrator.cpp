#include "integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "error.hpp"

namespace gr {

Integrator::Integrator(State& s, const ForceConfig& config, const PistonLoad& load, PistonFreedom freedom,
                       double skin)
    : s_(s), field_(s, config), nl_(skin), load_(load), freedom_(freedom) {
  if (!freedom_.x) s_.piston.vx = 0.0;
  if (!freedom_.y) s_.piston.vy = 0.0;
  nl_.build(s_, config.left_wall);
  evaluate();
}

void Integrator::evaluate() {
  field_.compute(s_, nl_, forces_);
  piston_fx_ = load_.fx(s_.time) + forces_.on_top.x;
  piston_fy_ = load_.fy(s_.time) + forces_.on_top.y;
}

void Integrator::step() {
  const double dt = s_.dt, h = 0.5 * dt;
  const size_t n = s_.size();
  double* x = s_.x.data();
  double* y = s_.y.data();
  double* vx = s_.vx.data();
  double* vy = s_.vy.data();
  double* angle = s_.angle.data();
  double* spin = s_.spin.data();
  const double* m = s_.mass.data();
  const double* inertia = s_.inertia.data();
  for (size_t i = 0; i < n; ++i) {
    vx[i] += h * forces_.fx[i] / m[i];
    vy[i] += h * forces_.fy[i] / m[i];
    spin[i] += h * forces_.torque[i] / inertia[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    angle[i] += dt * spin[i];
  }
  Piston& p = s_.piston;
  if (freedom_.x) {
    p.vx += h * piston_fx_ / p.mass;
    p.x += dt * p.vx;
  }
  if (freedom_.y) {
    p.vy += h * piston_fy_ / p.mass;
    p.y += dt * p.vy;
  }
  s_.time += dt;
  nl_.update(s_, field_.config().left_wall);
  evaluate();
  for (size_t i = 0; i < n; ++i) {
    vx[i] += h * forces_.fx[i] / m[i];
    vy[i] += h * forces_.fy[i] / m[i];
    spin[i] += h * forces_.torque[i] / inertia[i];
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
  double e = kinetic_energy() + forces_.elastic_energy;
  for (size_t i = 0; i < s_.size(); ++i) e -= s_.mass[i] * (c.gravity_x * s_.x[i] + c.gravity_y * s_.y[i]);
  if (freedom_.y) e += load_.p * s_.piston.y;
  return e;
}

double stable_dt(const State& s, double min_overlap) {
  Neighbours nl(0.0);
  nl.build(s, true);
  Forces f;
  ForceField(s, ForceConfig::of(s).conservative()).compute(s, nl, f);
  // The floor keeps the step finite for a state with no contact at all.
  const double delta = std::max({f.max_overlap, min_overlap, 1e-6});
  const double m_small = *std::min_element(s.mass.begin(), s.mass.end());
  const double stiffness = 1.5 * s.model.hertz_g * std::sqrt(delta);
  const double period = 2.0 * M_PI * std::sqrt(0.5 * m_small / stiffness);
  return period / 40.0;
}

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
