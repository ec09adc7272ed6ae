// Verlet lists built from cell lists: pairs closer than contact + skin, and
// the grains within skin of each wall. Rebuilt only when some grain (or the
// piston) has moved far enough to bring a new contact, so the cost per step
// grows linearly with N.
#pragma once
#include <vector>

#include "model/contact_history.hpp"
#include "model/state.hpp"

namespace gr {

class Neighbours {
 public:
  explicit Neighbours(double skin) : skin_(skin) {}
  // Rebuilds if needed; returns whether it did.
  bool update(const State& s, bool left_wall);
  // The two halves of update, for a caller that has just moved the grains on
  // its own threads (Integrator): the largest squared displacement since the
  // last build of the grains first .. first + count - 1, and, given the
  // largest over all grains, whether the list must be rebuilt.
  double displacement2(const State& s, size_t first, size_t count) const;
  bool stale(const State& s, bool left_wall, double max_displacement2) const;
  void build(const State& s, bool left_wall);
  long builds() const { return builds_; }
  // Puts a contact history in the order of these lists: an entry for each
  // listed pair and wall grain, its numbers found by its key (0 for a
  // contact h does not hold), the entries of contacts not listed dropped
  // (none touching: a list holds every pair that can touch until the next
  // rebuild). After every build of a list whose law keeps a history.
  void align(ContactHistory& h) const;

  // The listed pairs, i < j, ordered by i (pairs first_pair[i] ..
  // first_pair[i+1] - 1 have grain i first), with their constants: contact
  // distance R_i + R_j and reduced mass. j_pairs[j_start[g] .. j_start[g+1])
  // are the pairs whose second grain is g, in pair order. So each grain sums
  // its own forces in a fixed order, whatever the number of threads.
  std::vector<int> pair_i, pair_j;
  std::vector<double> pair_reach, pair_meff;
  std::vector<int> first_pair, j_start, j_pairs;
  std::vector<int> near_left, near_right, near_bottom, near_top;  // ascending
  // The list of a wall, 0 .. 3 = left, right, bottom, top (gr::Wall).
  const std::vector<int>& near(int wall) const {
    const std::vector<int>* lists[4] = {&near_left, &near_right, &near_bottom, &near_top};
    return *lists[wall];
  }

 private:
  double skin_;
  long builds_ = 0;
  bool left_wall_ = true;
  std::vector<double> x0_, y0_;
  double piston0_ = 0.0;
  std::vector<int> cell_head_, cell_next_;
};

// The skin used by the tools: a twentieth of the small grain's diameter.
// No result depends on it (the pairs' order does not: build), only the
// speed: a smaller skin lists fewer pairs that are apart, and rebuilds more
// often (bench/engine, at N = 700 and 10^4: doc/design.md 5).
inline constexpr double default_skin = 0.05;

}  // namespace gr
