#include "cli/drive_settings.hpp"

#include <stdexcept>

#include "base/byte_stream.hpp"
#include "base/error.hpp"
#include "cli/tool.hpp"
#include "io/xdmf.hpp"
#include "protocol/predicted_peak.hpp"

namespace gr {

DriveRunSettings drive_settings(const Args& args) {
  DriveRunSettings s;
  DriveSettings& ds = s.sweep;
  try {
    s.auto_count = parse_auto_count(args.text("omega"));
    if (s.auto_count == 0) ds.omegas = parse_frequencies(args.text("omega"));
  } catch (const std::invalid_argument& e) {
    throw usage_error("--omega", e.what());
  }
  ds.shear = args.text("mode") == "shear";
  ds.amplitude = args.real("amplitude");
  ds.transient = args.integer("transient");
  ds.cycles = args.integer("cycles");
  ds.samples = args.integer("samples");
  ds.independent = args.flag("independent");
  ds.dt = args.real("dt");
  ds.steps_per_sample = args.integer("steps-per-sample");
  if (args.has("direction")) s.direction = parse_direction(args.text("direction"));  // one of the table's choices
  s.input = args.input();
  s.output = args.text("output");
  // None for standard output, and none kept on the null device.
  s.checkpoint = args.has("checkpoint")                              ? args.text("checkpoint")
                 : s.output == "-" || is_null_device(s.output) ? ""
                                                                     : s.output + ".partial";
  if (is_null_device(s.checkpoint)) s.checkpoint.clear();
  s.resume = args.flag("resume");
  // The table asks -o FILE or --checkpoint of --resume; the null device keeps no checkpoint either.
  if (s.resume && s.checkpoint.empty())
    throw usage_error("--resume", "needs a checkpoint to go on from: give -o FILE or --checkpoint");
  if (args.has("trajectory")) s.trajectory = args.text("trajectory");  // a file name, not -, by the table
  // A trajectory discarded discards its sidecar too.
  if (!s.trajectory.empty()) {
    s.sidecar = is_null_device(s.trajectory) ? s.trajectory : xdmf_path(s.trajectory);
    ds.frame_every = args.integer("every");
  }
  s.compression = compression_of(args);
  s.progress = progress_mode(args);
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
