#include "io/state_io.hpp"

#include <cmath>
#include <stdexcept>

#include "base/error.hpp"
#include "io/h5file.hpp"
#include "model/state_check.hpp"

namespace gr {

namespace {

// The contact law (version 4 on): its name, contact_law, and its parameters
// as root attributes, each with its unit (model/contact_law.hpp); the
// tangential velocity, which every law has, as text.
void write_law(hid_t loc, const ContactLaw& law) {
  h5::write_attr(loc, "contact_law", law_name(law));
  std::visit(
      [&](const auto& l) {
        l.parameters(l, [&](const char* name, const char* unit, double value) { h5::write_attr(loc, name, value, unit); });
        h5::write_attr(loc, "tangential_velocity", to_string(l.tangential));
      },
      law);
}

// Versions 1 to 3 hold the paper's law alone, without its name.
ContactLaw read_law(hid_t loc, int version, const std::string& source) {
  ContactLaw law;
  if (version >= 4) {
    try {
      law = law_named(h5::read_attr_string(loc, "contact_law", source));
    } catch (const std::invalid_argument& e) {
      throw data_error(source, e.what());
    }
  }
  std::visit(
      [&](auto& l) {
        l.parameters(l, [&](const char* name, const char*, double& value) { value = h5::read_attr_double(loc, name, source); });
        try {
          l.tangential = tangential_from_string(h5::read_attr_string(loc, "tangential_velocity", source));
        } catch (const std::invalid_argument& e) {
          throw data_error(source, e.what());
        }
      },
      law);
  return law;
}

// The contact history of a law that keeps one (version 4 on), in /contacts:
// pairs (i, j) and walls (wall, grain) as integers, their numbers beside
// them; only the entries that are not all 0.
void write_contacts(hid_t loc, const State& s, h5::Compression compression) {
  const int width = history_width(s.model.law);
  if (width == 0) return;
  ContactHistory h = s.contacts;
  fit_history(h, s.model.law);
  h = h.kept();
  const std::string units = std::visit(
      [](const auto& l) {
        if constexpr (std::decay_t<decltype(l)>::history > 0) return std::string(l.history_units);
        else return std::string();
      },
      s.model.law);
  std::vector<long> pairs, walls;
  std::vector<double> wall_values;
  for (size_t e = 0; e < h.pair_i.size(); ++e) pairs.insert(pairs.end(), {h.pair_i[e], h.pair_j[e]});
  for (int w = 0; w < 4; ++w) {
    for (int g : h.wall_grain[w]) walls.insert(walls.end(), {w, g});
    wall_values.insert(wall_values.end(), h.wall[w].begin(), h.wall[w].end());
  }
  H5Id group = h5::create_group(loc, "contacts");
  const size_t w = static_cast<size_t>(width);
  h5::write_longs(group.get(), "pairs", pairs.data(), h.pair_i.size(), 2, "1", compression);
  h5::write_doubles(group.get(), "pair_history", h.pair.data(), h.pair_i.size(), w, units, compression);
  h5::write_longs(group.get(), "walls", walls.data(), walls.size() / 2, 2, "1", compression);
  h5::write_doubles(group.get(), "wall_history", wall_values.data(), walls.size() / 2, w, units, compression);
}

// Checked by check_state, with the rest of the state.
ContactHistory read_contacts(hid_t loc, int version, const ContactLaw& law, const std::string& source) {
  ContactHistory h;
  fit_history(h, law);
  if (version < 4 || h.width == 0) return h;
  H5Id group = h5::open_group(loc, "contacts", source);
  const hid_t g = group.get();
  const size_t w = static_cast<size_t>(h.width);
  const size_t pairs = h5::length(g, "pairs", source), walls = h5::length(g, "walls", source);
  if (pairs > 4 * max_grains || walls > 4 * max_grains)
    throw data_error(source, "/contacts holds more contacts than a state may");
  const std::vector<long> p = h5::read_longs(g, "pairs", pairs, 2, source);
  h.pair = h5::read_doubles(g, "pair_history", pairs, w, source);
  const std::vector<long> k = h5::read_longs(g, "walls", walls, 2, source);
  const std::vector<double> values = h5::read_doubles(g, "wall_history", walls, w, source);
  auto index = [&](long v) {
    require(v >= 0 && v <= static_cast<long>(max_grains), source, "/contacts names grain " + std::to_string(v));
    return static_cast<int>(v);
  };
  for (size_t e = 0; e < pairs; ++e) {
    h.pair_i.push_back(index(p[2 * e]));
    h.pair_j.push_back(index(p[2 * e + 1]));
  }
  for (size_t e = 0; e < walls; ++e) {
    const long wall = k[2 * e];
    require(wall >= 0 && wall < 4, source, "/contacts/walls names wall " + std::to_string(wall) + ", not 0 to 3");
    h.wall_grain[wall].push_back(index(k[2 * e + 1]));
    h.wall[wall].insert(h.wall[wall].end(), values.begin() + static_cast<long>(e * w),
                        values.begin() + static_cast<long>((e + 1) * w));
  }
  return h;
}

}  // namespace

void write_state(hid_t loc, const State& s, h5::Compression compression) {
  const size_t n = s.size();
  h5::write_attr(loc, "format", std::string(state_format));
  h5::write_count(loc, "format_version", state_format_version);
  write_law(loc, s.model.law);
  h5::write_attr(loc, "gravity", std::vector<double>{s.model.gravity_x, s.model.gravity_y}, "a0/t0^2");
  h5::write_attr(loc, "time", s.time, "t0");
  h5::write_attr(loc, "dt", s.dt, "t0");
  h5::write_lines(loc, "history", s.history);

  H5Id grains = h5::create_group(loc, "grains");
  hid_t g = grains.get();
  h5::write_pairs(g, "position", s.x, s.y, "a0", compression);
  h5::write_pairs(g, "velocity", s.vx, s.vy, "a0/t0", compression);
  h5::write_doubles(g, "angle", s.angle.data(), n, 0, "rad", compression);
  h5::write_doubles(g, "spin", s.spin.data(), n, 0, "rad/t0", compression);
  h5::write_doubles(g, "diameter", s.diameter.data(), n, 0, "a0", compression);
  h5::write_doubles(g, "mass", s.mass.data(), n, 0, "m0", compression);
  h5::write_doubles(g, "inertia", s.inertia.data(), n, 0, "m0.a0^2", compression);

  H5Id walls = h5::create_group(loc, "walls");
  hid_t w = walls.get();
  h5::write_attr(w, "left", s.walls.left, "a0");
  h5::write_attr(w, "right", s.walls.right, "a0");
  h5::write_attr(w, "bottom", s.walls.bottom, "a0");
  h5::write_attr(w, "piston_y", s.piston.y, "a0");
  h5::write_attr(w, "piston_x", s.piston.x, "a0");
  h5::write_attr(w, "piston_vy", s.piston.vy, "a0/t0");
  h5::write_attr(w, "piston_vx", s.piston.vx, "a0/t0");
  h5::write_attr(w, "piston_mass", s.piston.mass, "m0");
  h5::write_attr(w, "static_load", s.piston.static_load, "f0");
  write_contacts(loc, s, compression);
}

State read_state(hid_t loc, const std::string& source) {
  // Version 1 was written without checksums; from 2 on every dataset has one.
  const int version = h5::check_layout(loc, state_format, 1, state_format_version, source);
  if (version >= 2) h5::require_checksums(loc, source);
  State s;
  s.model.law = read_law(loc, version, source);
  auto gravity = h5::read_attr_doubles(loc, "gravity", 2, source);
  s.model.gravity_x = gravity[0];
  s.model.gravity_y = gravity[1];
  s.time = h5::read_attr_double(loc, "time", source);
  s.dt = h5::read_attr_double(loc, "dt", source);
  s.history = h5::read_lines(loc, "history", source);

  H5Id grains = h5::open_group(loc, "grains", source);
  hid_t g = grains.get();
  const size_t n = h5::length(g, "diameter", source);
  if (n == 0) throw data_error(source, "the state holds no grains");
  if (n > max_grains) throw data_error(source, "/grains holds " + std::to_string(n) + " grains, more than a state may");
  h5::read_pairs(g, "position", n, source, s.x, s.y);
  h5::read_pairs(g, "velocity", n, source, s.vx, s.vy);
  s.angle = h5::read_doubles(g, "angle", n, 0, source);
  s.spin = h5::read_doubles(g, "spin", n, 0, source);
  s.diameter = h5::read_doubles(g, "diameter", n, 0, source);
  s.mass = h5::read_doubles(g, "mass", n, 0, source);
  s.inertia = h5::read_doubles(g, "inertia", n, 0, source);

  H5Id walls = h5::open_group(loc, "walls", source);
  hid_t w = walls.get();
  s.walls.left = h5::read_attr_double(w, "left", source);
  s.walls.right = h5::read_attr_double(w, "right", source);
  s.walls.bottom = h5::read_attr_double(w, "bottom", source);
  s.piston.y = h5::read_attr_double(w, "piston_y", source);
  s.piston.x = h5::read_attr_double(w, "piston_x", source);
  s.piston.vy = h5::read_attr_double(w, "piston_vy", source);
  s.piston.vx = h5::read_attr_double(w, "piston_vx", source);
  s.piston.mass = h5::read_attr_double(w, "piston_mass", source);
  s.piston.static_load = h5::read_attr_double(w, "static_load", source);
  s.contacts = read_contacts(loc, version, s.model.law, source);
  check_state(s, source);
  return s;
}

State state_of(const H5File& file) {
  // A drive record carries the state it ended in at /state.
  hid_t root = file.id();
  if (file.format() != state_format && h5::exists(root, "state")) {
    H5Id group = h5::open_group(root, "state", file.source());
    return read_state(group.get(), file.source());
  }
  return read_state(root, file.source());
}

State load_state(const std::string& path) { return state_of(H5File::read(path)); }

}  // namespace gr
