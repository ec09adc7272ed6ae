#include "model/hertz_law.hpp"

#include <cstdio>
#include <stdexcept>

#include "base/error.hpp"

namespace gr {

std::string to_string(TangentialVelocity t) { return t == TangentialVelocity::surface ? "surface" : "centre"; }

TangentialVelocity tangential_from_string(const std::string& s) {
  if (s == "surface") return TangentialVelocity::surface;
  if (s == "centre" || s == "center") return TangentialVelocity::centre;
  throw std::invalid_argument("tangential velocity must be 'surface' or 'centre', got '" + s + "'");
}

std::string lammps_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void HertzLaw::check(const std::string& source) const {
  require(std::isfinite(g) && g > 0, source, "hertz_g is " + message_number(g) + ": it must be positive");
  require(std::isfinite(gamma_n) && gamma_n >= 0, source, "gamma_n is " + message_number(gamma_n) + ": it must not be negative");
  require(std::isfinite(gamma_s) && gamma_s >= 0, source, "gamma_s is " + message_number(gamma_s) + ": it must not be negative");
}

// LAMMPS' hertz is F = k_n sqrt(R_eff delta_L) delta_L; ours g (s delta_L)^(3/2),
// s = overlap_scale. Its mass_velocity damping is -eta m_eff v_n, ours
// -gamma_n m_eff |r_ij| v_n, equal at contact for eta = gamma_n |r_ij|.
double HertzLaw::lammps_stiffness(double reff, double overlap_scale) const {
  return std::pow(overlap_scale, 1.5) * g / std::sqrt(reff);
}

std::string HertzLaw::lammps_normal(double reff, double overlap_scale, double length) const {
  return "hertz " + lammps_number(lammps_stiffness(reff, overlap_scale)) + " " + lammps_number(gamma_n * length) +
         " damping mass_velocity";
}

// No Coulomb limit: mu = 1e10.
std::string HertzLaw::lammps(double reff, double overlap_scale, double length) const {
  return lammps_normal(reff, overlap_scale, length) + " tangential linear_nohistory " +
         lammps_number(lammps_damping_ratio()) + " 1e10";
}

std::string HertzLaw::lammps_refusal() const {
  if (tangential != TangentialVelocity::surface)
    return "LAMMPS' tangential damping sees the surface velocity; this state's model uses the centre velocity "
           "(--tangential centre)";
  if (gamma_n == 0 && gamma_s != 0)
    return "LAMMPS' tangential damping is a multiple of the normal one, which this state's model sets to 0 "
           "(gamma_n = 0, gamma_s > 0)";
  return "";
}

std::string HertzLaw::lammps_comment() const {
  return "# gr-tools' contact model in LAMMPS (gr-export(1)): Hertz F = g delta^1.5 is LAMMPS' hertz with\n"
         "# k_n = g / sqrt(R_eff) per pair of sizes; our damping -gamma_n m_eff |r_ij| v_n is mass_velocity with\n"
         "# eta = gamma_n (R_i + R_j), exact at contact and off by delta / (R_i + R_j) when overlapping; the\n"
         "# tangential damping is linear_nohistory with x_gamma_t = gamma_s / gamma_n and no Coulomb limit\n"
         "# (mu = 1e10). A wall is our image grain: k_n = 2^1.5 g / sqrt(R_i), eta = 2 gamma_n R_i.\n";
}

}  // namespace gr
