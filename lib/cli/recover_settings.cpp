#include "cli/recover_settings.hpp"

#include <cmath>
#include <stdexcept>

#include "base/error.hpp"
#include "cli/tool.hpp"
#include "cli/track_options.hpp"

namespace gr {

RecoverToolSettings recover_settings(const Args& args) {
  RecoverToolSettings s;
  RecoverySettings& rs = s.recovery;
  try {
    rs.waits = parse_frequencies(args.text("wait"), "waiting times");
  } catch (const std::invalid_argument& e) {
    throw usage_error("--wait", e.what());
  }
  for (size_t k = 1; k < rs.waits.size(); ++k)
    if (!(rs.waits[k] > rs.waits[k - 1]))
      throw usage_error("--wait", "the waiting times must rise, but " + message_number(rs.waits[k]) + " follows " +
                                      message_number(rs.waits[k - 1]));
  const std::string cw = args.text("condition-omega");
  if (cw != "auto" &&
      (!parse_number(cw, rs.condition_omega) || !(rs.condition_omega > 0) || !std::isfinite(rs.condition_omega)))
    throw usage_error("--condition-omega", "must be a positive number or auto, got '" + cw + "'");
  s.amplitude = args.real("amplitude");
  s.condition_amplitude = args.real("condition-amplitude");
  s.condition_cycles = args.integer("condition-cycles");
  s.input = args.input();
  s.output = args.text("output");
  s.progress = progress_mode(args);
  s.quiet = args.flag("quiet");
  return s;
}

RecoverySettings recovery_for(const RecoverToolSettings& s, const ToolSpec& tool, const Args& args, State& loaded) {
  RecoverySettings rs = s.recovery;
  rs.probe = tracking_from(tool, args, loaded);
  rs.probe.drive.amplitude = s.amplitude;
  rs.condition = rs.probe.drive;
  rs.condition.amplitude = s.condition_amplitude;
  rs.condition.transient = 0;
  rs.condition.cycles = s.condition_cycles;
  rs.condition.omegas = {rs.condition_omega > 0 ? rs.condition_omega : rs.probe.omega};
  check_settings(rs.condition, loaded);
  return rs;
}

}  // namespace gr
