// The paper's contact law (doc/design.md 1), the default: the Hertz normal
// force g delta^(3/2), viscous normal and tangential damping, no tangential
// spring and no Coulomb limit. A contact law is a type with the members
// this one has; model/contact_law.hpp lists the laws, and the engine's
// loops are templates over them (as HOOMD-blue's pair loop is over its
// evaluators), so that the hot loop inlines the law it runs.
#pragma once
#include <cmath>
#include <string>

namespace gr {

// How the tangential damping sees the relative velocity (doc/design.md 1).
enum class TangentialVelocity {
  surface,  // of the two surfaces at the contact point, spins included (default)
  centre,   // of the two centres, the paper's literal reading
};
std::string to_string(TangentialVelocity t);
TangentialVelocity tangential_from_string(const std::string& s);  // throws std::invalid_argument

// One contact as a law sees it: grain i at R_i, j at R_j (or the image of
// i across a wall).
struct Contact {
  double rx, ry, r;  // R_i - R_j and its length (not a unit vector: doc/design.md 1)
  double delta;      // the overlap, 0 when apart
  double meff;       // the reduced mass
  double vx, vy;     // v_i - v_j
  double spin_arm;   // R_i w_i + R_j w_j; 0 for the centre-velocity reading
  // For a law with contact history (model/contact_history.hpp): how far i
  // moved against j since the history last advanced, (ux, uy) = u_i - u_j
  // and u_arm = R_i dtheta_i + R_j dtheta_j; zero in a diagnostic evaluation.
  double ux = 0.0, uy = 0.0, u_arm = 0.0;
};

// What a law gives for a contact.
struct ContactForce {
  double fx, fy;   // force on grain i
  double ft;       // its component along t_hat = (-n_y, n_x); the torque on each grain is -radius * ft
  double fn;       // the elastic normal force (the "contact force" of the summaries)
  double energy;   // the elastic energy stored in the contact
};

// The contact linearised about a static state (lib/linear/linearise): the
// normal tangent stiffness and elastic force, the tangential stiffness on
// the contact point's slip, the normal and tangential damping coefficients.
struct LinearContact {
  double kn, fn, kt, cn, ct;
};

struct HertzLaw {
  static constexpr const char* name = "hertz";
  static constexpr int history = 0;  // numbers kept per contact between steps
  double g = 10.0;        // Hertz constant
  double gamma_n = 0.1;   // normal damping
  double gamma_s = 0.1;   // tangential damping
  TangentialVelocity tangential = TangentialVelocity::surface;

  // The numerical parameters as a state stores them: f(name, unit, value)
  // for each, value a reference into law (const or not).
  template <class Self, class F> static void parameters(Self& law, F&& f) {
    f("hertz_g", "f0/a0^(3/2)", law.g);
    f("gamma_n", "1/(a0.t0)", law.gamma_n);
    f("gamma_s", "1/(a0.t0)", law.gamma_s);
  }
  // Throws data_error naming source unless the parameters make a law.
  void check(const std::string& source) const;
  // The same law without velocity-dependent forces (minimisers, energies).
  HertzLaw conservative() const {
    HertzLaw l = *this;
    l.gamma_n = l.gamma_s = 0.0;
    return l;
  }
  // Whether the spins enter the tangential relative velocity.
  bool spins() const { return tangential == TangentialVelocity::surface; }

  // The elastic normal force g delta^(3/2), its tangent stiffness
  // (3/2) g delta^(1/2) and the energy, its integral.
  double normal_force(double delta) const { return g * delta * std::sqrt(delta); }
  double normal_stiffness(double delta) const { return 1.5 * g * std::sqrt(delta); }
  double normal_energy(double delta) const { return 0.4 * g * delta * delta * std::sqrt(delta); }
  // The damping coefficients at separation r (|r_ij|, not a unit vector):
  // the forces are minus these times the normal and contact-point
  // tangential relative speeds.
  double normal_damping(double meff, double r) const { return gamma_n * meff * r; }
  double tangential_damping(double meff, double r) const { return gamma_s * meff * r; }

  // The stiffness that sets the time step: of the stiffest oscillation of a
  // contact at overlap delta, as a spring between the two reduced masses.
  double step_stiffness(double delta) const { return normal_stiffness(delta); }
  // The largest overlap of a head-on impact at relative speed v between
  // grains of reduced mass meff: delta_max = (5 meff v^2 / 4 g)^(2/5) (doc/design.md 5).
  double impact_depth(double meff, double v) const { return std::pow(5 * meff * v * v / (4 * g), 0.4); }

  //   F^el = g delta^(3/2) n_hat
  //   F^n  = -gamma_n meff (r_ij . v_ij) n_hat        (r_ij not a unit vector)
  //   F^t  = -gamma_s meff (t_ij . v_c)  t_hat        v_c: surface velocity at the contact
  // The history pointer is for laws that keep one; advance says whether a
  // step may change it (never in a diagnostic evaluation).
  template <bool advance>
  ContactForce evaluate(const Contact& c, double* /*history*/) const {
    const Resolved q = resolve(c);
    return q.force(-tangential_damping(c.meff, c.r) * q.vt, normal_energy(c.delta));
  }

  // What a law built on this one starts from: the contact's normal n_hat,
  // its tangential relative speed at the contact point, and the normal
  // force, elastic and with its damping; and the force on grain i of
  // normal component fn and tangential ft.
  struct Resolved {
    double nx, ny, vt, fel, fn;
    ContactForce force(double ft, double energy) const { return {fn * nx - ft * ny, fn * ny + ft * nx, ft, fel, energy}; }
  };
  Resolved resolve(const Contact& c) const {
    const double inv_r = 1.0 / c.r;
    const double nx = c.rx * inv_r, ny = c.ry * inv_r;
    const double vn = nx * c.vx + ny * c.vy;
    const double vt = nx * c.vy - ny * c.vx - c.spin_arm;
    const double fel = normal_force(c.delta);
    return {nx, ny, vt, fel, fel - normal_damping(c.meff, c.r) * vn};
  }

  LinearContact linear(const Contact& c, const double* /*history*/) const {
    return {normal_stiffness(c.delta), normal_force(c.delta), 0.0, normal_damping(c.meff, c.r),
            tangential_damping(c.meff, c.r)};
  }

  // LAMMPS' pair_style granular words for a contact that LAMMPS sees with
  // effective radius reff and overlap ours / overlap_scale (1 for a pair, 2
  // for a wall: our image pair overlaps twice the grain's penetration), and
  // whose damping length |r_ij| at contact is length: gr-export(1).
  std::string lammps(double reff, double overlap_scale, double length) const;
  // Its parts that other laws share: LAMMPS' k_n for such a contact, the
  // words of the normal force and damping, and LAMMPS' x_gamma_t.
  double lammps_stiffness(double reff, double overlap_scale) const;
  std::string lammps_normal(double reff, double overlap_scale, double length) const;
  double lammps_damping_ratio() const { return gamma_n > 0 ? gamma_s / gamma_n : 0.0; }
  // Why LAMMPS cannot reproduce the law, or "".
  std::string lammps_refusal() const;
  // Comment lines for the LAMMPS input: how its coefficients are ours.
  std::string lammps_comment() const;
};

// A number for a LAMMPS input: every digit.
std::string lammps_number(double v);

}  // namespace gr
