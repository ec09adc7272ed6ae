// The checkpoint of a sweep (gr-drive(1), CHECKPOINT): what --resume goes
// on from. A checkpoint that another sweep left under the same name (other
// settings, another input state: a study rerun with other DRIVE_FLAGS or
// LOAD_FLAGS) is set aside under a name of its own, not refused and not
// lost, and taken back by a later run of its own sweep.
#pragma once
#include <string>

#include "model/drive_record.hpp"

namespace gr {

// Where a checkpoint of the sweep of record r is set aside: path.KEY, KEY a
// digest of its settings and input state.
std::string set_aside_path(const std::string& path, const DriveRecord& r);

// The record that a run with --resume, which starts as `fresh`, goes on
// from: fresh itself when there is no checkpoint of its sweep, else fresh
// with the checkpoint's frequencies and state. A checkpoint at path of
// another sweep is moved to its set_aside_path, and one of this sweep set
// aside before is moved back to path, each said in one line on standard
// error (tool names the tool). data_error for a checkpoint that cannot be
// trusted: damaged, changed after it was written (record.hpp), or without
// a content digest, or a complete record.
DriveRecord resume_point(const std::string& path, const DriveRecord& fresh, const std::string& tool);

// For the message of a write that failed (a full disk): "; the checkpoint
// PATH holds the N frequencies finished: make room and run the same command
// with --resume", or that none is kept.
std::string checkpoint_kept(const std::string& path, size_t count);

}  // namespace gr
