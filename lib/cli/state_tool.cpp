#include "cli/state_tool.hpp"

#include <iostream>

#include "base/byte_stream.hpp"
#include "io/h5file.hpp"
#include "io/state_io.hpp"
#include "base/error.hpp"
#include "cli/tool.hpp"
#include "table/tsv.hpp"

namespace gr {

std::vector<OptionSpec> model_options() {
  return {
      {"hertz-g", 0, OptionKind::real, "10", "G", "Hertz constant g of the normal force g delta^(3/2).",
       Bound::positive},
      {"gamma-n", 0, OptionKind::real, "0.1", "GAMMA", "Normal damping gamma_n.", Bound::non_negative},
      {"gamma-s", 0, OptionKind::real, "0.1", "GAMMA", "Tangential damping gamma_s.", Bound::non_negative},
      choice_option("tangential", "surface", {"surface", "centre"},
                    "Relative velocity seen by the tangential damping: 'surface', the velocity of the two surfaces "
                    "at the contact point, spins included (the standard reading, and the default); 'centre', the "
                    "velocity of the centres, the paper's literal reading: the torques still spin the grains, but "
                    "the spins do not act back on the forces."),
  };
}

std::vector<OptionSpec> friction_options() {
  return {
      {"friction", 0, OptionKind::real, "", "MU",
       "Coulomb friction at every contact, grains and walls (doc/design.md 1): MU > 0 chooses the Cundall-Strack "
       "law, a tangential spring on each contact's slip (see --stiffness-ratio) with the tangential force held "
       "within MU |F_n|, the normal law and the damping as without; 0, the paper's frictionless law. gr-pack "
       "makes the paper's law unless given; gr-load keeps the state's law unless given, and then starts every "
       "spring unstretched.",
       Bound::non_negative},
      OptionSpec{"stiffness-ratio", 0, OptionKind::real, "0.8", "RATIO",
       "With --friction: the tangential spring's stiffness over the normal tangent stiffness, k_t = RATIO (3/2) g "
       "delta^(1/2) (Mindlin's ratio 2 (1 - nu) / (2 - nu) of a Poisson ratio nu: 0.8 for nu = 1/3, 0.87 for "
       "glass, nu = 0.22).",
       Bound::positive}
          .with_needs({"friction"}),
  };
}

FrictionChoice friction_choice(const Args& args) {
  FrictionChoice c;
  c.given = args.given("friction");
  if (c.given) c.mu = args.real("friction");
  c.stiffness_ratio = args.real("stiffness-ratio");
  c.ratio_given = args.given("stiffness-ratio");
  return c;
}

Error law_choice_usage(const LawChoiceError& e) {
  switch (e.fault()) {
    case LawChoiceError::Fault::ratio_without_friction:
      return usage_error("--stiffness-ratio", "has no meaning without friction (--friction 0)");
    case LawChoiceError::Fault::friction_over_centres:
      return usage_error("--friction", "acts on the slip of the contact point: it needs --tangential surface");
  }
  return usage_error("--friction", e.what());
}

Model model_from(const Args& args) {
  HertzLaw law;
  law.g = args.real("hertz-g");
  law.gamma_n = args.real("gamma-n");
  law.gamma_s = args.real("gamma-s");
  law.tangential = tangential_from_string(args.text("tangential"));  // one of the table's choices
  Model m;
  m.law = law;
  return m;
}

OptionSpec report_option() {
  return {"report", 0, OptionKind::text, "", "FILE",
          "Also write the summary of the packing as a one-row table to FILE (see COLUMNS OF --REPORT).",
          Bound::none, FileRole::output};
}

void write_state_outputs(const ToolSpec& tool, const Args& args, State& s) {
  s.history.push_back(history_line(tool, args));
  H5File file = H5File::create();
  write_state(file.id(), s, compression_of(args));
  const PackingSummary m = summarise(s);
  std::vector<OutputFile> outputs = {{args.text("output"), file.image(), true}};
  if (args.has("report")) {
    Table report = summary_table(m);
    report.history = s.history;
    outputs.push_back({args.text("report"), format_tsv(report), false});
  }
  write_outputs(outputs);
  if (!args.flag("quiet")) std::cerr << tool.name << ": " << summary_line(m) << "\n";
}

ManSection summary_section() {
  ManSection s = columns_section(
      "Columns of --report",
      "After writing its state the tool prints one summary line on standard error (not with --quiet). With "
      "--report FILE the same numbers go to FILE as a table of one row (the history of the state comes "
      "first). All forces are conservative contact forces of the stored positions: velocities do not enter. "
      "The columns:",
      summary_columns());
  s.paragraphs.push_back(table_format);
  return s;
}

ManSection preparation_threads_section() {
  return {"Threads",
          {"From 10000 grains each step of the damped settling (gr-pack) runs on OpenMP threads as gr-drive's "
           "do (gr-drive(1), THREADS), and so does each FIRE iteration (gr-pack and gr-load): each thread "
           "takes its own block of grains, and the sums over all grains that FIRE needs (the power F . v, "
           "|F|^2 and |v|^2) are added by one thread in grain order, so the state is the same bit for bit "
           "whatever the number of threads (OMP_NUM_THREADS). Every 2000 iterations FIRE tries 20 on the "
           "threads and 20 on one, and goes on with the faster: the cores may be taken by other programs. "
           "On two cores (bench/preparation) two threads ran FIRE 1.5x faster than one at 10^4 grains "
           "and 1.6x at 10^5 (on one thread 21 ns a grain and iteration at 10^5, against 15 at N = 700).",
           "Most of a large packing's preparation is FIRE, and the iterations it needs grow with the pile, as "
           "about N^0.7 (doc/design.md, section 5): with the defaults a pour of 10^4 grains took about 95 s on two "
           "cores and its load to p = 0.005 88 s, against about 1 s each at N = 700. At 10^5 grains the pour "
           "would near the limit of 2e6 iterations."}};
}

}  // namespace gr
