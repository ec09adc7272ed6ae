#include "forces.hpp"

#include <algorithm>
#include <cmath>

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
  out.max_overlap = std::max(out.max_overlap, delta);
  // Moving the grain by dd changes the image overlap by 2 dd: half the pair energy.
  out.elastic_energy += 0.5 * hertz_energy(law.g, delta);
}

}  // namespace

void ForceField::compute(const State& s, const Neighbours& nl, Forces& out) const {
  const size_t n = s.size();
  out.fx.resize(n);
  out.fy.resize(n);
  out.torque.resize(n);
  const double gx = config_.gravity_x, gy = config_.gravity_y, drag = config_.drag;
  for (size_t i = 0; i < n; ++i) {
    out.fx[i] = s.mass[i] * (gx - drag * s.vx[i]);
    out.fy[i] = s.mass[i] * (gy - drag * s.vy[i]);
    out.torque[i] = 0.0;
  }
  out.on_left = out.on_right = out.on_bottom = out.on_top = WallForce{};
  out.elastic_sum = 0.0;
  out.contacts = 0;
  out.max_overlap = 0.0;
  out.elastic_energy = 0.0;

  const ContactLaw law = config_.law;
  const bool surface = config_.surface_velocity;
  const double* rad = radius_.data();
  const size_t pairs = nl.pair_i.size();
  for (size_t k = 0; k < pairs; ++k) {
    const int i = nl.pair_i[k], j = nl.pair_j[k];
    const double rx = s.x[i] - s.x[j], ry = s.y[i] - s.y[j];
    const double reach = rad[i] + rad[j];
    const double r2 = rx * rx + ry * ry;
    if (r2 >= reach * reach) continue;
    const double r = std::sqrt(r2);
    const double delta = reach - r;
    const double meff = s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]);
    const double spin_arm = surface ? rad[i] * s.spin[i] + rad[j] * s.spin[j] : 0.0;
    const ContactForce c =
        hertz_contact(law, rx, ry, r, delta, meff, s.vx[i] - s.vx[j], s.vy[i] - s.vy[j], spin_arm);
    out.fx[i] += c.fx;
    out.fy[i] += c.fy;
    out.fx[j] -= c.fx;
    out.fy[j] -= c.fy;
    out.torque[i] -= rad[i] * c.ft;
    out.torque[j] -= rad[j] * c.ft;
    out.elastic_sum += c.fn_elastic;
    out.contacts += 1;
    out.max_overlap = std::max(out.max_overlap, delta);
    out.elastic_energy += hertz_energy(law.g, delta);
  }

  for (int i : nl.near_left)
    wall_contact(law, surface, s, rad[i], i, s.x[i] - s.walls.left, 1.0, 0.0, 0.0, 0.0, out, out.on_left);
  for (int i : nl.near_right)
    wall_contact(law, surface, s, rad[i], i, s.walls.right - s.x[i], -1.0, 0.0, 0.0, 0.0, out, out.on_right);
  for (int i : nl.near_bottom)
    wall_contact(law, surface, s, rad[i], i, s.y[i] - s.walls.bottom, 0.0, 1.0, 0.0, 0.0, out, out.on_bottom);
  for (int i : nl.near_top)
    wall_contact(law, surface, s, rad[i], i, s.piston.y - s.y[i], 0.0, -1.0, s.piston.vx, s.piston.vy, out,
                 out.on_top);
}

}  // namespace gr
