#include "cli/export_settings.hpp"

#include "base/error.hpp"

namespace gr {

ExportSettings export_settings(const Args& args) {
  ExportSettings s;
  s.format = args.text("format") == "xyz" ? ExportFormat::xyz : ExportFormat::lammps;  // one of the table's choices
  if (args.has("frame")) s.frame = args.integer("frame");  // non-negative by the table
  s.input = args.input();
  s.output = args.text("output");
  if (args.has("lammps-input")) {
    if (s.output == "-") throw usage_error("--lammps-input", "reads the data file by its name: give -o FILE");
    s.lammps_input = args.text("lammps-input");
  }
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
