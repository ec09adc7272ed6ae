#include "cli/contact_settings.hpp"

namespace gr {

ContactSettings contact_settings(const Args& args) {
  ContactSettings s;
  s.inputs = args.inputs_or_stdin();
  s.output = args.text("output");
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
