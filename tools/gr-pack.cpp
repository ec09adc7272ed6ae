// gr-pack: make an unloaded granular packing by the paper's pouring protocol,
// or import one from a table.
#include "cli/pack_settings.hpp"
#include "cli/state_tool.hpp"
#include "cli/tool.hpp"
#include "io/state_io.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-pack";
  t.purpose = "make an unloaded 2D bidisperse granular packing";
  t.synopsis = "[options] [-o STATE]";
  t.max_inputs = 0;
  t.description = {
      "gr-pack pours N disks, a mixture of small (diameter 1) and large (diameter RATIO) grains, into a box and "
      "brings them to rest, following the preparation of Olson Reichhardt et al. (the paper), section II. The "
      "result is an unloaded state (gr-state(5)) for gr-load(1).",
      "The grains start as a granular gas on a jittered lattice, moving at GAS-SPEED in random directions. "
      "With the left wall open and the piston held at the top, gravity GRAVITY along +x settles them against "
      "the right wall; a background drag of rate GRAVITY/0.02 (terminal speed 0.02) damps the pour, which "
      "lasts long enough for the gas to fall and 5 drag times more. FIRE then brings the pile to rest. The "
      "left wall closes at the packing's edge (x = 0), gravity turns to -y, the packing settles for 5 drag "
      "times and FIRE brings it to rest again. The state keeps gravity (0, -GRAVITY); gr-load removes it by "
      "default. The drag and FIRE act only here, never in a measurement.",
      "The box height is chosen so that the packing's height over width is ASPECT, assuming an area fraction "
      "of 0.84; the width follows from the pour. With the defaults about 26 grains touch the piston at "
      "N = 700, as in the paper.",
      "With --import FILE the protocol is skipped: the grains are read from a table (a line of column names, "
      "then one line of numbers per grain; '#' lines are comments) with columns x, y and diameter "
      "(optionally vx with vy, spin and angle) in any order, and the box is --box or the tightest box around "
      "the grains. Gravity is then (0, -GRAVITY).",
      "FILE may also be a LAMMPS data file (recognised by its header line 'N atoms'): the Atoms section of "
      "atom_style sphere (id type diameter density x y z), and Velocities if there are any (vx, vy and wz as "
      "the spin), grains ordered by atom ID; other sections (Masses aside) are refused. The masses, inertia "
      "and contact model are ours (the data file's densities and types are not read). A point particle "
      "(diameter 0; at most one) is not a grain but the piston, as gr-export(1) writes it: its y is the "
      "piston's, its density column the piston's mass (unless --piston-mass), its velocity the piston's. The "
      "box is --box, else the walls named by the title line of a file written by gr-export, else the data "
      "file's box (xlo and xhi the side walls, ylo the bottom, the piston that point or else yhi: a file LAMMPS "
      "wrote from gr-export's input comes back into the same box).",
      "What an import cannot read is refused (exit 1), never dropped: a column other than those above (vz, "
      "mass: rename or remove it), a column named twice, vx without vy or vy without vx, a Velocities section "
      "that lacks an atom (as in LAMMPS, a Velocities section gives every atom's velocity; without one all are "
      "at rest), an atom count that is not a whole number from 1 to 10^8. The grains' own numbers are checked "
      "first (finite positions, velocities, angles and spins; positive diameters), before the box and the "
      "piston's mass are made from them, then the state as gr-state(5) says (CHECKS ON READ), which keeps the "
      "walls within 10^6 smallest diameters of the origin."};
  t.options = {
      gr::OptionSpec{"grains", 'n', OptionKind::integer, "700", "N", "Number of grains.", Bound::positive, gr::FileRole::none,
       static_cast<double>(gr::max_grains)}.with_excludes({"import"}),
      gr::OptionSpec{"ratio", 0, OptionKind::real, "1.4", "RATIO", "Diameter of the large grains over that of the small.",
       Bound::positive}.with_excludes({"import"}),
      gr::OptionSpec{"large-fraction", 0, OptionKind::real, "0.5", "F", "Fraction of large grains (rounded to a whole number).",
       Bound::non_negative, gr::FileRole::none, 1}.with_excludes({"import"}),
      gr::OptionSpec{"seed", 0, OptionKind::integer, "1", "SEED",
       "Seed of the random gas (GSL mt19937, which takes 32-bit seeds).", Bound::non_negative, gr::FileRole::none,
       4294967295.0}.with_excludes({"import"}),
      gr::OptionSpec{"aspect", 0, OptionKind::real, "0.57", "H/W", "Height over width of the packed box.", Bound::positive}.with_excludes({"import"}),
      gr::OptionSpec{"gravity", 0, OptionKind::real, "1e-4", "G_G",
       "Gravitational acceleration g_g of the preparation; the weight of grain i is m_i g_g.",
       Bound::non_negative}
          .with_needs({"gravity>0|import"}, "pouring needs a positive gravity"),
      gr::OptionSpec{"gas-speed", 0, OptionKind::real, "0.01", "V", "Initial speed of the grains in the gas.",
       Bound::non_negative}.with_excludes({"import"}),
      {"piston-mass", 0, OptionKind::real, "0", "M",
       "Piston mass; 0 gives the mass of one layer of grains across the box: width / mean diameter times the "
       "mean grain mass.",
       Bound::non_negative},
      {"ftol", 0, OptionKind::real, "1e-4", "TOL",
       "At rest when every grain's net force is below TOL times the mean grain-grain contact force.",
       Bound::positive},
      {"import", 0, OptionKind::text, "", "FILE", "Read the grains from a TSV or a LAMMPS data file instead of pouring them.",
       Bound::none, gr::FileRole::input},
      gr::OptionSpec{"box", 0, OptionKind::text, "", "L,R,B,T",
       "With --import: left, right and bottom walls and the piston height.", Bound::none}.with_needs({"import"}),
  };
  for (auto& o : gr::model_options()) t.options.push_back(o);
  for (auto& o : gr::friction_options()) t.options.push_back(o);
  t.options.push_back(gr::report_option());
  t.options.push_back(gr::output_option("the state"));
  t.options.push_back(gr::compress_option("the state"));
  t.options.push_back(gr::progress_option());
  t.options.push_back(gr::quiet_option());
  t.sections = {gr::summary_section(),
                {"Departures",
                 {"The paper gives no gravity, gas speed or piston mass; the defaults above are ours. The "
                  "pour uses a background drag and FIRE to come to rest in reasonable time, as doc/design.md "
                  "allows for preparation."}},
                gr::preparation_threads_section()};
  t.examples = {{"gr-pack -n 700 -o packed.h5", "The paper's packing."},
                {"gr-pack -n 60 | gr-load -p 0.005 > loaded.h5", "A small packing, loaded, through a pipe."},
                {"gr-pack --import column.tsv --box 0,1,0,10.2 --gravity 0 -o column.h5",
                 "An exact configuration from a table."}};
  t.see_also = {"gr-load(1)", "gr-export(1)", "gr-state(5)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::PackRunSettings settings = gr::pack_settings(args);
    gr::State s = gr::make_packing(settings, tool.name);
    gr::write_state_outputs(tool, args, s);
  });
}
