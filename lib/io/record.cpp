#include "io/record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "base/error.hpp"
#include "io/h5file.hpp"
#include "model/state_check.hpp"
#include "io/state_io.hpp"

namespace gr {

namespace {

std::string group_name(size_t k) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%04zu", k);
  return buf;
}

void write_sweep(hid_t root, const DriveRecord& r, h5::Compression c) {
  H5Id sweep = h5::create_group(root, "sweep");
  std::vector<double> omegas, branches;
  for (size_t k = 0; k < r.sweep.size(); ++k) {
    const FrequencyRecord& f = r.sweep[k];
    omegas.push_back(f.omega);
    branches.push_back(f.branch);
    H5Id g = h5::create_group(sweep.get(), group_name(k));
    hid_t id = g.get();
    const size_t ns = f.time.size(), n = f.mean_x.size();
    h5::write_attr(id, "omega", f.omega, "rad/t0");
    h5::write_attr(id, "dt", f.dt, "t0");
    h5::write_count(id, "steps_per_sample", f.steps_per_sample);
    h5::write_attr(id, "start_time", f.start_time, "t0");
    h5::write_doubles(id, "time", f.time.data(), ns, 0, "t0", c);
    h5::write_pairs(id, "top_force", f.top_x, f.top_y, "f0", c);
    h5::write_pairs(id, "bottom_force", f.bottom_x, f.bottom_y, "f0", c);
    h5::write_pairs(id, "piston", f.piston_x, f.piston_y, "a0", c);
    h5::write_doubles(id, "contacts", f.contacts.data(), ns, 0, "1", c);
    h5::write_pairs(id, "mean_position", f.mean_x, f.mean_y, "a0", c);
    h5::write_doubles(id, "max_displacement", f.max_displacement.data(), n, 0, "a0", c);
  }
  // The frequencies as one vector, in the order driven (the groups' omega).
  h5::write_doubles(sweep.get(), "omega", omegas.data(), omegas.size(), 0, "rad/t0", c);
  // The branch of each (version 4): +1 reached from below, -1 from above.
  h5::write_doubles(sweep.get(), "branch", branches.data(), branches.size(), 0, "1", c);
}

// A record older than version 4 has no branches: it went one way, as its
// frequencies are ordered (an independent one, rising, by convention).
void infer_branches(DriveRecord& r) {
  const bool falling = !r.independent && r.sweep.size() >= 2 && r.sweep[1].omega < r.sweep[0].omega;
  for (auto& f : r.sweep) f.branch = falling ? branch_down : branch_up;
}

}  // namespace

std::string record_image(const DriveRecord& r, h5::Compression compression) {
  H5File file = H5File::create();
  hid_t root = file.id();
  h5::write_attr(root, "format", std::string(record_format));
  h5::write_count(root, "format_version", record_format_version);
  h5::write_attr(root, "mode", r.mode);
  h5::write_attr(root, "amplitude", r.amplitude, "f0");
  h5::write_attr(root, "drive_force", r.drive_force, "f0");
  h5::write_count(root, "transient_cycles", r.transient);
  h5::write_count(root, "measured_cycles", r.cycles);
  h5::write_count(root, "samples_per_cycle", r.samples_per_cycle);
  h5::write_count(root, "independent", r.independent ? 1 : 0);
  h5::write_count(root, "complete", r.complete ? 1 : 0);
  h5::write_count(root, "frequencies", static_cast<long>(r.sweep.size()));
  h5::write_attr(root, "input_digest", r.input_digest);
  h5::write_attr(root, "sweep_settings", r.settings);
  // A checkpoint carries the digest of its content, which a resume checks:
  // an edit that keeps HDF5's checksums valid (h5py) changes it.
  if (!r.complete) h5::write_attr(root, "content_digest", record_digest(r));
  h5::write_lines(root, "history", r.history);
  {
    H5Id state = h5::create_group(root, "state");
    write_state(state.get(), r.state, compression);
  }
  write_sweep(root, r, compression);
  return file.image();
}

