// gr-ensemble: the same table from several packings, with the mean of one
// column over them and its standard error.
#include <cstdio>
#include <sstream>

#include "base/byte_stream.hpp"
#include "analysis/ensemble.hpp"
#include "base/error.hpp"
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
      {"summary", 0, OptionKind::flag, "", "",
       "One row (per KEY value with --by): the columns common to all packings and the statistics.", Bound::none},
      gr::output_option("the ensemble table"),
      gr::quiet_option(),
  };
  t.max_inputs = -1;
  t.sections = {gr::columns_section("Columns",
                                    "Each packing's columns, then the label column (not with --summary), then:",
                                    gr::ensemble_columns("COLUMN", "COLUMN's"))};
  t.examples = {{"gr-ensemble --of omega0 --labels 1,2,3 s1/peak.tsv s2/peak.tsv s3/peak.tsv > peak.tsv",
                 "The peaks of three packings, with omega0_mean and omega0_sem."},
                {"gr-ensemble --of delta --by p --summary s1/delta-omega0.tsv s2/delta-omega0.tsv",
                 "Delta omega_0 against p, each p's mean and standard error over two packings."}};
  t.see_also = {"gr-fit(1)", "gr-spectrum(1)"};
  return t;
}

std::vector<std::string> split_labels(const std::string& text) {
  std::vector<std::string> labels;
  std::stringstream s(text);
  for (std::string l; std::getline(s, l, ',');) labels.push_back(l);
  return labels;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const std::vector<std::string>& inputs = args.inputs();
    if (inputs.empty()) throw gr::usage_error("", "no tables: give one per packing");
    std::vector<std::string> labels = args.has("labels") ? split_labels(args.text("labels")) : std::vector<std::string>{};
    if (args.has("labels") && labels.size() != inputs.size())
      throw gr::usage_error("--labels", "gives " + std::to_string(labels.size()) + " label" + (labels.size() == 1 ? "" : "s") +
                                            " for " + std::to_string(inputs.size()) + " table" + (inputs.size() == 1 ? "" : "s"));
    for (size_t k = labels.size(); k < inputs.size(); ++k) labels.push_back(std::to_string(k + 1));

    std::vector<gr::Member> members;
    for (size_t k = 0; k < inputs.size(); ++k) members.push_back({inputs[k], labels[k], gr::read_table(inputs[k], tool.name)});
    gr::check_distinct(members);
    const std::string& of = args.text("of");
    const std::string by = args.has("by") ? args.text("by") : "";
    members = gr::on_common_columns(members, {of, by});
    gr::Table out = args.flag("summary") ? gr::ensemble_summary(members, of, by)
                                         : gr::ensemble_rows(members, of, args.text("label"), by);
    out.add_history({gr::history_line(tool, args)});
    for (const auto& line : gr::members_left_out(members, of, args.text("label"), by))
      std::fprintf(stderr, "%s: %s: not in the mean\n", tool.name.c_str(), line.c_str());
    gr::write_outputs({{args.text("output"), gr::format_tsv(out), false}});
    if (!args.flag("quiet")) {
      const gr::Table& first = members.front().table;
      const std::vector<gr::EnsembleStats> groups = gr::ensemble_stats(members, of, by);
      for (size_t r = 0; r < groups.size(); ++r) {
        char where[64] = "";
        if (!by.empty()) std::snprintf(where, sizeof where, " at %s = %.6g", by.c_str(), first.rows[r][first.column(by, "")]);
        std::fprintf(stderr, "%s: %s%s = %.6g +- %.2g over %zu of %zu packings\n", tool.name.c_str(), of.c_str(), where,
                     groups[r].mean, groups[r].sem, groups[r].members, members.size());
      }
    }
  });
}
