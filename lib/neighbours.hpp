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

  std::vector<int> pair_i, pair_j;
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
