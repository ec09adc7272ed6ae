#include "engine/minimise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "engine/neighbours.hpp"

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

  double dt = s.dt, alpha = alpha_start;
  int positive = 0;
  RelaxResult result;
  for (long it = 0; it < settings.max_iterations; ++it) {
    const bool rebuilt = nl.update(s, c.left_wall);
    if (turning) {
      if (rebuilt) nl.align(s.contacts);
      field.compute(s, nl, f, Motion{ux.data(), uy.data(), turn.data(), 1.0, 0.0, 0.0});
      std::fill(ux.begin(), ux.end(), 0.0);
      std::fill(uy.begin(), uy.end(), 0.0);
      std::fill(turn.begin(), turn.end(), 0.0);
    } else {
      field.compute(s, nl, f);
    }
    const double fp = piston_free ? f.on_top.y - load : 0.0;

    double max2 = 0.0, power = fp * s.piston.vy, f2 = fp * fp;
    for (size_t i = 0; i < n; ++i) {
      const double g2 = f.fx[i] * f.fx[i] + f.fy[i] * f.fy[i];
      max2 = std::max(max2, g2);
      power += f.fx[i] * s.vx[i] + f.fy[i] * s.vy[i];
      f2 += g2;
    }
    if (turning)
      for (size_t i = 0; i < n; ++i) {
        const double q = f.torque[i] / radius[i];
        max2 = std::max(max2, q * q);
        power += f.torque[i] * s.spin[i];
        f2 += q * q;
      }
    result.iterations = it;
    result.max_residual = std::sqrt(max2);
    result.piston_residual = std::fabs(fp);
    result.mean_contact_force = f.mean_contact_force();
    // Grain-grain contacts set the scale wherever there are any (every
    // packing); without them the walls' contacts do.
    result.force_scale = f.contacts > 0 ? result.mean_contact_force : mean_wall_force(f);
    const double scale = result.force_scale;
    if (scale > 0 && result.max_residual < settings.grain_limit(scale) &&
        result.piston_residual <= settings.piston_limit(load, scale)) {
      result.converged = true;
      break;
    }

    if (power > 0) {
      if (++positive > n_min) {
        dt = std::min(dt * f_inc, dt_max);
        alpha *= f_alpha;
      }
    } else {
      // Overshoot: step back half a step and stop.
      positive = 0;
      dt *= f_dec;
      alpha = alpha_start;
      for (size_t i = 0; i < n; ++i) {
        if (turning) {
          ux[i] -= 0.5 * dt * s.vx[i];
          uy[i] -= 0.5 * dt * s.vy[i];
          turn[i] -= 0.5 * dt * s.spin[i];
          s.angle[i] -= 0.5 * dt * s.spin[i];
          s.spin[i] = 0.0;
        }
        s.x[i] -= 0.5 * dt * s.vx[i];
        s.y[i] -= 0.5 * dt * s.vy[i];
        s.vx[i] = s.vy[i] = 0.0;
      }
      s.piston.y -= 0.5 * dt * s.piston.vy;
      s.piston.vy = 0.0;
    }

    // Semi-implicit Euler, then FIRE's mixing of v towards F.
    for (size_t i = 0; i < n; ++i) {
      s.vx[i] += dt * f.fx[i] / s.mass[i];
      s.vy[i] += dt * f.fy[i] / s.mass[i];
    }
    if (turning)
      for (size_t i = 0; i < n; ++i) s.spin[i] += dt * f.torque[i] / s.inertia[i];
    if (piston_free) s.piston.vy += dt * fp / s.piston.mass;
    double vnorm2 = s.piston.vy * s.piston.vy;
    for (size_t i = 0; i < n; ++i) vnorm2 += s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
    if (turning)
      for (size_t i = 0; i < n; ++i) vnorm2 += radius[i] * s.spin[i] * radius[i] * s.spin[i];
    const double mix = f2 > 0 ? alpha * std::sqrt(vnorm2 / f2) : 0.0;
    for (size_t i = 0; i < n; ++i) {
      s.vx[i] = (1 - alpha) * s.vx[i] + mix * f.fx[i];
      s.vy[i] = (1 - alpha) * s.vy[i] + mix * f.fy[i];
      s.x[i] += dt * s.vx[i];
      s.y[i] += dt * s.vy[i];
    }
    if (turning)
      for (size_t i = 0; i < n; ++i) {
        // R w' = (1 - alpha) R w + mix tau / R
        s.spin[i] = (1 - alpha) * s.spin[i] + mix * f.torque[i] / (radius[i] * radius[i]);
        s.angle[i] += dt * s.spin[i];
        ux[i] += dt * s.vx[i];
        uy[i] += dt * s.vy[i];
        turn[i] += dt * s.spin[i];
      }
    if (piston_free) {
      s.piston.vy = (1 - alpha) * s.piston.vy + mix * fp;
      s.piston.y += dt * s.piston.vy;
    }
  }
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
