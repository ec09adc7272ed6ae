// gr-contacts' tables: the contact number per frequency of a drive record,
// and the contacts of each grain of a state.
#pragma once
#include <string>

#include "model/drive_record.hpp"
#include "model/state.hpp"
#include "table/tsv.hpp"

namespace gr {

// One row per frequency of r: <Z_c> over the measured samples, and its range.
const Columns& frequency_contact_columns();
void add_frequency_contact_rows(Table& t, const DriveRecord& r);

// One row per grain of s, with its contacts and whether it is a rattler.
const Columns& grain_contact_columns();
Table grain_contact_table(const State& s);
// The summary of such a table: "N grains, <Z_c> Z (rattlers included), R rattlers".
std::string grain_contact_summary(const Table& grains);

}  // namespace gr
