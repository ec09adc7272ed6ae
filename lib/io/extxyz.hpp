// Extended XYZ (the format of ASE and OVITO): one block per frame, a count
// line, a line of key=value pairs (the box as Lattice, the columns as
// Properties, the time), then one line per grain.
#pragma once
#include <string>
#include <vector>

#include "engine/frame.hpp"
#include "model/state.hpp"

namespace gr {

// The frames of grains sized as in s, in the box of s's walls (the piston
// height of each frame): columns type (as the LAMMPS export numbers sizes),
// pos, velo (z = 0), radius, contacts and force (lib/engine/frame).
std::string extxyz(const State& s, const std::vector<Frame>& frames);

}  // namespace gr
