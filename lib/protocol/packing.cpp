#include "protocol/packing.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "base/error.hpp"
#include "engine/instability.hpp"
#include "engine/integrator.hpp"
#include "engine/step_size.hpp"
#include "model/state_check.hpp"

namespace gr {

namespace {

// Random close packing of 50:50 bidisperse 1:1.4 disks (O'Hern et al., PRE 68,
// 011306, 2003): used only to size the box before pouring.
constexpr double expected_area_fraction = 0.84;

using Rng = std::unique_ptr<gsl_rng, void (*)(gsl_rng*)>;

// Runs damped dynamics for a duration, with progress and a stability check.
void settle(State& s, const ForceConfig& config, double duration, Progress& progress, double from, double to,
            const std::string& stage) {
  Integrator run(s, config, PistonLoad{}, PistonFreedom{});
  const long steps = static_cast<long>(std::ceil(duration / s.dt));
  for (long k = 0; k < steps; ++k) {
    run.step();
    if (k % 1000 == 999) {
      check_bounded(s, config.left_wall);
      progress.update(from + (to - from) * static_cast<double>(k) / static_cast<double>(steps), stage);
    }
  }
  check_bounded(s, config.left_wall);
}

void relax_or_fail(State& s, const ForceConfig& config, const RelaxSettings& settings, const std::string& stage) {
  RelaxResult r = relax(s, config, 0.0, false, settings);
  if (!r.converged)
    throw simulation_error(stage + ": the packing " + r.not_at_rest(settings, 0.0));
}

}  // namespace

double layer_mass(const State& s) {
  const double n = static_cast<double>(s.size());
  const double mean_d = std::accumulate(s.diameter.begin(), s.diameter.end(), 0.0) / n;
  const double mean_m = std::accumulate(s.mass.begin(), s.mass.end(), 0.0) / n;
  return (s.walls.right - s.walls.left) / mean_d * mean_m;
}

State pour(const PackSettings& ps, Progress& progress) {
  Rng rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), ps.seed);

  const long n = ps.n;
  const long n_large = std::lround(ps.large_fraction * static_cast<double>(n));
  const double d_large = ps.size_ratio;
  std::vector<double> diameters(static_cast<size_t>(n), 1.0);
  std::fill(diameters.begin(), diameters.begin() + n_large, d_large);
  gsl_ran_shuffle(rng.get(), diameters.data(), diameters.size(), sizeof(double));
  double area = 0;
  for (double d : diameters) area += 0.25 * M_PI * d * d;

  State s;
  s.model = ps.model;
  s.model.gravity_x = ps.gravity;
  s.model.gravity_y = 0.0;
  const double packed_area = area / expected_area_fraction;
  const double height = std::sqrt(packed_area * ps.aspect);
  const double d_max = std::max(1.0, d_large);
  // The box, from the grains' sizes and ASPECT, in the range every state
  // must keep (model/state_check.hpp). N is bounded, so too much area comes
  // of RATIO, and a side too long for its area of ASPECT.
  const double reach = max_extent_in_diameters * std::min(1.0, d_large), width = packed_area / height;
  if (!(height <= reach && width <= reach))
    throw usage_error(packed_area <= reach * reach ? "--aspect" : "--ratio",
                      "grains of diameters 1 and " + message_number(d_large) + " need a box of area " +
                          message_number(packed_area) +
                          (std::isfinite(packed_area) ? ", " + message_number(width) + " wide and " + message_number(height) + " high" : std::string()) +
                          ": more than " + message_number(max_extent_in_diameters) +
                          " times the smallest diameter, where double precision cannot resolve their overlaps");
  // Grains pour against the right wall at x = 0; the left side stays open.
  s.walls = {-1e300, 0.0, 0.0};
  s.piston.y = height;
  const double spacing = 1.2 * d_max;
  const long rows = static_cast<long>(height / spacing);
  if (rows < 1) throw usage_error("--aspect", "the box is lower than one grain");
  const double row_pitch = height / static_cast<double>(rows);
  for (long k = 0; k < n; ++k) {
    const double d = diameters[static_cast<size_t>(k)];
    const long col = k / rows, row = k % rows;
    const double jx = (gsl_rng_uniform(rng.get()) - 0.5) * 0.9 * (spacing - d);
    const double jy = (gsl_rng_uniform(rng.get()) - 0.5) * 0.9 * (row_pitch - d);
    s.add_grain(-(static_cast<double>(col) + 0.5) * spacing + jx, (static_cast<double>(row) + 0.5) * row_pitch + jy, d);
    const double angle = 2 * M_PI * gsl_rng_uniform(rng.get());
    s.vx.back() = ps.gas_speed * std::cos(angle);
    s.vy.back() = ps.gas_speed * std::sin(angle);
  }
  const double gas_width = std::ceil(static_cast<double>(n) / static_cast<double>(rows)) * spacing;

  // The step resolves a head-on impact of two small grains at twice the
  // terminal speed: the law's impact depth (doc/design.md 5).
  const double v = 2 * std::max(pour_terminal_speed, ps.gas_speed);
  const double impact = std::visit([&](const auto& law) { return law.impact_depth(0.5, v); }, s.model.law);
  s.dt = stable_dt(s, impact);

  const double drag = ps.gravity / pour_terminal_speed;
  ForceConfig pour_config = ForceConfig::of(s);
  pour_config.left_wall = false;
  pour_config.drag = drag;
  const double fall = std::max(0.0, gas_width - packed_area / height);
  settle(s, pour_config, fall / pour_terminal_speed + 5.0 / drag, progress, 0.0, 0.6, "pouring (gravity +x)");
  progress.update(0.6, "coming to rest (gravity +x)");
  relax_or_fail(s, pour_config, ps.relax, "pouring");

  // Close the left wall at the packing's edge, and put it at x = 0.
  double left = s.x[0] - 0.5 * s.diameter[0];
  for (size_t i = 0; i < s.size(); ++i) left = std::min(left, s.x[i] - 0.5 * s.diameter[i]);
  for (double& x : s.x) x -= left;
  s.walls = {0.0, -left, 0.0};

  s.model.gravity_x = 0.0;
  s.model.gravity_y = -ps.gravity;
  ForceConfig down = ForceConfig::of(s);
  down.drag = drag;
  settle(s, down, 5.0 / drag, progress, 0.7, 0.9, "settling (gravity -y)");
  progress.update(0.9, "coming to rest (gravity -y)");
  relax_or_fail(s, down, ps.relax, "settling");

  s.piston.mass = ps.piston_mass > 0 ? ps.piston_mass : layer_mass(s);
  s.piston.static_load = 0.0;
  s.dt = stable_dt(s, 0.0);
  progress.finish();
  return s;
}

