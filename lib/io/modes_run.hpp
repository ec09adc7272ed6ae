// gr-modes' run: a loaded state linearised, and its modes, their shapes and
// density of states, or its linear response, as the files they go to, so
// that the tool's main only reads its options, calls modes_files and writes.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "base/byte_stream.hpp"
#include "io/h5file.hpp"
#include "model/state.hpp"

namespace gr {

struct ModesRunSettings {
  bool shear = false;
  bool response = false;       // the linear response instead of the modes
  std::vector<double> omegas;  // with response: its frequencies; empty when auto_count > 0
  long auto_count = 0;         // > 0: that many about the predicted omega_0 (--omega auto:N)
  double amplitude = 0.025;    // with response: the drive's
  long count = 0;              // > 0: the count modes nearest near; 0: all, dense
  double near = 0;
  double piston_mass = 0;  // > 0: linearised with this piston mass instead of the state's
  std::string input = "-";
  std::string output = "-";  // the modes or the response
  std::optional<std::string> vectors, shapes, dos;  // the modes' other files
  long shape_count = 4;      // modes in the shapes' table
  long bins = 50;            // of the density of states
  h5::Compression compression = h5::Compression::none;  // of vectors
  bool quiet = false;
};

// The files of loaded (read from s.input) as s says, the table or modes
// file first; history is the line their history ends with. say gets, as it
// happens, what the tool says on standard error without its "tool: ": the
// automatic window and the summary of contacts and zero modes.
std::vector<OutputFile> modes_files(const ModesRunSettings& s, State loaded, const std::string& history,
                                    const std::function<void(const std::string&)>& say);

}  // namespace gr
