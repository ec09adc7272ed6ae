#include "engine/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/forces.hpp"
#include "engine/neighbours.hpp"

namespace gr {

namespace {

// Area fraction by rasterising the disks on a fine grid over the window,
// one grid row at a time: the covered nodes of a row are the union of the
// runs of nodes inside each disk that crosses it, so that memory grows with
// the grains, not with the window (a box of 10^5 x 10^5 is 1.6e13 nodes).
double window_area_fraction(const State& s, double x0, double x1, double y0, double y1) {
  const double h = 0.025;
  if (x1 - x0 < 4 * h || y1 - y0 < 4 * h) return std::nan("");
  const double cols = std::floor((x1 - x0) / h), rows = std::floor((y1 - y0) / h);
  // A grid index as a long, clamped to 0 .. count - 1 before the cast.
  auto index = [](double v, double count) { return static_cast<long>(std::min(std::max(v, 0.0), count - 1)); };
  struct Span {
    size_t grain;
    long ia, ib, ja, jb;  // the nodes of its bounding box
  };
  std::vector<Span> spans;
  for (size_t i = 0; i < s.size(); ++i) {
    const double r = 0.5 * s.diameter[i];
    if (s.x[i] + r < x0 || s.x[i] - r > x1 || s.y[i] + r < y0 || s.y[i] - r > y1) continue;
    spans.push_back({i, index(std::floor((s.x[i] - r - x0) / h), cols), index(std::floor((s.x[i] + r - x0) / h) + 1, cols),
                     index(std::floor((s.y[i] - r - y0) / h), rows), index(std::floor((s.y[i] + r - y0) / h) + 1, rows)});
  }
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.ja < b.ja; });
  std::vector<const Span*> active;
  std::vector<std::pair<long, long>> runs;
  double count = 0;
  size_t next = 0;
  for (long j = spans.empty() ? 0 : spans.front().ja; next < spans.size() || !active.empty(); ++j) {
    if (active.empty() && spans[next].ja > j) j = spans[next].ja;
    while (next < spans.size() && spans[next].ja == j) active.push_back(&spans[next++]);
    runs.clear();
    for (const Span* g : active) {
      const size_t i = g->grain;
      const double r = 0.5 * s.diameter[i];
      long start = -1;
      for (long k = g->ia; k <= g->ib + 1; ++k) {
        bool inside = false;
        if (k <= g->ib) {
          const double px = x0 + (static_cast<double>(k) + 0.5) * h - s.x[i],
                       py = y0 + (static_cast<double>(j) + 0.5) * h - s.y[i];
          inside = px * px + py * py < r * r;
        }
        if (inside && start < 0) start = k;
        if (!inside && start >= 0) runs.push_back({start, k - 1}), start = -1;
      }
    }
    std::sort(runs.begin(), runs.end());
    for (size_t a = 0; a < runs.size();) {
      long to = runs[a].second;
      size_t b = a + 1;
      for (; b < runs.size() && runs[b].first <= to + 1; ++b) to = std::max(to, runs[b].second);
      count += static_cast<double>(to - runs[a].first + 1);
      a = b;
    }
    active.erase(std::remove_if(active.begin(), active.end(), [j](const Span* g) { return g->jb <= j; }), active.end());
  }
  return count / (cols * rows);
}

}  // namespace

ContactCounts count_contacts(const State& s) {
  const size_t n = s.size();
  Neighbours nl(0.0);
  nl.build(s, true);
  ContactCounts c;
  c.grains.assign(n, 0);
  c.walls.assign(n, 0);
  for (size_t k = 0; k < nl.pair_i.size(); ++k) {
    const int i = nl.pair_i[k], j = nl.pair_j[k];
    const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j], reach = 0.5 * (s.diameter[i] + s.diameter[j]);
    if (dx * dx + dy * dy < reach * reach) {
      ++c.grains[i];
      ++c.grains[j];
    }
  }
  for (int i : nl.near_left) c.walls[i] += s.x[i] - s.walls.left < 0.5 * s.diameter[i];
  for (int i : nl.near_right) c.walls[i] += s.walls.right - s.x[i] < 0.5 * s.diameter[i];
  for (int i : nl.near_bottom) c.walls[i] += s.y[i] - s.walls.bottom < 0.5 * s.diameter[i];
  for (int i : nl.near_top) {
    const bool touching = s.piston.y - s.y[i] < 0.5 * s.diameter[i];
    c.walls[i] += touching;
    c.top += touching;
  }
  return c;
}

