// The linear response (linear/response.hpp) as a table of gr-spectrum's
// layout, so that gr-fit(1) reads a prediction as it reads a sweep.
#pragma once
#include <vector>

#include "linear/response.hpp"
#include "table/tsv.hpp"

namespace gr {

// gr-spectrum's table (omega nu eta S_t S_b phase amplitude p ...), so that
// gr-fit(1) reads it unchanged: S = |a|^2 / 2, the power of a sine of
// amplitude |a| in its bin; phase = arg(a_b / a_t); epsilon = |a_piston| /
// height and stress = |a_b| / width, the strain and stress the drive of this
// amplitude gives to linear order (height: the piston above the bottom wall).
Table transmission_table(const std::vector<ResponsePoint>& points, double amplitude, double static_load,
                         double height, double width);

}  // namespace gr
