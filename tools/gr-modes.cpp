// gr-modes: the normal modes of a loaded packing and its linear response to
// the piston's drive, from the equations of motion linearised about it.
#include <cstdio>

#include "analysis/spectrum.hpp"
#include "base/byte_stream.hpp"
#include "cli/modes_settings.hpp"
#include "cli/tool.hpp"
#include "io/state_io.hpp"
#include "linear/modes.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-modes";
  t.purpose = "normal modes and linear-response spectrum of a loaded packing, without driving it";
  t.synopsis = "[options] [STATE] [-o MODES]  |  --response --omega LIST [options] [STATE] [-o TABLE]";
  t.description = {
      "gr-modes reads a state at rest (gr-state(5), normally from gr-load(1)) and linearises the equations of "
      "motion about it: M q'' + C q' + K q = f, q the x, y and angle of every grain and the piston's free "
      "coordinates: its y when compressing, its y and x when shearing (gr-drive(1) lets the piston move in "
      "both then). The model is the engine's (see LINEARISATION): K holds the Hertz tangent stiffness of every "
      "contact and the pre-stress term of the grain-grain contacts, C their normal and tangential damping.",
      "By default it writes the undamped normal modes, K v = omega^2 M v, one row per mode with omega rising "
      "(see COLUMNS). --vectors writes the mode shapes as HDF5 (gr-modes(5)), --dos the density of states. "
      "All modes come from a dense symmetric eigensolver (Eigen), whose cost grows as N^3 (see SPEED); with --count K only the K modes nearest --near are computed, by shift-invert Lanczos "
      "(Spectra) on the sparse matrices, for large packings.",
      "With --response it solves instead the damped system driven by the force F = (A/10) e^{i omega t} on "
      "the piston (gr-drive(1)'s convention, along y, or x when shearing), (K - omega^2 M + i omega C) q = F, "
      "at each frequency of --omega by a sparse LDL^T factorisation of that complex symmetric matrix (sparse "
      "LU with pivoting where the residual says LDL^T went wrong), and writes the dynamic forces of the grains "
      "on the top wall "
      "f_t and on the bottom wall f_b as gr-spectrum(1) would from a driven record: eta = |f_b|^2 / |f_t|^2, "
      "the component y when compressing and x when shearing, so that gr-fit --peak finds the resonance "
      "omega_0 in the limit A -> 0 without any drive cycle.",
      "A summary goes to standard error: the contacts, the rattlers, and the zero modes with where they come "
      "from (see ZERO MODES)."};
  t.options = {
      gr::choice_option("mode", "compress", {"compress", "shear"},
                        "The piston's free coordinates and the drive: y (compress) or y and x with the drive along "
                        "x (shear)."),
      gr::OptionSpec{"response", 0, OptionKind::flag, "", "", "Write the linear response eta(omega) instead of the modes.",
       Bound::none}.with_needs({"omega"}),
      gr::OptionSpec{"omega", 0, OptionKind::text, "", "LIST",
       "With --response: the frequencies, as gr-drive's: w1,w2,... or START:STOP:COUNT[:log], or auto[:N], the "
       "window gr-drive --omega auto sweeps: N (default 31) evenly spaced from 0.4 to 1.6 times the omega_0 this "
       "response predicts (gr-drive(1), AUTOMATIC WINDOW), the grid at the end of the history line.",
       Bound::none}.with_needs({"response"}),
      gr::OptionSpec{"amplitude", 'A', OptionKind::real, "0.025", "A",
       "With --response: the drive amplitude (force A/10). It scales S_t and S_b, not eta.", Bound::non_negative}.with_needs({"response"}),
      gr::OptionSpec{"count", 0, OptionKind::integer, "0", "K",
       "Only the K modes nearest --near, by shift-invert Lanczos; 0: all modes, dense.", Bound::non_negative}.with_excludes({"response"}),
      gr::OptionSpec{"near", 0, OptionKind::real, "0", "W",
       "With --count: the modes whose omega^2 lie nearest W^2; 0: the lowest.", Bound::non_negative}.with_needs({"count>0"}),
      {"piston-mass", 0, OptionKind::real, "0", "M",
       "Linearise with piston mass M instead of the state's (0: the state's).", Bound::non_negative},
      gr::OptionSpec{"vectors", 0, OptionKind::text, "", "FILE", "Also write the mode shapes to FILE (HDF5, gr-modes(5)).",
       Bound::none, gr::FileRole::output}.with_excludes({"response"}),
      gr::OptionSpec{"shapes", 0, OptionKind::text, "", "FILE",
       "Also write the grains' displacements in the lowest modes above zero to FILE (see COLUMNS).", Bound::none,
       gr::FileRole::output}.with_excludes({"response"}),
      gr::OptionSpec{"shape-count", 0, OptionKind::integer, "4", "K", "Modes in the --shapes table.", Bound::positive}.with_excludes({"response"}),
      gr::OptionSpec{"dos", 0, OptionKind::text, "", "FILE", "Also write the density of states to FILE (see COLUMNS).",
       Bound::none, gr::FileRole::output}.with_excludes({"response"}),
      gr::OptionSpec{"bins", 0, OptionKind::integer, "50", "N", "Bins of the density of states, from 0 to the largest omega.",
       Bound::positive}.with_excludes({"response"}),
      gr::output_option("the modes or the response table"),
      gr::compress_option("the --vectors file").with_needs({"vectors"}),
      gr::quiet_option(),
  };
  t.sections = {
      {"Linearisation",
       {"About a state at rest, with overlap delta, separation r = |R_i - R_j|, unit normal n = (R_i - R_j)/r "
        "and t = (-n_y, n_x), a grain-grain contact adds to K the Hessian of its elastic energy, "
        "k_n n n^T - (f / r) t t^T in the relative displacement u_i - u_j, with k_n = 1.5 g delta^(1/2) the "
        "Hertz tangent stiffness and f = g delta^(3/2) its force: the second term, from the turning of the "
        "contact normal, softens the pre-stressed contact. It adds to C gamma_n m_eff r n n^T on the relative "
        "velocity and gamma_s m_eff r b b^T, b the contact-point tangential velocity t . (v_i - v_j) - R_i w_i - "
        "R_j w_j (spins included; only t . (v_i - v_j) for a state with the centre-velocity reading), as the "
        "engine's contact law does, r not a unit vector.",
        "A wall contact is the same law with the image grain: separation 2d, overlap 2(R - d), m_eff = m/2 and "
        "twice the grain's slip against the wall, so that on the grain's own coordinates it adds "
        "2 k_n(2(R - d)) along the wall's normal to K and 2 gamma_n (m/2)(2d) and 2 gamma_s (m/2)(2d) to C. "
        "The wall is flat, so its normal does not turn: no pre-stress term. On the piston the same terms act "
        "on the relative coordinate of grain and piston. The force of the grains on a wall is minus their "
        "forces from it; its dynamic part is linear in q and q', and gives f_t and f_b. Gravity and the static "
        "load p are constant forces: they enter only through the state they hold at rest.",
        "No tangential spring means no stiffness on any angle: every angle is a zero mode of K, and the "
        "rotations enter the response only through the tangential damping.",
        "Under friction (the Cundall-Strack law, gr-load(1) --friction) every contact also adds its tangential "
        "spring k_t b b^T on the contact point's slip b (twice k_t at a wall), every contact taken as "
        "sticking: the angles of grains in contact are held, and a grain with one contact keeps one zero "
        "mode, rolling on it. The terms of the springs' static tangential forces (the turning of t under "
        "them, k_t changing with delta at a fixed stretch) make K unsymmetric and are left out; so are the "
        "slides of contacts that sit at their Coulomb limit. Both are of the order of mu times the normal "
        "terms at the contacts they touch: with stretched springs (a state loaded with friction) K and C "
        "differ from central differences of the engine by up to a tenth of their largest entries, and the "
        "linear response is an estimate; about unstretched springs they agree to 1e-9 "
        "(tests/friction.bats)."}},
      {"Zero modes",
       {"Coordinates that no stiffness acts on are exact zero modes and are kept out of the eigensolver: the N "
        "angles (under friction, those of grains without contact), and both translations of a grain with no "
        "contact. In the dense listing they appear as unit "
        "modes of omega^2 = 0; with --count they are counted but not listed. The summary counts the zero modes "
        "(|omega^2| below 1e-7 times the largest) and explains them: the free angles; the rattlers' translations, "
        "2 for a grain with no contact and 1 for a grain with one (it can slide across its contact); when "
        "shearing, the piston's x, which no stiffness holds (a flat wall); and what is left, if any, as "
        "floppy modes of the backbone. Modes with omega^2 < 0 are unstable (a buckling chain, a state not at "
        "rest): their omega is printed negative.",
        "Rattlers (fewer than 2 contacts, walls included, as gr-contacts(1) counts them) are kept, with the "
        "contacts they have: the response at omega > 0 is that of the state as it is, and a rattler without "
        "contact simply does not move in it."}},
      gr::columns_section("Columns", "The modes, one row per mode:", gr::modes_columns()),
      gr::columns_section("Columns with --response",
                          "gr-spectrum(1)'s table, one row per frequency, with S = |a|^2 / 2 for the complex "
                          "amplitude a of f_t or f_b and phase = arg(a_b / a_t):",
                          gr::transmission_columns()),
      gr::columns_section("Columns of --dos", "One row per bin:", gr::density_columns()),
      gr::columns_section("Columns of --shapes", "One row per grain and mode:", gr::shapes_columns()),
      {"Against a driven sweep",
       {"The prediction is that of the state given, and the Hertz law makes it sensitive to the contacts that "
        "carry almost no force: a contact's stiffness goes as f^(1/3), so a contact left by gr-load(1) with "
        "f = 1e-4 of the mean contact force (its --ftol) still has a twentieth of a typical contact's "
        "stiffness. The first cycles of any drive, even at A = 1e-7, open such contacts, and the packing "
        "settles into a nearby state without them, which the sweep then measures. In a 60-grain packing at "
        "p = 0.005 the prediction for the loaded state missed the driven eta (A = 1e-5, 8 steps per sample) by "
        "up to 12% near the peak (3% after gr-load --ftol 1e-8); linearised about the state after ten drive "
        "cycles (the /state of a drive record, which gr-modes reads) it agreed within 0.6% at every frequency, "
        "and the fitted omega_0 within 0.1% (tests/modes.bats). In the 700-grain demo packing (seed 1, "
        "p = 0.005) the prediction for the loaded state came within 3% of the driven eta at A = 1e-5 at every "
        "frequency and within 0.1% in omega_0; for the state after that sweep, within 0.6%. gr-drive's default "
        "step leaves up to 1.5% in eta near the peak (see its TIME STEP).",
        "In shear the loaded state is further from the state a sweep measures, and a shear prediction "
        "linearises the state after a few shear cycles. The first cycles of a shear drive at A = 1e-5 open more "
        "of the weak contacts (a 60-grain packing, seed 1, p = 0.005: 98 grain and 24 wall contacts, 96 and 23 "
        "after ten cycles, against 97 and 24 after ten compressional ones). Against a driven shear sweep from the "
        "loaded state (A = 1e-5, 8 steps per sample, 13 frequencies around the peak), the prediction for the "
        "loaded state missed eta by up to 36% (seed 1) and a factor 2 (seed 3), and omega_0 by +5% and +13%; "
        "for the /state of a record of ten shear cycles at A = 1e-5 (gr-drive --mode shear -A 1e-5 --transient 0 "
        "--cycles 10) it agreed within 0.23% and 0.64% at every frequency and 0.01% and 0.14% in omega_0 "
        "(tests/modes.bats checks seed 1). gr-drive --omega auto linearises its input as given: give it that "
        "state for a shear sweep."}},
      {"Speed",
       {"bench/modes measures the response of N = 700 at 200 frequencies, all modes of N = 700, and the "
        "response of a 10^4-grain packing at 36 frequencies."}}};
  t.examples = {
      {"gr-modes loaded.h5 --dos dos.tsv --vectors modes.h5 > modes.tsv", "All modes, their shapes, the DOS."},
      {"gr-modes --response --omega 0.02:0.2:200 loaded.h5 | gr-fit --peak", "omega_0 at A -> 0."},
      {"gr-modes --count 20 --near 0.1 big.h5", "The 20 modes nearest omega = 0.1 of a large packing."}};
  t.see_also = {"gr-drive(1)", "gr-spectrum(1)", "gr-fit(1)", "gr-contacts(1)", "gr-modes(5)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::ModesRunSettings settings = gr::modes_settings(args);
    const std::vector<gr::OutputFile> files = gr::modes_files(
        settings, gr::load_state(settings.input), gr::history_line(tool, args), [&](const std::string& what) {
          if (!settings.quiet) std::fprintf(stderr, "%s: %s\n", tool.name.c_str(), what.c_str());
        });
    gr::write_outputs(files);
  });
}
