// The drive record's file (man/gr-record.5): layout "gr-record", version 4
// (version 1, without checksums or a count of its frequencies, 2, with
// fixed-length ASCII text, no units and no /sweep/omega, and 3, without
// /sweep/branch, are read too). What
// it holds is model/drive_record.hpp.
#pragma once
#include <string>

#include "io/h5file.hpp"
#include "model/drive_record.hpp"

namespace gr {

inline constexpr const char* record_format = "gr-record";
inline constexpr int record_format_version = 4;

std::string record_image(const DriveRecord& r, h5::Compression compression = h5::Compression::none);
// Reads and checks a record; a state file is refused with a message that
// says so, and so is an incomplete record (an interrupted sweep's
// checkpoint) unless allow_incomplete.
DriveRecord record_of(const H5File& file, bool allow_incomplete = false);
DriveRecord load_record(const std::string& path, bool allow_incomplete = false);

}  // namespace gr
