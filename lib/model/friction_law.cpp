#include "model/friction_law.hpp"

#include "base/error.hpp"

namespace gr {

void FrictionLaw::check(const std::string& source) const {
  HertzLaw::check(source);
  require(std::isfinite(mu) && mu > 0, source,
          "friction is " + message_number(mu) + ": it must be positive (without friction the law is the paper's, hertz)");
  require(std::isfinite(stiffness_ratio) && stiffness_ratio > 0, source,
          "stiffness_ratio is " + message_number(stiffness_ratio) + ": it must be positive");
  require(tangential == TangentialVelocity::surface, source,
          "the Cundall-Strack law's spring and limit act on the slip of the contact point: tangential_velocity must "
          "be surface");
}

// LAMMPS' mindlin tangential model: F_t = -k_t a xi_L - x_gamma_t eta m_eff v_t,
// a = sqrt(R_eff delta_L) the contact radius, xi_L our stretch over s
// (overlap_scale) as its overlap is; ours k_t xi = RATIO (3/2) g (s
// delta_L)^(1/2) s xi_L, so LAMMPS' k_t is (3/2) RATIO times its k_n.
std::string FrictionLaw::lammps(double reff, double overlap_scale, double length) const {
  return lammps_normal(reff, overlap_scale, length) + " tangential mindlin " +
         lammps_number(1.5 * stiffness_ratio * lammps_stiffness(reff, overlap_scale)) + " " +
         lammps_number(lammps_damping_ratio()) + " " + lammps_number(mu);
}

std::string FrictionLaw::lammps_comment() const {
  return "# gr-tools' contact model in LAMMPS (gr-export(1)): Hertz F = g delta^1.5 is LAMMPS' hertz with\n"
         "# k_n = g / sqrt(R_eff) per pair of sizes; our damping -gamma_n m_eff |r_ij| v_n is mass_velocity with\n"
         "# eta = gamma_n (R_i + R_j), exact at contact and off by delta / (R_i + R_j) when overlapping; the\n"
         "# Cundall-Strack spring k_t = ratio (3/2) g delta^(1/2) with its Coulomb limit is mindlin with\n"
         "# k_t = (3/2) ratio k_n, x_gamma_t = gamma_s / gamma_n and mu. A wall is our image grain:\n"
         "# k_n = 2^1.5 g / sqrt(R_i), eta = 2 gamma_n R_i. LAMMPS' data file holds no contact history: its\n"
         "# springs start unstretched.\n";
}

}  // namespace gr
