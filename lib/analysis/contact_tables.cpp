#include "analysis/contact_tables.hpp"

#include <algorithm>
#include <cstdio>

#include "engine/diagnostics.hpp"
#include "analysis/record_columns.hpp"

namespace gr {

const Columns& frequency_contact_columns() {
  static const Columns c = {
      omega_column(),
      {"z_mean", "1", "<Z_c>, grain-grain contacts per grain averaged over the measured samples"},
      {"z_min", "1", "smallest sample of <Z_c> (each sample the mean over its interval)"},
      {"z_max", "1", "largest sample of <Z_c>"},
      amplitude_column(),
      load_column(),
      branch_column(),
  };
  return c;
}

void add_frequency_contact_rows(Table& t, const DriveRecord& r) {
  for (const auto& f : r.sweep) {
    double sum = 0;
    for (double z : f.contacts) sum += z;
    t.add({{"omega", f.omega}, {"z_mean", sum / static_cast<double>(f.contacts.size())},
           {"z_min", *std::min_element(f.contacts.begin(), f.contacts.end())},
           {"z_max", *std::max_element(f.contacts.begin(), f.contacts.end())}, {"amplitude", r.amplitude},
           {"p", r.state.piston.static_load}, {"branch", static_cast<double>(f.branch)}});
  }
}

const Columns& grain_contact_columns() {
  static const Columns c = {
      {"i", "1", "index of the grain in the state"},
      {"x", "a0", "position of its centre"},
      {"y", "a0", "position of its centre"},
      {"diameter", "a0", "its diameter"},
      {"z", "1", "its contacts with other grains"},
      {"walls", "1", "its contacts with the walls and the piston"},
      {"rattler", "1", "1 for a grain with fewer than 2 contacts of any kind (a zero mode), else 0"},
  };
  return c;
}

Table grain_contact_table(const State& s) {
  const ContactCounts c = count_contacts(s);
  Table t(grain_contact_columns());
  for (size_t i = 0; i < s.size(); ++i)
    t.add({{"i", static_cast<double>(i)}, {"x", s.x[i]}, {"y", s.y[i]}, {"diameter", s.diameter[i]},
           {"z", static_cast<double>(c.grains[i])}, {"walls", static_cast<double>(c.walls[i])},
           {"rattler", c.rattler(i) ? 1.0 : 0.0}});
  return t;
}

std::string grain_contact_summary(const Table& grains) {
  const size_t cz = grains.column("z", ""), cr = grains.column("rattler", "");
  double z = 0, rattlers = 0;
  for (const auto& row : grains.rows) {
    z += row[cz];
    rattlers += row[cr];
  }
  const size_t n = grains.rows.size();  // one row per grain
  char line[160];
  std::snprintf(line, sizeof line, "%zu grains, <Z_c> %.4f (rattlers included), %.0f rattlers", n,
                z / static_cast<double>(n), rattlers);
  return line;
}

}  // namespace gr
