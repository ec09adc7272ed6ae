#include "io/export_run.hpp"

#include "base/error.hpp"
#include "io/extxyz.hpp"
#include "io/lammps_data.hpp"
#include "io/trajectory.hpp"

namespace gr {

Export export_files(const ExportSettings& s, const H5File& file, const std::string& history) {
  Trajectory t = frames_of(file);
  if (t.frames.empty()) throw data_error(file.source(), "the trajectory holds no frames");
  if (s.frame) {
    const long k = *s.frame;
    if (k >= static_cast<long>(t.frames.size()))
      throw usage_error("--frame", std::to_string(k) + " is past the last frame, " + std::to_string(t.frames.size() - 1));
    t.frames = {t.frames[static_cast<size_t>(k)]};
  } else if (s.format == ExportFormat::lammps) {
    t.frames = {t.frames.back()};
  }

  Export out;
  if (s.format == ExportFormat::xyz) {
    out.files.push_back({s.output, extxyz(t.input, t.frames), false});
  } else {
    const State state = state_at(t.input, t.frames.front());
    out.files.push_back({s.output, lammps_data(state, file.source()), false});
    if (s.lammps_input) {
      std::string input;
      for (const auto& line : t.history) input += "# " + line + "\n";
      input += "# " + history + "\n" + lammps_input(state, s.output);
      out.files.push_back({*s.lammps_input, input, false});
    }
  }
  const size_t n = t.frames.size();
  out.summary = std::to_string(n) + " frame" + (n == 1 ? "" : "s") + " of " + std::to_string(t.input.size()) +
                " grains as " + (s.format == ExportFormat::xyz ? "extended XYZ" : "a LAMMPS data file");
  return out;
}

}  // namespace gr
