#include "io/pack_run.hpp"

#include "io/lammps_data.hpp"

namespace gr {

State make_packing(const PackRunSettings& s, const std::string& tool) {
  if (s.import) {
    ImportBox box = s.box;  // the file adds what it says of the piston
    Model model = s.pour.model;
    model.gravity_y = -s.pour.gravity;
    const Table grains = read_import(*s.import, tool, box);
    return import_packing(grains, *s.import, box, model, s.pour.piston_mass);
  }
  Progress progress(tool, s.progress);
  return pour(s.pour, progress);
}

}  // namespace gr
