#include "protocol/drive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "base/error.hpp"
#include "base/unset_array.hpp"
#include "engine/instability.hpp"
#include "engine/integrator.hpp"
#include "engine/step_size.hpp"
#include "base/interrupt.hpp"
#include "model/state_check.hpp"
#include "table/tsv.hpp"

namespace gr {

namespace {

struct Span {
  double from, to;  // of the whole run, for progress
};

// The steps per sample as a real number, before it is known to fit a long.
double steps_needed(double omega, const DriveSettings& ds, double dt_max) {
  if (ds.steps_per_sample > 0) return static_cast<double>(ds.steps_per_sample);
  const double period = 2 * M_PI / omega;
  return std::max(1.0, std::ceil(period / (static_cast<double>(ds.samples) * dt_max) - 1e-9));
}

void check_interrupt(double omega) {
  if (interrupt_signal()) throw interrupted_error("during omega = " + message_number(omega));
}

FrequencyRecord measure(State& s, double omega, int branch, const DriveSettings& ds, Progress& progress, Span span) {
  const double period = 2 * M_PI / omega;
  // From the stiffest contact of the state as it is now: a sweep that goes on
  // from frequency to frequency may have stiffened.
  const double dt_max = ds.dt > 0 ? ds.dt : drive_dt(s);
  // A whole number of steps per sample and of samples per cycle, so that the
  // measured window holds whole cycles exactly.
  const long sps = steps_per_sample(omega, ds, dt_max);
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
    check_interrupt(omega);
    report(c + 1);
  }

  FrequencyRecord f;
  f.omega = omega;
  f.branch = branch;
  f.dt = s.dt;
  f.steps_per_sample = sps;
  f.start_time = s.time;
  const size_t ns = static_cast<size_t>(ds.cycles * ds.samples);
  for (auto* v : {&f.time, &f.top_x, &f.top_y, &f.bottom_x, &f.bottom_y, &f.piston_x, &f.piston_y, &f.contacts})
    v->resize(ns);
  // Positions as offsets from the start of the measurement, in single
  // precision: the offsets are small, and this is the bulk of the memory.
  const std::vector<double> x0 = s.x, y0 = s.y;
  // Left unset: each is written, once a sample, before it is read.
  const UnsetArray<float> dx = unset_array<float>(ns * n), dy = unset_array<float>(ns * n);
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
    if (ds.frame_every > 0 && (j + 1) % static_cast<size_t>(ds.frame_every) == 0)
      ds.on_frame(frame_of(s, run.forces(), run.neighbours(), omega));
    check_interrupt(omega);
    if ((j + 1) % static_cast<size_t>(ds.samples) == 0) {
      check_bounded(s, true);
      report(ds.transient + static_cast<long>((j + 1) / static_cast<size_t>(ds.samples)));
    }
  }
  // With no force on the piston over the whole window the drive reached
  // nothing: the piston left the packing.
  const std::vector<double>& drive_line = ds.shear ? f.top_x : f.top_y;
  if (std::all_of(drive_line.begin(), drive_line.end(), [](double v) { return v == 0.0; }))
    throw simulation_error("the piston lost the packing: no force of the grains on it over the measured cycles");

  // delta r_i = max_t |r_i(t) - r_i(0)|, r_i(0) the mean position (doc/design.md 2.6).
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
  // The largest square, then its root: the root is monotonic (correctly
  // rounded), so the same number, for one root a grain instead of one a sample.
  for (size_t j = 0; j < ns; ++j)
    for (size_t i = 0; i < n; ++i) {
      const double ex = dx[j * n + i] - mx[i], ey = dy[j * n + i] - my[i];
      const double d2 = ex * ex + ey * ey;
      f.max_displacement[i] = d2 > f.max_displacement[i] ? d2 : f.max_displacement[i];
    }
  for (double& d : f.max_displacement) d = std::sqrt(d);
  return f;
}

