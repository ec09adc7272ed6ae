// gr-contacts: the contact number <Z_c> per frequency of drive records, or
// per grain of a state, with its rattlers.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "byte_stream.hpp"
#include "diagnostics.hpp"
#include "error.hpp"
#include "h5file.hpp"
#include "record.hpp"
#include "record_tool.hpp"
#include "state_io.hpp"
#include "tool.hpp"
#include "tsv.hpp"

namespace {

gr::ToolSpec spec() {
  gr::ToolSpec t;
  t.name = "gr-contacts";
  t.purpose = "contact numbers of drive records (per frequency) or of a state (per grain)";
  t.synopsis = "[options] [RECORD... | STATE] [-o TABLE]";
  t.max_inputs = -1;
  t.description = {
      "For drive records (gr-record(5)) gr-contacts writes one row per frequency, sorted by omega: the "
      "grain-grain contact number <Z_c> = N^-1 sum_i Z_i averaged over the measured samples (z_mean), and "
      "its smallest and largest sample values (z_min, z_max); each sample is itself the mean over its "
      "interval. Columns: omega z_mean z_min z_max amplitude p.",
      "For a state (gr-state(5)) it writes one row per grain: i x y diameter z (contacts with other grains) "
      "walls (contacts with walls and piston) rattler (1 for a grain with fewer than 2 contacts of any "
      "kind, a zero mode of the packing), and prints on standard error the number of grains, <Z_c> and the "
      "number of rattlers.",
      "<Z_c> follows the paper's definition: the sum runs over all N grains, rattlers included, and counts "
      "grain-grain contacts only (a contact is an overlap, r_ij < (D_i + D_j) / 2)."};
  t.options = {gr::allow_incomplete_option(), gr::mix_option(), gr::output_option("the table"), gr::quiet_option()};
  t.examples = {{"gr-contacts sweep.h5", "<Z_c>(omega) of a sweep."},
                {"gr-contacts loaded.h5 > grains.tsv", "Per-grain contacts of a state, and its rattlers."}};
  t.see_also = {"gr-drive(1)", "gr-spectrum(1)", "gr-state(5)", "gr-record(5)"};
  return t;
}

gr::Table per_grain(const gr::State& s, const gr::ToolSpec& tool, bool quiet) {
  const gr::ContactCounts c = gr::count_contacts(s);
  gr::Table t;
  t.columns = {"i", "x", "y", "diameter", "z", "walls", "rattler"};
  long rattlers = 0, z = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    rattlers += c.rattler(i);
    z += c.grains[i];
    t.rows.push_back({static_cast<double>(i), s.x[i], s.y[i], s.diameter[i], static_cast<double>(c.grains[i]),
                      static_cast<double>(c.walls[i]), c.rattler(i) ? 1.0 : 0.0});
  }
  if (!quiet)
    std::fprintf(stderr, "%s: %zu grains, <Z_c> %.4f (rattlers included), %ld rattlers\n", tool.name.c_str(),
                 s.size(), static_cast<double>(z) / static_cast<double>(s.size()), rattlers);
  return t;
}

void per_frequency(const gr::DriveRecord& r, gr::Table& t) {
  for (const auto& f : r.sweep) {
    double sum = 0;
    for (double z : f.contacts) sum += z;
    t.rows.push_back({f.omega, sum / static_cast<double>(f.contacts.size()),
                      *std::min_element(f.contacts.begin(), f.contacts.end()),
                      *std::max_element(f.contacts.begin(), f.contacts.end()), r.amplitude,
                      r.state.piston.static_load});
  }
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    std::vector<std::string> inputs = args.inputs();
    if (inputs.empty()) inputs.push_back("-");

    gr::Table table;
    table.columns = {"omega", "z_mean", "z_min", "z_max", "amplitude", "p"};
    gr::DriveRecord first;
    for (const auto& path : inputs) {
      const gr::H5File file = gr::H5File::read(path);
      if (file.format() == gr::state_format) {
        if (inputs.size() > 1) throw gr::usage_error(path, "a state is read alone, not with other inputs");
        table = per_grain(gr::state_of(file), tool, args.flag("quiet"));
      } else {
        gr::DriveRecord r = gr::read_record(file, args, tool.name);
        if (&path == &inputs.front()) {
          first = r;
          first.sweep.clear();
        } else {
          gr::check_same_sweep(first, r, file.source(), args);
        }
        per_frequency(r, table);
      }
    }
    if (table.columns.front() == "omega") table.sort_by(0);
    gr::write_atomic(args.text("output"), gr::format_tsv(table), false);
  });
}
