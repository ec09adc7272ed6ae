// The state file (man/gr-state.5): layout "gr-state", version 4 (versions 1,
// without checksums, 2, with fixed-length ASCII text and no units, and 3,
// without the law's name, are read too, as the paper's law). A drive record
// (gr-record) holds a state at /state, which is read in its place.
#pragma once
#include <hdf5.h>

#include <string>

#include "io/h5file.hpp"
#include "model/state.hpp"

namespace gr {

inline constexpr const char* state_format = "gr-state";
inline constexpr int state_format_version = 4;
// More grains than any state may hold (10^8: 7 GB of grain data).
inline constexpr size_t max_grains = 100000000;

// Writes the state into a file or group location.
void write_state(hid_t loc, const State& s, h5::Compression compression = h5::Compression::none);
// Reads and validates a state at a location; source names it in errors.
State read_state(hid_t loc, const std::string& source);

// The state of a file: its root, or /state of a drive record.
State state_of(const H5File& file);
// A whole file; path "-" is standard input.
State load_state(const std::string& path);

}  // namespace gr