// The settings as one line of text, every number exact: what a checkpoint
// must share with the run that resumes it.
std::string settings_text(const DriveSettings& ds) {
  std::string s = std::string("mode=") + (ds.shear ? "shear" : "compress");
  char buf[40];
  std::snprintf(buf, sizeof buf, " A=%.17g", ds.amplitude);
  s += buf;
  s += " omega=";
  for (size_t k = 0; k < ds.omegas.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s%.17g", k ? "," : "", ds.omegas[k]);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, " dt=%.17g", ds.dt);
  s += " transient=" + std::to_string(ds.transient) + " cycles=" + std::to_string(ds.cycles) +
       " samples=" + std::to_string(ds.samples) + " independent=" + (ds.independent ? "1" : "0") + buf +
       " steps_per_sample=" + std::to_string(ds.steps_per_sample);
  return s;
}

}  // namespace

Direction parse_direction(const std::string& text) {
  if (text == "up") return Direction::up;
  if (text == "down") return Direction::down;
  if (text == "updown") return Direction::updown;
  throw std::invalid_argument("must be up, down or updown, got '" + text + "'");
}

void plan_sweep(DriveSettings& ds, std::vector<double> w, Direction d) {
  ds.branches.clear();
  if (d == Direction::given) {
    const bool falling = !ds.independent && w.size() >= 2 && w[1] < w[0];
    ds.omegas = w;
    ds.branches.assign(w.size(), falling ? branch_down : branch_up);
    // A rise that turns into a fall: up, then down from the first frequency
    // that does not rise (a top given twice starts the down branch).
    if (!falling && !ds.independent) {
      size_t k = 1;
      while (k < w.size() && w[k] > w[k - 1]) ++k;
      for (size_t j = k; j < w.size(); ++j) ds.branches[j] = branch_down;
    }
    return;
  }
  std::sort(w.begin(), w.end());
  if (d == Direction::down) std::reverse(w.begin(), w.end());
  ds.omegas = w;
  ds.branches.assign(w.size(), d == Direction::down ? branch_down : branch_up);
  if (d == Direction::updown)
    for (auto it = w.rbegin(); it != w.rend(); ++it) {
      ds.omegas.push_back(*it);
      ds.branches.push_back(branch_down);
    }
}

int branch_of(const DriveSettings& ds, size_t k) { return ds.branches.empty() ? branch_up : ds.branches.at(k); }

long steps_per_sample(double omega, const DriveSettings& ds, double dt_max) {
  const double k = steps_needed(omega, ds, dt_max);
  if (!(k <= static_cast<double>(max_steps_per_sample)))
    throw usage_error("--omega", "omega = " + message_number(omega) + " would need " + message_number(k) + " steps per sample");
  return static_cast<long>(k);
}

void check_drivable(const State& loaded, const std::string& source) {
  if (loaded.piston.static_load == 0)
    throw data_error(source, "the piston carries no static load (p = 0), as in the unloaded packing gr-pack "
                             "writes: nothing holds it to the grains, and the drive would push it away from them; "
                             "load the packing first (gr-load -p P, then gr-drive)");
}

