#include "record.hpp"

#include <cstdio>

#include "error.hpp"
#include "h5file.hpp"
#include "state_io.hpp"

namespace gr {

namespace {

std::string group_name(size_t k) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%04zu", k);
  return buf;
}

}  // namespace

std::string record_image(const DriveRecord& r) {
  H5File file = H5File::create();
  hid_t root = file.id();
  h5::write_attr(root, "format", std::string(record_format));
  h5::write_attr(root, "format_version", static_cast<double>(record_format_version));
  h5::write_attr(root, "mode", r.mode);
  h5::write_attr(root, "amplitude", r.amplitude);
  h5::write_attr(root, "drive_force", r.drive_force);
  h5::write_attr(root, "transient_cycles", static_cast<double>(r.transient));
  h5::write_attr(root, "measured_cycles", static_cast<double>(r.cycles));
  h5::write_attr(root, "samples_per_cycle", static_cast<double>(r.samples_per_cycle));
  h5::write_attr(root, "independent", r.independent ? 1.0 : 0.0);
  h5::write_attr(root, "complete", r.complete ? 1.0 : 0.0);
  h5::write_lines(root, "history", r.history);
  {
    H5Id state = h5::create_group(root, "state");
    write_state(state.get(), r.state);
  }
  H5Id sweep = h5::create_group(root, "sweep");
  for (size_t k = 0; k < r.sweep.size(); ++k) {
    const FrequencyRecord& f = r.sweep[k];
    H5Id g = h5::create_group(sweep.get(), group_name(k));
    hid_t id = g.get();
    const size_t ns = f.time.size(), n = f.mean_x.size();
    h5::write_attr(id, "omega", f.omega);
    h5::write_attr(id, "dt", f.dt);
    h5::write_attr(id, "steps_per_sample", static_cast<double>(f.steps_per_sample));
    h5::write_attr(id, "start_time", f.start_time);
    h5::write_doubles(id, "time", f.time.data(), ns, 0);
    h5::write_pairs(id, "top_force", f.top_x, f.top_y);
    h5::write_pairs(id, "bottom_force", f.bottom_x, f.bottom_y);
    h5::write_pairs(id, "piston", f.piston_x, f.piston_y);
    h5::write_doubles(id, "contacts", f.contacts.data(), ns, 0);
    h5::write_pairs(id, "mean_position", f.mean_x, f.mean_y);
    h5::write_doubles(id, "max_displacement", f.max_displacement.data(), n, 0);
  }
  return file.image();
}

DriveRecord record_of(const H5File& file) {
  const std::string& source = file.source();
  hid_t root = file.id();
  if (file.format() == state_format)
    throw data_error(source, "a state, where a drive record was expected (make one with gr-drive)");
  h5::check_layout(root, record_format, record_format_version, source);
  DriveRecord r;
  r.mode = h5::read_attr_string(root, "mode", source);
  r.amplitude = h5::read_attr_double(root, "amplitude", source);
  r.drive_force = h5::read_attr_double(root, "drive_force", source);
  r.transient = static_cast<long>(h5::read_attr_double(root, "transient_cycles", source));
  r.cycles = static_cast<long>(h5::read_attr_double(root, "measured_cycles", source));
  r.samples_per_cycle = static_cast<long>(h5::read_attr_double(root, "samples_per_cycle", source));
  r.independent = h5::read_attr_double(root, "independent", source) != 0;
  r.complete = h5::read_attr_double(root, "complete", source) != 0;
  {
    H5Id state = h5::open_group(root, "state", source);
    r.state = read_state(state.get(), source);
  }
  r.history = h5::read_lines(root, "history", source);
  if (r.cycles <= 0 || r.samples_per_cycle <= 0) throw data_error(source, "measured_cycles and samples_per_cycle must be positive");
  const size_t ns = static_cast<size_t>(r.cycles * r.samples_per_cycle), n = r.state.size();
  H5Id sweep = h5::open_group(root, "sweep", source);
  for (size_t k = 0; h5::exists(sweep.get(), group_name(k)); ++k) {
    H5Id g = h5::open_group(sweep.get(), group_name(k), source);
    hid_t id = g.get();
    FrequencyRecord f;
    f.omega = h5::read_attr_double(id, "omega", source);
    f.dt = h5::read_attr_double(id, "dt", source);
    f.steps_per_sample = static_cast<long>(h5::read_attr_double(id, "steps_per_sample", source));
    f.start_time = h5::read_attr_double(id, "start_time", source);
    f.time = h5::read_doubles(id, "time", ns, 0, source);
    h5::read_pairs(id, "top_force", ns, source, f.top_x, f.top_y);
    h5::read_pairs(id, "bottom_force", ns, source, f.bottom_x, f.bottom_y);
    h5::read_pairs(id, "piston", ns, source, f.piston_x, f.piston_y);
    f.contacts = h5::read_doubles(id, "contacts", ns, 0, source);
    h5::read_pairs(id, "mean_position", n, source, f.mean_x, f.mean_y);
    f.max_displacement = h5::read_doubles(id, "max_displacement", n, 0, source);
    r.sweep.push_back(std::move(f));
  }
  return r;
}

DriveRecord load_record(const std::string& path) { return record_of(H5File::read(path)); }

}  // namespace gr
