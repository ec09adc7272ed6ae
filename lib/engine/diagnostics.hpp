// What a packing is like at rest: forces on the walls, residual forces,
// overlaps, area fraction, contact numbers and rattlers.
#pragma once
#include <string>
#include <vector>

#include "model/state.hpp"
#include "table/tsv.hpp"

namespace gr {

struct PackingSummary {
  double n = 0;
  double width = 0, height = 0;      // of the box, wall to wall and bottom to piston
  double area_fraction = 0;          // grain area / box area
  double bulk_area_fraction = 0;     // inside the box inset by two large diameters
  double max_overlap = 0;            // largest contact overlap (grain-image pair for walls)
  double mean_contact_force = 0;     // mean g delta^1.5 over grain-grain contacts
  double max_residual = 0;           // largest net conservative force on a grain
  double mean_z = 0;                 // grain-grain contacts per grain, all grains
  double rattlers = 0;               // grains with fewer than 2 contacts (walls included)
  double mean_z_backbone = 0;        // mean grain-grain Z over the non-rattlers
  double top_grains = 0;             // grains touching the piston
  double piston_force = 0;           // force of the grains on the piston, +y
  double bottom_force = 0;           // force of the grains on the bottom wall, -y
  double left_force = 0, right_force = 0;  // outward forces on the side walls
  double weight = 0;                 // total weight along -y
  double static_load = 0;            // p
  double kinetic_energy = 0;
};

// Contacts of each grain in a state: with other grains, and with walls.
struct ContactCounts {
  std::vector<int> grains, walls;
  long top = 0;  // grains touching the piston
  // Fewer than 2 contacts of any kind: a rattler, a zero mode of the packing.
  bool rattler(size_t i) const { return grains[i] + walls[i] < 2; }
};
ContactCounts count_contacts(const State& s);

PackingSummary summarise(const State& s);
// The table of gr-pack and gr-load --report, one row.
const Columns& summary_columns();
Table summary_table(const PackingSummary& m);
std::string summary_line(const PackingSummary& m);

}  // namespace gr
