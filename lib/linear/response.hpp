// The damped, driven linear response of a linearised packing
// (gr-modes(1)): (K - omega^2 M + i omega C) q = F e_drive at each
// frequency, and the complex amplitudes of the wall forces it gives.
#pragma once
#include <complex>
#include <vector>

#include "linear/linearise.hpp"

namespace gr {

struct ResponsePoint {
  double omega;
  // Complex amplitudes, f(t) = Re(a e^{i omega t}), of the dynamic force of
  // the grains on the top wall (the piston) and on the bottom wall.
  std::complex<double> top, bottom;
  // And of the piston's displacement along the drive.
  std::complex<double> piston;
};

// Sparse LU at each frequency (one symbolic analysis for all). force is the
// drive's amplitude on the piston. Throws simulation_error when a matrix
// does not factorise.
std::vector<ResponsePoint> linear_response(const Linearised& L, double force, const std::vector<double>& omegas);

}  // namespace gr
