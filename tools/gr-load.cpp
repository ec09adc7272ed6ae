// gr-load: load a packing to a static pressure p, increment by increment.
#include "cli/load_settings.hpp"
#include "cli/state_tool.hpp"
#include "cli/tool.hpp"
#include "io/state_io.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-load";
  t.purpose = "load a granular packing to a static piston force";
  t.synopsis = "[options] [STATE] [-o STATE]";
  t.description = {
      "gr-load reads a state (gr-state(5); a drive record's /state is read as well), releases the piston and "
      "raises the static load on it in INCREMENTS equal steps to P, bringing the packing to rest after each "
      "step (the paper, section II). P is the total downward force on the piston, not a force per grain or per "
      "length: the paper's p = 0.005 gives 1.92e-4 per grain touching the piston with its 26 such grains.",
      "The piston moves in y only, under the load and the forces of the grains on it; its x stays fixed. "
      "Gravity is removed before loading unless --gravity on, and the output state records the gravity that "
      "applies from then on.",
      "The output is at rest: all velocities and spins are zero, and its time step dt is chosen afresh from "
      "the stiffest contact (a fortieth of the period of two small grains joined by the Hertz tangent "
      "stiffness 1.5 g delta^(1/2) of the largest overlap, or with friction by three times the tangential "
      "spring's, if that is stiffer: a spring at the rim moves a disk's contact point three times as far as "
      "its centre)."};
  t.options = {
      gr::OptionSpec{"pressure", 'p', OptionKind::real, "0.005", "P", "Total static force on the piston.",
                     Bound::non_negative}
          .with_needs({"pressure>0|gravity=on"}, "p = 0 with gravity off leaves nothing to hold the packing together"),
      {"increments", 0, OptionKind::integer, "10", "K", "Number of equal load increments.", Bound::positive,
       gr::FileRole::none, 1e6},
      gr::choice_option("gravity", "off", {"on", "off"},
                        "Whether the preparation's gravity stays on during loading and in the output."),
      {"piston-mass", 0, OptionKind::real, "0", "M", "Piston mass; 0 keeps the state's.", Bound::non_negative},
      {"ftol", 0, OptionKind::real, "1e-4", "TOL",
       "Settle criterion: at rest when every grain's net force is below TOL times the mean grain-grain contact "
       "force (where no two grains touch, as with a single grain between the walls: the mean force of the wall "
       "contacts) and the piston's net force below TOL times the current load.",
       Bound::positive},
  };
  for (auto& o : gr::friction_options()) t.options.push_back(o);
  t.options.insert(t.options.end(), {
      gr::report_option(),
      gr::output_option("the loaded state"),
      gr::compress_option("the state"),
      gr::progress_option(),
      gr::quiet_option(),
  });
  t.sections = {{"Settle criterion",
                 {"Each increment is brought to rest by FIRE (Bitzek et al., PRL 97, 170201, 2006) on the "
                  "conservative forces (contacts, gravity when on, the load on the piston); the damping of the "
                  "contact law plays no part in a static state. The criterion is the force one of --ftol, "
                  "checked at every FIRE iteration; velocities are then set to zero. A packing that does not "
                  "come to rest in 2e6 iterations is an error (exit 3).",
                  "With friction (--friction, or a state poured with it) the grains turn under FIRE as well, their "
                  "torques held to the same criterion (a torque over the grain's radius), and each FIRE "
                  "iteration stretches the tangential springs by the slip it makes: the springs end holding the "
                  "static tangential forces, within the Coulomb limit, and the state keeps them (gr-state(5), "
                  "/contacts) for gr-drive."}},
                gr::summary_section(), gr::preparation_threads_section()};
  t.examples = {{"gr-load -p 0.005 packed.h5 -o loaded.h5", "The paper's base pressure."},
                {"gr-pack -n 100 | gr-load -p 0.01 --report summary.tsv > loaded.h5",
                 "Through a pipe, with the summary kept as a table."}};
  t.see_also = {"gr-pack(1)", "gr-state(5)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::LoadToolSettings settings = gr::load_settings(args);
    gr::Progress progress(tool.name, settings.progress);
    gr::State s = gr::load_state(settings.input);
    try {
      gr::load(s, settings.load, progress);  // chooses the law over the state's
    } catch (const gr::LawChoiceError& e) {
      throw gr::law_choice_usage(e);
    }
    gr::write_state_outputs(tool, args, s);
  });
}
