#include "cli/contact_settings.hpp"

namespace gr {

ContactSettings contact_settings(const Args& args) {
  ContactSettings s;
  if (!args.inputs().empty()) s.inputs = args.inputs();
  s.output = args.text("output");
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
