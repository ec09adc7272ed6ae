// A trajectory: frames of a driven packing (lib/engine/frame) in one HDF5 file,
// layout "gr-trajectory" (man/gr-trajectory.5), one group per frame, each
// dataset of a frame one chunk; and the state the frames started from, for
// the diameters, walls and model.
#pragma once
#include <string>
#include <vector>

#include "engine/frame.hpp"
#include "io/h5file.hpp"
#include "model/state.hpp"

namespace gr {

inline constexpr const char* trajectory_format = "gr-trajectory";
inline constexpr int trajectory_format_version = 1;

struct Trajectory {
  State input;  // the state driven: grains' sizes, walls, model
  long every = 1;  // a frame every this many samples of the measured cycles
  std::vector<Frame> frames;
  std::vector<std::string> history;
};

// The bytes of a trajectory file.
std::string trajectory_image(const Trajectory& t);
// Reads and validates a trajectory; source names it in errors.
Trajectory read_trajectory(const H5File& file);
// The frames of any file with grains: a trajectory's, or a state's (or a
// drive record's /state) as one frame (lib/engine/frame's one force evaluation).
Trajectory frames_of(const H5File& file);

// The name of frame k's group, e.g. "/frames/000012".
std::string frame_group(size_t k);

// Bytes a trajectory of this many frames of n grains holds in memory.
inline double trajectory_bytes(double frames, double n) { return frames * n * 6.0 * sizeof(double); }

// The state s with the grains, piston and time of a frame (a state to export).
State state_at(const State& s, const Frame& f);

}  // namespace gr
