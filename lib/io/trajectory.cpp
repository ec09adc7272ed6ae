#include "io/trajectory.hpp"

#include <cstdio>

#include "base/error.hpp"
#include "io/state_io.hpp"

namespace gr {

std::string frame_group(size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "/frames/%06zu", k);
  return name;
}

std::string trajectory_image(const Trajectory& t) {
  H5File file = H5File::create();
  const hid_t root = file.id();
  const size_t n = t.input.size(), count = t.frames.size();
  h5::write_attr(root, "format", std::string(trajectory_format));
  h5::write_count(root, "format_version", trajectory_format_version);
  h5::write_count(root, "every", t.every);
  h5::write_lines(root, "history", t.history);
  {
    H5Id input = h5::create_group(root, "input");
    write_state(input.get(), t.input);
  }
  {
    // What a viewer needs besides the frames: each grain's radius, and the
    // grains as vertices (the XDMF topology).
    H5Id grains = h5::create_group(root, "grains");
    std::vector<double> radius(n);
    std::vector<long> index(n);
    for (size_t i = 0; i < n; ++i) {
      radius[i] = 0.5 * t.input.diameter[i];
      index[i] = static_cast<long>(i);
    }
    h5::write_doubles(grains.get(), "radius", radius.data(), n, 0, "a0");
    h5::write_longs(grains.get(), "index", index.data(), n);
  }
  std::vector<double> time(count), omega(count), px(count), py(count), pvx(count), pvy(count);
  for (size_t k = 0; k < count; ++k) {
    const Frame& f = t.frames[k];
    time[k] = f.time;
    omega[k] = f.omega;
    px[k] = f.piston_x;
    py[k] = f.piston_y;
    pvx[k] = f.piston_vx;
    pvy[k] = f.piston_vy;
  }
  h5::write_doubles(root, "time", time.data(), count, 0, "t0");
  h5::write_doubles(root, "omega", omega.data(), count, 0, "rad/t0");
  h5::write_pairs(root, "piston_position", px, py, "a0");
  h5::write_pairs(root, "piston_velocity", pvx, pvy, "a0/t0");
  H5Id frames = h5::create_group(root, "frames", count);
  for (size_t k = 0; k < count; ++k) {
    const Frame& f = t.frames[k];
    H5Id g = h5::create_group(root, frame_group(k));
    h5::write_pairs(g.get(), "position", f.x, f.y, "a0");
    h5::write_pairs(g.get(), "velocity", f.vx, f.vy, "a0/t0");
    h5::write_doubles(g.get(), "contacts", f.contacts.data(), n, 0, "1");
    h5::write_doubles(g.get(), "force", f.force.data(), n, 0, "f0");
  }
  return file.image();
}

Trajectory read_trajectory(const H5File& file) {
  const hid_t root = file.id();
  const std::string& source = file.source();
  h5::check_layout(root, trajectory_format, 1, trajectory_format_version, source);
  h5::require_checksums(root, source);
  Trajectory t;
  t.every = h5::read_count(root, "every", 1, 1L << 40, source);
  t.history = h5::read_lines(root, "history", source);
  {
    H5Id input = h5::open_group(root, "input", source);
    t.input = read_state(input.get(), source);
  }
  const size_t n = t.input.size();
  const size_t count = h5::length(root, "time", source);
  const std::vector<double> time = h5::read_doubles(root, "time", count, 0, source);
  const std::vector<double> omega = h5::read_doubles(root, "omega", count, 0, source);
  std::vector<double> px, py, pvx, pvy;
  h5::read_pairs(root, "piston_position", count, source, px, py);
  h5::read_pairs(root, "piston_velocity", count, source, pvx, pvy);
  t.frames.resize(count);
  for (size_t k = 0; k < count; ++k) {
    Frame& f = t.frames[k];
    f.time = time[k];
    f.omega = omega[k];
    f.piston_x = px[k];
    f.piston_y = py[k];
    f.piston_vx = pvx[k];
    f.piston_vy = pvy[k];
  }
  // The frames in the order of their names, which is theirs (frame_group).
  H5Id frames = h5::open_group(root, "frames", source);
  size_t k = 0;
  h5::for_each_member(frames.get(), source, [&](const std::string& name, hid_t g) {
    if (k >= count || "/frames/" + name != frame_group(k))
      throw data_error(source, k < count ? "missing group " + frame_group(k)
                                         : "group /frames/" + name + " is past the " + std::to_string(count) +
                                               " frames that /time lists");
    Frame& f = t.frames[k++];
    h5::read_pairs(g, "position", n, source, f.x, f.y);
    h5::read_pairs(g, "velocity", n, source, f.vx, f.vy);
    f.contacts = h5::read_doubles(g, "contacts", n, 0, source);
    f.force = h5::read_doubles(g, "force", n, 0, source);
  });
  if (k < count) throw data_error(source, "missing group " + frame_group(k));
  return t;
}

Trajectory frames_of(const H5File& file) {
  if (file.format() == trajectory_format) return read_trajectory(file);
  Trajectory t;
  t.input = state_of(file);
  t.history = t.input.history;
  t.frames.push_back(frame_of(t.input));
  return t;
}

State state_at(const State& s, const Frame& f) {
  State out = s;
  out.x = f.x;
  out.y = f.y;
  out.vx = f.vx;
  out.vy = f.vy;
  out.piston.x = f.piston_x;
  out.piston.y = f.piston_y;
  out.piston.vx = f.piston_vx;
  out.piston.vy = f.piston_vy;
  out.time = f.time;
  return out;
}

}  // namespace gr
