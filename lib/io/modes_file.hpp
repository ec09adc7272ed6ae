// The modes file (man/gr-modes.5): layout "gr-modes", version 2 (version 1
// had fixed-length ASCII text, counts as doubles and no units). The state
// the modes belong to, their omega^2 and their mass-normalised shapes.
#pragma once
#include <string>
#include <vector>

#include "io/h5file.hpp"
#include "linear/linearise.hpp"
#include "linear/modes.hpp"
#include "model/state.hpp"

namespace gr {

inline constexpr const char* modes_format = "gr-modes";
inline constexpr int modes_format_version = 2;

// The bytes of an HDF5 file holding the modes of s (linearised as L).
std::string modes_image(const State& s, const Linearised& L, const Modes& m, const std::vector<std::string>& history,
                        h5::Compression compression = h5::Compression::none);

}  // namespace gr