void check_settings(const DriveSettings& ds, const State& loaded) {
  const std::vector<double>& w = ds.omegas;
  if (w.size() > static_cast<size_t>(max_frequencies))
    throw usage_error("--omega", std::to_string(w.size()) + " frequencies, more than a record may hold (" +
                                     std::to_string(max_frequencies) + ")");
  if (!ds.branches.empty() && ds.branches.size() != w.size()) throw std::logic_error("one branch per frequency");
  // No frequency twice on one branch (the highest of an updown sweep ends
  // both).
  for (int b : {branch_up, branch_down}) {
    std::vector<double> sorted;
    for (size_t k = 0; k < w.size(); ++k)
      if (branch_of(ds, k) == b) sorted.push_back(w[k]);
    std::sort(sorted.begin(), sorted.end());
    for (size_t k = 1; k < sorted.size(); ++k)
      if (sorted[k] == sorted[k - 1]) throw usage_error("--omega", message_number(sorted[k]) + " is given twice");
  }
  // A sweep goes on from frequency to frequency: upward as the paper does,
  // or downward, but in one direction on each branch.
  if (!ds.independent && w.size() > 2) {
    const bool rising = w[1] > w[0];
    for (size_t k = 2; k < w.size(); ++k) {
      if (branch_of(ds, k) != branch_of(ds, k - 1)) continue;  // the turn of an updown sweep
      if ((w[k] > w[k - 1]) != (ds.branches.empty() ? rising : branch_of(ds, k) == branch_up))
        throw usage_error("--omega", "a sweep must rise or fall throughout, but " + message_number(w[k]) + " follows " +
                                         message_number(w[k - 1]) + " (a rise may turn into a fall once, up and then "
                                         "down; --independent takes frequencies in any order)");
    }
  }
  if (ds.samples < min_samples_per_cycle)
    throw usage_error("--samples", "must be at least " + std::to_string(min_samples_per_cycle) +
                                       ", so that the drive line lies below the Nyquist frequency");
  if (ds.cycles * ds.samples > max_samples)
    throw usage_error("--cycles", "CYCLES x SAMPLES = " + std::to_string(ds.cycles * ds.samples) +
                                      " samples per frequency, more than " + std::to_string(max_samples));
  const double bytes = 8.0 * static_cast<double>(loaded.size()) * static_cast<double>(ds.cycles * ds.samples);
  if (bytes > 8e9)
    throw usage_error("--cycles", "the positions of " + std::to_string(loaded.size()) + " grains over " +
                                      std::to_string(ds.cycles * ds.samples) + " samples need " + message_number(bytes / 1e9) +
                                      " GB (at most 8): fewer cycles or samples");
  const double period = contact_period(loaded, 0.0);
  if (ds.dt > period / M_PI)
    throw usage_error("--dt", message_number(ds.dt) + " exceeds the stability limit T/pi = " + message_number(period / M_PI) +
                                  " of the state's stiffest contact (period T)");
  // No mode of the packing lies above its contact frequency 2 pi / T.
  const double omega_c = 2 * M_PI / period;
  const double dt_max = ds.dt > 0 ? ds.dt : drive_dt(loaded);
  for (double omega : w) {
    if (omega > 100 * omega_c)
      throw usage_error("--omega", "omega = " + message_number(omega) + " is more than 100 times the contact frequency " +
                                       message_number(omega_c) + " of the state: no mode of the packing lies there");
    const double steps = static_cast<double>(ds.transient + ds.cycles) * static_cast<double>(ds.samples) *
                         steps_needed(omega, ds, dt_max);
    if (!(steps <= 1e11))
      throw usage_error("--omega", "omega = " + message_number(omega) + " would take " + message_number(steps) +
                                       " steps at a step of " + message_number(dt_max) + " (at most 1e11)");
  }
}

DriveRecord start_record(const State& loaded, const DriveSettings& ds) {
  DriveRecord rec;
  rec.mode = ds.shear ? "shear" : "compress";
  rec.amplitude = ds.amplitude;
  rec.drive_force = drive_force_per_amplitude * ds.amplitude;
  rec.transient = ds.transient;
  rec.cycles = ds.cycles;
  rec.samples_per_cycle = ds.samples;
  rec.independent = ds.independent;
  rec.input_digest = state_digest(loaded);
  rec.settings = settings_text(ds);
  rec.state = loaded;
  rec.history = loaded.history;
  return rec;
}

namespace {

// The settings of settings_text by name.
std::vector<std::pair<std::string, std::string>> settings_words(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> words;
  for (size_t a = 0; a < text.size();) {
    size_t b = text.find(' ', a);
    if (b == std::string::npos) b = text.size();
    const std::string w = text.substr(a, b - a);
    const size_t eq = w.find('=');
    words.push_back({w.substr(0, eq), eq == std::string::npos ? "" : w.substr(eq + 1)});
    a = b + 1;
  }
  return words;
}

// A value of settings_text (numbers to 17 digits, a list of them) as
// messages print it: a long list by its count and ends.
std::string short_value(const std::string& word) {
  std::vector<std::string> items;
  for (size_t a = 0; a <= word.size();) {
    size_t b = word.find(',', a);
    if (b == std::string::npos) b = word.size();
    double v = 0;
    const std::string item = word.substr(a, b - a);
    items.push_back(parse_number(item, v) ? message_number(v) : item);
    a = b + 1;
  }
  if (items.size() > 4) return std::to_string(items.size()) + " from " + items.front() + " to " + items.back();
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ",") + item;
  return out;
}

}  // namespace