PackingSummary summarise(const State& s) {
  PackingSummary m;
  const size_t n = s.size();
  Neighbours nl(0.0);
  nl.build(s, true);
  Forces f;
  ForceField(s, ForceConfig::of(s).conservative()).compute(s, nl, f);

  const ContactCounts cc = count_contacts(s);
  m.top_grains = static_cast<double>(cc.top);

  double area = 0, dmax = 0, zsum = 0, zback = 0, mass = 0, residual2 = 0, ke = 0;
  for (size_t i = 0; i < n; ++i) {
    area += M_PI * 0.25 * s.diameter[i] * s.diameter[i];
    dmax = std::max(dmax, s.diameter[i]);
    mass += s.mass[i];
    zsum += cc.grains[i];
    if (cc.rattler(i)) m.rattlers += 1;
    else zback += cc.grains[i];
    residual2 = std::max(residual2, f.fx[i] * f.fx[i] + f.fy[i] * f.fy[i]);
    ke += 0.5 * (s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]) + s.inertia[i] * s.spin[i] * s.spin[i]);
  }
  m.n = static_cast<double>(n);
  m.width = s.walls.right - s.walls.left;
  m.height = s.piston.y - s.walls.bottom;
  m.area_fraction = area / (m.width * m.height);
  const double inset = 2 * dmax;
  m.bulk_area_fraction = window_area_fraction(s, s.walls.left + inset, s.walls.right - inset,
                                              s.walls.bottom + inset, s.piston.y - inset);
  m.max_overlap = f.max_overlap();
  m.mean_contact_force = f.mean_contact_force();
  m.max_residual = std::sqrt(residual2);
  m.mean_z = zsum / m.n;
  m.mean_z_backbone = m.n > m.rattlers ? zback / (m.n - m.rattlers) : 0.0;
  m.piston_force = f.on_top.y;
  m.bottom_force = -f.on_bottom.y;
  m.left_force = -f.on_left.x;
  m.right_force = f.on_right.x;
  m.weight = 0.0 - mass * s.model.gravity_y;  // 0, not -0, without gravity
  m.static_load = s.piston.static_load;
  m.kinetic_energy = ke;
  return m;
}

const Columns& summary_columns() {
  static const Columns c = {
      {"n", "1", "grains"},
      {"width", "a0", "of the box, wall to wall"},
      {"height", "a0", "of the box, bottom to piston"},
      {"area_fraction", "1", "grain area over box area"},
      {"bulk_area_fraction", "1",
       "the same inside the box inset by two large diameters from every wall, measured on a grid of spacing 0.025"},
      {"max_overlap", "a0",
       "largest overlap of a contact; for a wall the overlap of the grain-image pair, twice the penetration"},
      {"mean_contact_force", "f0", "mean g delta^1.5 over grain-grain contacts"},
      {"max_residual", "f0", "largest net conservative force on a grain"},
      {"mean_z", "1", "grain-grain contacts per grain, rattlers included"},
      {"rattlers", "1", "grains with fewer than 2 contacts, walls counted"},
      {"mean_z_backbone", "1", "mean grain-grain contacts of the other grains"},
      {"top_grains", "1", "grains touching the piston"},
      {"piston_force", "f0", "force of the grains on the piston, +y"},
      {"bottom_force", "f0", "force of the grains on the bottom wall, -y"},
      {"left_force", "f0", "force of the grains on the left wall, outward"},
      {"right_force", "f0", "force of the grains on the right wall, outward"},
      {"weight", "f0", "of all grains, -y"},
      {"static_load", "f0", "p, the static load on the piston"},
      {"kinetic_energy", "f0.a0", "of the grains, translation and rotation"},
  };
  return c;
}

Table summary_table(const PackingSummary& m) {
  Table t(summary_columns());
  t.add({{"n", m.n}, {"width", m.width}, {"height", m.height}, {"area_fraction", m.area_fraction},
         {"bulk_area_fraction", m.bulk_area_fraction}, {"max_overlap", m.max_overlap},
         {"mean_contact_force", m.mean_contact_force}, {"max_residual", m.max_residual}, {"mean_z", m.mean_z},
         {"rattlers", m.rattlers}, {"mean_z_backbone", m.mean_z_backbone}, {"top_grains", m.top_grains},
         {"piston_force", m.piston_force}, {"bottom_force", m.bottom_force}, {"left_force", m.left_force},
         {"right_force", m.right_force}, {"weight", m.weight}, {"static_load", m.static_load},
         {"kinetic_energy", m.kinetic_energy}});
  return t;
}

std::string summary_line(const PackingSummary& m) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%.0f grains in %.2f x %.2f, area fraction %.4f (bulk %.4f), <Z> %.3f (%.0f rattlers, "
                "backbone %.3f), %.0f on the piston; p %.4g, piston force %.6g, bottom %.6g, weight %.4g; "
                "max overlap %.3g, max residual %.2g of mean contact force %.3g",
                m.n, m.width, m.height, m.area_fraction, m.bulk_area_fraction, m.mean_z, m.rattlers,
                m.mean_z_backbone, m.top_grains, m.static_load, m.piston_force, m.bottom_force, m.weight,
                m.max_overlap, m.mean_contact_force > 0 ? m.max_residual / m.mean_contact_force : 0.0,
                m.mean_contact_force);
  return buf;
}

}  // namespace gr
