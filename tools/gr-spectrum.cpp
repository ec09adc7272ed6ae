// gr-spectrum: power spectra of the recorded wall forces and the
// transmission eta = S_b / S_t at the drive frequency, per frequency.
#include <iostream>

#include "base/byte_stream.hpp"
#include "cli/record_tool.hpp"
#include "cli/spectrum_settings.hpp"
#include "cli/tool.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-spectrum";
  t.purpose = "transmission eta(omega) from the power spectra of drive records";
  t.synopsis = "[options] [RECORD...] [-o TABLE]";
  t.max_inputs = -1;
  t.description = {
      "gr-spectrum reads one or more drive records (gr-record(5); none or - reads standard input) and computes "
      "the power spectra S(nu) of the forces of the grains on the top wall, f_t, and on the bottom wall, f_b, "
      "over the measured cycles of each frequency (FFTW, no window: the record holds whole cycles, so the "
      "drive line falls in one bin, bin CYCLES, and does not leak). It writes one row per frequency, sorted "
      "by omega: eta = S_b(nu_d) / S_t(nu_d) at the drive frequency nu_d = omega / 2 pi, both powers, and "
      "the phase of f_b relative to f_t there.",
      "Each row carries the branch of its frequency (1 up, -1 down: gr-drive --direction). The branches are "
      "kept apart: the rows of the up branch come first, then those of the down branch, each sorted by "
      "omega, so that an updown record, or an up and a down record given together, gives one table whose "
      "branches gr-fit(1) reads apart. A frequency measured twice on one branch is an error (exit 1), not "
      "two rows: a record given twice, or two sweeps over the same frequencies (split sweeps of "
      "--independent must not overlap).",
      "The component is y for a compressional record and x for a shear one, unless --component says "
      "otherwise. S(nu_k) = 2 |X_k|^2 / n^2 for n samples: a sine of amplitude a has power a^2 / 2 in its "
      "bin (the DC and Nyquist bins carry |X_k|^2 / n^2).",
      "eta_sem, the standard error of eta, comes from the spread of the measured cycles: they are split into "
      "B contiguous blocks of whole cycles (--blocks; block j holds cycles floor(j CYCLES / B) to "
      "floor((j + 1) CYCLES / B), so the drive line is a bin of each block's spectrum too), eta is found in "
      "each block as in the whole, and eta_sem is the standard deviation of the B values over sqrt(B). To "
      "first order in the noise eta is the mean of the block values, so eta_sem is its standard error as "
      "long as the blocks are independent: a block must be long against the correlation time of the "
      "forces (the ring-down of the resonance, about Q / pi cycles). B = 10 splits gr-drive's default 50 "
      "cycles into blocks of 5 and gives eta_sem to about 1 / sqrt(2 (B - 1)), 24%. A record of fewer than "
      "2B cycles (a block needs 2, or its drive line lies next to the DC bin) gets eta_sem nan and a "
      "warning. eta_sem is the statistical error of the measured window only: a slow drift of eta across "
      "it, a transient not yet decayed, shows as a trend of the block values and is not covered (it moves "
      "eta against a later window by more than eta_sem); a longer TRANSIENT of gr-drive removes it.",
      "With --harmonics each row also gives the second and third harmonics of the drive in both wall forces, "
      "S(2 nu_d) / S(nu_d) and S(3 nu_d) / S(nu_d) of f_t and of f_b, each with its standard error over the "
      "same blocks as eta_sem (see COLUMNS WITH --HARMONICS): the nonlinearity of the response that nonlinear "
      "acoustics and NRUS read, which the A -> 0 limit of gr-modes --response has none of. A sample is the mean "
      "of the force over its interval (gr-drive(1)), which scales the k-th harmonic by sinc(pi k / SAMPLES) "
      "against the force itself (0.2% and 0.7% in power at k = 2 and 3 and 64 samples); the ratios are "
      "corrected for it, so that records of other --samples give the same ones. A harmonic at or above the "
      "Nyquist frequency (k >= SAMPLES / 2) is nan.",
      "With --full it writes the whole spectra instead, one row per bin and frequency.", gr::table_format};
  t.options = {
      gr::choice_option("component", "auto", {"auto", "x", "y"},
                        "Force component analysed; auto: y when compressing, x when shearing."),
      gr::OptionSpec{"blocks", 0, OptionKind::integer, std::to_string(gr::default_blocks), "B",
                     "Blocks of cycles for eta_sem.", Bound::positive}
          .with_min(2),
      gr::OptionSpec{"harmonics", 0, OptionKind::flag, "", "",
                     "Also the second and third harmonics of the drive in the forces on the top and the bottom "
                     "wall, over the drive line, with their standard errors (COLUMNS WITH --HARMONICS).",
                     Bound::none}
          .with_excludes({"full"}),
      {"full", 0, OptionKind::flag, "", "", "Write whole spectra rather than the drive line.", Bound::none},
      gr::allow_incomplete_option(),
      gr::mix_option(),
      gr::output_option("the table"),
      gr::quiet_option(),
  };
  t.sections = {gr::columns_section("Columns", "One row per frequency, the up branch first, each branch sorted by omega:", gr::transmission_columns()),
                {"Strain",
                 {"epsilon and stress put a sweep in the terms of nonlinear resonant ultrasound spectroscopy, whose "
                  "experiments give the resonance against the dynamic strain (gr-nrus(1)). epsilon = a_p / H: a_p "
                  "is the amplitude of the piston's displacement along the analysed component at the drive line, "
                  "sqrt(2 S) of the power S of the sampled piston position in bin CYCLES (the piston is sampled at "
                  "the end of each interval, its own value: no box-car enters), and H the packing's height, the "
                  "mean piston position over the measured cycles above the bottom wall. Compressional, epsilon is "
                  "the amplitude of the axial strain of the column; shearing (the x component), of the shear strain. "
                  "The experiments measure the strain at the sample's free end (an accelerometer, an "
                  "interferometer): the piston is that end here.",
                  "stress = F_b / L: F_b is the amplitude of the force of the grains on the bottom wall at the drive "
                  "line, sqrt(2 S_b), divided by sin(pi / S) / (pi / S) for S samples a cycle (the box-car of the "
                  "sample means, which scales eta's two powers alike, is undone here), and L = right - left the "
                  "wall's length: a stress of the 2D packing, force per length, in f0/a0.",
                  "Both are amplitudes of the first harmonic: a response with harmonics (a jumping, chaotic "
                  "packing) has more in other bins (--full). gr-fit --peak writes them at the peak, and gr-modes "
                  "--response, the linear response, writes them to linear order in A."}},
                gr::columns_section("Columns with --harmonics",
                                    "After those above, in each row, for the frequency's drive line nu_d:",
                                    gr::harmonic_columns()),
                gr::columns_section("Columns with --full", "One row per bin and frequency:", gr::spectrum_columns()),
                gr::record_checks_section()};
  t.examples = {{"gr-spectrum sweep.h5 > eta.tsv", "eta(omega) of one sweep."},
                {"gr-spectrum part1.h5 part2.h5 -o eta.tsv", "A sweep split with gr-drive --independent."}};
  t.see_also = {"gr-drive(1)", "gr-fit(1)", "gr-record(5)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::SpectrumSettings settings = gr::spectrum_settings(args);
    gr::SweepRecords records(args, tool.name);
    gr::SpectrumTable found = gr::spectrum_table(
        settings, [&](const std::string& path) { return records.read(gr::H5File::read(path)); });
    found.table.add_history({gr::history_line(tool, args)});
    // Said once every record has been read.
    if (!settings.quiet)
      for (const auto& w : found.warnings) std::cerr << tool.name << ": warning: " << w << "\n";
    gr::write_atomic(settings.output, gr::format_tsv(found.table), false);
  });
}
