// gr-export: a state or trajectory in the formats of other programs:
// extended XYZ (OVITO, ASE) and LAMMPS' data file with an input that
// reproduces our forces.
#include <cstdio>

#include "base/byte_stream.hpp"
#include "base/error.hpp"
#include "cli/export_settings.hpp"
#include "cli/tool.hpp"
#include "engine/neighbours.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-export";
  t.purpose = "write a state or trajectory as extended XYZ or as a LAMMPS data file and input";
  t.synopsis = "[options] [STATE|RECORD|TRAJECTORY] [-o FILE]";
  t.description = {
      "gr-export reads a state (gr-state(5)), the final state of a drive record (gr-record(5)) or a trajectory "
      "(gr-trajectory(5), from gr-drive --trajectory) and writes it for other programs.",
      "--format xyz (the default) writes extended XYZ, which OVITO and ASE (ase.io.read) read: one block per "
      "frame (every frame of a trajectory, or --frame K alone; a state is one frame), its second line "
      "Lattice (the box from the walls to the piston, with its corner as Origin), Properties, Time, omega "
      "(the drive frequency, 0 for a state) and piston (its x and y); then per grain: type (1, 2, ... by "
      "ascending diameter), pos and velo (z = 0), radius, contacts (with other grains) and force (the sum of "
      "the magnitudes of its contact forces, walls included). The contacts and forces of a state come from one "
      "force evaluation of its model; those of a trajectory were taken during the drive.",
      "--format lammps writes a LAMMPS data file (atom_style sphere: id type diameter density x y z, and the "
      "Velocities, the spin as wz) of one state or frame (--frame K, default the last): the grains, one atom "
      "type per diameter, and last the piston as a point particle (diameter 0, its density column its mass) of "
      "a type of its own; the box is the walls (x from the left to the right wall, y from the bottom to a "
      "largest diameter above the piston). With --lammps-input FILE it also writes the LAMMPS input that sets "
      "up our model and reads it: units lj, dimension 2, pair_style granular, the walls as wall/gran fixes, the "
      "piston as a wall that moves with its particle under the static load and the drive, the coefficients "
      "chosen so that LAMMPS' forces and piston are ours (see LAMMPS). Append a run and a dump to it and run "
      "lmp -in FILE [-var A A -var omega W [-var shear 1]]. gr-pack --import reads the data file back into the "
      "same box, and so a file LAMMPS writes from it (write_data), piston included."};
  t.options = {
      gr::choice_option("format", "xyz", {"xyz", "lammps"}, "Extended XYZ, or a LAMMPS data file."),
      {"frame", 0, OptionKind::integer, "", "K",
       "Only frame K of a trajectory (0 the first); default: all for xyz, the last for lammps.",
       Bound::non_negative},
      gr::OptionSpec{"lammps-input", 0, OptionKind::text, "", "FILE",
                     "With --format lammps: also write the LAMMPS input for the data file to FILE; it reads the "
                     "data file by the name given to -o.",
                     Bound::none, gr::FileRole::output}
          .with_needs({"format=lammps"})
          .with_needs({"output!=-"}, "reads the data file by its name"),
      gr::output_option("the export"),
      gr::quiet_option(),
  };
  t.sections = {
      {"Lammps",
       {"LAMMPS' granular hertz law is F = k_n sqrt(R_eff) delta^1.5 with R_eff = R_i R_j / (R_i + R_j), so each "
        "pair of sizes has k_n = g / sqrt(R_eff). Its mass_velocity damping is -eta m_eff v_n, ours is -gamma_n "
        "m_eff |r_ij| v_n with r_ij not a unit vector (gr-drive(1)), so eta = gamma_n (R_i + R_j): exact at "
        "contact, off by delta / (R_i + R_j) (below 1e-2 in a loaded packing) while the grains overlap and move. "
        "The tangential damping is linear_nohistory with x_gamma_t = gamma_s / gamma_n and mu = 1e10 (our "
        "model has no Coulomb limit), on the surface velocities, spins included, as ours; a state made with "
        "--tangential centre is refused (exit 1). Each wall is our image grain: a flat wall/gran with "
        "k_n = 2^1.5 g / sqrt(R_i) and eta = 2 gamma_n R_i per size; gravity, when the state has any, is a "
        "fix gravity. fix nve/sphere disc (I = m R^2 / 2, as ours) and enforce2d integrate, with the state's "
        "step and our neighbour skin, " + gr::message_number(gr::default_skin) + ".",
        "The piston: LAMMPS' walls carry no mass or load, so the input makes one. Its point particle (the data "
        "file's last atom, of the piston's mass, excluded from every pair) is integrated by fix nve; a plane "
        "region through it, moving with it (region move), is the piston's wall, a wall/gran/region fix per size "
        "with the law of the other walls, whose per-atom contact forces (contacts) are summed (compute reduce) "
        "into the force of the grains on the piston; fix addforce puts on the particle that force, the static "
        "load -p along y and the drive (A/10) sin(omega t), along y, or along x with -var shear 1 (the piston "
        "then free in x too; in compression its x is held, as in gr-drive(1)). The variables p (default the "
        "state's load), A and omega (default 0: the load alone) and shear are LAMMPS index variables, set with "
        "lmp -var; t is LAMMPS' time from step 0, so the drive's phase starts at zero as gr-drive's does at each "
        "frequency.",
        "Under friction (the Cundall-Strack law, gr-load(1) --friction) the tangential model is mindlin, whose "
        "spring k_t a xi (a = sqrt(R_eff delta) the contact radius) is ours for k_t = 1.5 RATIO k_n, with "
        "x_gamma_t = gamma_s / gamma_n and mu; the walls likewise. LAMMPS' data file holds no contact "
        "history, so a state whose springs are stretched is refused (exit 1): export one whose springs are "
        "not, such as gr-pack --import of the grains with --friction. LAMMPS turns a grain by the tangential "
        "force of a grain-grain contact at its contact point, R - delta/2 from the centre, ours at R "
        "(doc/design.md 1): the torques differ by delta / 2R, and so do turning trajectories; "
        "tests/friction.bats compares 300 steps of grains that do not turn, and one step of grains that do.",
        "At rest the forces agree to rounding: tests/exchange.bats runs LAMMPS for zero steps on an exported "
        "packing and compares its forces with ours grain by grain (1e-6 of the mean force; bench/engine does "
        "the same for 700 grains). Driven (40 grains at p = 0.005, omega = 0.05, 2 cycles at gr-drive's step "
        "for 16 samples of 40 steps), LAMMPS' piston follows gr-drive's to 0.08% of its motion in compression "
        "(A = 0.025) and to 0.07% (x) and 0.7% (y) in shear (A = 0.05); tests/exchange.bats checks 1% and 2%.",
        "What the input omits: nve/sphere evaluates the damping with the half-step velocity, so a run drifts "
        "from ours at order dt (gr-drive(1), TIME STEP); a run is one frequency, not a sweep (no transient, no "
        "measured window, none of gr-drive's sampled forces, positions or contacts: add thermo or fix ave/time "
        "output of v_piston_fy, c_piston_wall and the like); a shear drive that moves the piston sideways by "
        "more than half the box width loses its particle (LAMMPS stops: lost atoms); and, as before, LAMMPS' "
        "damping differs from ours by delta / (R_i + R_j) while grains overlap and move.",
        "LAMMPS takes a sphere's density per volume even in 2D; the data file gives 6 / (pi D), whose sphere "
        "has our mass D^2, and the input sets the masses per type exactly."}}};
  t.examples = {{"gr-export sweep-frames.h5 -o sweep.xyz", "The frames of gr-drive --trajectory, for OVITO."},
                {"gr-export --format lammps loaded.h5 -o grains.data --lammps-input in.lmp",
                 "A loaded packing for LAMMPS: echo 'run 1000' >> in.lmp; lmp -in in.lmp -var A 0.025 -var omega "
                 "0.05 drives it as gr-drive -A 0.025 --omega 0.05 does."}};
  t.see_also = {"gr-drive(1)", "gr-pack(1)", "gr-trajectory(5)", "gr-state(5)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::ExportSettings settings = gr::export_settings(args);
    const gr::Export e = gr::export_files(settings, gr::H5File::read(settings.input), gr::history_line(tool, args));
    gr::write_outputs(e.files);
    if (!settings.quiet) std::fprintf(stderr, "%s: %s\n", tool.name.c_str(), e.summary.c_str());
  });
}
