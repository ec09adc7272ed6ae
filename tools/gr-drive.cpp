// gr-drive: sweep a sinusoidal piston drive across frequencies and record
// the wall forces (the paper's measurement).
#include <cstdio>
#include <stdexcept>

#include "byte_stream.hpp"
#include "drive.hpp"
#include "error.hpp"
#include "interrupt.hpp"
#include "record.hpp"
#include "state_io.hpp"
#include "tool.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-drive";
  t.purpose = "drive a loaded packing at a sweep of frequencies and record the wall forces";
  t.synopsis = "--omega LIST [options] [STATE] [-o RECORD]";
  t.description = {
      "gr-drive reads a loaded state (gr-state(5), or the /state of a drive record to continue from it) and adds "
      "a sinusoidal force to the static load on the piston, F(t) = (A/10) sin(omega t), along y (compress) or x "
      "(shear). At each frequency it runs TRANSIENT cycles, discarded, then records CYCLES cycles: the forces "
      "the grains exert on the top wall f_t and on the bottom wall f_b (both components), the piston position "
      "and the mean grain-grain contact number, SAMPLES times per cycle; and per grain its mean position and "
      "its largest displacement from it, delta r_i = max_t |r_i(t) - r_i(0)|. The output is a drive record "
      "(gr-record(5)) for gr-spectrum(1), gr-contacts(1) and gr-softspots(1).",
      "The frequencies are swept in the order given (give them rising, as the paper does); each starts from "
      "the state the previous one left, the drive phase starting at zero. With --independent every frequency "
      "starts from the input state instead, so a sweep can be split across processes and the records merged "
      "by gr-spectrum.",
      "The amplitude convention: the drive force on the piston is A/10. The paper says that p = 0.005 puts "
      "1.92e-4 on each grain touching the piston (so 26 such grains and p the total force) and that A = 0.030 "
      "puts 1.15e-4 on each; the two agree only if the total drive force is A/10, and that is what this tool "
      "applies. The paper's amplitudes can be given as they are.",
      "Each sample is the mean of the wall forces and contact numbers over its interval (a box-car that keeps "
      "contact rattling above the sampling rate from aliasing; it scales the drive line of f_t and f_b alike), "
      "the piston position at its end. The step is the largest below --dt (default: the state's) that fits a "
      "whole number of times in a sample, so the measured window holds whole cycles exactly.",
      "The piston moves in y (and in x when shearing) under the static load, the drive and the grains. "
      "Gravity is the state's (gr-load removes it by default). The record appears under its name only when "
      "the sweep is complete. After each frequency the record so far goes to a checkpoint, CHECKPOINT "
      "(default FILE.partial for -o FILE; none for standard output unless given), marked incomplete. SIGINT "
      "or SIGTERM end the sweep within a sample: the finished frequencies stay in the checkpoint and the tool "
      "exits 130 or 143. With --resume the same command goes on from the checkpoint, if there is one, and "
      "writes the record an uninterrupted run would have written, the same bit for bit in every dataset; a "
      "checkpoint made with other settings or from another state is refused. The checkpoint is removed once "
      "the record is written. No other tool reads a checkpoint unless told to (--allow-incomplete).",
      "The settings are checked against the state before the first step: frequencies given twice, a sweep "
      "that does not rise (or fall) throughout, a frequency more than 100 times the contact frequency 2 pi / T "
      "of the state's stiffest contact, a --dt above the stability limit T/pi, more than 1e11 steps at one "
      "frequency, or positions that would need more than 8 GB are refused (exit 2). A compressional drive "
      "force A/10 above the static load p lifts the piston off the packing for part of each cycle: the tool "
      "says so on standard error. A run that becomes unstable (a value not finite, a grain out of the box) or "
      "whose piston loses the packing (no force on it over the measured cycles) stops with a message naming "
      "the frequency (exit 3)."};
  t.options = {
      {"omega", 0, OptionKind::text, "", "LIST",
       "Angular drive frequencies: w1,w2,... or START:STOP:COUNT (evenly spaced) or START:STOP:COUNT:log. "
       "Required.",
       Bound::none},
      {"amplitude", 'A', OptionKind::real, "0.025", "A", "Drive amplitude A; the force on the piston is A/10.",
       Bound::non_negative},
      {"mode", 0, OptionKind::text, "compress", "compress|shear", "Drive along y (compress) or x (shear).",
       Bound::none},
      {"transient", 0, OptionKind::integer, "20", "CYCLES", "Cycles discarded at each frequency.",
       Bound::non_negative, gr::FileRole::none, static_cast<double>(gr::max_cycles)},
      {"cycles", 0, OptionKind::integer, "50", "CYCLES", "Cycles recorded at each frequency.", Bound::positive,
       gr::FileRole::none, static_cast<double>(gr::max_cycles)},
      {"samples", 0, OptionKind::integer, "64", "N",
       "Samples per cycle, at least 3; the drive line is bin CYCLES of a spectrum of CYCLES x N samples.",
       Bound::positive, gr::FileRole::none, static_cast<double>(gr::max_samples_per_cycle)},
      {"independent", 0, OptionKind::flag, "", "", "Start every frequency from the input state.", Bound::none},
      {"dt", 0, OptionKind::real, "0", "DT", "Largest time step; 0: a tenth of the period of the stiffest contact at the start of each frequency "
       "(see TIME STEP).",
       Bound::non_negative},
      {"steps-per-sample", 0, OptionKind::integer, "0", "K",
       "Exactly K steps per sample (the step is then 2 pi / (omega SAMPLES K)), instead of the largest step "
       "below DT: K and 2K halve the step exactly, for convergence checks. 0: from DT.",
       Bound::non_negative, gr::FileRole::none, static_cast<double>(gr::max_steps_per_sample)},
      {"checkpoint", 0, OptionKind::text, "", "CHECKPOINT",
       "Where the finished frequencies are kept while the sweep runs; default FILE.partial for -o FILE.",
       Bound::none, gr::FileRole::output},
      {"resume", 0, OptionKind::flag, "", "",
       "Go on from the checkpoint of an interrupted run of the same command, if there is one.", Bound::none},
      gr::output_option("the drive record"),
      gr::progress_option(),
      gr::quiet_option(),
  };
  t.sections = {{"Noise",
                 {"Without gravity (gr-load's default) a packing keeps its rattlers: grains with no or only "
                  "force-free contacts, which the drive knocks about. Their collisions make eta sensitive to any "
                  "small change of the run, the time step included: in a 40-grain packing at p = 0.02 and "
                  "A = 0.001, eta near the peak moved by 1 to 3% between K, 2K, 4K and 8K steps per sample, "
                  "with no trend. With gravity kept on (gr-load --gravity on) the same sweep converges: 0.1% "
                  "between K and 2K. Read eta of a small packing without gravity as carrying a few per cent of "
                  "such noise; tests/sweep.bats checks time-step convergence with gravity on."}},
                {"Memory",
                 {"Positions are kept for every sample of the frequency being measured, as single-precision "
                  "offsets: 8 bytes x N x CYCLES x SAMPLES (18 MB for N = 700 and the defaults)."}},
                {"Time step",
                 {"By default the step is T/10, T the period of two small grains joined by the Hertz tangent "
                  "stiffness of the largest overlap of the state being driven (gr-load(1) prepares with T/40). "
                  "DESIGN.md asks that eta(omega) change by less than 1% when the step is halved. bench/timestep "
                  "(N = 700, p = 0.005, A = 0.025, gravity on, three frequencies around the peak) measured "
                  "0.46%, 0.29%, 0.22%, 0.14% and 0.07% for T/5, T/8, T/10, T/15 and T/40 against half the "
                  "step; T/10 is the largest that passes while staying a factor 3 below the stability limit "
                  "T/pi of velocity Verlet, as driven overlaps exceed the loaded ones. Without gravity the same "
                  "comparison moves by 0.5-1.7% at any step, T/40 included (see NOISE)."}},
                {"Threads",
                 {"Packings of 10000 grains or more split each time step over OpenMP threads (OMP_NUM_THREADS; "
                  "by default one per core), each thread a block of grains that moves every 20 steps to follow "
                  "the threads' measured speeds. Each grain's force is summed in the same order whatever the "
                  "number of threads and wherever the blocks lie, so the record is the same bit for bit. On two "
                  "cores (bench/scaling) two threads ran 1.5-1.7x faster than one at 10^4 grains and 2.0-2.2x at "
                  "10^5, depending on what else the machine ran. When the threads run slower than one thread would "
                  "(the cores taken by other programs: two such sweeps side by side, each with two threads on two "
                  "cores, ran 30x slower than serial), the run goes on alone for a while and tries again later, "
                  "with the same results. Smaller packings run on one thread, and `make -j` runs sweeps side by "
                  "side instead."}},
                {"Departures",
                 {"The paper does not say whether gravity stays on while driving; we follow gr-load(1), which "
                  "removes it by default so that p alone loads the packing. The A/10 convention is ours, chosen "
                  "so that the paper's stated per-grain forces hold for both p and A."}}};
  t.examples = {{"gr-drive -A 0.025 --omega 0.02:0.08:25 loaded.h5 -o sweep.h5", "A compressional sweep."},
                {"gr-pack -n 60 | gr-load | gr-drive --omega 0.05:0.2:16 | gr-spectrum | gr-fit --peak",
                 "The whole measurement through pipes."}};
  t.see_also = {"gr-load(1)", "gr-spectrum(1)", "gr-contacts(1)", "gr-record(5)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    gr::DriveSettings ds;
    if (!args.has("omega")) throw gr::usage_error("--omega", "is required: give the frequencies to sweep");
    try {
      ds.omegas = gr::parse_frequencies(args.text("omega"));
    } catch (const std::invalid_argument& e) {
      throw gr::usage_error("--omega", e.what());
    }
    const std::string mode = args.text("mode");
    if (mode != "compress" && mode != "shear") throw gr::usage_error("--mode", "must be compress or shear, got '" + mode + "'");
    ds.shear = mode == "shear";
    ds.amplitude = args.real("amplitude");
    ds.transient = args.integer("transient");
    ds.cycles = args.integer("cycles");
    ds.samples = args.integer("samples");
    ds.independent = args.flag("independent");
    ds.dt = args.real("dt");
    ds.steps_per_sample = args.integer("steps-per-sample");
    const std::string output = args.text("output");
    const std::string checkpoint =
        args.has("checkpoint") ? args.text("checkpoint") : output == "-" ? "" : output + ".partial";
    if (args.flag("resume") && checkpoint.empty())
      throw gr::usage_error("--resume", "needs a checkpoint to go on from: give -o FILE or --checkpoint");
    if (!checkpoint.empty()) gr::check_outputs({output, checkpoint}, args.input_files());
    const bool quiet = args.flag("quiet");

    gr::State loaded = gr::load_state(args.input());
    gr::check_settings(ds, loaded);
    if (!ds.shear && gr::drive_force_per_amplitude * ds.amplitude > loaded.piston.static_load && !quiet)
      std::fprintf(stderr, "%s: the drive force A/10 = %.4g exceeds the static load p = %.4g: the piston leaves the "
                           "packing for part of each cycle\n",
                   tool.name.c_str(), gr::drive_force_per_amplitude * ds.amplitude, loaded.piston.static_load);
    loaded.history.push_back(gr::history_line(tool, args));

    gr::DriveRecord record = gr::start_record(loaded, ds);
    if (args.flag("resume") && gr::file_exists(checkpoint)) {
      gr::DriveRecord saved = gr::load_record(checkpoint, true);
      const std::string why = gr::cannot_resume(saved, record);
      if (!why.empty())
        throw gr::data_error(checkpoint, "cannot be resumed by this run: " + why + "; remove it, or run without --resume");
      record.sweep = std::move(saved.sweep);
      record.state = std::move(saved.state);
    }

    gr::catch_interrupts();
    gr::Progress progress(tool.name, gr::progress_mode(args));
    auto keep = [&](const gr::DriveRecord& partial) {
      if (!checkpoint.empty()) gr::write_atomic(checkpoint, gr::record_image(partial), true);
    };
    try {
      gr::run_sweep(record, loaded, ds, progress, keep);
    } catch (const gr::Error& e) {
      if (!gr::interrupt_signal()) throw;
      progress.finish();
      const std::string kept = std::to_string(record.sweep.size()) + " of " + std::to_string(ds.omegas.size()) +
                               " frequencies finished";
      throw gr::Error(e.code(), "", e.what() + (": " + kept) +
                                        (checkpoint.empty() || record.sweep.empty()
                                             ? ", none kept"
                                             : " and kept in " + checkpoint + "; the same command with --resume goes on"));
    }

    gr::write_atomic(output, gr::record_image(record), true);
    if (!checkpoint.empty()) gr::remove_file(checkpoint);
    if (!quiet) std::fprintf(stderr, "%s: %s\n", tool.name.c_str(), gr::sweep_summary(record, progress.elapsed()).c_str());
  });
}
