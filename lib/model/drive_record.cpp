#include "model/drive_record.hpp"

#include "base/digest.hpp"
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

std::string record_digest(const DriveRecord& r) {
  Digest d;
  d.add(state_digest(r.state));
  for (const std::string* text : {&r.mode, &r.input_digest, &r.settings}) d.add(*text);
  for (double v : {r.amplitude, r.drive_force, static_cast<double>(r.transient), static_cast<double>(r.cycles),
                   static_cast<double>(r.samples_per_cycle), r.independent ? 1.0 : 0.0, r.complete ? 1.0 : 0.0,
                   static_cast<double>(r.sweep.size())})
    d.add(v);
  for (const FrequencyRecord& f : r.sweep) {
    for (double v : {f.omega, f.dt, static_cast<double>(f.steps_per_sample), f.start_time, static_cast<double>(f.branch)})
      d.add(v);
    for (const auto* v : {&f.time, &f.top_x, &f.top_y, &f.bottom_x, &f.bottom_y, &f.piston_x, &f.piston_y, &f.contacts,
                          &f.mean_x, &f.mean_y, &f.max_displacement})
      d.add(*v);
  }
  return d.hex();
}

}  // namespace gr
