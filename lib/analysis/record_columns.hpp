// The columns that tables of several tools share, labelling a row by the
// drive record it comes from: defined once here.
#pragma once
#include "table/tsv.hpp"

namespace gr {

inline Column omega_column() { return {"omega", "rad/t0", "angular drive frequency"}; }
inline Column amplitude_column() {
  return {"amplitude", "f0", "drive amplitude A of the record (the force on the piston is A/10)"};
}
inline Column branch_column() {
  return {"branch", "1",
          "branch of the frequency: 1 up (the sweep reached it from below), -1 down (from above); see gr-drive(1), "
          "DIRECTIONS"};
}
inline Column load_column() { return {"p", "f0", "static load p of the record's state (the total force on the piston)"}; }

}  // namespace gr
