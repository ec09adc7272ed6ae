#include "io/checkpoint.hpp"

#include <cstdio>
#include <iostream>

#include "base/byte_stream.hpp"
#include "base/digest.hpp"
#include "base/error.hpp"
#include "io/record.hpp"
#include "protocol/drive.hpp"

namespace gr {

namespace {

std::string frequencies(size_t n) { return std::to_string(n) + (n == 1 ? " frequency" : " frequencies"); }

std::string sweep_key(const DriveRecord& r) {
  Digest d;
  d.add(r.settings);
  d.add(r.input_digest);
  return d.hex();
}

void move(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) throw data_error(from, "cannot be moved to " + to);
}

// The checkpoint at path, read and checked: one that cannot be trusted is
// an error, whichever sweep it belongs to.
DriveRecord trusted(const std::string& path) {
  DriveRecord saved = load_record(path, true);
  if (saved.complete)
    throw data_error(path, "is a complete record, not a checkpoint: give another --checkpoint, or remove it");
  if (saved.content_digest.empty())
    throw data_error(path, "carries no content_digest (a checkpoint of an older gr-drive), so its content cannot be "
                           "checked: remove it to start the sweep afresh");
  return saved;
}

}  // namespace

std::string checkpoint_kept(const std::string& path, size_t count) {
  if (count == 0 || !file_exists(path)) return "; no frequency is kept: the sweep must start afresh";
  return "; the checkpoint " + path + " holds the " + frequencies(count) +
         " finished: make room, then the same command with --resume goes on";
}

std::string set_aside_path(const std::string& path, const DriveRecord& r) { return path + "." + sweep_key(r); }

DriveRecord resume_point(const std::string& path, const DriveRecord& fresh, const std::string& tool) {
  auto going_on = [&](const DriveRecord& saved) {
    DriveRecord r = fresh;
    r.sweep = saved.sweep;
    r.state = saved.state;
    return r;
  };
  std::string moved;  // what was set aside, for the message
  if (file_exists(path)) {
    const DriveRecord saved = trusted(path);
    const std::string why = cannot_resume(saved, fresh);
    if (why.empty()) return going_on(saved);
    // Another sweep's: kept for it. Of two checkpoints of one sweep the
    // longer holds the shorter (a sweep is the same run after run), so the
    // shorter goes.
    const std::string aside = set_aside_path(path, saved);
    if (file_exists(aside) && trusted(aside).sweep.size() > saved.sweep.size()) remove_file(path);
    else move(path, aside);
    moved = tool + ": " + path + ": " + why.substr(why.find(' ') + 1) + ": set aside as " + aside +
            ", where its own sweep with --resume goes on from it";
  }
  const std::string mine = set_aside_path(path, fresh);
  if (file_exists(mine)) {
    const DriveRecord saved = trusted(mine);
    if (cannot_resume(saved, fresh).empty()) {
      move(mine, path);
      const std::string kept = frequencies(saved.sweep.size());
      if (moved.empty())
        std::cerr << tool << ": " << mine << ": this sweep's checkpoint, set aside by a run of other settings: going on "
                  << "from its " << kept << "\n";
      else
        std::cerr << moved << "; this sweep goes on from its own, set aside before (" << mine << "): " << kept << "\n";
      return going_on(saved);
    }
  }
  if (!moved.empty()) std::cerr << moved << "; this sweep starts afresh\n";
  return fresh;
}

}  // namespace gr
