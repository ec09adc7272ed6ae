// gr-pack's run: an unloaded packing poured, or imported from a file, as
// its settings say.
#pragma once
#include <optional>
#include <string>

#include "base/progress.hpp"
#include "model/state.hpp"
#include "protocol/packing.hpp"

namespace gr {

struct PackRunSettings {
  PackSettings pour;                  // its model, gravity and piston mass an import's as well
  std::optional<std::string> import;  // the file of grains (a table or LAMMPS data); none: pour
  ImportBox box;                      // with import: --box, when given
  ProgressMode progress = ProgressMode::off;  // of the pour
};

// The packing s says: the grains of s.import (read errors name tool) in
// their box, gravity (0, -s.pour.gravity), or the pour.
State make_packing(const PackRunSettings& s, const std::string& tool);

}  // namespace gr
