#include "io/contact_run.hpp"

#include "analysis/branches.hpp"
#include "analysis/contact_tables.hpp"
#include "base/error.hpp"
#include "io/state_io.hpp"

namespace gr {

ContactTable contact_table(const ContactSettings& s, const std::function<DriveRecord(const H5File&)>& read_record) {
  ContactTable out;
  Table& table = out.table;
  table = Table(frequency_contact_columns());
  FrequencySet measured;
  for (const auto& path : s.inputs) {
    const H5File file = H5File::read(path);
    if (file.format() == state_format) {
      if (s.inputs.size() > 1) throw usage_error(path, "a state is read alone, not with other inputs");
      const State state = state_of(file);
      table = grain_contact_table(state);
      out.summary = grain_contact_summary(table);
      table.add_history(state.history);
    } else {
      const DriveRecord r = read_record(file);
      measured.add(r, file.source());
      add_frequency_contact_rows(table, r);
      table.add_history(r.history);
    }
  }
  if (table.columns.front() == "omega") sort_by_branch(table);
  return out;
}

}  // namespace gr
