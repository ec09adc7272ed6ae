#include "cli/state_tool.hpp"

#include <iostream>

#include "base/byte_stream.hpp"
#include "io/h5file.hpp"
#include "io/state_io.hpp"
#include "base/error.hpp"
#include "cli/tool.hpp"
#include "table/tsv.hpp"

namespace gr {

std::vector<OptionSpec> model_options() {
  return {
      {"hertz-g", 0, OptionKind::real, "10", "G", "Hertz constant g of the normal force g delta^(3/2).",
       Bound::positive},
      {"gamma-n", 0, OptionKind::real, "0.1", "GAMMA", "Normal damping gamma_n.", Bound::non_negative},
      {"gamma-s", 0, OptionKind::real, "0.1", "GAMMA", "Tangential damping gamma_s.", Bound::non_negative},
      {"tangential", 0, OptionKind::text, "surface", "surface|centre",
       "Relative velocity seen by the tangential damping: 'surface', the velocity of the two surfaces at "
       "the contact point, spins included (the standard reading, and the default); 'centre', the velocity of the centres, the paper's "
       "literal reading: the torques still spin the grains, but the spins do not act back on the forces.",
       Bound::none},
  };
}

Model model_from(const Args& args) {
  HertzLaw law;
  law.g = args.real("hertz-g");
  law.gamma_n = args.real("gamma-n");
  law.gamma_s = args.real("gamma-s");
  try {
    law.tangential = tangential_from_string(args.text("tangential"));
  } catch (const std::invalid_argument& e) {
    throw usage_error("--tangential", e.what());
  }
  Model m;
  m.law = law;
  return m;
}

OptionSpec report_option() {
  return {"report", 0, OptionKind::text, "", "FILE",
          "Also write the summary of the packing as a one-row table to FILE (see COLUMNS OF --REPORT).",
          Bound::none, FileRole::output};
}

void write_state_outputs(const ToolSpec& tool, const Args& args, State& s) {
  s.history.push_back(history_line(tool, args));
  H5File file = H5File::create();
  write_state(file.id(), s, compression_of(args));
  const PackingSummary m = summarise(s);
  std::vector<OutputFile> outputs = {{args.text("output"), file.image(), true}};
  if (args.has("report")) {
    Table report = summary_table(m);
    report.history = s.history;
    outputs.push_back({args.text("report"), format_tsv(report), false});
  }
  write_outputs(outputs);
  if (!args.flag("quiet")) std::cerr << tool.name << ": " << summary_line(m) << "\n";
}

ManSection summary_section() {
  ManSection s = columns_section(
      "Columns of --report",
      "After writing its state the tool prints one summary line on standard error (not with --quiet). With "
      "--report FILE the same numbers go to FILE as a table of one row (the history of the state comes "
      "first). All forces are conservative contact forces of the stored positions: velocities do not enter. "
      "The columns:",
      summary_columns());
  s.paragraphs.push_back(table_format);
  return s;
}

}  // namespace gr
