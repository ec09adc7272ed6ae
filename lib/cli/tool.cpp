#include "cli/tool.hpp"

#include <iostream>
#include <new>

#include "base/byte_stream.hpp"
#include "base/error.hpp"
#include "base/version.hpp"

namespace gr {

int run_tool(const ToolSpec& tool, int argc, char** argv, const std::function<void(const Args&)>& body) {
  try {
    Args args = parse_args(tool, argc, argv);
    if (args.exit_now()) return exit_ok;
    check_outputs(args.output_files(), args.input_files());
    body(args);
    return exit_ok;
  } catch (const Error& e) {
    std::cerr << tool.name << ": " << (e.subject().empty() ? "" : e.subject() + ": ") << e.what() << "\n";
    return e.code();
  } catch (const std::bad_alloc&) {
    std::cerr << tool.name << ": out of memory\n";
    return exit_simulation;
  } catch (const std::exception& e) {
    std::cerr << tool.name << ": internal error: " << e.what() << "\n";
    return exit_data;
  }
}

ProgressMode progress_mode(const Args& args) {
  // The table holds its values and that it does not combine with --quiet.
  const std::string& p = args.text("progress");
  if (args.flag("quiet")) return ProgressMode::off;
  if (p == "never") return ProgressMode::off;
  if (stderr_is_terminal()) return ProgressMode::terminal;
  return p == "always" ? ProgressMode::lines : ProgressMode::off;
}

h5::Compression compression_of(const Args& args) {
  return args.flag("compress") ? h5::Compression::deflate : h5::Compression::none;
}

std::string history_line(const ToolSpec& tool, const Args& args) {
  return tool.name + " " + build_version() + ": " + args.command_line() + " [effective: " + args.effective() + "]";
}

}  // namespace gr
