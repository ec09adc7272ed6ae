#include "tool.hpp"

#include <iostream>
#include <new>

#include "error.hpp"
#include "version.hpp"

namespace gr {

int run_tool(const ToolSpec& tool, int argc, char** argv, const std::function<void(const Args&)>& body) {
  try {
    Args args = parse_args(tool, argc, argv);
    if (args.exit_now()) return exit_ok;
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

std::string history_line(const ToolSpec& tool, const Args& args) {
  return tool.name + " " + build_version() + ": " + args.command_line() + " [effective: " + args.effective() + "]";
}

}  // namespace gr
