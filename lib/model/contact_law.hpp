// The contact law of the paper (doc/design.md 1) as one stateless kernel, used
// for grain-grain pairs and, with the image grain, for walls.
#pragma once
#include <cmath>

namespace gr {

struct ContactLaw {
  double g;        // Hertz constant
  double gamma_n;  // normal damping
  double gamma_s;  // tangential damping
};

struct ContactForce {
  double fx, fy;  // force on grain i
  double ft;      // its component along t_hat = (-n_y, n_x); the torque on each grain is -radius * ft
  double fn_elastic;
};

// The elastic normal force g delta^(3/2) and its tangent stiffness
// d/d(delta) = (3/2) g delta^(1/2): the linearised contact (lib/linear/linearise).
inline double hertz_force(double g, double delta) { return g * delta * std::sqrt(delta); }
inline double hertz_stiffness(double g, double delta) { return 1.5 * g * std::sqrt(delta); }

// The damping coefficients of a contact at separation r (|r_ij|, not a unit
// vector: doc/design.md 1): the normal and tangential forces are minus these
// times the normal and contact-point tangential relative speeds.
inline double normal_damping(ContactLaw law, double meff, double r) { return law.gamma_n * meff * r; }
inline double tangential_damping(ContactLaw law, double meff, double r) { return law.gamma_s * meff * r; }

// Grain i at R_i, j at R_j; (rx, ry) = R_i - R_j, r its length, delta the
// overlap, meff the reduced mass, (vx, vy) = v_i - v_j, and spin_arm =
// R_i w_i + R_j w_j (0 for the centre-velocity reading).
//   F^el = g delta^(3/2) n_hat
//   F^n  = -gamma_n meff (r_ij . v_ij) n_hat        (r_ij not a unit vector)
//   F^t  = -gamma_s meff (t_ij . v_c)  t_hat        v_c: surface velocity at the contact
inline ContactForce hertz_contact(ContactLaw law, double rx, double ry, double r, double delta, double meff,
                                  double vx, double vy, double spin_arm) {
  const double inv_r = 1.0 / r;
  const double nx = rx * inv_r, ny = ry * inv_r;
  const double vn = nx * vx + ny * vy;
  const double vt = nx * vy - ny * vx - spin_arm;
  const double fel = hertz_force(law.g, delta);
  const double fn = fel - normal_damping(law, meff, r) * vn;
  const double ft = -tangential_damping(law, meff, r) * vt;
  return {fn * nx - ft * ny, fn * ny + ft * nx, ft, fel};
}

// Elastic energy stored in a contact of overlap delta: the integral of g delta^(3/2).
inline double hertz_energy(double g, double delta) { return 0.4 * g * delta * delta * std::sqrt(delta); }

}  // namespace gr
