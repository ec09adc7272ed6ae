// The XDMF sidecar of a trajectory (lib/io/trajectory): XML that points into
// the HDF5 file, so that ParaView (and meshio) read the frames as a time
// series of point clouds: a Temporal collection of Polyvertex grids, with
// the radius and the per-grain fields as point attributes (the positions
// among them, for meshio, which keeps the first frame's points).
#pragma once
#include <string>

#include "io/trajectory.hpp"

namespace gr {

// The sidecar's path for a trajectory written to path: its extension
// replaced by .xdmf (FILE.h5 -> FILE.xdmf; FILE -> FILE.xdmf).
std::string xdmf_path(const std::string& path);

// The XDMF text for t written to h5_path; the references name the HDF5 file
// by its path relative to the sidecar, which lies beside it.
std::string xdmf_text(const Trajectory& t, const std::string& h5_path);

}  // namespace gr
