// gr-drive: sweep a sinusoidal piston drive across frequencies and record
// the wall forces (the paper's measurement).
#include "base/byte_stream.hpp"
#include "cli/drive_settings.hpp"
#include "cli/tool.hpp"
#include "io/state_io.hpp"
#include "protocol/drive.hpp"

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
      "The frequencies are swept in the order given (give them rising, as the paper does), or in the order "
      "--direction names; each starts from the state the previous one left, the drive phase starting at zero. "
      "With --independent every frequency starts from the input state instead, so a sweep can be split across "
      "processes and the records merged by gr-spectrum. Each frequency of the record is marked with its "
      "branch, up (reached from below) or down (from above): see DIRECTIONS.",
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
      "(default FILE.partial for -o FILE; none for standard output or /dev/null unless given), marked incomplete. SIGINT "
      "or SIGTERM end the sweep within a sample: the finished frequencies stay in the checkpoint and the tool "
      "exits 130 or 143; after the last frequency, while the record and a trajectory are being written, they "
      "end it at once, writing nothing, the checkpoint holding every frequency. With --resume the same command goes on from the checkpoint, if there is one, and "
      "writes the record an uninterrupted run would have written, the same bit for bit in every dataset; without "
      "--resume a run starts afresh, and its first checkpoint replaces one that is there. The "
      "checkpoint is removed once the record is written. No other tool reads a checkpoint unless told to "
      "(--allow-incomplete).",
      "A checkpoint carries a digest of its content (content_digest, gr-record(5)), which every reader of it "
      "checks: one changed after it was written, by a program that keeps HDF5's checksums valid (h5py: forces "
      "scaled, a grain moved, the time changed), is refused (exit 1), and so is one without a digest (an older "
      "gr-drive's). The digest is not a key's signature: it tells a changed or damaged checkpoint, not a forged "
      "one whose digest was computed again. A checkpoint of another sweep under the same name (other settings or "
      "another input state: a study rerun without the DRIVE_FLAGS or LOAD_FLAGS it was killed with) is neither "
      "refused nor lost: --resume sets it aside as CHECKPOINT.KEY, KEY a digest of its settings and input state, "
      "and says so on standard error (even with -q), and a later --resume of that sweep takes it back and goes "
      "on from it. Before the sweep the tool makes and removes a temporary beside each output, so that a "
      "missing or read-only directory is an error (exit 1) before the first step, not after the last; when the "
      "record cannot be written at the end (a full disk), the message says how many frequencies the checkpoint "
      "holds and that the same command with --resume goes on.",
      "The settings are checked against the state before the first step: frequencies given twice, a sweep "
      "that does not rise (or fall) throughout, a frequency more than 100 times the contact frequency 2 pi / T "
      "of the state's stiffest contact, a --dt above the stability limit T/pi, more than 1e11 steps at one "
      "frequency, or positions that would need more than 8 GB are refused (exit 2); so is, as bad data (exit 1), a "
      "state whose piston carries no static load (p = 0), as the unloaded packing gr-pack writes: nothing would "
      "hold the piston to the grains; load it with gr-load(1) first. A compressional drive "
      "force A/10 above the static load p lifts the piston off the packing for part of each cycle: the tool "
      "says so on standard error. A run that becomes unstable (a value not finite, a grain out of the box) or "
      "whose piston loses the packing (no force on it over the measured cycles) stops with a message naming "
      "the frequency (exit 3)."};
  t.options = {
      gr::OptionSpec{"omega", 0, OptionKind::text, "", "LIST",
       "Angular drive frequencies: w1,w2,... or START:STOP:COUNT (evenly spaced) or START:STOP:COUNT:log, or "
       "auto[:N]: N (default 31) evenly spaced from 0.4 to 1.6 times the omega_0 that the linear response of the "
       "input state predicts (see AUTOMATIC WINDOW).",
       Bound::none}.as_required(),
      gr::OptionSpec{"direction", 0, OptionKind::text, "", "",
       "Sweep the frequencies of --omega rising (up), falling (down), or rising and then falling back over the "
       "same ones (updown: one record holding both branches, the highest frequency measured at the end of "
       "each); see DIRECTIONS. Default: in the order given, which must rise or fall throughout, or rise and "
       "then fall.",
       Bound::none}.with_choices({"up", "down", "updown"}).with_excludes({"independent"}),
      {"amplitude", 'A', OptionKind::real, "0.025", "A", "Drive amplitude A; the force on the piston is A/10.",
       Bound::non_negative},
      gr::choice_option("mode", "compress", {"compress", "shear"}, "Drive along y (compress) or x (shear)."),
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
      gr::OptionSpec{"resume", 0, OptionKind::flag, "", "",
       "Go on from the checkpoint of an interrupted run of the same command, if there is one; a checkpoint of "
       "another sweep is set aside for it (see DESCRIPTION).",
       Bound::none}
          .with_needs({"output!=-|checkpoint"}, "needs a checkpoint to go on from"),
      gr::OptionSpec{"trajectory", 0, OptionKind::text, "", "FILE",
       "Also write frames of the measured cycles to FILE (gr-trajectory(5)) and the XDMF sidecar that ParaView "
       "opens beside it (FILE with its extension replaced by .xdmf); see TRAJECTORY.",
       Bound::none, gr::FileRole::output}
          .with_needs({"trajectory!=-"}, "needs a file name (the XDMF sidecar points to it)")
          .with_excludes({"resume"}),
      gr::OptionSpec{"every", 0, OptionKind::integer, "64", "K",
       "With --trajectory: a frame at the end of every K-th sample of the measured cycles.", Bound::positive,
       gr::FileRole::none, static_cast<double>(gr::max_samples)}.with_needs({"trajectory"}),
      gr::output_option("the drive record"),
      gr::compress_option("the record and its checkpoint"),
      gr::progress_option(),
      gr::quiet_option(),
  };
  t.sections = {{"Automatic window",
                 {"With --omega auto[:N] the frequencies come from the state: the tool linearises it and solves its "
                  "damped linear response to the drive, as gr-modes --response does (the same code; --mode shear "
                  "gives the shear response), first at 81 frequencies log-spaced over the 4 decades below the "
                  "contact frequency 2 pi / T of its stiffest contact, then at 41 evenly spaced over the two scan "
                  "steps either side of the highest eta, and fits that peak as gr-fit --peak --readout lorentzian does: omega_0, the "
                  "resonance at A -> 0. A peak this does not resolve (the fit fails, or a half width is below the "
                  "spacing: a Q above about 90, as the stuck springs of a frictional packing give) is scanned again "
                  "the same way over two steps of that scan either side of its highest eta, up to four times. It sweeps N frequencies (default 31) evenly spaced from 0.4 omega_0 to "
                  "1.6 omega_0, rising, and says so on standard error. A state whose response has no peak in "
                  "the scan (the highest eta at or next to one of its ends, a response that is not finite, no contact at "
                  "all) is refused as bad data (exit 1), before any step. The grid swept is in the record's "
                  "sweep_settings and, every omega to 17 digits, at the end of its history line; --resume "
                  "computes it again from the same input state, so it resumes the same sweep.",
                  "Why this width: a finite drive moves the peak, and by more than its width. In five 60-grain "
                  "packings (seeds 1-5, p = 0.005) swept over this window (31 frequencies, the default cycles) at "
                  "A = 1e-5, 0.01, 0.025 and 0.04, the driven eta was highest at a frequency between 0.60 and "
                  "1.40 omega_0, and at both ends of the window below 0.78 of that highest value. Softer (a packing whose A = 0.025 peak "
                  "lay at 0.6 omega_0) because the drive softens the contacts; harder (up to 1.4 omega_0) where "
                  "the drive opens the nearly force-free contacts a loading leaves and the sweep measures a "
                  "stiffer state than the one linearised (see gr-modes(1), AGAINST A DRIVEN SWEEP). A sweep "
                  "that finds its peak at an end of the window needs a wider one, given as START:STOP:COUNT. In shear the "
                  "loaded state's omega_0 lay 3% and 9% above the driven peak at A = 1e-5 (seeds 1 and 3): "
                  "the first shear cycles open weak contacts; the state after ten of them predicts it to 0.2% "
                  "(gr-modes(1), AGAINST A DRIVEN SWEEP)."}},
                {"Directions",
                 {"A softening resonance driven hard enough is bistable over a band of frequencies: below the "
                  "peak of the response curve, which leans to lower frequencies, a state of small response and "
                  "one of large response both persist. Which one a sweep finds depends on where it came from. "
                  "Swept up it stays on the lower branch until that branch ends and jumps up onto the upper one; "
                  "swept down it stays on the upper branch past the peak until that branch ends, at a lower "
                  "frequency, and jumps down. The two jumps and the area between the two branches measure the "
                  "hysteresis (gr-fit --hysteresis). The paper swept up.",
                  "--direction up or down sorts the frequencies of --omega; updown sweeps them up and then down "
                  "again without a break, so that 2N frequencies are measured for N given, the highest twice "
                  "(the last of the up branch, then the first of the down branch, which starts from the state "
                  "the up branch left). Every frequency is recorded with its branch (/sweep/branch, "
                  "gr-record(5)), which gr-spectrum(1) and gr-contacts(1) write as the column branch, 1 for up "
                  "and -1 for down, and by which gr-fit(1) keeps the branches apart. Without --direction the "
                  "branch is the direction of the order given; a list that rises and then falls is an up branch "
                  "and then, from the first frequency that does not rise (a top given twice starts it), a down "
                  "branch. --independent frequencies all start from the input "
                  "state, have no history and no branch of their own: they are marked up, and --direction "
                  "does not combine with --independent.",
                  "A jump found on a coarse grid is placed to within its bracket, the two frequencies it lies "
                  "between. To place it to a finer step, sweep again from the same loaded state with the same "
                  "frequencies up to the bracket and then finer steps across it (--omega w1,w2,..., each to 17 "
                  "digits as /sweep/omega holds it: one part in 1e16 of omega changes the run; for the down "
                  "branch of an updown sweep, the whole up branch, the top again and the down branch to the "
                  "bracket first): every frequency up to the bracket then repeats the first sweep bit for bit, "
                  "so the fine steps start from the same state with the same history, and the second sweep "
                  "costs the frequencies up to the bracket again plus the fine ones (bench/refine prints both "
                  "and what they find)."}},
                {"Noise",
                 {"Without gravity (gr-load's default) a driven packing keeps its rattlers and, at the paper's "
                  "amplitudes, is often chaotic or settles in one of several states: eta of one frequency then "
                  "depends on any small change of the run. Changing omega by 1e-6 of itself (a phase of 4e-4 "
                  "over 70 cycles) moved eta by up to 8% in 60-grain packings at A = 0.04 and up to 3% at "
                  "A = 0.005 (bench/accuracy steps), by 0.17% rms over the demo's sweep (N = 700, A = 0.025; "
                  "0.55% at most), and by 1e-5, smoothly, at A = 1e-5. A change of the step moves eta by as "
                  "much, and now and then a run falls into another state of the packing, several per cent "
                  "away. This scatter is statistical: gr-fit's errors, from the scatter of eta about the fitted "
                  "peak, include it. (The differences of 1-3% between step sizes once read as this noise were "
                  "mostly the systematic error of an earlier integrator; see TIME STEP.) With gravity kept on "
                  "(gr-load --gravity on) a 40-grain packing at p = 0.02, A = 0.001 responds smoothly: replicas "
                  "agree to 1e-6 and eta converges at order 2 in the step."}},
                {"Memory",
                 {"Positions are kept for every sample of the frequency being measured, as single-precision "
                  "offsets: 8 bytes x N x CYCLES x SAMPLES (18 MB for N = 700 and the defaults)."}},
                {"Time step",
                 {"By default the step is T/10, T the period of two small grains joined by the Hertz tangent "
                  "stiffness of the largest overlap of the state being driven (under friction, by three times the "
                  "tangential spring's if that is stiffer: gr-load(1)), taken at the start of each "
                  "frequency (gr-load(1) prepares with T/40); the step used is the largest below it that fits a "
                  "whole number K of times in a sample. T/10 stays a factor 3 below velocity Verlet's stability "
                  "limit T/pi, as driven overlaps exceed the loaded ones.",
                  "The damping forces are evaluated with the velocity predicted for the end of the step, "
                  "v + dt F/m (gr-tools' integrator, after Groot and Warren), so that eta converges as dt^2 and "
                  "its dt -> 0 limit is the Richardson extrapolation eta(2K) + (eta(2K) - eta(K)) / 3 from K and "
                  "2K steps per sample (--steps-per-sample halves the step exactly). Evaluated with the "
                  "half-step velocity instead (LAMMPS' nve/sphere, and earlier versions of gr-tools) the "
                  "damping lags by dt/2, which stiffens every damped contact and shifts the resonance up: eta "
                  "converged only as dt, and at the default step it was 1 to 2% off its limit on the flanks of "
                  "the resonance (a 60-grain packing at A = 1e-5: -1.0% at 0.85 omega_0, +1.9% at 1.15 omega_0).",
                  "Where the packing responds smoothly (A = 1e-5; bench/accuracy rule: three 60-grain packings at "
                  "p = 0.005, nine frequencies from half to twice omega_0) eta converges at order 2, and at "
                  "T/10 lies within 0.23% of its limit (T/14: 0.11%; T/7: 0.43%; at T/5 it was off by up to "
                  "180%): T/10 is the cheapest of these steps that keeps 0.5% "
                  "with a margin. tests/accuracy.bats checks 0.5% on both flanks. At the paper's amplitudes the step's "
                  "error is of the size of the scatter of NOISE: in the demo's sweep (N = 700, A = 0.025) eta "
                  "at the default step differs from the limit by 0.26% rms over the 31 frequencies, what that "
                  "scatter alone gives, and omega_0 by 0.16%, a fourteenth of its fit error; in 60-grain "
                  "packings at A = 0.005 and 0.04, averaged over 8 replicas, by at most 0.23% on average over "
                  "each flank and the peak. Single frequencies, where the response is not smooth in the step, "
                  "converge unevenly: one at A = 0.005 was off by 1.5% (standard error 0.13%); at A = 0.04 the "
                  "scatter of single runs, up to 8%, hides the step's error at single frequencies. bench/accuracy prints the budget of step, transient and measured window; the "
                  "README gives it for the demo and for PRESET=paper."}},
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
                {"Trajectory",
                 {"With --trajectory FILE the sweep also keeps frames: at the end of every K-th sample (--every) "
                  "of the measured cycles of each frequency, counted from the first measured sample of that "
                  "frequency (so the transient gives none, and with K = SAMPLES one frame ends each cycle), each "
                  "grain's position, velocity, contacts with other grains and the sum of the magnitudes of its "
                  "contact forces (walls included), and the piston's position and velocity, at that instant. "
                  "They go to FILE, an HDF5 file of layout gr-trajectory(5), one group per frame, with the state "
                  "driven; the XDMF sidecar beside it (a Temporal collection of Polyvertex grids, the position, the radius "
                  "and the per-grain fields as point attributes) opens in ParaView (File, Open, the .xdmf, the "
                  "XDMF reader; glyphs scaled by radius draw the grains) and in meshio, whose TimeSeriesReader "
                  "keeps the first frame's points and gives each frame's positions as the point data position "
                  "(gr-trajectory(5)). gr-export(1) writes the frames as "
                  "extended XYZ for OVITO or ASE. The frames are held in memory, 48 bytes per grain and frame, "
                  "and written with the record, all at once; writing them takes a time that grows faster than their "
                  "number, each frame's name compared with those before it in the checksummed header of /frames "
                  "(gr-trajectory(5)), so keep a trajectory to some thousands of frames with --every. An "
                  "interrupted sweep writes no trajectory, and "
                  "--trajectory does not combine with --resume (the checkpoint keeps no frames)."}},
                {"Departures",
                 {"The paper does not say whether gravity stays on while driving; we follow gr-load(1), which "
                  "removes it by default so that p alone loads the packing. The A/10 convention is ours, chosen "
                  "so that the paper's stated per-grain forces hold for both p and A."}}};
  t.examples = {{"gr-drive -A 0.025 --omega 0.02:0.08:25 loaded.h5 -o sweep.h5", "A compressional sweep."},
                {"gr-pack -n 60 | gr-load | gr-drive --omega 0.05:0.2:16 | gr-spectrum | gr-fit --peak",
                 "The whole measurement through pipes."}};
  t.see_also = {"gr-load(1)", "gr-modes(1)", "gr-spectrum(1)", "gr-contacts(1)", "gr-record(5)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::DriveRunSettings settings = gr::drive_settings(args);
    // Before the first step: a missing or read-only directory fails now, not after the sweep.
    gr::check_outputs(settings.outputs(), args.input_files());
    gr::run_drive(settings, gr::load_state(settings.input), gr::history_line(tool, args), tool.name);
  });
}
