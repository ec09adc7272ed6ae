#include "analysis/softspot_selection.hpp"

#include <cmath>
#include <cstdio>

#include "analysis/spectrum.hpp"
#include "base/error.hpp"

namespace gr {

namespace {

size_t nearest(const DriveRecord& r, double omega) {
  size_t best = 0;
  for (size_t k = 1; k < r.sweep.size(); ++k)
    if (std::fabs(r.sweep[k].omega - omega) < std::fabs(r.sweep[best].omega - omega)) best = k;
  return best;
}

size_t chosen_frequency(const DriveRecord& r, const SoftSpotSettings& s) {
  switch (s.choice) {
    case FrequencyChoice::index:
      if (s.index >= r.sweep.size())
        throw usage_error("--index", "the record has " + std::to_string(r.sweep.size()) + " frequencies");
      return s.index;
    case FrequencyChoice::nearest:
      return nearest(r, s.omega);
    case FrequencyChoice::largest_eta:
      break;
  }
  const int c = r.mode == "shear" ? 0 : 1;
  size_t k = 0;
  for (size_t j = 1; j < r.sweep.size(); ++j)
    if (transmission(r, r.sweep[j], c).eta > transmission(r, r.sweep[k], c).eta) k = j;
  return k;
}

}  // namespace

double peak_omega(const Table& fit, const std::string& path) {
  if (fit.rows.empty()) throw data_error(path, "no rows");
  return fit.rows[0][fit.column("omega0", path)];
}

SoftSpotSelection select_soft_spots(const DriveRecord& r, const SoftSpotSettings& s, const std::string& source) {
  if (r.sweep.empty()) throw data_error(source, "the record holds no frequency");
  SoftSpotSelection out;
  out.index = chosen_frequency(r, s);
  const FrequencyRecord& f = r.sweep[out.index];
  const FrequencyRecord mapped = s.null_model ? shuffled_displacements(f, s.null_seed) : f;
  out.map = displacement_map(r.state, mapped, s.grid, s.kernel);
  char criterion[128];
  switch (s.criterion) {
    case SpotCriterion::outliers: {
      double spread = 0;
      out.spots = outlier_grains(mapped, s.radius, s.level, &spread);
      std::snprintf(criterion, sizeof criterion, "(single grains, excess above %g x the spread %.4g)", s.level, spread);
      break;
    }
    case SpotCriterion::sigmas:
    case SpotCriterion::threshold: {
      const double t = s.criterion == SpotCriterion::threshold ? s.level : map_threshold(out.map, s.level);
      out.spots = soft_spots(out.map, t);
      std::snprintf(criterion, sizeof criterion, "above %.4g", t);
      break;
    }
    case SpotCriterion::prominence: {
      const double spread = robust_spread(out.map);
      out.spots = prominent_spots(out.map, s.level);
      std::snprintf(criterion, sizeof criterion, "of prominence above %.4g (%g x the spread %.4g)", s.level * spread,
                    s.level, spread);
      break;
    }
  }
  out.criterion = criterion;
  out.spot_table = spot_table(out.spots, r, f);
  out.map_table = map_table(out.map);
  return out;
}

}  // namespace gr
