// What a contact law with memory keeps per contact between steps (the
// stretch of a tangential spring): `width` numbers for each pair of grains,
// keyed by (i, j), i < j, and for each grain touching a wall, keyed by the
// wall and the grain. A law without memory keeps none (width 0). While the
// engine runs, the entries follow the order of its neighbour lists
// (engine/neighbours.hpp, Neighbours::align), carried across every rebuild;
// a state file holds the entries with a number other than 0.
#pragma once
#include <vector>

namespace gr {

struct ContactHistory {
  int width = 0;
  std::vector<int> pair_i, pair_j;
  std::vector<double> pair;        // width numbers per pair
  std::vector<int> wall_grain[4];  // per wall, in gr::Wall order: left, right, bottom, top (the piston)
  std::vector<double> wall[4];     // width numbers per grain listed

  // The entries with a number other than 0, pairs ordered by (i, j) and each
  // wall's grains ascending: the form a file keeps, the same however the
  // entries were ordered.
  ContactHistory kept() const;
  // No entry at all.
  bool empty() const;
};

}  // namespace gr
