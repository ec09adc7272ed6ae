// gr-ensemble: the same table from several packings, with the mean of one
// column over them and its standard error.
#include <cstdio>

#include "base/byte_stream.hpp"
#include "cli/ensemble_settings.hpp"
#include "cli/tool.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-ensemble";
  t.purpose = "combine one table per packing into an ensemble: a column's mean and its standard error";
  t.synopsis = "--of COLUMN [options] TABLE... [-o TABLE]";
  t.description = {
      "gr-ensemble reads K tables of one row each, made the same way from K packings (the gr-fit(1) tables of "
      "the peaks of one (p, A) for K seeds, say), and writes them as one table, on the columns that every table "
      "has (a fit's table carries the columns that were constant over its input, which can differ between "
      "packings): "
      "each packing's row, a column naming the packing (--label, from --labels), and the mean of column "
      "COLUMN over the packings with its standard error, standard deviation and the number of packings that "
      "entered them. With --summary it writes one row instead: the columns whose value is the same in every "
      "packing (p and A of a sweep), then the mean, standard error, standard deviation and count.",
      "With --by KEY the tables have a row per value of column KEY (a packing's Delta omega_0 for every p, "
      "say), the same values in the same order in every table; each row is averaged with the same row of the "
      "other packings, and --summary writes one row per KEY value. A packing with no row for some KEY value "
      "is an error, not a gap: write its row with nan.",
      "A packing whose COLUMN is not a finite number (nan: gr-fit found no peak) is left out of the mean and "
      "counted out of `packings`; its row stays in the table, and standard error names it, one line each, "
      "even with -q. The standard error is the sample standard deviation (K - 1 in the denominator) over "
      "sqrt(K); with fewer than two packings it is nan.",
      "With --err ERR each packing's own standard error of COLUMN (gr-fit's omega0_err for its omega0, say) "
      "enters too: COLUMN_mean_err is COLUMN_sem and sqrt(sum of the K errors squared) / K in quadrature, and "
      "the line on standard error gives it. Use it where a packing's value is itself a measurement with an "
      "error that the spread need not show: K packings whose peaks are read at the same grid point of the same "
      "frequency list have COLUMN_sd = 0, while each is only known to within that grid's resolution. Where the "
      "errors are independent and the spread already shows them, the quadrature counts them twice, and "
      "COLUMN_mean_err overstates the error by at most a factor sqrt(2): the conservative side.",
      "Each table must be a packing of its own: a file given twice (by name or through a link) or a copy of "
      "another (the same rows and the same history, which names the packing; tables without a history are not "
      "compared) is refused (exit 1), as is a label given twice (--labels 1,1 or 1,1.0; exit 2), since either "
      "would count one packing twice in every mean.",
      gr::table_format};
  t.options = {
      gr::OptionSpec{"of", 0, OptionKind::text, "", "COLUMN", "The column to average over the packings.", Bound::none}
          .as_required(),
      {"labels", 0, OptionKind::text, "", "L1,L2,...",
       "The packings' labels (numbers), one per table in order; default 1, 2, ..., K.", Bound::none},
      {"label", 0, OptionKind::text, "seed", "NAME", "The name of the labels' column.", Bound::none},
      {"by", 0, OptionKind::text, "", "KEY",
       "Tables of a row per value of column KEY, averaged row by row (see above).", Bound::none},
      {"err", 0, OptionKind::text, "", "ERR",
       "Column ERR holds each packing's own standard error of COLUMN; adds COLUMN_mean_err (see above).", Bound::none},
      {"summary", 0, OptionKind::flag, "", "",
       "One row (per KEY value with --by): the columns common to all packings and the statistics.", Bound::none},
      gr::output_option("the ensemble table"),
      gr::quiet_option(),
  };
  t.max_inputs = -1;
  t.sections = {gr::columns_section("Columns",
                                    "Each packing's columns, then the label column (not with --summary), then:",
                                    gr::ensemble_columns("COLUMN", "COLUMN's", true))};
  t.examples = {{"gr-ensemble --of omega0 --labels 1,2,3 s1/peak.tsv s2/peak.tsv s3/peak.tsv > peak.tsv",
                 "The peaks of three packings, with omega0_mean and omega0_sem."},
                {"gr-ensemble --of omega0 --err omega0_err --summary s1/peak.tsv s2/peak.tsv s3/peak.tsv",
                 "Their mean and omega0_mean_err, the standard error with each peak's own error (its grid's) in it."},
                {"gr-ensemble --of delta --by p --summary s1/delta-omega0.tsv s2/delta-omega0.tsv",
                 "Delta omega_0 against p, each p's mean and standard error over two packings."}};
  t.see_also = {"gr-fit(1)", "gr-spectrum(1)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::EnsembleSettings settings = gr::ensemble_settings(args);
    std::vector<gr::Member> members;
    for (size_t k = 0; k < settings.inputs.size(); ++k)
      members.push_back({settings.inputs[k], settings.labels[k], gr::read_table(settings.inputs[k], tool.name)});
    gr::EnsembleResult result = gr::ensemble_of(std::move(members), settings);
    result.table.add_history({gr::history_line(tool, args)});
    for (const auto& line : result.left_out) std::fprintf(stderr, "%s: %s: not in the mean\n", tool.name.c_str(), line.c_str());
    gr::write_outputs({{settings.output, gr::format_tsv(result.table), false}});
    if (!settings.quiet)
      for (const auto& line : result.stats) std::fprintf(stderr, "%s: %s\n", tool.name.c_str(), line.c_str());
  });
}
