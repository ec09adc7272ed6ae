// What the tools that read drive records share: the options that let them
// read a checkpoint (--allow-incomplete) or records of different sweeps as
// one (--mix), and reading records under those rules.
#pragma once
#include <string>
#include <vector>

#include "h5file.hpp"
#include "options.hpp"
#include "record.hpp"

namespace gr {

OptionSpec allow_incomplete_option();
OptionSpec mix_option();

// Reads a record under the rules of --allow-incomplete; the checkpoint of
// an interrupted sweep is reported on stderr (unless --quiet) when allowed.
DriveRecord read_record(const H5File& file, const Args& args, const std::string& tool);

// Refuses (data_error) a record that does not belong to the same sweep as
// the first, unless --mix.
void check_same_sweep(const DriveRecord& first, const DriveRecord& next, const std::string& source, const Args& args);

}  // namespace gr
