// gr-softspots' body: which frequency of a record to map, which criterion
// picks the spots, and the tables they make, so that a test can run the
// same selection as the tool.
#pragma once
#include <string>

#include "analysis/softspots.hpp"
#include "model/drive_record.hpp"
#include "table/tsv.hpp"

namespace gr {

// Which frequency: the one of largest eta (the default), the K-th, or the
// one nearest a given omega (--omega, or omega0 of a gr-fit --peak table).
enum class FrequencyChoice { largest_eta, index, nearest };

// Which local maxima of the map, or which grains, are soft spots.
enum class SpotCriterion {
  sigmas,      // above the map's mean + K standard deviations
  threshold,   // above an absolute height T
  prominence,  // prominence above K robust spreads
  outliers,    // single grains above their neighbours by K robust spreads
};

struct SoftSpotSettings {
  FrequencyChoice choice = FrequencyChoice::largest_eta;
  size_t index = 0;    // with FrequencyChoice::index
  double omega = 0;    // with FrequencyChoice::nearest
  std::string peak;    // the gr-fit --peak table omega comes from, "" for none
  SpotCriterion criterion = SpotCriterion::sigmas;
  double level = 1.5;  // K, or T for SpotCriterion::threshold
  double radius = 2;   // with SpotCriterion::outliers
  double grid = 0.5, kernel = 1;
  bool null_model = false;  // map the displacements shuffled (a null model)
  unsigned long null_seed = 0;
  std::string map;     // where to write the map, "" for nowhere
  std::string output = "-";
  bool quiet = false;
};

// omega0 of the first row of a gr-fit --peak table read from path.
double peak_omega(const Table& fit, const std::string& path);

struct SoftSpotSelection {
  size_t index = 0;  // of the frequency mapped
  DisplacementMap map;
  std::vector<SoftSpot> spots;
  std::string criterion;  // how the spots were chosen, for the message
  Table spot_table;       // without history
  Table map_table;
};

// The spots of record r (read from source) under settings s. A record
// without frequencies is bad data, an index past its end a usage error.
SoftSpotSelection select_soft_spots(const DriveRecord& r, const SoftSpotSettings& s, const std::string& source);

}  // namespace gr
