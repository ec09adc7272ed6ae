#include "model/drive_record.hpp"

#include "base/error.hpp"
#include "model/state_check.hpp"

namespace gr {

std::string mismatch(const DriveRecord& a, const DriveRecord& b) {
  if (a.mode != b.mode) return "mode " + b.mode + " where the first record has " + a.mode;
  if (a.amplitude != b.amplitude)
    return "amplitude " + message_number(b.amplitude) + " where the first record has " + message_number(a.amplitude);
  if (a.state.piston.static_load != b.state.piston.static_load)
    return "load p = " + message_number(b.state.piston.static_load) + " where the first record has " +
           message_number(a.state.piston.static_load);
  if (packing_digest(a.state) != packing_digest(b.state)) return "another packing than the first record";
  if (a.transient != b.transient || a.cycles != b.cycles || a.samples_per_cycle != b.samples_per_cycle)
    return "another protocol (transient, cycles, samples) than the first record";
  return "";
}

}  // namespace gr
