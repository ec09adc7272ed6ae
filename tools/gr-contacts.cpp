// gr-contacts: the contact number <Z_c> per frequency of drive records, or
// per grain of a state, with its rattlers.
#include <cstdio>

#include "analysis/contact_tables.hpp"
#include "base/byte_stream.hpp"
#include "cli/contact_settings.hpp"
#include "cli/record_tool.hpp"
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

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::ContactSettings settings = gr::contact_settings(args);
    gr::SweepRecords records(args, tool.name);
    gr::ContactTable found =
        gr::contact_table(settings, [&](const gr::H5File& file) { return records.read(file); });
    if (!settings.quiet && !found.summary.empty())
      std::fprintf(stderr, "%s: %s\n", tool.name.c_str(), found.summary.c_str());
    found.table.add_history({gr::history_line(tool, args)});
    gr::write_atomic(settings.output, gr::format_tsv(found.table), false);
  });
}
