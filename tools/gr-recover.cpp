// gr-recover: condition a loaded packing by a strong drive, remove it, and
// follow its resonance while it rests under the static load (slow dynamics).
#include <cstdio>

#include "base/byte_stream.hpp"
#include "cli/recover_settings.hpp"
#include "cli/tool.hpp"
#include "cli/track_options.hpp"
#include "io/state_io.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-recover";
  t.purpose = "condition a loaded packing by a strong drive and follow its resonance as it rests (slow dynamics)";
  t.synopsis = "[options] [STATE] [-o TABLE]";
  t.description = {
      "gr-recover reads a loaded state (gr-state(5), or the /state of a drive record) and runs the protocol of "
      "the experiments on conditioning and slow dynamics. First a probe: the resonance of the state as it "
      "is, by fixed-phase tracking at the small amplitude -A (gr-track(1), TRACKING), omega0_before. Then the "
      "conditioning: the drive F(t) = (A_c / 10) sin(omega_c t) of gr-drive(1), at --condition-amplitude and "
      "--condition-omega (by default the probe's omega0_before), for --condition-cycles cycles from the input "
      "state. Then the drive is removed (at the end of a whole cycle, where its force is zero) and the "
      "packing rests under the static load alone, the contact damping on, the piston free. At each waiting "
      "time of --wait, counted from the removal, a copy of the resting packing is probed, again by tracking "
      "at -A, starting where the previous probe ended; the packing itself rests on untouched, so the probes "
      "measure without conditioning what they measure (no experiment can). One row per waiting time: omega0 "
      "with its error and its shift from omega0_before.",
      "A probe is not instantaneous: it drives its copy for probe_time (its steps' cycles), and the copy "
      "rests, and relaxes, meanwhile: omega0 at a wait shorter than probe_time is an average over the "
      "probe. A packing at rest after the drive, whose contacts do not age (the model's frictionless Hertz "
      "contacts keep no history), can still relax slowly through its soft modes: whether it does, and by "
      "how much, is what the table shows.",
      "A probe that does not converge gives omega0 nan, converged 0 and a message, and the run goes on; a "
      "probe of the input state that does not converge fails the run (exit 3). SIGINT or SIGTERM end it at "
      "once (exit 130, 143), writing nothing. Times in t0 (the Hertz constant g = 10 sets it)."};
  t.options = {
      {"amplitude", 'A', OptionKind::real, "0.002", "A", "The probes' drive amplitude A (the force on the piston is A/10).",
       Bound::positive},
      {"condition-amplitude", 0, OptionKind::real, "0.025", "A_C", "The conditioning drive's amplitude.", Bound::positive},
      {"condition-omega", 0, OptionKind::text, "auto", "W|auto",
       "The conditioning drive's frequency; auto: the resonance the first probe found.", Bound::none},
      {"condition-cycles", 0, OptionKind::integer, "100", "CYCLES", "Cycles of the conditioning drive.", Bound::positive,
       gr::FileRole::none, static_cast<double>(gr::max_cycles)},
      {"wait", 0, OptionKind::text, "100:100000:7:log", "LIST",
       "Waiting times after the drive is removed, rising: w1,w2,... or START:STOP:COUNT[:log] (t0).", Bound::none},
  };
  for (const gr::OptionSpec& o : gr::tracking_options("each probe")) t.options.push_back(o);
  t.options.push_back(gr::output_option("the table"));
  t.options.push_back(gr::progress_option());
  t.options.push_back(gr::quiet_option());
  t.sections = {gr::tracking_section(),
                gr::columns_section("Columns", "One row per waiting time:", gr::recovery_columns())};
  t.sections.back().paragraphs.push_back(gr::table_format);
  t.examples = {{"gr-recover loaded.h5 -o recovery.tsv", "Condition at A = 0.025 for 100 cycles; probe 7 times up to 1e5 t0."},
                {"gr-recover --condition-amplitude 0.04 --wait 30:300000:10:log loaded.h5",
                 "Harder, and longer."}};
  t.see_also = {"gr-track(1)", "gr-drive(1)", "gr-nrus(1)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::RecoverToolSettings settings = gr::recover_settings(args);
    gr::State loaded = gr::load_state(settings.input);
    const gr::RecoverySettings rs = gr::recovery_for(settings, tool, args, loaded);
    gr::Progress progress(tool.name, settings.progress);
    const gr::RecoveryTable found = gr::recovery_table(loaded, rs, progress);
    if (!settings.quiet)
      for (const std::string& line : found.summary) std::fprintf(stderr, "%s: %s\n", tool.name.c_str(), line.c_str());
    gr::write_atomic(settings.output, gr::format_tsv(found.table), false);
  });
}
