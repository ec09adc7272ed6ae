#include "cli/export_settings.hpp"

namespace gr {

ExportSettings export_settings(const Args& args) {
  ExportSettings s;
  s.format = args.text("format") == "xyz" ? ExportFormat::xyz : ExportFormat::lammps;  // one of the table's choices
  if (args.has("frame")) s.frame = args.integer("frame");  // non-negative by the table
  s.input = args.input();
  s.output = args.text("output");
  if (args.has("lammps-input")) s.lammps_input = args.text("lammps-input");  // with -o FILE, by the table
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
