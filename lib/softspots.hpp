// Soft spots (doc/design.md 2 step 6): the map of the grains' largest
// displacements delta r_i over the box, and its local maxima.
#pragma once
#include <vector>

#include "record.hpp"
#include "tsv.hpp"

namespace gr {

struct DisplacementMap {
  double x0 = 0, y0 = 0, spacing = 0;  // centre of node (0, 0), node spacing
  int nx = 0, ny = 0;
  std::vector<double> value;  // ny rows of nx, row-major: value[j * nx + i] at (x0 + i h, y0 + j h)
  double at(int i, int j) const { return value[static_cast<size_t>(j) * nx + i]; }
};

// Gaussian kernel average of delta r_i on a regular grid over the box:
// m(x) = sum_i w_i delta r_i / sum_i w_i, w_i = exp(-|x - r_i(0)|^2 / 2 sigma^2),
// r_i(0) the mean positions, grains beyond 3 sigma left out.
DisplacementMap displacement_map(const State& box, const FrequencyRecord& f, double spacing, double sigma);

struct SoftSpot {
  double x, y, value;
};

// Nodes higher than their 8 neighbours and above threshold, highest first.
std::vector<SoftSpot> soft_spots(const DisplacementMap& m, double threshold);

// The default threshold: the map's mean plus k standard deviations.
double map_threshold(const DisplacementMap& m, double k);

// gr-softspots' tables: the spots found at frequency f of record r, and the
// map, one block of rows per grid row.
const Columns& spot_columns();
Table spot_table(const std::vector<SoftSpot>& spots, const DriveRecord& r, const FrequencyRecord& f);
const Columns& map_columns();
Table map_table(const DisplacementMap& m);

}  // namespace gr
