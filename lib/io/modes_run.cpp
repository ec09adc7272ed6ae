#include "io/modes_run.hpp"

#include "analysis/response_table.hpp"
#include "base/error.hpp"
#include "engine/diagnostics.hpp"
#include "io/modes_file.hpp"
#include "linear/linearise.hpp"
#include "linear/modes.hpp"
#include "linear/response.hpp"
#include "protocol/drive.hpp"
#include "protocol/predicted_peak.hpp"
#include "table/tsv.hpp"

namespace gr {

namespace {

// The summary: contacts, rattlers and what the zero modes are (m: the modes, none for the response).
std::string summary(const State& s, const Linearised& L, const Modes* m) {
  const ContactCounts cc = count_contacts(s);
  long rattlers = 0, loose = 0;
  for (size_t i = 0; i < s.size(); ++i)
    if (cc.rattler(i)) {
      ++rattlers;
      loose += 2 - cc.grains[i] - cc.walls[i];
    }
  std::string out = printed("%zu grains, %ld grain and %ld wall contacts, %ld rattlers; %ld coordinates", s.size(),
                            L.pair_contacts, L.wall_contacts, rattlers, static_cast<long>(L.size()));
  if (m) {
    const double largest = m->omega2.size() ? m->omega2.cwiseAbs().maxCoeff() : 0.0;
    const ZeroModes z = count_zero_modes(m->omega2, largest);
    if (m->omega2.size() < L.size()) {  // --count: a few modes, the decoupled ones apart
      out += printed("; %ld modes listed, %ld zero and %ld unstable among them; %ld decoupled coordinates "
                     "(exact zero modes, not listed)",
                     static_cast<long>(m->omega2.size()), z.zero, z.unstable, m->decoupled);
    } else {
      const long piston = L.shear ? 1 : 0;
      const long angles = free_angles(L);
      out += printed("; %ld modes: %ld zero (%ld angles, %ld rattler translations, %ld piston x, %ld more), "
                     "%ld unstable",
                     static_cast<long>(m->omega2.size()), z.zero, angles, loose, piston, z.zero - angles - loose - piston,
                     z.unstable);
    }
  }
  return out;
}

}  // namespace

std::vector<OutputFile> modes_files(const ModesRunSettings& s, State st, const std::string& history,
                                    const std::function<void(const std::string&)>& say) {
  st.history.push_back(history);
  if (s.piston_mass > 0) st.piston.mass = s.piston_mass;
  std::vector<double> omegas = s.omegas;
  if (s.auto_count > 0) {
    const AutoSweep a = auto_sweep(st, s.shear, s.auto_count, s.input == "-" ? "standard input" : s.input);
    omegas = a.omegas;
    st.history.back() += " " + a.history_note();
    say(a.summary());
  }
  const Linearised L = linearise(st, s.shear);

  if (s.response) {
    const auto points = linear_response(L, drive_force_per_amplitude * s.amplitude, omegas);
    say(summary(st, L, nullptr));
    Table table = transmission_table(points, s.amplitude, st.piston.static_load, st.piston.y - st.walls.bottom,
                                     st.walls.right - st.walls.left);
    table.add_history(st.history);
    return {{s.output, format_tsv(table), false}};
  }
  const Modes m = s.count > 0 ? nearest_modes(L, s.count, s.near) : all_modes(L);
  say(summary(st, L, &m));
  auto text = [&](Table t) {
    t.add_history(st.history);
    return format_tsv(t);
  };
  std::vector<OutputFile> files = {{s.output, text(modes_table(L, m)), false}};
  if (s.dos) files.push_back({*s.dos, text(density_table(density_of_states(m.omega2, s.bins))), false});
  if (s.shapes) files.push_back({*s.shapes, text(shapes_table(st, L, m, s.shape_count)), false});
  if (s.vectors) files.push_back({*s.vectors, modes_image(st, L, m, st.history, s.compression), true});
  return files;
}

}  // namespace gr
