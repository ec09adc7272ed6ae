#include "cli/spectrum_settings.hpp"

namespace gr {

SpectrumSettings spectrum_settings(const Args& args) {
  SpectrumSettings s;
  const std::string& component = args.text("component");  // one of the table's choices
  s.component = component == "x" ? 0 : component == "y" ? 1 : -1;
  s.full = args.flag("full");
  s.harmonics = args.flag("harmonics");
  s.blocks = args.integer("blocks");  // at least 2 by the table
  s.inputs = args.inputs_or_stdin();
  s.output = args.text("output");
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
