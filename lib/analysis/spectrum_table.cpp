#include "analysis/spectrum_table.hpp"

#include "analysis/branches.hpp"

namespace gr {

SpectrumTable spectrum_table(const SpectrumSettings& s, const std::function<DriveRecord(const std::string& path)>& read) {
  SpectrumTable out;
  Table& table = out.table;
  table = Table(s.full ? spectrum_columns() : transmission_columns());
  Table harmonic(harmonic_columns());  // with harmonics, beside the others
  FrequencySet measured;
  for (const auto& path : s.inputs) {
    const DriveRecord r = read(path);
    measured.add(r, path == "-" ? "standard input" : path);
    const int c = s.component >= 0 ? s.component : r.mode == "shear" ? 0 : 1;
    if (!s.full && !blocks_resolved(r, s.blocks))
      out.warnings.push_back(path + ": " + std::to_string(r.cycles) + " cycles make fewer than " +
                             std::to_string(s.blocks) + " blocks of 2: eta_sem is nan (record at least " +
                             std::to_string(2 * s.blocks) + " cycles, or lower --blocks)");
    for (const auto& f : r.sweep) {
      if (s.full) add_spectrum_rows(table, r, f, c);
      else add_transmission_row(table, r, f, c, s.blocks);
      if (s.harmonics) add_harmonic_row(harmonic, r, f, c, s.blocks);
    }
    table.add_history(r.history);
  }
  if (s.harmonics) table.add_columns(harmonic);
  sort_by_branch(table);
  return out;
}

}  // namespace gr
