#include "engine/frame.hpp"

#include <cmath>

namespace gr {

Frame frame_of(const State& s, const Forces& f, const Neighbours& nl, double omega) {
  Frame fr;
  fr.time = s.time;
  fr.omega = omega;
  fr.piston_x = s.piston.x;
  fr.piston_y = s.piston.y;
  fr.piston_vx = s.piston.vx;
  fr.piston_vy = s.piston.vy;
  fr.x = s.x;
  fr.y = s.y;
  fr.vx = s.vx;
  fr.vy = s.vy;
  const size_t n = s.size();
  fr.contacts.assign(n, 0.0);
  fr.force.assign(n, 0.0);
  // A listed pair touches when its overlap is positive; its force is on i,
  // and the opposite on j.
  for (size_t k = 0; k < nl.pair_i.size(); ++k) {
    if (!(f.pair_delta[k] > 0)) continue;
    const int i = nl.pair_i[k], j = nl.pair_j[k];
    const double magnitude = std::hypot(f.pair_fx[k], f.pair_fy[k]);
    fr.contacts[i] += 1;
    fr.contacts[j] += 1;
    fr.force[i] += magnitude;
    fr.force[j] += magnitude;
  }
  for (int w = 0; w < 4; ++w) {
    const std::vector<int>& near = nl.near(w);
    for (size_t k = 0; k < near.size(); ++k)
      if (f.wall[w].delta[k] > 0) fr.force[near[k]] += std::hypot(f.wall[w].fx[k], f.wall[w].fy[k]);
  }
  return fr;
}

Frame frame_of(const State& s) {
  Neighbours nl(default_skin);
  nl.build(s, true);
  Forces f;
  ForceField(s, ForceConfig::of(s)).compute(s, nl, f);
  return frame_of(s, f, nl, 0.0);
}

}  // namespace gr
