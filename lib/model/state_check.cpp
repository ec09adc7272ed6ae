#include "model/state_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numeric>

#include "base/digest.hpp"
#include "base/error.hpp"

namespace gr {

namespace {

void finite_values(const std::vector<double>& v, const std::string& name, const std::string& source) {
  for (size_t i = 0; i < v.size(); ++i)
    require(std::isfinite(v[i]), source, name + " of grain " + std::to_string(i) + " is not finite");
}

void positive_values(const std::vector<double>& v, const std::string& name, const std::string& source) {
  for (size_t i = 0; i < v.size(); ++i)
    require(std::isfinite(v[i]) && v[i] > 0, source,
         name + " of grain " + std::to_string(i) + " is " + message_number(v[i]) + ": it must be positive and finite");
}

// Centres closer than half their contact distance: no packing the tools
// make comes near (loaded overlaps are a few per cent of a diameter), and
// the contact law has no meaning there.
void no_coincident_grains(const State& s, const std::string& source) {
  const size_t n = s.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return s.x[a] < s.x[b]; });
  const double dmax = *std::max_element(s.diameter.begin(), s.diameter.end());
  for (size_t a = 0; a < n; ++a) {
    const size_t i = order[a];
    for (size_t b = a + 1; b < n && s.x[order[b]] - s.x[i] < 0.5 * dmax; ++b) {
      const size_t j = order[b];
      const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
      const double half_reach = 0.25 * (s.diameter[i] + s.diameter[j]);
      if (dx * dx + dy * dy < half_reach * half_reach)
        throw data_error(source, "grains " + std::to_string(std::min(i, j)) + " and " + std::to_string(std::max(i, j)) +
                                     " lie on top of each other (centres " + message_number(std::sqrt(dx * dx + dy * dy)) +
                                     " apart, less than half their contact distance)");
    }
  }
}

// The walls within max_extent_in_diameters of the smallest grain from the origin.
void within_reach(const State& s, const std::string& source) {
  const double dmin = *std::min_element(s.diameter.begin(), s.diameter.end());
  const double reach = max_extent_in_diameters * dmin;
  double far = 0;
  for (double v : {s.walls.left, s.walls.right, s.walls.bottom, s.piston.y}) far = std::max(far, std::fabs(v));
  require(far <= reach, source,
          "a wall lies at " + message_number(far) + ", more than " + message_number(max_extent_in_diameters) +
              " times the smallest diameter (" + message_number(dmin) +
              ") from the origin: double precision cannot resolve the grains' overlaps there");
}

// The contact history: the law's width, every key a grain of the state
// (pairs i < j), none twice, every number finite.
void check_contacts(const State& s, const std::string& source) {
  const ContactHistory& h = s.contacts;
  const size_t n = s.size();
  const int width = history_width(s.model.law);
  if (h.empty() && h.pair.empty()) return;
  require(h.width == width, source, "the contact history holds " + std::to_string(h.width) +
                                        " numbers a contact, the law " + std::to_string(width));
  const size_t w = static_cast<size_t>(width);
  require(h.pair_j.size() == h.pair_i.size() && h.pair.size() == w * h.pair_i.size(), source,
          "the contact history's pairs and their numbers differ in length");
  std::vector<std::pair<int, int>> keys;
  for (size_t e = 0; e < h.pair_i.size(); ++e) {
    const int i = h.pair_i[e], j = h.pair_j[e];
    require(i >= 0 && i < j && static_cast<size_t>(j) < n, source,
            "/contacts/pairs holds (" + std::to_string(i) + ", " + std::to_string(j) + "): not two grains i < j of " +
                std::to_string(n));
    keys.emplace_back(i, j);
  }
  std::sort(keys.begin(), keys.end());
  require(std::adjacent_find(keys.begin(), keys.end()) == keys.end(), source, "/contacts/pairs holds a pair twice");
  for (int wall = 0; wall < 4; ++wall) {
    std::vector<int> grains = h.wall_grain[wall];
    require(h.wall[wall].size() == w * grains.size(), source,
            "the contact history's wall grains and their numbers differ in length");
    for (int g : grains)
      require(g >= 0 && static_cast<size_t>(g) < n, source,
              "/contacts/walls names grain " + std::to_string(g) + " of " + std::to_string(n));
    std::sort(grains.begin(), grains.end());
    require(std::adjacent_find(grains.begin(), grains.end()) == grains.end(), source,
            "/contacts/walls holds a grain twice at one wall");
    for (double v : h.wall[wall]) require(std::isfinite(v), source, "/contacts/wall_history holds a number not finite");
  }
  for (double v : h.pair) require(std::isfinite(v), source, "/contacts/pair_history holds a number not finite");
}

}  // namespace

