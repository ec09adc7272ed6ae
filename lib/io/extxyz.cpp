#include "io/extxyz.hpp"

#include <cstdio>

#include "io/lammps_data.hpp"

namespace gr {

std::string extxyz(const State& s, const std::vector<Frame>& frames) {
  std::vector<double> sizes;
  const std::vector<int> type = size_types(s.diameter, sizes);
  std::string out;
  char line[512];
  for (const Frame& f : frames) {
    // The cell spans the box from the bottom-left corner (Origin, which OVITO
    // reads); the grains are not periodic.
    std::snprintf(line, sizeof line,
                  "%zu\nLattice=\"%.17g 0 0 0 %.17g 0 0 0 1\" Origin=\"%.17g %.17g -0.5\" "
                  "Properties=type:I:1:pos:R:3:velo:R:3:radius:R:1:contacts:I:1:force:R:1 "
                  "Time=%.17g omega=%.17g piston=\"%.17g %.17g\" pbc=\"F F F\"\n",
                  s.size(), s.walls.right - s.walls.left, f.piston_y - s.walls.bottom, s.walls.left, s.walls.bottom,
                  f.time, f.omega, f.piston_x, f.piston_y);
    out += line;
    for (size_t i = 0; i < s.size(); ++i) {
      std::snprintf(line, sizeof line, "%d %.17g %.17g 0 %.17g %.17g 0 %.17g %.0f %.17g\n", type[i], f.x[i], f.y[i],
                    f.vx[i], f.vy[i], 0.5 * s.diameter[i], f.contacts[i], f.force[i]);
      out += line;
    }
  }
  return out;
}

}  // namespace gr
