// Coulomb friction, the Cundall-Strack law (Cundall and Strack, Geotechnique
// 29, 47 (1979)) with a Hertz-Mindlin style stiffness (doc/design.md 1): the
// paper's normal law and both dampings (model/hertz_law.hpp), and on each
// contact a tangential spring on the slip of the contact point, of
// stiffness k_t = RATIO (3/2) g delta^(1/2), RATIO times the normal tangent
// stiffness (Mindlin's k_t / k_n = 2 (1 - nu) / (2 - nu)). The tangential
// force, spring and damping together, is held within the Coulomb limit
// mu |F_n|, F_n the normal force, damping included; beyond it the contact
// slides and the spring keeps the stretch the limit allows. The history is
// that stretch xi along t_hat (the slip of i against j since the contact
// began), one number a contact: F_t = -k_t xi - gamma_s m_eff |r_ij| v_t.
// An image pair at a wall stretches by twice the grain's slip, as its
// velocity is twice the grain's (a grain sliding on a wall rubs on it).
#pragma once
#include <algorithm>
#include <cmath>
#include <string>

#include "model/hertz_law.hpp"

namespace gr {

struct FrictionLaw : HertzLaw {
  static constexpr const char* name = "cundall-strack";
  static constexpr int history = 1;
  static constexpr const char* history_units = "a0";
  double mu = 0.5;               // Coulomb friction coefficient
  double stiffness_ratio = 0.8;  // k_t over the normal tangent stiffness: Mindlin's for nu = 1/3

  template <class Self, class F> static void parameters(Self& law, F&& f) {
    HertzLaw::parameters(law, f);
    f("friction", "1", law.mu);
    f("stiffness_ratio", "1", law.stiffness_ratio);
  }
  void check(const std::string& source) const;
  FrictionLaw conservative() const {
    FrictionLaw l = *this;
    l.gamma_n = l.gamma_s = 0.0;
    return l;
  }

  double tangential_stiffness(double delta) const { return stiffness_ratio * normal_stiffness(delta); }
  // The tangential spring moves the contact points, which a force at the
  // rim moves three times as far as the centres (1/m + R^2/I = 3/m for a
  // disk): as a spring on the reduced mass it is 3 k_t.
  double step_stiffness(double delta) const {
    return std::max(normal_stiffness(delta), 3.0 * tangential_stiffness(delta));
  }

  // The spring, stretched by this step's slip (advance: stored), then the
  // Coulomb limit on the whole tangential force; a contact apart keeps
  // nothing.
  template <bool advance>
  ContactForce evaluate(const Contact& c, double* xi) const {
    const Resolved q = resolve(c);
    const double kt = tangential_stiffness(c.delta), ct = tangential_damping(c.meff, c.r);
    double stretch = *xi + (q.nx * c.uy - q.ny * c.ux - c.u_arm);
    double ft = -kt * stretch - ct * q.vt;
    const double limit = mu * std::fabs(q.fn);
    if (std::fabs(ft) > limit) {
      ft = std::copysign(limit, ft);
      stretch = kt > 0.0 ? -(ft + ct * q.vt) / kt : 0.0;
    }
    if constexpr (advance) *xi = c.delta > 0.0 ? stretch : 0.0;
    return q.force(ft, normal_energy(c.delta) + 0.5 * kt * stretch * stretch);
  }

  // Every contact sticks: its spring k_t acts on the contact point's slip.
  // The terms of the stored tangential force (the turning of t_hat under
  // it, and k_t changing with delta at a fixed stretch) are left out: they
  // make K unsymmetric, and are of order |F_t| / (k_n delta) <= mu of the
  // normal terms at the same contact.
  LinearContact linear(const Contact& c, const double* /*xi*/) const {
    return {normal_stiffness(c.delta), normal_force(c.delta), tangential_stiffness(c.delta),
            normal_damping(c.meff, c.r), tangential_damping(c.meff, c.r)};
  }

  std::string lammps(double reff, double overlap_scale, double length) const;
  std::string lammps_comment() const;
};

}  // namespace gr
