#include "drive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "error.hpp"
#include "integrator.hpp"

namespace gr {

namespace {

struct Span {
  double from, to;  // of the whole run, for progress
};

FrequencyRecord measure(State& s, double omega, const DriveSettings& ds, Progress& progress, Span span) {
  const double period = 2 * M_PI / omega;
  // From the stiffest contact of the state as it is now: a sweep that goes on
  // from frequency to frequency may have stiffened.
  const double dt_max = ds.dt > 0 ? ds.dt : drive_dt(s);
  // A whole number of steps per sample and of samples per cycle, so that the
  // measured window holds whole cycles exactly.
  const long sps = ds.steps_per_sample > 0
                       ? ds.steps_per_sample
                       : std::max(1L, static_cast<long>(std::ceil(period / (ds.samples * dt_max) - 1e-9)));
  s.dt = period / static_cast<double>(ds.samples * sps);

  PistonLoad load;
  load.p = s.piston.static_load;
  load.amplitude = drive_force_per_amplitude * ds.amplitude;
  load.omega = omega;
  load.t0 = s.time;
  load.shear = ds.shear;
  PistonFreedom freedom;
  freedom.y = true;
  freedom.x = ds.shear;
  Integrator run(s, ForceConfig::of(s), load, freedom);

  const size_t n = s.size();
  const long total_cycles = ds.transient + ds.cycles;
  char label[64];
  std::snprintf(label, sizeof label, "omega %.5g", omega);
  auto report = [&](long cycle) {
    progress.update(span.from + (span.to - span.from) * static_cast<double>(cycle) / static_cast<double>(total_cycles),
                    label);
  };
  for (long c = 0; c < ds.transient; ++c) {
    run.run(ds.samples * sps);
    check_bounded(s, true);
    report(c + 1);
  }

  FrequencyRecord f;
  f.omega = omega;
  f.dt = s.dt;
  f.steps_per_sample = sps;
  f.start_time = s.time;
  const size_t ns = static_cast<size_t>(ds.cycles * ds.samples);
  for (auto* v : {&f.time, &f.top_x, &f.top_y, &f.bottom_x, &f.bottom_y, &f.piston_x, &f.piston_y, &f.contacts})
    v->resize(ns);
  // Positions as offsets from the start of the measurement, in single
  // precision: the offsets are small, and this is the bulk of the memory.
  const std::vector<double> x0 = s.x, y0 = s.y;
  std::vector<float> dx(ns * n), dy(ns * n);
  const double inv = 1.0 / static_cast<double>(sps);
  for (size_t j = 0; j < ns; ++j) {
    double tx = 0, ty = 0, bx = 0, by = 0, z = 0;
    for (long k = 0; k < sps; ++k) {
      run.step();
      const Forces& fr = run.forces();
      tx += fr.on_top.x;
      ty += fr.on_top.y;
      bx += fr.on_bottom.x;
      by += fr.on_bottom.y;
      z += 2.0 * static_cast<double>(fr.contacts);
    }
    f.time[j] = f.start_time + (static_cast<double>(j) + 0.5) * period / static_cast<double>(ds.samples);
    f.top_x[j] = tx * inv;
    f.top_y[j] = ty * inv;
    f.bottom_x[j] = bx * inv;
    f.bottom_y[j] = by * inv;
    f.contacts[j] = z * inv / static_cast<double>(n);
    f.piston_x[j] = s.piston.x;
    f.piston_y[j] = s.piston.y;
    for (size_t i = 0; i < n; ++i) {
      dx[j * n + i] = static_cast<float>(s.x[i] - x0[i]);
      dy[j * n + i] = static_cast<float>(s.y[i] - y0[i]);
    }
    if ((j + 1) % static_cast<size_t>(ds.samples) == 0) {
      check_bounded(s, true);
      report(ds.transient + static_cast<long>((j + 1) / static_cast<size_t>(ds.samples)));
    }
  }

  // delta r_i = max_t |r_i(t) - r_i(0)|, r_i(0) the mean position (DESIGN.md 2.6).
  f.mean_x.assign(n, 0.0);
  f.mean_y.assign(n, 0.0);
  f.max_displacement.assign(n, 0.0);
  std::vector<double> mx(n, 0.0), my(n, 0.0);
  for (size_t j = 0; j < ns; ++j)
    for (size_t i = 0; i < n; ++i) {
      mx[i] += dx[j * n + i];
      my[i] += dy[j * n + i];
    }
  for (size_t i = 0; i < n; ++i) {
    mx[i] /= static_cast<double>(ns);
    my[i] /= static_cast<double>(ns);
    f.mean_x[i] = x0[i] + mx[i];
    f.mean_y[i] = y0[i] + my[i];
  }
  for (size_t j = 0; j < ns; ++j)
    for (size_t i = 0; i < n; ++i) {
      const double ex = dx[j * n + i] - mx[i], ey = dy[j * n + i] - my[i];
      f.max_displacement[i] = std::max(f.max_displacement[i], std::sqrt(ex * ex + ey * ey));
    }
  return f;
}

}  // namespace

DriveRecord sweep(const State& loaded, const DriveSettings& ds, Progress& progress, const SweepCallback& after_each) {
  DriveRecord rec;
  rec.mode = ds.shear ? "shear" : "compress";
  rec.amplitude = ds.amplitude;
  rec.drive_force = drive_force_per_amplitude * ds.amplitude;
  rec.transient = ds.transient;
  rec.cycles = ds.cycles;
  rec.samples_per_cycle = ds.samples;
  rec.independent = ds.independent;
  rec.state = loaded;
  rec.history = loaded.history;
  State current = loaded;
  const double count = static_cast<double>(ds.omegas.size());
  for (size_t k = 0; k < ds.omegas.size(); ++k) {
    State s = ds.independent ? loaded : current;
    const double omega = ds.omegas[k];
    try {
      rec.sweep.push_back(measure(s, omega, ds, progress, {static_cast<double>(k) / count, (k + 1.0) / count}));
    } catch (const Error& e) {
      char where[64];
      std::snprintf(where, sizeof where, "at omega = %.6g: ", omega);
      throw Error(e.code(), e.subject(), where + std::string(e.what()));
    }
    if (!ds.independent) {
      current = s;
      rec.state = s;
    }
    if (after_each) after_each(rec);
  }
  rec.complete = true;
  progress.finish();
  return rec;
}

std::string sweep_summary(const DriveRecord& r, double seconds) {
  double steps = 0, lo = 0, hi = 0;
  for (const auto& f : r.sweep) {
    steps += static_cast<double>((r.transient + r.cycles) * r.samples_per_cycle * f.steps_per_sample);
    lo = lo == 0 ? f.omega : std::min(lo, f.omega);
    hi = std::max(hi, f.omega);
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%zu frequencies, omega %.5g to %.5g, %s, A = %.4g; %ld + %ld cycles each, %.4g steps in %.1f s",
                r.sweep.size(), lo, hi, r.mode.c_str(), r.amplitude, r.transient, r.cycles, steps, seconds);
  return buf;
}

std::vector<double> parse_frequencies(const std::string& text) {
  auto number = [&](const std::string& w) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(w, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (w.empty() || used != w.size() || !std::isfinite(v)) throw std::invalid_argument("'" + w + "' is not a number");
    if (!(v > 0)) throw std::invalid_argument("frequencies must be positive, got " + w);
    return v;
  };
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    for (size_t a = 0, b; a <= text.size(); a = b + 1) {
      b = text.find(':', a);
      if (b == std::string::npos) b = text.size();
      parts.push_back(text.substr(a, b - a));
    }
    if (parts.size() < 3 || parts.size() > 4 || (parts.size() == 4 && parts[3] != "log" && parts[3] != "lin"))
      throw std::invalid_argument("expected start:stop:count or start:stop:count:log, got '" + text + "'");
    const double a = number(parts[0]), b = number(parts[1]);
    size_t used = 0;
    long count = 0;
    try {
      count = std::stol(parts[2], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != parts[2].size() || count < 1) throw std::invalid_argument("count must be a positive integer, got '" + parts[2] + "'");
    const bool log = parts.size() == 4 && parts[3] == "log";
    for (long k = 0; k < count; ++k) {
      const double u = count == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(count - 1);
      out.push_back(log ? a * std::pow(b / a, u) : a + (b - a) * u);
    }
  } else {
    for (size_t a = 0, b; a <= text.size(); a = b + 1) {
      b = text.find(',', a);
      if (b == std::string::npos) b = text.size();
      out.push_back(number(text.substr(a, b - a)));
    }
  }
  if (out.empty()) throw std::invalid_argument("no frequencies");
  return out;
}

}  // namespace gr