namespace {

void all_finite(const std::vector<double>& v, const std::string& what, const std::string& source) {
  for (double x : v) require(std::isfinite(x), source, what + " holds a value that is not finite");
}

// What the numbers of one frequency must be, beyond finite: a time base
// that is the one its omega, dt and steps give (samples at the middles of
// equal intervals of period / samples_per_cycle from start_time), contact
// numbers and displacements that are not negative.
void check_frequency(const FrequencyRecord& f, long samples_per_cycle, const std::string& where,
                     const std::string& source) {
  const double period = 2 * M_PI / f.omega, interval = period / static_cast<double>(samples_per_cycle);
  const double steps = static_cast<double>(samples_per_cycle) * static_cast<double>(f.steps_per_sample);
  require(std::fabs(f.dt * steps - period) <= 1e-9 * period, source,
          where + ": dt x steps_per_sample x samples_per_cycle = " + message_number(f.dt * steps) +
              " is not the period 2 pi / omega = " + message_number(period));
  for (size_t j = 0; j < f.time.size(); ++j) {
    const double expected = f.start_time + (static_cast<double>(j) + 0.5) * interval;
    if (!(std::fabs(f.time[j] - expected) <= 1e-6 * interval + 1e-12 * std::fabs(expected)))
      throw data_error(source, where + ": time[" + std::to_string(j) + "] = " + message_number(f.time[j]) + " where omega " +
                                   message_number(f.omega) + " and start_time " + message_number(f.start_time) +
                                   " put sample " + std::to_string(j) + " at " + message_number(expected) +
                                   ": the time base is not that of the frequency");
  }
  for (size_t j = 0; j < f.contacts.size(); ++j)
    require(f.contacts[j] >= 0, source,
            where + ": contacts[" + std::to_string(j) + "] is " + message_number(f.contacts[j]) + ": a contact number is not negative");
  for (size_t i = 0; i < f.max_displacement.size(); ++i)
    require(f.max_displacement[i] >= 0, source,
            where + ": max_displacement of grain " + std::to_string(i) + " is " + message_number(f.max_displacement[i]) +
                ": a displacement is not negative");
}

// No frequency twice in one branch: a branch measures each once, and the
// readers' tables have a row per frequency and branch (an updown record
// holds each frequency once going up and once coming down).
void distinct_frequencies(const std::vector<FrequencyRecord>& sweep, const std::string& source) {
  std::vector<std::tuple<int, double, size_t>> order;
  for (size_t k = 0; k < sweep.size(); ++k) order.push_back({sweep[k].branch, sweep[k].omega, k});
  std::sort(order.begin(), order.end());
  for (size_t k = 1; k < order.size(); ++k)
    if (std::get<0>(order[k]) == std::get<0>(order[k - 1]) && std::get<1>(order[k]) == std::get<1>(order[k - 1]))
      throw data_error(source, "/sweep/" + group_name(std::get<2>(order[k - 1])) + " and /sweep/" +
                                   group_name(std::get<2>(order[k])) + " both hold omega = " +
                                   message_number(std::get<1>(order[k])) + " on one branch: a sweep measures each frequency once a branch");
}

// A checkpoint's content against the digest it was written with (a record
// without one, complete or an older gr-drive's checkpoint, keeps "").
void check_content_digest(hid_t root, DriveRecord& r, const std::string& source) {
  if (r.complete || !h5::has_attr(root, "content_digest")) return;
  r.content_digest = h5::read_attr_string(root, "content_digest", source);
  if (r.content_digest != record_digest(r))
    throw data_error(source, "its numbers do not give its content_digest: the checkpoint was changed after gr-drive "
                             "wrote it (its HDF5 checksums still hold), and is not resumed or read");
}

}  // namespace

