#include "io/modes_file.hpp"

#include "io/h5file.hpp"
#include "io/state_io.hpp"

namespace gr {

std::string modes_image(const State& s, const Linearised& L, const Modes& m, const std::vector<std::string>& history,
                        h5::Compression compression) {
  H5File file = H5File::create();
  hid_t root = file.id();
  h5::write_attr(root, "format", std::string(modes_format));
  h5::write_count(root, "format_version", modes_format_version);
  h5::write_attr(root, "mode", std::string(L.shear ? "shear" : "compress"));
  h5::write_count(root, "decoupled", static_cast<long>(m.decoupled));
  h5::write_lines(root, "history", history);
  {
    H5Id state = h5::create_group(root, "state");
    write_state(state.get(), s, compression);
  }
  // The coordinates mix translations and angles (man/gr-modes.5), and so do
  // the units of mass and shapes: sum_a mass_a shapes[k,a]^2 = 1 in either.
  h5::write_doubles(root, "mass", L.mass.data(), static_cast<size_t>(L.size()), 0,
                    "m0 (x, y, piston), m0.a0^2 (angle)", compression);
  h5::write_doubles(root, "omega2", m.omega2.data(), static_cast<size_t>(m.omega2.size()), 0, "rad^2/t0^2",
                    compression);
  // Row k is mode k: Eigen stores columns one after another, which is the
  // row-major array of the transpose.
  h5::write_doubles(root, "shapes", m.shapes.data(), static_cast<size_t>(m.shapes.cols()),
                    static_cast<size_t>(m.shapes.rows()), "a0/m0^(1/2) (x, y, piston), rad/m0^(1/2) (angle)",
                    compression);
  return file.image();
}

}  // namespace gr
