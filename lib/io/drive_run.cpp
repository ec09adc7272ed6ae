#include "io/drive_run.hpp"

#include <cmath>
#include <cstdio>

#include "base/byte_stream.hpp"
#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "io/checkpoint.hpp"
#include "io/record.hpp"
#include "io/trajectory.hpp"
#include "io/xdmf.hpp"
#include "protocol/predicted_peak.hpp"

namespace gr {

std::vector<std::string> DriveRunSettings::outputs() const {
  std::vector<std::string> all = {output};
  for (const std::string& o : {checkpoint, trajectory, sidecar})
    if (!o.empty()) all.push_back(o);
  return all;
}

void run_drive(const DriveRunSettings& s, State loaded, std::string history, const std::string& tool) {
  DriveSettings ds = s.sweep;
  check_drivable(loaded, s.input == "-" ? "standard input" : s.input);
  if (s.auto_count > 0) {
    const AutoSweep a = auto_sweep(loaded, ds.shear, s.auto_count, s.input);
    ds.omegas = a.omegas;
    history += " " + a.history_note();
    if (!s.quiet) std::fprintf(stderr, "%s: %s\n", tool.c_str(), a.summary().c_str());
  }
  plan_sweep(ds, ds.omegas, s.direction);
  check_settings(ds, loaded);
  if (!ds.shear && drive_force_per_amplitude * ds.amplitude > loaded.piston.static_load && !s.quiet)
    std::fprintf(stderr, "%s: the drive force A/10 = %.4g exceeds the static load p = %.4g: the piston leaves the "
                         "packing for part of each cycle\n",
                 tool.c_str(), drive_force_per_amplitude * ds.amplitude, loaded.piston.static_load);
  loaded.history.push_back(history);
  Trajectory frames;
  if (!s.trajectory.empty()) {
    const double count = static_cast<double>(ds.omegas.size()) *
                         std::floor(static_cast<double>(ds.cycles * ds.samples) / static_cast<double>(ds.frame_every));
    if (trajectory_bytes(count, static_cast<double>(loaded.size())) > 8e9)
      throw usage_error("--every", "the trajectory's " + message_number(count) + " frames would need more than 8 GB");
    ds.on_frame = [&](const Frame& f) { frames.frames.push_back(f); };
    frames.input = loaded;
    frames.every = ds.frame_every;
    frames.history = loaded.history;
  }

  DriveRecord record = start_record(loaded, ds);
  if (s.resume) record = resume_point(s.checkpoint, record, tool);

  catch_interrupts();
  Progress progress(tool, s.progress);
  auto keep = [&](const DriveRecord& partial) {
    if (s.checkpoint.empty()) return;
    try {
      write_atomic(s.checkpoint, record_image(partial, s.compression), true);
    } catch (const Error& e) {
      throw Error(e.code(), e.subject(), e.what() + checkpoint_kept(s.checkpoint, partial.sweep.size() - 1));
    }
  };
  try {
    run_sweep(record, loaded, ds, progress, keep);
  } catch (const Error& e) {
    if (!interrupt_signal()) throw;
    progress.abandon();
    const std::string kept =
        std::to_string(record.sweep.size()) + " of " + std::to_string(ds.omegas.size()) + " frequencies finished";
    throw Error(e.code(), "", e.what() + (": " + kept) +
                                  (s.checkpoint.empty() || record.sweep.empty()
                                       ? ", none kept"
                                       : " and kept in " + s.checkpoint + "; the same command with --resume" +
                                             (s.trajectory.empty() ? "" : " (and without --trajectory)") + " goes on"));
  }

  // Every frequency is done. A signal from here on ends the tool at once
  // (making the images of a long trajectory can take minutes, and no sample
  // is left to look at the flag); one that came after the last sample ends
  // it now. Either way the checkpoint, holding every frequency, stays.
  release_interrupts();
  if (interrupt_signal())
    throw interrupted_error("all " + std::to_string(record.sweep.size()) + " frequencies finished" +
                            (s.checkpoint.empty() ? ", none kept"
                                                  : " and kept in " + s.checkpoint +
                                                        "; the same command with --resume" +
                                                        (s.trajectory.empty() ? "" : " (and without --trajectory)") +
                                                        " writes the record"));
  std::vector<OutputFile> files = {{s.output, record_image(record, s.compression), true}};
  if (!s.trajectory.empty()) {
    files.push_back({s.trajectory, trajectory_image(frames), true});
    files.push_back({s.sidecar, xdmf_text(frames, s.trajectory), false});
  }
  try {
    write_outputs(files, s.checkpoint.empty() ? std::vector<std::string>{} : std::vector<std::string>{s.checkpoint});
  } catch (const Error& e) {
    if (s.checkpoint.empty() || !file_exists(s.checkpoint)) throw;
    throw Error(e.code(), e.subject(), e.what() + checkpoint_kept(s.checkpoint, record.sweep.size()) +
                                           (s.trajectory.empty() ? "" : " (without --trajectory)"));
  }
  if (!s.quiet) std::fprintf(stderr, "%s: %s\n", tool.c_str(), sweep_summary(record, progress.elapsed()).c_str());
}

}  // namespace gr
