// gr-track: hold a loaded packing at its resonance by fixed-phase tracking,
// at each of a list of amplitudes, instead of sweeping across it.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "base/byte_stream.hpp"
#include "base/error.hpp"
#include "base/interrupt.hpp"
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
    std::vector<double> amplitudes;
    try {
      amplitudes = gr::parse_frequencies(args.text("amplitude"), "amplitudes");
    } catch (const std::invalid_argument& e) {
      throw gr::usage_error("--amplitude", e.what());
    }
    const bool quiet = args.flag("quiet");
    const bool ramp = args.flag("ramp");

    gr::State loaded = gr::load_state(args.input());
    gr::TrackSettings ts = gr::tracking_from(tool, args, loaded);

    gr::catch_interrupts();
    gr::Progress progress(tool.name, gr::progress_mode(args));
    gr::Table table(gr::tracked_columns()), steps(gr::track_step_columns());
    gr::State s = loaded;
    const double count = static_cast<double>(amplitudes.size());
    for (size_t k = 0; k < amplitudes.size(); ++k) {
      if (!ramp) s = loaded;
      ts.drive.amplitude = amplitudes[k];
      const gr::Tracked r = gr::track_resonance(s, ts, progress, static_cast<double>(k) / count, (k + 1.0) / count);
      gr::add_tracked_row(table, r, ts, loaded.piston.static_load);
      gr::add_step_rows(steps, r, ts);
      if (!quiet) {
        if (r.converged)
          std::fprintf(stderr, "%s: A = %.4g: omega0 = %.6g +- %.2g after %zu steps (%ld cycles)\n", tool.name.c_str(),
                       amplitudes[k], r.omega0, r.omega0_err, r.steps.size(), r.cycles);
        else
          std::fprintf(stderr, "%s: A = %.4g: not converged: %s\n", tool.name.c_str(), amplitudes[k], r.why.c_str());
      }
      // The next amplitude starts where this one ended, with its slope.
      ts.omega = r.converged ? r.omega0 : r.steps.back().omega;
      if (r.slope < 0) ts.slope = r.slope;
    }
    progress.finish();
    table.add_history(loaded.history);
    steps.add_history(loaded.history);
    std::vector<gr::OutputFile> files = {{args.text("output"), gr::format_tsv(table), false}};
    if (args.has("steps")) files.push_back({args.text("steps"), gr::format_tsv(steps), false});
    gr::write_outputs(files);
  });
}