void check_grains(const State& s, const std::string& source) {
  require(s.size() > 0, source, "the state holds no grains");
  for (const auto& [v, name] : {std::pair{&s.x, "x"}, {&s.y, "y"}, {&s.vx, "vx"}, {&s.vy, "vy"}, {&s.angle, "angle"},
                                {&s.spin, "spin"}})
    finite_values(*v, name, source);
  positive_values(s.diameter, "the diameter", source);
  positive_values(s.mass, "the mass", source);
  positive_values(s.inertia, "the moment of inertia", source);
}

void check_state(const State& s, const std::string& source) {
  check_grains(s, source);
  const Model& m = s.model;
  check_law(m.law, source);
  require(std::isfinite(m.gravity_x) && std::isfinite(m.gravity_y), source, "gravity is not finite");
  require(std::isfinite(s.time), source, "time is not finite");
  require(std::isfinite(s.dt) && s.dt >= 0, source, "dt is " + message_number(s.dt) + ": it must be finite, not negative");
  const Walls& w = s.walls;
  const Piston& p = s.piston;
  for (double v : {w.left, w.right, w.bottom, p.y, p.x, p.vy, p.vx})
    require(std::isfinite(v), source, "a wall or piston coordinate or velocity is not finite");
  require(w.right > w.left && p.y > w.bottom, source,
       "the box is empty: walls left < right and bottom < piston_y are required");
  within_reach(s, source);
  require(std::isfinite(p.mass) && p.mass > 0, source, "piston_mass is " + message_number(p.mass) + ": it must be positive");
  require(std::isfinite(p.static_load) && p.static_load >= 0, source,
       "static_load is " + message_number(p.static_load) + ": it must not be negative");
  // Within a diameter of the box, as the engine's own stability check allows.
  for (size_t i = 0; i < s.size(); ++i) {
    const double d = s.diameter[i];
    require(s.x[i] > w.left - d && s.x[i] < w.right + d && s.y[i] > w.bottom - d && s.y[i] < p.y + d, source,
         "grain " + std::to_string(i) + " lies outside the box");
  }
  no_coincident_grains(s, source);
  check_contacts(s, source);
}

std::string state_digest(const State& s) {
  Digest d;
  for (const auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.angle, &s.spin, &s.diameter, &s.mass, &s.inertia}) d.add(*v);
  for (double v : {s.walls.left, s.walls.right, s.walls.bottom, s.piston.y, s.piston.x, s.piston.vy, s.piston.vx,
                   s.piston.mass, s.piston.static_load})
    d.add(v);
  // The law's parameters where the paper's three stood, so that a state of
  // the paper's law keeps the digest it had before laws were named.
  std::visit([&](const auto& law) { law.parameters(law, [&](const char*, const char*, double v) { d.add(v); }); },
             s.model.law);
  for (double v : {s.model.gravity_x, s.model.gravity_y, s.time, s.dt}) d.add(v);
  const bool spins = std::visit([](const auto& law) { return law.spins(); }, s.model.law);
  d.add(spins ? 0.0 : 1.0);
  if (s.model.law.index() != 0) {
    const std::string name = law_name(s.model.law);
    d.add(name.data(), name.size());
  }
  if (history_width(s.model.law) > 0) {
    ContactHistory h = s.contacts;
    fit_history(h, s.model.law);
    h = h.kept();
    for (size_t e = 0; e < h.pair_i.size(); ++e) {
      d.add(static_cast<double>(h.pair_i[e]));
      d.add(static_cast<double>(h.pair_j[e]));
    }
    d.add(h.pair);
    for (int w = 0; w < 4; ++w) {
      for (int g : h.wall_grain[w]) d.add(static_cast<double>(g));
      d.add(h.wall[w]);
    }
  }
  return d.hex();
}

std::string packing_digest(const State& s) {
  Digest d;
  d.add(s.diameter);
  for (double v : {s.walls.left, s.walls.right, s.walls.bottom}) d.add(v);
  return d.hex();
}

}  // namespace gr
