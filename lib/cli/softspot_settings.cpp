#include "cli/softspot_settings.hpp"

namespace gr {

SoftSpotSettings softspot_settings(const Args& args) {
  SoftSpotSettings s;
  if (args.has("index")) {
    s.choice = FrequencyChoice::index;
    s.index = static_cast<size_t>(args.integer("index"));
  } else if (args.has("omega")) {
    s.choice = FrequencyChoice::nearest;
    s.omega = args.real("omega");
  } else if (args.has("peak")) {
    s.choice = FrequencyChoice::nearest;  // omega from the table, once read
    s.peak = args.text("peak");
  }
  // --sigmas has a default: it holds unless another criterion is given.
  if (args.has("outliers")) {
    s.criterion = SpotCriterion::outliers;
    s.level = args.real("outliers");
  } else if (args.has("threshold")) {
    s.criterion = SpotCriterion::threshold;
    s.level = args.real("threshold");
  } else if (args.has("prominence")) {
    s.criterion = SpotCriterion::prominence;
    s.level = args.real("prominence");
  } else {
    s.level = args.real("sigmas");
  }
  s.radius = args.real("radius");
  s.grid = args.real("grid");
  s.kernel = args.real("kernel");
  s.null_model = args.has("null");
  if (s.null_model) s.null_seed = static_cast<unsigned long>(args.integer("null"));
  if (args.has("map")) s.map = args.text("map");
  s.output = args.text("output");
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
