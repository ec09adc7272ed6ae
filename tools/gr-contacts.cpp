// gr-contacts: the contact number <Z_c> per frequency of drive records, or
// per grain of a state, with its rattlers.
#include <cstdio>
#include <iostream>

#include "base/byte_stream.hpp"
#include "analysis/contact_tables.hpp"
#include "base/error.hpp"
#include "io/h5file.hpp"
#include "io/record.hpp"
#include "cli/record_tool.hpp"
#include "io/state_io.hpp"
#include "analysis/branches.hpp"
#include "cli/tool.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  gr::ToolSpec t;
  t.name = "gr-contacts";
  t.purpose = "contact numbers of drive records (per frequency) or of a state (per grain)";
  t.synopsis = "[options] [RECORD... | STATE] [-o TABLE]";
  t.max_inputs = -1;
  t.description = {
      "For drive records (gr-record(5)) gr-contacts writes one row per frequency, sorted by omega within its "
      "branch (the up branch first; see gr-spectrum(1)): the "
      "grain-grain contact number <Z_c> = N^-1 sum_i Z_i averaged over the measured samples (z_mean), and "
      "its smallest and largest sample values (z_min, z_max); each sample is itself the mean over its "
      "interval.",
      "For a state (gr-state(5)) it writes one row per grain, with its contacts and whether it is a "
      "rattler, and prints on standard error the number of grains, <Z_c> and the number of rattlers.",
      "<Z_c> follows the paper's definition: the sum runs over all N grains, rattlers included, and counts "
      "grain-grain contacts only (a contact is an overlap, r_ij < (D_i + D_j) / 2).",
      gr::table_format};
  t.options = {gr::allow_incomplete_option(), gr::mix_option(), gr::output_option("the table"), gr::quiet_option()};
  t.sections = {gr::columns_section("Columns", "Of drive records, one row per frequency:",
                                    gr::frequency_contact_columns()),
                gr::columns_section("Columns of a state", "One row per grain:", gr::grain_contact_columns()),
                gr::record_checks_section()};
  t.examples = {{"gr-contacts sweep.h5", "<Z_c>(omega) of a sweep."},
                {"gr-contacts loaded.h5 > grains.tsv", "Per-grain contacts of a state, and its rattlers."}};
  t.see_also = {"gr-drive(1)", "gr-spectrum(1)", "gr-state(5)", "gr-record(5)"};
  return t;
}

// The per-grain table, with its summary on stderr.
gr::Table per_grain(const gr::State& s, const gr::ToolSpec& tool, bool quiet) {
  gr::Table t = gr::grain_contact_table(s);
  if (!quiet) {
    const size_t cz = t.column("z", ""), cr = t.column("rattler", "");
    double z = 0, rattlers = 0;
    for (const auto& row : t.rows) {
      z += row[cz];
      rattlers += row[cr];
    }
    std::fprintf(stderr, "%s: %zu grains, <Z_c> %.4f (rattlers included), %.0f rattlers\n", tool.name.c_str(),
                 s.size(), z / static_cast<double>(s.size()), rattlers);
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    std::vector<std::string> inputs = args.inputs();
    if (inputs.empty()) inputs.push_back("-");

    gr::Table table(gr::frequency_contact_columns());
    gr::SweepRecords records(args, tool.name);
    gr::FrequencySet measured;
    for (const auto& path : inputs) {
      const gr::H5File file = gr::H5File::read(path);
      if (file.format() == gr::state_format) {
        if (inputs.size() > 1) throw gr::usage_error(path, "a state is read alone, not with other inputs");
        const gr::State s = gr::state_of(file);
        table = per_grain(s, tool, args.flag("quiet"));
        table.add_history(s.history);
      } else {
        const gr::DriveRecord r = records.read(file);
        measured.add(r, file.source());
        gr::add_frequency_contact_rows(table, r);
        table.add_history(r.history);
      }
    }
    if (table.columns.front() == "omega") gr::sort_by_branch(table);
    table.add_history({gr::history_line(tool, args)});
    gr::write_atomic(args.text("output"), gr::format_tsv(table), false);
  });
}
