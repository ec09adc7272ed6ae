// gr-softspots: the map of the grains' largest displacements at one drive
// frequency, and its soft spots (local maxima).
#include <cstdio>

#include "base/byte_stream.hpp"
#include "base/error.hpp"
#include "io/record.hpp"
#include "cli/record_tool.hpp"
#include "analysis/softspots.hpp"
#include "cli/softspot_settings.hpp"
#include "cli/tool.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-softspots";
  t.purpose = "map the grains' largest displacements at one frequency and find the soft spots";
  t.synopsis = "[--index K | --omega W | --peak FIT] [options] [RECORD] [-o SPOTS]";
  t.description = {
      "gr-softspots reads a drive record (gr-record(5)) and picks one of its frequencies: by --index, the one "
      "nearest --omega, the one nearest the omega0 of a gr-fit(1) table given by --peak, or by default the "
      "one with the largest eta. For each grain the record holds delta r_i = max_t |r_i(t) - r_i(0)| over "
      "the measured cycles, r_i(0) its mean position.",
      "The map is a Gaussian kernel average of delta r_i on a regular grid of spacing GRID over the box: "
      "m(x) = sum_i w_i delta r_i / sum_i w_i with w_i = exp(-|x - r_i(0)|^2 / 2 KERNEL^2), grains farther "
      "than 3 KERNEL left out. The soft spots are local maxima of the map (grid nodes higher than their 8 "
      "neighbours) that stand out of it: by default those above the map's mean plus SIGMAS standard "
      "deviations (--sigmas); or those above an absolute height (--threshold); or, with --prominence K, "
      "those whose prominence (how far the map descends from the maximum before it can reach a higher one; "
      "for the highest, its height above the lowest node) exceeds K times the map's robust spread (1.4826 "
      "times the median absolute deviation of its nodes). Prominence over spread does not change when every "
      "delta r_i is scaled, so that one K could serve every A, p and N, where a height threshold rises with "
      "the drive; against a null model its K could not be fixed (see CALIBRATION OF --PROMINENCE).",
      "With --outliers K the spots are single grains, as the paper describes them (\"an individual grain "
      "has a much higher amplitude of motion than the grains that surround it\"): a grain whose delta r_i is "
      "above that of every grain within RADIUS of it (mean positions) and exceeds their median by more than "
      "the median such excess plus K times the robust spread of the excesses over all grains (see SINGLE "
      "GRAINS). The map is still written (--map) but does not enter.",
      "With --null SEED the map is made from the same delta r_i dealt out to the grains in a random order "
      "(GSL's mt19937 seeded with SEED): the same distribution of values without spatial structure, whose "
      "spots are noise; the number of spots a criterion finds there is its false-alarm rate.",
      "The output lists the spots, highest first; their number goes to standard error. --map writes the "
      "map, one block of rows per grid row separated by blank lines (gnuplot's pm3d and contour read it as "
      "is).",
      gr::table_format};
  t.options = {
      {"index", 0, OptionKind::integer, "", "K", "The K-th frequency of the record (0 the first).",
       Bound::non_negative},
      {"omega", 0, OptionKind::real, "", "W", "The recorded frequency nearest W.", Bound::positive},
      {"peak", 0, OptionKind::text, "", "FILE", "The recorded frequency nearest omega0 of a gr-fit --peak table.",
       Bound::none, gr::FileRole::input},
      {"grid", 0, OptionKind::real, "0.5", "H", "Spacing of the map's grid.", Bound::positive},
      {"kernel", 0, OptionKind::real, "1", "SIGMA", "Width of the Gaussian kernel.", Bound::positive},
      {"sigmas", 0, OptionKind::real, "1.5", "K", "Spots above the map's mean + K standard deviations (the default).",
       Bound::non_negative},
      {"prominence", 0, OptionKind::real, "", "K",
       "Instead: spots whose prominence exceeds K times the map's robust spread.", Bound::non_negative},
      {"threshold", 0, OptionKind::real, "", "T", "Instead: spots above an absolute height T.",
       Bound::non_negative},
      {"outliers", 0, OptionKind::real, "", "K",
       "Instead: single grains that move more than their neighbours, by K robust spreads (see SINGLE GRAINS; "
       "5.5 is the calibrated value).",
       Bound::positive},
      gr::OptionSpec{"radius", 0, OptionKind::real, "2", "R", "With --outliers: a grain's neighbours lie within R of it.",
       Bound::positive}.with_needs({"outliers"}),
      {"null", 0, OptionKind::integer, "", "SEED", "Map the displacements shuffled among the grains (a null model).",
       Bound::non_negative},
      {"map", 0, OptionKind::text, "", "FILE", "Also write the map to FILE.", Bound::none,
       gr::FileRole::output},
      gr::allow_incomplete_option(),
      gr::output_option("the soft spots"),
      gr::quiet_option(),
  };
  t.groups = {{gr::GroupRule::at_most_one, {"index", "omega", "peak"}},
              {gr::GroupRule::at_most_one, {"sigmas", "threshold", "prominence", "outliers"}}};
  t.sections = {{"Single grains",
                 {"--outliers asks of each grain whether it moves more than the grains around it, which is what the "
                  "paper calls a soft spot. Its excess (delta r_i less the median delta r of its neighbours) is "
                  "compared with the spread of all grains' excesses, so that the criterion does not change when "
                  "every delta r_i is scaled (by the drive's amplitude, say), and does not look at the map, whose "
                  "kernel spreads one grain's motion over its neighbourhood.",
                  "K = 5.5 was fixed once, on synthetic records (gr-probe spikes, tests/softspots.bats): a smooth "
                  "field times 1 + noise g_i (g_i standard normal, noise 5% and 20%) on the 700 grains of a "
                  "packing. Without planted spots the largest excess of a map is 5.0 to 5.4 spreads at the 95th "
                  "percentile of 60 maps (median 3.9), so at K = 5.5 fewer than 1 map in 20 shows a spot that is "
                  "noise; at N = 150 the 95th percentile is 3.9 (the largest of fewer grains). Planted single "
                  "grains raised by 8 noise standard deviations are found 56 times in 60, by 10 every time. On the "
                  "sweeps of PRESET=ensemble (N = 700, p = 0.005) real maps hold 10 to 30 such grains near the "
                  "resonance, nearly as many at K = 8 as at K = 3.5: they stand far out of the noise, a third of "
                  "them rattlers of the loaded state (gr-contacts)."}},
                {"Calibration of --prominence",
                 {"bench/softspots compares real maps (N = 150 and 700, p = 0.005, A = 0.010 and 0.030, near the "
                  "resonance) with null maps of their own delta r_i shuffled (--null): the largest prominence of a "
                  "null map is 7 to 27 times its robust spread (median over 40 seeds; 95th percentile 12 to 46), "
                  "that of the real maps 4 to 29 times. The highest peaks of a map of delta r_i are made by single "
                  "grains that move far (rattlers), which the shuffle keeps: against this null model no real map's "
                  "maximum stands out, and a K fixed from it would find no spot. So --prominence has no default; "
                  "--outliers counts those single grains instead."}},
                gr::columns_section("Columns", "The soft spots, highest first:", gr::spot_columns()),
                gr::columns_section("Columns of --map", "One row per node of the grid:", gr::map_columns()),
                gr::record_checks_section()};
  t.examples = {{"gr-softspots --peak peak.tsv --map map.tsv sweep.h5 > spots.tsv",
                 "Soft spots at the resonance, and the map to draw."}};
  t.see_also = {"gr-drive(1)", "gr-fit(1)", "gr-record(5)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    gr::SoftSpotSettings settings = gr::softspot_settings(args);
    gr::Table fit;  // of --peak
    if (!settings.peak.empty()) {
      fit = gr::read_table(settings.peak, tool.name);
      settings.omega = gr::peak_omega(fit, settings.peak);
    }
    const gr::H5File file = gr::H5File::read(args.input());
    const gr::DriveRecord r = gr::SweepRecords(args, tool.name).read(file);

    gr::SoftSpotSelection found = gr::select_soft_spots(r, settings, file.source());

    gr::Table& out = found.spot_table;
    out.add_history(r.history);
    out.add_history(fit.history);
    out.add_history({gr::history_line(tool, args)});
    std::vector<gr::OutputFile> files = {{settings.output, gr::format_tsv(out), false}};
    if (!settings.map.empty()) {
      found.map_table.history = out.history;
      files.push_back({settings.map, gr::format_tsv(found.map_table), false});
    }
    gr::write_outputs(files);
    if (!settings.quiet)
      std::fprintf(stderr, "%s: omega = %.6g (frequency %zu of %zu): %zu soft spots %s (map %d x %d)\n",
                   tool.name.c_str(), r.sweep[found.index].omega, found.index, r.sweep.size(), found.spots.size(),
                   found.criterion.c_str(), found.map.nx, found.map.ny);
  });
}
