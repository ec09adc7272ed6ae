// Soft spots (doc/design.md 2 step 6): the map of the grains' largest
// displacements delta r_i over the box, and its local maxima.
#pragma once
#include <vector>

#include "model/drive_record.hpp"
#include "table/tsv.hpp"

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

// The map of the same displacements dealt out to the grains in a random
// order (GSL's mt19937, seeded): a null model with the map's distribution
// of values and no spatial structure, to calibrate a criterion against.
FrequencyRecord shuffled_displacements(const FrequencyRecord& f, unsigned long seed);

struct SoftSpot {
  double x, y, value;
  // How far the map descends from this maximum before it can reach a
  // higher one (the topographic prominence, over the 8-neighbour grid); for
  // the highest maximum, its height above the map's lowest node.
  double prominence;
};

// Every local maximum of the map (a node higher than its 8 neighbours; of a
// plateau, its first node in scan order), with its prominence, highest first.
std::vector<SoftSpot> local_maxima(const DisplacementMap& m);

// The map's robust spread: 1.4826 times the median absolute deviation of
// its nodes from their median (the standard deviation, for Gaussian values).
double robust_spread(const DisplacementMap& m);

// Soft spots as single grains (the paper's "an individual grain has a much
// higher amplitude of motion than the grains that surround it"): a grain's
// neighbours are the grains whose mean positions lie within `radius` of its
// own; its excess is its delta r_i less the median of theirs.
struct GrainExcess {
  double excess = 0;      // 0 for a grain with no neighbour
  size_t neighbours = 0;
  bool highest = false;   // its delta r_i above every neighbour's
};
std::vector<GrainExcess> grain_excesses(const FrequencyRecord& f, double radius);
// The grains that are highest among their neighbours and whose excess, less
// the median excess, exceeds k times the robust spread of the excesses (over
// the grains with neighbours), highest delta r_i first; prominence holds that
// excess less the median. The spread goes to *spread when given. Scaling
// every delta r_i scales excesses and spread alike: the count does not
// depend on the drive's amplitude as such, nor on N.
std::vector<SoftSpot> outlier_grains(const FrequencyRecord& f, double radius, double k, double* spread = nullptr);

// The soft spots by prominence: the local maxima whose prominence exceeds k
// times the map's robust spread (and 1e-9 of the map's largest value, so
// that rounding is no spot), highest first.
std::vector<SoftSpot> prominent_spots(const DisplacementMap& m, double k);
// The soft spots by height: the local maxima above threshold, highest first.
std::vector<SoftSpot> soft_spots(const DisplacementMap& m, double threshold);

// A threshold of height: the map's mean plus k standard deviations.
double map_threshold(const DisplacementMap& m, double k);

// gr-softspots' tables: the spots found at frequency f of record r, and the
// map, one block of rows per grid row.
const Columns& spot_columns();
Table spot_table(const std::vector<SoftSpot>& spots, const DriveRecord& r, const FrequencyRecord& f);
const Columns& map_columns();
Table map_table(const DisplacementMap& m);

}  // namespace gr
