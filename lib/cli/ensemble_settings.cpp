#include "cli/ensemble_settings.hpp"

#include <sstream>

#include "base/error.hpp"

namespace gr {

EnsembleSettings ensemble_settings(const Args& args) {
  EnsembleSettings s;
  s.inputs = args.inputs();
  if (s.inputs.empty()) throw usage_error("", "no tables: give one per packing");
  if (args.has("labels")) {
    std::stringstream text(args.text("labels"));
    for (std::string l; std::getline(text, l, ',');) s.labels.push_back(l);
    if (s.labels.size() != s.inputs.size())
      throw usage_error("--labels", "gives " + std::to_string(s.labels.size()) + " label" +
                                        (s.labels.size() == 1 ? "" : "s") + " for " + std::to_string(s.inputs.size()) +
                                        " table" + (s.inputs.size() == 1 ? "" : "s"));
  }
  for (size_t k = s.labels.size(); k < s.inputs.size(); ++k) s.labels.push_back(std::to_string(k + 1));
  s.of = args.text("of");
  if (args.has("by")) s.by = args.text("by");
  if (args.has("err")) s.err = args.text("err");
  s.label = args.text("label");
  s.summary = args.flag("summary");
  s.output = args.text("output");
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
