#include "cli/modes_settings.hpp"

#include <stdexcept>

#include "base/error.hpp"
#include "cli/tool.hpp"
#include "protocol/drive.hpp"
#include "protocol/predicted_peak.hpp"

namespace gr {

ModesRunSettings modes_settings(const Args& args) {
  ModesRunSettings s;
  s.shear = args.text("mode") == "shear";
  s.response = args.flag("response");
  if (s.response) {
    try {
      s.auto_count = parse_auto_count(args.text("omega"));
      if (s.auto_count == 0) s.omegas = parse_frequencies(args.text("omega"));
    } catch (const std::invalid_argument& e) {
      throw usage_error("--omega", e.what());
    }
  }
  s.amplitude = args.real("amplitude");
  s.count = args.integer("count");
  s.near = args.real("near");
  s.piston_mass = args.real("piston-mass");
  s.input = args.input();
  s.output = args.text("output");
  if (args.has("vectors")) s.vectors = args.text("vectors");
  if (args.has("shapes")) s.shapes = args.text("shapes");
  if (args.has("dos")) s.dos = args.text("dos");
  s.shape_count = args.integer("shape-count");
  s.bins = args.integer("bins");
  s.compression = compression_of(args);
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