std::string settings_difference(const std::string& made, const std::string& wanted) {
  const auto a = settings_words(made), b = settings_words(wanted);
  std::string out;
  for (const auto& [name, value] : a) {
    std::string other = "none";
    for (const auto& w : b)
      if (w.first == name) other = w.second;
    if (value == other) continue;
    out += (out.empty() ? "" : "; ") + name + " " + short_value(value) + ", not " + short_value(other);
  }
  return out.empty() ? "other settings" : out;
}

std::string cannot_resume(const DriveRecord& checkpoint, const DriveRecord& fresh) {
  if (checkpoint.complete) return "it is a complete record, not a checkpoint";
  if (checkpoint.input_digest != fresh.input_digest) return "it started from another input state";
  if (checkpoint.settings != fresh.settings)
    return "it was made with other settings (" + settings_difference(checkpoint.settings, fresh.settings) + ")";
  return "";
}

void run_sweep(DriveRecord& rec, const State& loaded, const DriveSettings& ds, Progress& progress,
               const SweepCallback& after_each) {
  const double count = static_cast<double>(ds.omegas.size());
  for (size_t k = rec.sweep.size(); k < ds.omegas.size(); ++k) {
    State s = ds.independent ? loaded : rec.state;
    const double omega = ds.omegas[k];
    try {
      rec.sweep.push_back(measure(s, omega, branch_of(ds, k), ds, progress, {static_cast<double>(k) / count, (k + 1.0) / count}));
    } catch (const Error& e) {
      if (interrupt_signal()) throw;
      throw Error(e.code(), e.subject(), "at omega = " + message_number(omega) + ": " + e.what());
    }
    if (!ds.independent) rec.state = s;
    if (after_each) after_each(rec);
  }
  rec.complete = true;
  progress.finish();
}

FrequencyRecord drive_frequency(State& s, double omega, const DriveSettings& ds, Progress& progress, double from,
                                double to) {
  return measure(s, omega, branch_up, ds, progress, {from, to});
}

DriveRecord sweep(const State& loaded, const DriveSettings& ds, Progress& progress, const SweepCallback& after_each) {
  DriveRecord rec = start_record(loaded, ds);
  run_sweep(rec, loaded, ds, progress, after_each);
  return rec;
}

std::string sweep_summary(const DriveRecord& r, double seconds) {
  double steps = 0;
  // The frequencies as driven: "A to B" for each run of one branch, in order.
  std::string span;
  char buf[256];
  for (size_t k = 0; k < r.sweep.size(); ++k) {
    const FrequencyRecord& f = r.sweep[k];
    steps += static_cast<double>((r.transient + r.cycles) * r.samples_per_cycle * f.steps_per_sample);
    if (k == 0 || f.branch != r.sweep[k - 1].branch) {
      size_t e = k;
      while (e + 1 < r.sweep.size() && r.sweep[e + 1].branch == f.branch) ++e;
      // One run that falls says so ("0.06 to 0.03, falling"); "then" says it of a down branch after an up one.
      const bool whole = k == 0 && e + 1 == r.sweep.size();
      std::snprintf(buf, sizeof buf, "%s%.5g to %.5g%s", span.empty() ? "" : ", then ", f.omega, r.sweep[e].omega,
                    whole && r.sweep[e].omega < f.omega ? ", falling" : "");
      span += buf;
    }
  }
  std::snprintf(buf, sizeof buf, "%zu frequencies, omega %s, %s, A = %.4g; %ld + %ld cycles each, %.4g steps in %.1f s",
                r.sweep.size(), span.c_str(), r.mode.c_str(), r.amplitude, r.transient, r.cycles, steps, seconds);
  return buf;
}

std::vector<double> parse_frequencies(const std::string& text, const std::string& what) {
  auto number = [&](const std::string& w) {
    double v = 0;
    if (!parse_number(w, v)) throw std::invalid_argument(number_refusal(w));
    if (!std::isfinite(v)) throw std::invalid_argument("'" + w + "' is not a number");
    if (!(v > 0)) throw std::invalid_argument(what + " must be positive, got " + w);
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
    // Before the list is made: a count of 10^9 would fill memory first.
    if (count > max_frequencies)
      throw std::invalid_argument(parts[2] + " frequencies, more than a record may hold (" + std::to_string(max_frequencies) + ")");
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
  if (out.empty()) throw std::invalid_argument("no " + what);
  return out;
}

}  // namespace gr