DriveRecord record_of(const H5File& file, bool allow_incomplete) {
  const std::string& source = file.source();
  hid_t root = file.id();
  if (file.format() == state_format)
    throw data_error(source, "a state, where a drive record was expected (make one with gr-drive)");
  const int version = h5::check_layout(root, record_format, 1, record_format_version, source);
  if (version >= 2) h5::require_checksums(root, source);
  DriveRecord r;
  r.mode = h5::read_attr_string(root, "mode", source);
  require(r.mode == "compress" || r.mode == "shear", source, "mode '" + r.mode + "' is neither compress nor shear");
  r.amplitude = h5::read_attr_double(root, "amplitude", source);
  r.drive_force = h5::read_attr_double(root, "drive_force", source);
  require(std::isfinite(r.amplitude) && r.amplitude >= 0 && std::isfinite(r.drive_force) && r.drive_force >= 0, source,
       "amplitude and drive_force must be finite and not negative");
  r.transient = h5::read_count(root, "transient_cycles", 0, max_cycles, source);
  r.cycles = h5::read_count(root, "measured_cycles", 1, max_cycles, source);
  // The drive line, bin CYCLES, must lie below the Nyquist bin.
  r.samples_per_cycle = h5::read_count(root, "samples_per_cycle", min_samples_per_cycle, max_samples_per_cycle, source);
  require(r.cycles * r.samples_per_cycle <= max_samples, source, "measured_cycles x samples_per_cycle is too large");
  r.independent = h5::read_count(root, "independent", 0, 1, source) != 0;
  r.complete = h5::read_count(root, "complete", 0, 1, source) != 0;
  if (!r.complete && !allow_incomplete)
    throw data_error(source, "an incomplete record (the checkpoint of an interrupted sweep): resume it with "
                             "gr-drive --resume, or read it anyway with --allow-incomplete");
  if (version >= 2) {
    r.input_digest = h5::read_attr_string(root, "input_digest", source);
    r.settings = h5::read_attr_string(root, "sweep_settings", source);
  }
  {
    H5Id state = h5::open_group(root, "state", source);
    r.state = read_state(state.get(), source);
  }
  r.history = h5::read_lines(root, "history", source);
  const size_t ns = static_cast<size_t>(r.cycles * r.samples_per_cycle), n = r.state.size();
  H5Id sweep = h5::open_group(root, "sweep", source);
  // Version 1 has no count: its groups run until one is missing.
  const long count = version >= 2 ? h5::read_count(root, "frequencies", 0, max_frequencies, source) : max_frequencies;
  for (long k = 0; k < count; ++k) {
    const std::string name = group_name(static_cast<size_t>(k));
    if (version < 2 && !h5::exists(sweep.get(), name)) break;
    H5Id g = h5::open_group(sweep.get(), name, source);
    hid_t id = g.get();
    FrequencyRecord f;
    f.omega = h5::read_attr_double(id, "omega", source);
    f.dt = h5::read_attr_double(id, "dt", source);
    require(std::isfinite(f.omega) && f.omega > 0 && std::isfinite(f.dt) && f.dt > 0, source,
         "/sweep/" + name + ": omega and dt must be positive and finite");
    f.steps_per_sample = h5::read_count(id, "steps_per_sample", 1, max_steps_per_sample, source);
    f.start_time = h5::read_attr_double(id, "start_time", source);
    require(std::isfinite(f.start_time), source, "/sweep/" + name + ": start_time is not finite");
    f.time = h5::read_doubles(id, "time", ns, 0, source);
    h5::read_pairs(id, "top_force", ns, source, f.top_x, f.top_y);
    h5::read_pairs(id, "bottom_force", ns, source, f.bottom_x, f.bottom_y);
    h5::read_pairs(id, "piston", ns, source, f.piston_x, f.piston_y);
    f.contacts = h5::read_doubles(id, "contacts", ns, 0, source);
    h5::read_pairs(id, "mean_position", n, source, f.mean_x, f.mean_y);
    f.max_displacement = h5::read_doubles(id, "max_displacement", n, 0, source);
    for (const auto* v : {&f.time, &f.top_x, &f.top_y, &f.bottom_x, &f.bottom_y, &f.piston_x, &f.piston_y, &f.contacts,
                          &f.mean_x, &f.mean_y, &f.max_displacement})
      all_finite(*v, "/sweep/" + name, source);
    check_frequency(f, r.samples_per_cycle, "/sweep/" + name, source);
    r.sweep.push_back(std::move(f));
  }
  if (version >= 2 && h5::exists(sweep.get(), group_name(static_cast<size_t>(count))))
    throw data_error(source, "/sweep holds more frequencies than its count says");
  if (version >= 3) {
    const std::vector<double> omegas = h5::read_doubles(sweep.get(), "omega", r.sweep.size(), 0, source);
    for (size_t k = 0; k < omegas.size(); ++k)
      if (omegas[k] != r.sweep[k].omega)
        throw data_error(source, "/sweep/omega[" + std::to_string(k) + "] differs from the omega of /sweep/" +
                                     group_name(k));
  }
  if (version >= 4) {
    const std::vector<double> branches = h5::read_doubles(sweep.get(), "branch", r.sweep.size(), 0, source);
    for (size_t k = 0; k < branches.size(); ++k) {
      if (branches[k] != branch_up && branches[k] != branch_down)
        throw data_error(source, "/sweep/branch[" + std::to_string(k) + "] is " + message_number(branches[k]) +
                                     ", neither 1 (up) nor -1 (down)");
      r.sweep[k].branch = static_cast<int>(branches[k]);
    }
  } else {
    infer_branches(r);
  }
  distinct_frequencies(r.sweep, source);
  check_content_digest(root, r, source);
  return r;
}

DriveRecord load_record(const std::string& path, bool allow_incomplete) {
  return record_of(H5File::read(path), allow_incomplete);
}

}  // namespace gr
