#include "io/lammps_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "base/byte_stream.hpp"
#include "base/error.hpp"

namespace gr {

namespace {

// More types than this and the pair coefficients (types^2 / 2 lines) stop
// being a readable input.
constexpr size_t max_types = 64;

std::string number(double v) { return lammps_number(v); }

const char* const walls_title = "walls left right bottom piston:";

}  // namespace

std::vector<int> size_types(const std::vector<double>& diameter, std::vector<double>& sizes) {
  sizes = diameter;
  std::sort(sizes.begin(), sizes.end());
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  std::vector<int> type(diameter.size());
  for (size_t i = 0; i < diameter.size(); ++i)
    type[i] = static_cast<int>(std::lower_bound(sizes.begin(), sizes.end(), diameter[i]) - sizes.begin()) + 1;
  return type;
}

std::string lammps_data(const State& s, const std::string& source) {
  std::vector<double> sizes;
  const std::vector<int> type = size_types(s.diameter, sizes);
  if (sizes.size() > max_types)
    throw data_error(source, std::to_string(sizes.size()) + " grain sizes: LAMMPS needs an atom type for each, and " +
                                 "this writer takes at most " + std::to_string(max_types));
  const std::string refused = std::visit([](const auto& law) { return law.lammps_refusal(); }, s.model.law);
  if (!refused.empty()) throw data_error(source, refused);
  const ContactHistory kept = s.contacts.kept();
  size_t remembered = kept.pair_i.size();
  for (const auto& w : kept.wall_grain) remembered += w.size();
  if (remembered > 0)
    throw data_error(source, "LAMMPS' data file holds no contact history, and this state's law remembers " +
                                 std::to_string(remembered) + " contacts (their tangential springs stretched): "
                                 "LAMMPS would start them unstretched");
  const double margin = sizes.back();
  std::string out = "gr-tools state, " + std::string(walls_title) + " " + number(s.walls.left) + " " +
                    number(s.walls.right) + " " + number(s.walls.bottom) + " " + number(s.piston.y) + "\n\n";
  out += std::to_string(s.size()) + " atoms\n" + std::to_string(sizes.size()) + " atom types\n\n";
  out += number(s.walls.left - margin) + " " + number(s.walls.right + margin) + " xlo xhi\n";
  out += number(s.walls.bottom - margin) + " " + number(s.piston.y + margin) + " ylo yhi\n";
  out += "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  // LAMMPS takes a sphere's density per volume even in 2D: 6 / (pi D) gives
  // our mass D^2 (the input also sets the masses exactly).
  for (size_t i = 0; i < s.size(); ++i)
    out += std::to_string(i + 1) + " " + std::to_string(type[i]) + " " + number(s.diameter[i]) + " " +
           number(6.0 / (M_PI * s.diameter[i])) + " " + number(s.x[i]) + " " + number(s.y[i]) + " 0\n";
  out += "\nVelocities\n\n";
  for (size_t i = 0; i < s.size(); ++i)
    out += std::to_string(i + 1) + " " + number(s.vx[i]) + " " + number(s.vy[i]) + " 0 0 0 " + number(s.spin[i]) + "\n";
  return out;
}

std::string lammps_input(const State& s, const std::string& data_path) {
  std::vector<double> sizes;
  size_types(s.diameter, sizes);
  // The law's coefficients for a pair of radii ri, rj (wall: ri alone, its image pair).
  auto pair_law = [&](double ri, double rj) {
    return std::visit([&](const auto& law) { return law.lammps(ri * rj / (ri + rj), 1.0, ri + rj); }, s.model.law);
  };
  auto wall_law = [&](double r) {
    return std::visit([&](const auto& law) { return law.lammps(r, 2.0, 2 * r); }, s.model.law);
  };
  std::string out = std::visit([](const auto& law) { return law.lammps_comment(); }, s.model.law) +
      "# The piston is a wall at rest at its position (LAMMPS' walls carry no mass or load). LAMMPS' fix\n"
      "# nve/sphere evaluates the damping with the half-step velocity, ours with the predicted one\n"
      "# (gr-drive(1), TIME STEP): the forces agree, trajectories differ at order dt.\n"
      "units lj\ndimension 2\natom_style sphere\nboundary f f p\ncomm_modify vel yes\n";
  out += "read_data " + data_path + "\n";
  for (size_t a = 0; a < sizes.size(); ++a) {
    const std::string t = std::to_string(a + 1);
    out += "set type " + t + " mass " + number(grain_mass(sizes[a])) + "\ngroup size" + t + " type " + t + "\n";
  }
  out += "pair_style granular\n";
  for (size_t a = 0; a < sizes.size(); ++a)
    for (size_t b = a; b < sizes.size(); ++b) {
      const double ri = 0.5 * sizes[a], rj = 0.5 * sizes[b];
      out += "pair_coeff " + std::to_string(a + 1) + " " + std::to_string(b + 1) + " " + pair_law(ri, rj) + "\n";
    }
  out += "neighbor 0.2 bin\nneigh_modify delay 0 every 1 check yes\ntimestep " + number(s.dt) + "\n";
  out += "fix integrate all nve/sphere disc\nfix plane all enforce2d\n";
  const double gx = s.model.gravity_x, gy = s.model.gravity_y, gg = std::hypot(gx, gy);
  if (gg > 0) out += "fix weight all gravity " + number(gg) + " vector " + number(gx / gg) + " " + number(gy / gg) + " 0\n";
  for (size_t a = 0; a < sizes.size(); ++a) {
    const std::string t = std::to_string(a + 1);
    const double r = 0.5 * sizes[a];
    const std::string law = wall_law(r);
    out += "fix sides" + t + " size" + t + " wall/gran granular " + law + " xplane " + number(s.walls.left) + " " +
           number(s.walls.right) + "\n";
    out += "fix floor" + t + " size" + t + " wall/gran granular " + law + " yplane " + number(s.walls.bottom) + " NULL\n";
    out += "fix piston" + t + " size" + t + " wall/gran granular " + law + " yplane NULL " + number(s.piston.y) + "\n";
  }
  return out;
}

namespace {

// The words of a line without its comment.
std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

double to_number(const std::string& w, const std::string& source, size_t line) {
  double v = 0;
  if (!parse_number(w, v) || !std::isfinite(v))
    throw data_error(source, "line " + std::to_string(line) + ": '" + w + "' is not a number");
  return v;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

bool is_section(const std::vector<std::string>& w) {
  return !w.empty() && std::isupper(static_cast<unsigned char>(w[0][0])) && !std::isdigit(static_cast<unsigned char>(w[0][0]));
}

}  // namespace

bool is_lammps_data(const std::string& text) {
  const std::vector<std::string> lines = lines_of(text);
  // The first line is a title; the header follows until the first section.
  for (size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> w = words(lines[k]);
    if (w.size() == 2 && w[1] == "atoms") return true;
    if (is_section(w)) return false;
  }
  return false;
}

Table parse_lammps_data(const std::string& text, const std::string& source, ImportBox& box) {
  const std::vector<std::string> lines = lines_of(text);
  if (lines.empty()) throw data_error(source, "empty LAMMPS data file");
  const size_t at = lines[0].find(walls_title);
  if (at != std::string::npos && !box.given) {
    std::istringstream in(lines[0].substr(at + std::string(walls_title).size()));
    ImportBox b;
    if (in >> b.left >> b.right >> b.bottom >> b.top) {
      b.given = true;
      box = b;
    }
  }
  long atoms = -1;
  std::map<long, std::vector<double>> atom, velocity;  // by ID: diameter, x, y; vx, vy, spin
  std::string section;
  for (size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> w = words(lines[k]);
    if (w.empty()) continue;
    if (is_section(w)) {
      section = w[0];
      if (section != "Atoms" && section != "Velocities" && section != "Masses")
        throw data_error(source, "line " + std::to_string(k + 1) + ": section " + section +
                                     " is not read (gr-pack reads Atoms, Velocities and Masses)");
      const size_t hash = lines[k].find('#');
      if (section == "Atoms" && hash != std::string::npos) {
        const std::vector<std::string> style = words(lines[k].substr(hash + 1));
        if (!style.empty() && style[0] != "sphere")
          throw data_error(source, "line " + std::to_string(k + 1) + ": atom style " + style[0] +
                                       "; gr-pack reads atom_style sphere (id type diameter density x y z)");
      }
      continue;
    }
    if (section.empty()) {
      if (w.size() == 2 && w[1] == "atoms") atoms = static_cast<long>(to_number(w[0], source, k + 1));
      continue;
    }
    if (section == "Masses") continue;
    const bool atoms_line = section == "Atoms";
    // Atoms: id type diameter density x y z [ix iy iz]; Velocities: id vx vy vz wx wy wz.
    if (atoms_line ? w.size() != 7 && w.size() != 10 : w.size() != 7)
      throw data_error(source, "line " + std::to_string(k + 1) + ": expected " +
                                   (atoms_line ? "id type diameter density x y z" : "id vx vy vz wx wy wz"));
    std::vector<double> v;
    for (const auto& x : w) v.push_back(to_number(x, source, k + 1));
    const long id = static_cast<long>(v[0]);
    auto& into = atoms_line ? atom : velocity;
    if (into.count(id)) throw data_error(source, "line " + std::to_string(k + 1) + ": atom " + w[0] + " is given twice");
    into[id] = atoms_line ? std::vector<double>{v[2], v[4], v[5]} : std::vector<double>{v[1], v[2], v[6]};
  }
  if (atoms < 0) throw data_error(source, "no 'N atoms' line in the header");
  if (static_cast<long>(atom.size()) != atoms)
    throw data_error(source, "the header says " + std::to_string(atoms) + " atoms, the Atoms section holds " +
                                 std::to_string(atom.size()));
  Table t(Columns{{"x", "a0", ""}, {"y", "a0", ""}, {"diameter", "a0", ""}, {"vx", "a0/t0", ""}, {"vy", "a0/t0", ""},
                  {"spin", "rad/t0", ""}});
  for (const auto& [id, a] : atom) {
    const auto v = velocity.find(id);
    const std::vector<double> u = v == velocity.end() ? std::vector<double>{0, 0, 0} : v->second;
    t.add({{"x", a[1]}, {"y", a[2]}, {"diameter", a[0]}, {"vx", u[0]}, {"vy", u[1]}, {"spin", u[2]}});
  }
  if (velocity.size() > atom.size() || std::any_of(velocity.begin(), velocity.end(), [&](const auto& e) { return !atom.count(e.first); }))
    throw data_error(source, "the Velocities section names an atom the Atoms section does not");
  return t;
}

Table read_import(const std::string& path, const std::string& tool, ImportBox& box) {
  const std::string text = read_all(path), source = path == "-" ? "standard input" : path;
  return is_lammps_data(text) ? parse_lammps_data(text, source, box) : table_of_text(text, source, tool);
}

}  // namespace gr
