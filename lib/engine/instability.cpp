#include "engine/instability.hpp"

#include <cmath>
#include <cstdio>

#include "base/error.hpp"

namespace gr {

void check_bounded(const State& s, bool left_wall) {
  auto fail = [&](size_t i, const char* what) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "unstable run: grain %zu %s at t = %.6g (dt = %.3g); try a smaller --dt", i, what,
                  s.time, s.dt);
    throw simulation_error(buf);
  };
  for (size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s.x[i] + s.y[i] + s.vx[i] + s.vy[i] + s.spin[i])) fail(i, "is not finite");
    const double d = s.diameter[i];
    if ((left_wall && s.x[i] < s.walls.left - d) || s.x[i] > s.walls.right + d || s.y[i] < s.walls.bottom - d ||
        s.y[i] > s.piston.y + d)
      fail(i, "left the box");
  }
  if (!std::isfinite(s.piston.y + s.piston.vy + s.piston.x + s.piston.vx)) fail(0, "(the piston) is not finite");
}

}  // namespace gr