namespace {

// The columns an import reads. Any other is refused, not dropped: a column
// named vz or mass would otherwise be read as nothing.
const char* const import_columns[] = {"x", "y", "diameter", "vx", "vy", "spin", "angle"};

void check_import_columns(const Table& grains, const std::string& source) {
  for (const auto& name : grains.columns)
    if (std::find(std::begin(import_columns), std::end(import_columns), name) == std::end(import_columns))
      throw data_error(source, "column '" + name + "' is not read (an import reads x, y, diameter, and optionally vx "
                                               "with vy, spin and angle): remove it, or name it as one of those");
  if (grains.has_column("vx") != grains.has_column("vy"))
    throw data_error(source, std::string("column ") + (grains.has_column("vx") ? "vx without vy" : "vy without vx") +
                                 ": give both components of the velocity, or neither");
}

}  // namespace

State import_packing(const Table& grains, const std::string& source, const ImportBox& box, const Model& model,
                     double piston_mass) {
  check_import_columns(grains, source);
  const size_t cx = grains.column("x", source), cy = grains.column("y", source),
               cd = grains.column("diameter", source);
  if (grains.rows.empty()) throw data_error(source, "no grains in the table");
  State s;
  s.model = model;
  for (const auto& row : grains.rows) {
    s.add_grain(row[cx], row[cy], row[cd]);
    if (grains.has_column("vx")) {
      s.vx.back() = row[grains.column("vx", source)];
      s.vy.back() = row[grains.column("vy", source)];
    }
    if (grains.has_column("spin")) s.spin.back() = row[grains.column("spin", source)];
    if (grains.has_column("angle")) s.angle.back() = row[grains.column("angle", source)];
  }
  // Before the box and the piston's mass are made from them.
  check_grains(s, source);
  if (box.given) {
    s.walls = {box.left, box.right, box.bottom};
    s.piston.y = box.top;
  } else {
    s.walls = {s.x[0], s.x[0], s.y[0]};
    s.piston.y = s.y[0];
    for (size_t i = 0; i < s.size(); ++i) {
      const double r = 0.5 * s.diameter[i];
      s.walls.left = std::min(s.walls.left, s.x[i] - r);
      s.walls.right = std::max(s.walls.right, s.x[i] + r);
      s.walls.bottom = std::min(s.walls.bottom, s.y[i] - r);
      s.piston.y = std::max(s.piston.y, s.y[i] + r);
    }
  }
  for (size_t i = 0; i < s.size(); ++i)
    if (s.x[i] <= s.walls.left || s.x[i] >= s.walls.right || s.y[i] <= s.walls.bottom || s.y[i] >= s.piston.y)
      throw data_error(source, "grain " + std::to_string(i) + " has its centre outside the box");
  s.piston.mass = piston_mass > 0 ? piston_mass : box.piston_mass > 0 ? box.piston_mass : layer_mass(s);
  s.piston.x = box.piston_x;
  s.piston.vx = box.piston_vx;
  s.piston.vy = box.piston_vy;
  check_state(s, source);
  s.dt = stable_dt(s, 0.0);
  return s;
}

}  // namespace gr
