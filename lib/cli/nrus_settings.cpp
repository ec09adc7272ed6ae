#include "cli/nrus_settings.hpp"

#include "base/byte_stream.hpp"
#include "model/drive_record.hpp"

namespace gr {

NrusSettings nrus_settings(const Args& args) {
  NrusSettings s;
  if (args.has("branch")) s.branch = args.text("branch") == "up" ? branch_up : branch_down;
  const std::string& reference = args.text("reference");
  if (reference != "smallest") {
    // A reference file is an input: no output may overwrite it (run_tool has checked the others).
    std::vector<std::string> read = args.input_files();
    read.push_back(reference);
    check_outputs(args.output_files(), read);
    s.reference = reference;
  }
  s.inputs = args.inputs_or_stdin();
  s.output = args.text("output");
  if (args.has("fit")) s.fit = args.text("fit");
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
