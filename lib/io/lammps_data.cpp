#include "io/lammps_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "base/byte_stream.hpp"
#include "base/error.hpp"
#include "engine/neighbours.hpp"
#include "io/state_io.hpp"

namespace gr {

namespace {

// More types than this and the pair coefficients (types^2 / 2 lines) stop
// being a readable input.
constexpr size_t max_types = 64;

std::string number(double v) { return lammps_number(v); }

const char* const walls_title = "walls left right bottom piston:";

double piston_room(const std::vector<double>& sizes) { return sizes.back(); }
// Where the piston's particle stands when the piston's x is 0.
double piston_origin(double left, double right) { return 0.5 * (left + right); }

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
  std::string out = "gr-tools state, " + std::string(walls_title) + " " + number(s.walls.left) + " " +
                    number(s.walls.right) + " " + number(s.walls.bottom) + " " + number(s.piston.y) + "\n\n";
  // The grains, and the piston as a point particle (diameter 0, its density
  // column its mass) of a type of its own, the last.
  out += std::to_string(s.size() + 1) + " atoms\n" + std::to_string(sizes.size() + 1) + " atom types\n\n";
  // The box is the walls, so that a data file LAMMPS writes back (write_data,
  // whose title is its own) still says where they are; above, room for the
  // piston to rise by a largest diameter.
  out += number(s.walls.left) + " " + number(s.walls.right) + " xlo xhi\n";
  out += number(s.walls.bottom) + " " + number(s.piston.y + piston_room(sizes)) + " ylo yhi\n";
  out += "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  // LAMMPS takes a sphere's density per volume even in 2D: 6 / (pi D) gives
  // our mass D^2 (the input also sets the masses exactly).
  for (size_t i = 0; i < s.size(); ++i)
    out += std::to_string(i + 1) + " " + std::to_string(type[i]) + " " + number(s.diameter[i]) + " " +
           number(6.0 / (M_PI * s.diameter[i])) + " " + number(s.x[i]) + " " + number(s.y[i]) + " 0\n";
  const std::string piston = std::to_string(s.size() + 1);
  out += piston + " " + std::to_string(sizes.size() + 1) + " 0 " + number(s.piston.mass) + " " +
         number(piston_origin(s.walls.left, s.walls.right) + s.piston.x) + " " + number(s.piston.y) + " 0\n";
  out += "\nVelocities\n\n";
  for (size_t i = 0; i < s.size(); ++i)
    out += std::to_string(i + 1) + " " + number(s.vx[i]) + " " + number(s.vy[i]) + " 0 0 0 " + number(s.spin[i]) + "\n";
  out += piston + " " + number(s.piston.vx) + " " + number(s.piston.vy) + " 0 0 0 0\n";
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
  // The same law with no stiffness and no damping: the piston's particle's pairs, all excluded.
  const std::string no_law = std::visit([](const auto& law) { return law.lammps(1.0, 0.0, 0.0); }, s.model.law);
  const std::string piston_type = std::to_string(sizes.size() + 1), piston_id = std::to_string(s.size() + 1);
  std::string out =
      std::visit([](const auto& law) { return law.lammps_comment(); }, s.model.law) +
      "# The piston is ours: a flat wall (wall/gran/region on a plane region) that moves with a point\n"
      "# particle of the piston's mass (atom " + piston_id + ", type " + piston_type + ", touching nothing), which carries\n"
      "# the static load p, the drive (A/10) sin(omega t) along y (shear = 0) or x (shear = 1), and the\n"
      "# force of the grains on the wall. Set them with lmp -var A 0.025 -var omega 0.05 [-var shear 1];\n"
      "# the default A = 0 holds the packing under p alone. LAMMPS' fix nve/sphere evaluates the damping\n"
      "# with the half-step velocity, ours with the predicted one (gr-drive(1), TIME STEP): the forces\n"
      "# agree, trajectories differ at order dt.\n"
      "units lj\ndimension 2\natom_style sphere\nboundary f f p\ncomm_modify vel yes\natom_modify map array\n";
  out += "read_data " + data_path + "\n";
  std::string grain_types;
  for (size_t a = 0; a < sizes.size(); ++a) {
    const std::string t = std::to_string(a + 1);
    out += "set type " + t + " mass " + number(grain_mass(sizes[a])) + "\ngroup size" + t + " type " + t + "\n";
    grain_types += " " + t;
  }
  out += "group grains type" + grain_types + "\n";
  out += "pair_style granular\n";
  for (size_t a = 0; a < sizes.size(); ++a)
    for (size_t b = a; b < sizes.size(); ++b) {
      const double ri = 0.5 * sizes[a], rj = 0.5 * sizes[b];
      out += "pair_coeff " + std::to_string(a + 1) + " " + std::to_string(b + 1) + " " + pair_law(ri, rj) + "\n";
    }
  // The piston's particle has no pairs: coefficients of nothing, every pair excluded.
  out += "pair_coeff * " + piston_type + " " + no_law + "\n";
  out += "neighbor " + number(default_skin) + " bin\nneigh_modify delay 0 every 1 check yes";
  for (size_t a = 0; a <= sizes.size(); ++a) out += " exclude type " + std::to_string(a + 1) + " " + piston_type;
  out += "\ntimestep " + number(s.dt) + "\n";
  out += "fix integrate grains nve/sphere disc\n";
  const double gx = s.model.gravity_x, gy = s.model.gravity_y, gg = std::hypot(gx, gy);
  if (gg > 0)
    out += "fix weight grains gravity " + number(gg) + " vector " + number(gx / gg) + " " + number(gy / gg) + " 0\n";
  std::vector<std::string> laws;
  for (size_t a = 0; a < sizes.size(); ++a) {
    const std::string t = std::to_string(a + 1);
    const double r = 0.5 * sizes[a];
    laws.push_back(wall_law(r));
    out += "fix sides" + t + " size" + t + " wall/gran granular " + laws[a] + " xplane " + number(s.walls.left) + " " +
           number(s.walls.right) + "\n";
    out += "fix floor" + t + " size" + t + " wall/gran granular " + laws[a] + " yplane " + number(s.walls.bottom) + " NULL\n";
  }
  // The piston: its particle (the data file's last atom), the wall that
  // follows it, and its forces.
  const std::string x0 = number(piston_origin(s.walls.left, s.walls.right) + s.piston.x), y0 = number(s.piston.y);
  out += "variable p index " + number(s.piston.static_load) + "\nvariable A index 0\nvariable omega index 0\n"
         "variable shear index 0\n";
  out += "group piston type " + piston_type + "\n";
  // In compression the piston does not move in x (gr-drive(1)).
  out += "variable piston_vx equal ${shear}*" + number(s.piston.vx) + "\nvelocity piston set v_piston_vx NULL NULL units box\n";
  out += "variable piston_dx equal x[" + piston_id + "]-" + x0 + "\nvariable piston_dy equal y[" + piston_id + "]-" + y0 +
         "\nregion piston plane " + x0 + " " + y0 + " 0 0 -1 0 side in move v_piston_dx v_piston_dy NULL units box\n";
  std::string fx, fy;
  for (size_t a = 0; a < sizes.size(); ++a) {
    const std::string t = std::to_string(a + 1);
    out += "fix piston" + t + " size" + t + " wall/gran/region granular " + laws[a] + " region piston contacts\n";
    fx += " f_piston" + t + "[2]";
    fy += " f_piston" + t + "[3]";
  }
  // The wall's forces on the grains, summed; the grains' on the piston are their opposite.
  out += "compute piston_wall grains reduce sum" + fx + fy + "\n";
  std::string wall_x, wall_y;
  for (size_t a = 0; a < sizes.size(); ++a) {
    wall_x += "-c_piston_wall[" + std::to_string(a + 1) + "]";
    wall_y += "-c_piston_wall[" + std::to_string(sizes.size() + a + 1) + "]";
  }
  out += "variable piston_drive equal 0.1*${A}*sin(${omega}*time)\n";
  out += "variable piston_fx equal ${shear}*(v_piston_drive" + wall_x + ")\n";
  out += "variable piston_fy equal -${p}+(1-${shear})*v_piston_drive" + wall_y + "\n";
  out += "fix load piston addforce v_piston_fx v_piston_fy 0\nfix move piston nve\nfix plane all enforce2d\n";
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
  // The box of the header, and the point particle (diameter 0) that
  // gr-export's input adds as the piston: by ID, mass, x, y.
  double box_lo[2] = {0, 0}, box_hi[2] = {0, 0};
  int box_axes = 0;
  long piston_id = -1;
  std::vector<double> piston;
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
      if (w.size() == 2 && w[1] == "atoms") {
        const double count = to_number(w[0], source, k + 1);
        if (!(count >= 1 && count <= static_cast<double>(max_grains)) || count != std::floor(count))
          throw data_error(source, "line " + std::to_string(k + 1) + ": '" + w[0] + " atoms': the count must be a whole "
                                       "number from 1 to " + std::to_string(max_grains));
        atoms = static_cast<long>(count);
      }
      for (int a = 0; a < 2; ++a)
        if (w.size() == 4 && w[2] == std::string(1, "xy"[a]) + "lo" && w[3] == std::string(1, "xy"[a]) + "hi") {
          box_lo[a] = to_number(w[0], source, k + 1);
          box_hi[a] = to_number(w[1], source, k + 1);
          box_axes |= 1 << a;
        }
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
    if (atoms_line && v[2] == 0) {  // a point, not a grain: the piston (its "density" is its mass)
      if (piston_id >= 0)
        throw data_error(source, "line " + std::to_string(k + 1) + ": a second point particle (diameter 0): gr-pack "
                                     "takes one, as the piston");
      piston_id = id;
      piston = {v[3], v[4], v[5]};
      continue;
    }
    auto& into = atoms_line ? atom : velocity;
    if (into.count(id)) throw data_error(source, "line " + std::to_string(k + 1) + ": atom " + w[0] + " is given twice");
    into[id] = atoms_line ? std::vector<double>{v[2], v[4], v[5]} : std::vector<double>{v[1], v[2], v[6]};
  }
  if (atoms < 0) throw data_error(source, "no 'N atoms' line in the header");
  if (static_cast<long>(atom.size()) + (piston_id >= 0 ? 1 : 0) != atoms)
    throw data_error(source, "the header says " + std::to_string(atoms) + " atoms, the Atoms section holds " +
                                 std::to_string(atom.size() + (piston_id >= 0 ? 1 : 0)));
  // Without a title line of gr-export's (LAMMPS writes its own), the walls
  // are the box, and the piston its point particle, or else the top.
  if (!box.given && box_axes == 3) {
    box.given = true;
    box.left = box_lo[0];
    box.right = box_hi[0];
    box.bottom = box_lo[1];
    box.top = piston_id >= 0 ? piston[2] : box_hi[1];
  }
  if (piston_id >= 0) {
    box.piston_mass = piston[0];
    box.piston_x = piston[1] - piston_origin(box.left, box.right);
    const auto v = velocity.find(piston_id);
    if (v != velocity.end()) {
      box.piston_vx = v->second[0];
      box.piston_vy = v->second[1];
      velocity.erase(v);
    }
  }
  Table t(Columns{{"x", "a0", ""}, {"y", "a0", ""}, {"diameter", "a0", ""}, {"vx", "a0/t0", ""}, {"vy", "a0/t0", ""},
                  {"spin", "rad/t0", ""}});
  if (velocity.size() > atom.size() || std::any_of(velocity.begin(), velocity.end(), [&](const auto& e) { return !atom.count(e.first); }))
    throw data_error(source, "the Velocities section names an atom the Atoms section does not");
  // As LAMMPS reads it: a Velocities section gives every atom's velocity;
  // without one, every atom is at rest.
  for (const auto& [id, a] : atom) {
    const auto v = velocity.find(id);
    if (v == velocity.end() && !velocity.empty())
      throw data_error(source, "the Velocities section lacks atom " + std::to_string(id) + " (it holds " +
                                   std::to_string(velocity.size()) + " of " + std::to_string(atom.size()) +
                                   "): a Velocities section gives every atom's velocity");
    const std::vector<double> u = v == velocity.end() ? std::vector<double>{0, 0, 0} : v->second;
    t.add({{"x", a[1]}, {"y", a[2]}, {"diameter", a[0]}, {"vx", u[0]}, {"vy", u[1]}, {"spin", u[2]}});
  }
  return t;
}

Table read_import(const std::string& path, const std::string& tool, ImportBox& box) {
  const std::string source = path == "-" ? "standard input" : path, text = read_all(path, text_check(source));
  return is_lammps_data(text) ? parse_lammps_data(text, source, box) : table_of_text(text, source, tool);
}

}  // namespace gr
