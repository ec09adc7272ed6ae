// The options of a resonance tracking (protocol/tracking.hpp), shared by
// gr-track(1), which tracks at each amplitude, and gr-recover(1), whose
// probes are trackings: defined once here.
#pragma once
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "cli/tool.hpp"
#include "model/state.hpp"
#include "protocol/tracking.hpp"

namespace gr {

// --mode, --omega, --phase, --transient, --cycles, --samples, --blocks,
// --dt, --steps-per-sample, --tolerance, --max-steps, --first-step;
// `what` names the tracking in their texts ("each tracking", "each probe").
std::vector<OptionSpec> tracking_options(const std::string& what);

// The settings of those options for the input state s (the amplitude is
// the caller's). --omega auto and --phase auto come from the linear
// response of s (linear_resonance); what they gave is said on standard
// error (unless --quiet) and goes with tool's history line, which this
// appends to s's history.
TrackSettings tracking_from(const ToolSpec& tool, const Args& args, State& s);

// gr-track's -A LIST, the amplitudes to track at (usage_error naming -A).
std::vector<double> amplitudes_from(const Args& args);

// The man page section on the tracking (gr-track(1) and gr-recover(1)).
ManSection tracking_section();

}  // namespace gr
