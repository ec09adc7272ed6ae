// gr-drive's run: the sweep of a loaded state from its settings to the
// record written, with what makes it survive an interruption (checkpoints,
// --resume) and the frames of --trajectory, so that a test can run what
// the tool runs.
#pragma once
#include <string>
#include <vector>

#include "base/progress.hpp"
#include "io/h5file.hpp"
#include "model/state.hpp"
#include "protocol/drive.hpp"

namespace gr {

struct DriveRunSettings {
  DriveSettings sweep;  // its omegas empty when auto_count > 0; frame_every set with a trajectory
  long auto_count = 0;  // > 0: that many frequencies about the predicted omega_0 (--omega auto:N)
  Direction direction = Direction::given;
  std::string input = "-";
  std::string output = "-";
  std::string checkpoint;  // "" none
  bool resume = false;     // go on from the checkpoint
  std::string trajectory;  // "" none
  std::string sidecar;     // the trajectory's XDMF, the null device with it
  h5::Compression compression = h5::Compression::none;
  ProgressMode progress = ProgressMode::off;
  bool quiet = false;

  // Every file the run writes, the record first.
  std::vector<std::string> outputs() const;
};

// Sweeps loaded (read from s.input) as s says and writes the record, its
// trajectory and sidecar; history is the line the record's state gets.
// Messages (the automatic window, a drive that lifts the piston, the
// summary) go to standard error with tool's name unless s.quiet. An
// interrupted sweep keeps the frequencies finished in the checkpoint and
// throws with how many, and a record that cannot be written throws saying
// what the checkpoint holds.
void run_drive(const DriveRunSettings& s, State loaded, std::string history, const std::string& tool);

}  // namespace gr
