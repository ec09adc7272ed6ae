#include "cli/fit_settings.hpp"

#include "model/drive_record.hpp"

namespace gr {

FitSettings fit_settings(const Args& args) {
  FitSettings s;
  s.mode = args.flag("power-law")    ? FitMode::power_law
           : args.flag("jumps")      ? FitMode::jumps
           : args.flag("hysteresis") ? FitMode::hysteresis
                                     : FitMode::peak;
  s.readout = parse_readout(args.text("readout"));
  if (args.has("x")) s.x = args.text("x");
  if (args.has("y")) s.y = args.text("y");
  if (args.has("y-err")) s.y_err = args.text("y-err");
  if (args.has("branch")) s.branch = args.text("branch") == "up" ? branch_up : branch_down;
  s.nan_on_no_fit = args.text("no-fit") == "nan";
  s.columns = args.flag("columns");
  if (args.has("curve")) s.curve = args.text("curve");
  s.inputs = args.inputs_or_stdin();
  s.output = args.text("output");
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
