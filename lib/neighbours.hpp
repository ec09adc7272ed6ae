// Verlet lists built from cell lists: pairs closer than contact + skin, and
// the grains within skin of each wall. Rebuilt only when some grain (or the
// piston) has moved far enough to bring a new contact, so the cost per step
// grows linearly with N.
#pragma once
#include <vector>

#include "state.hpp"

namespace gr {

class Neighbours {
 public:
  explicit Neighbours(double skin) : skin_(skin) {}
  // Rebuilds if needed; returns whether it did.
  bool update(const State& s, bool left_wall);
  void build(const State& s, bool left_wall);
  long builds() const { return builds_; }

  // The listed pairs, i < j, in the order the cells were visited, with
  // their constants: contact distance R_i + R_j and reduced mass.
  std::vector<int> pair_i, pair_j;
  std::vector<double> pair_reach, pair_meff;
  // For each grain, the pairs it is in, in increasing pair order: entries
  // grain_pairs[grain_start[i] .. grain_start[i+1]), with grain_sign +1 where
  // the grain is the pair's i, -1 where it is j. Each grain sums its own
  // forces in a fixed order whatever the number of threads, without a branch.
  std::vector<int> grain_start, grain_pairs;
  std::vector<double> grain_sign;
  std::vector<int> near_left, near_right, near_bottom, near_top;

 private:
  double skin_;
  long builds_ = 0;
  bool left_wall_ = true;
  std::vector<double> x0_, y0_;
  double piston0_ = 0.0;
  std::vector<int> cell_head_, cell_next_;
};

// The skin used by the tools: a fifth of the small grain's diameter.
inline constexpr double default_skin = 0.2;

}  // namespace gr
