// gr-track: hold a loaded packing at its resonance by fixed-phase tracking,
// at each of a list of amplitudes, instead of sweeping across it.
#include <cstdio>

#include "base/byte_stream.hpp"
#include "cli/tool.hpp"
#include "cli/track_options.hpp"
#include "io/state_io.hpp"
#include "protocol/tracking.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-track";
  t.purpose = "track the resonance of a loaded packing at fixed phase, at each of several drive amplitudes";
  t.synopsis = "[-A LIST] [options] [STATE] [-o TABLE]";
  t.description = {
      "gr-track reads a loaded state (gr-state(5), or the /state of a drive record) and drives it as gr-drive(1) "
      "does, F(t) = (A/10) sin(omega t) on the piston, but instead of sweeping omega across the resonance it "
      "moves omega, step by step, to where the phase of the bottom wall's force relative to the top wall's "
      "takes the value it has at the resonance (fixed-phase resonance tracking; see TRACKING). It does so at "
      "each amplitude of -A in turn, each from the input state (or, with --ramp, from the state the previous "
      "one left), starting from the frequency the previous one found, and writes one row per amplitude: "
      "omega0 with its error, the dynamic strain and stress there (gr-spectrum(1), STRAIN), eta, and what the "
      "tracking cost. gr-nrus(1) reads the table as it reads gr-fit --peak's.",
      "A tracking that has not converged after --max-steps steps writes omega0 nan and converged 0, says so on "
      "standard error, and the tool goes on (exit 0); --steps FILE keeps every step. SIGINT or SIGTERM end the "
      "run at once (exit 130, 143), writing nothing. Times and frequencies are in the units of gr-drive(1) "
      "(t0 set by the Hertz constant g = 10)."};
  t.options = {
      {"amplitude", 'A', OptionKind::text, "0.025", "LIST", "Drive amplitudes A, A1,A2,... (the force on the piston is A/10).",
       Bound::none},
      {"ramp", 0, OptionKind::flag, "", "",
       "Each amplitude from the state the previous one left, as an experiment raises its drive; default: each from "
       "the input state.",
       Bound::none},
      {"steps", 0, OptionKind::text, "", "FILE", "Also write every step of every tracking to FILE (see COLUMNS OF --STEPS).",
       Bound::none, gr::FileRole::output},
  };
  for (const gr::OptionSpec& o : gr::tracking_options("each tracking")) t.options.push_back(o);
  t.options.push_back(gr::output_option("the table"));
  t.options.push_back(gr::progress_option());
  t.options.push_back(gr::quiet_option());
  t.sections = {gr::tracking_section(),
                gr::columns_section("Columns", "One row per amplitude, in the order given:", gr::tracked_columns()),
                gr::columns_section("Columns of --steps", "One row per step:", gr::track_step_columns())};
  t.sections.back().paragraphs.push_back(gr::table_format);
  t.examples = {{"gr-track -A 0.001,0.005,0.01,0.02 loaded.h5 -o tracked.tsv", "omega_0 at four amplitudes."},
                {"gr-track -A 0.01 --phase 1.9 --omega 0.021 loaded.h5", "Hold a given phase from a given start."},
                {"gr-track -A 0.002,0.01 loaded.h5 | gr-nrus -o shift.tsv", "The NRUS shift against strain."}};
  t.see_also = {"gr-drive(1)", "gr-nrus(1)", "gr-recover(1)", "gr-modes(1)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const std::vector<double> amplitudes = gr::amplitudes_from(args);
    gr::State loaded = gr::load_state(args.input());
    const gr::TrackSettings ts = gr::tracking_from(tool, args, loaded);
    gr::Progress progress(tool.name, gr::progress_mode(args));
    const gr::AmplitudeTrackings found =
        gr::track_amplitudes(loaded, ts, amplitudes, args.flag("ramp"), progress, [&](const std::string& line) {
          if (!args.flag("quiet")) std::fprintf(stderr, "%s: %s\n", tool.name.c_str(), line.c_str());
        });
    progress.finish();
    std::vector<gr::OutputFile> files = {{args.text("output"), gr::format_tsv(found.table), false}};
    if (args.has("steps")) files.push_back({args.text("steps"), gr::format_tsv(found.steps), false});
    gr::write_outputs(files);
  });
}
