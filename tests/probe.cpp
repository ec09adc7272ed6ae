// gr-probe: runs the engine of lib/ on a state through scenarios that have an
// analytic or conserved answer, and prints what it measured as TSV. It is a
// test and benchmark helper, not a user tool.
//   gr-probe collide STATE DT DURATION   one grain against the bottom wall
//   gr-probe run STATE DT DURATION [PARALLEL_MIN [SPEED [fallback]]]   final
//       positions, velocities and spins, and the number of neighbour list
//       builds (threads from PARALLEL_MIN grains up, -1 the tools', kept on
//       unless "fallback": then left, as by the tools, while slower than one;
//       Gaussian velocities and spins of scale SPEED to start with, if > 0)
//   gr-probe energy STATE STEPS SEED SPEED [DT_SCALE]   undamped, fixed walls: energy drift
//   gr-probe steps STATE STEPS [OMEGA A [PARALLEL_MIN]]   microseconds per step,
//       loaded piston (driven at OMEGA with amplitude A, the tools' A/10
//       convention, if given; threads from PARALLEL_MIN grains up)
//   gr-probe forces STATE SEED SHIFT SPEED [OUT]   one force evaluation,
//       per grain, after moving the grains by Gaussian steps of scale SHIFT and
//       setting Gaussian velocities and spins of scale SPEED (0: none); the
//       state so moved to OUT, if given (for gr-export to hand it to LAMMPS)
//   gr-probe tones STATE OUT OMEGA AT PT AB PB   a drive record of known sinusoids:
//       f_t = 0.005 + AT sin(w t + PT) + 0.3 AT sin(2 w t) + 0.1 AT cos(5 w t),
//       f_b = 0.004 + AB sin(w t + PB) + 0.2 AB sin(3 w t), 50 cycles x 64 samples
//   gr-probe bumps STATE OUT X1 Y1 X2 Y2   a one-frequency record whose delta r_i
//       are two Gaussian bumps (width 2, heights 1 and 0.7) on 0.01, at the grains
//   gr-probe row CASE   a table of columns a, b, c and one row given by name
//       out of order (CASE ok), or with a name missing, repeated or unknown:
//       the table, or "refused: ..." and exit 4
//   gr-probe jacobian STATE compress|shear   the linearisation of lib/linearise
//       against central differences of the engine's forces (ForceField): the
//       largest difference of K, C and the top and bottom wall functionals,
//       each relative to the largest entry of what it checks
//   gr-probe damage FILE OUT WHAT ARGS   a broken copy, for the error tests:
//       format NAME (the layout's name), version NUMBER, drop PATH (remove a
//       dataset or group), attr PATH NUMBER[,NUMBER...] (an attribute, e.g.
//       /hertz_g or /walls/piston_mass, set to doubles), text PATH STRING, element
//       DATASET INDEX=NUMBER (one element of a dataset, flattened)
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <hdf5_hl.h>

#include "byte_stream.hpp"
#include "drive.hpp"
#include "error.hpp"
#include "h5file.hpp"
#include "integrator.hpp"
#include "linearise.hpp"
#include "record.hpp"
#include "state_io.hpp"
#include "tsv.hpp"

namespace {

int collide(gr::State s, double dt, double duration) {
  s.dt = dt;
  gr::Integrator run(s, gr::ForceConfig::of(s), gr::PistonLoad{}, gr::PistonFreedom{});
  const double radius = 0.5 * s.diameter[0];
  const double v_in = s.vy[0];
  double t_start = NAN, t_end = NAN, f_peak = 0.0;
  double prev_pen = radius - (s.y[0] - s.walls.bottom), prev_t = s.time;
  const long steps = static_cast<long>(duration / dt);
  for (long k = 0; k < steps; ++k) {
    run.step();
    const double pen = radius - (s.y[0] - s.walls.bottom);
    // The penetration is nearly linear in time where it crosses zero (the
    // force vanishes there), so linear interpolation finds the crossing.
    if (prev_pen <= 0 && pen > 0) t_start = prev_t + (s.time - prev_t) * (-prev_pen) / (pen - prev_pen);
    if (prev_pen > 0 && pen <= 0) t_end = prev_t + (s.time - prev_t) * prev_pen / (prev_pen - pen);
    f_peak = std::max(f_peak, -run.forces().on_bottom.y);
    prev_pen = pen;
    prev_t = s.time;
  }
  std::printf("t_contact\tf_peak\tv_in\tv_out\trestitution\n%.12g\t%.12g\t%.12g\t%.12g\t%.12g\n", t_end - t_start,
              f_peak, v_in, s.vy[0], -s.vy[0] / v_in);
  return 0;
}

// The state's model; with parallel_min >= 0, threads from that many grains
// up, kept on whatever they cost (the probe tests and times them).
gr::ForceConfig config_for(const gr::State& s, long parallel_min) {
  gr::ForceConfig config = gr::ForceConfig::of(s);
  if (parallel_min >= 0) {
    config.parallel_min = static_cast<size_t>(parallel_min);
    config.serial_fallback = false;
  }
  return config;
}

// Moves the grains by Gaussian steps of scale shift and sets Gaussian
// velocities and spins of scale speed.
void perturb(gr::State& s, unsigned long seed, double shift, double speed) {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  for (size_t i = 0; i < s.size(); ++i) {
    s.x[i] += shift * gsl_ran_gaussian(rng, 1.0);
    s.y[i] += shift * gsl_ran_gaussian(rng, 1.0);
    s.vx[i] = speed * gsl_ran_gaussian(rng, 1.0);
    s.vy[i] = speed * gsl_ran_gaussian(rng, 1.0);
    s.spin[i] = speed * gsl_ran_gaussian(rng, 1.0) / s.diameter[i];
  }
  gsl_rng_free(rng);
}

int run_for(gr::State s, double dt, double duration, long parallel_min, double speed, bool fallback) {
  if (speed > 0.0) perturb(s, 1, 0.0, speed);
  s.dt = dt;
  gr::ForceConfig config = config_for(s, parallel_min);
  config.serial_fallback = config.serial_fallback || fallback;
  gr::Integrator run(s, config, gr::PistonLoad{}, gr::PistonFreedom{});
  run.run(static_cast<long>(duration / dt));
  std::printf("i\tx\ty\tvx\tvy\tspin\tradius\n");
  for (size_t i = 0; i < s.size(); ++i)
    std::printf("%zu\t%.12g\t%.12g\t%.12g\t%.12g\t%.12g\t%.12g\n", i, s.x[i], s.y[i], s.vx[i], s.vy[i], s.spin[i],
                0.5 * s.diameter[i]);
  std::printf("# neighbour list builds %ld\n", run.neighbours().builds());
  return 0;
}

int energy(gr::State s, long steps, unsigned long seed, double speed, double dt_scale) {
  s.model.gamma_n = s.model.gamma_s = 0.0;
  s.model.gravity_x = s.model.gravity_y = 0.0;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  for (size_t i = 0; i < s.size(); ++i) {
    s.vx[i] = gsl_ran_gaussian(rng, speed);
    s.vy[i] = gsl_ran_gaussian(rng, speed);
    s.spin[i] = gsl_ran_gaussian(rng, speed) / s.diameter[i];
  }
  gsl_rng_free(rng);
  // The tools' rule for the step: resolve an impact at twice the speed.
  const double v = 2 * 3 * speed;
  s.dt = dt_scale * gr::stable_dt(s, std::pow(5 * 0.5 * v * v / (4 * s.model.hertz_g), 0.4));
  gr::Integrator run(s, gr::ForceConfig::of(s), gr::PistonLoad{}, gr::PistonFreedom{});
  const double e0 = run.total_energy();
  const double ke0 = run.kinetic_energy();
  double max_drift = 0.0;
  for (long k = 0; k < steps; ++k) {
    run.step();
    if (k % 10 == 0) max_drift = std::max(max_drift, std::fabs(run.total_energy() - e0) / e0);
  }
  gr::check_bounded(s, true);
  std::printf("steps\tdt\te0\tkinetic0_fraction\tmax_rel_drift\tfinal_rel_drift\trebuilds\n");
  std::printf("%ld\t%.6g\t%.12g\t%.6g\t%.6g\t%.6g\t%ld\n", steps, s.dt, e0, ke0 / e0, max_drift,
              std::fabs(run.total_energy() - e0) / e0, run.neighbours().builds());
  return 0;
}

int time_steps(gr::State s, long steps, double omega, double amplitude, long parallel_min) {
  gr::PistonLoad load;
  load.p = s.piston.static_load;
  load.omega = omega;
  load.amplitude = gr::drive_force_per_amplitude * amplitude;
  load.t0 = s.time;
  gr::PistonFreedom free;
  free.y = true;
  const gr::ForceConfig config = config_for(s, parallel_min);
  gr::Integrator run(s, config, load, free);
  run.run(steps / 10);  // warm up
  const auto t0 = std::chrono::steady_clock::now();
  run.run(steps);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  gr::check_bounded(s, true);
  std::printf("n\tsteps\tus_per_step\tns_per_grain_step\tlisted_pairs\tcontacts\trebuilds\n%zu\t%ld\t%.4g\t%.4g\t%zu\t%ld\t%ld\n",
              s.size(), steps, us / steps, 1e3 * us / steps / static_cast<double>(s.size()),
              run.neighbours().pair_i.size(), run.forces().contacts, run.neighbours().builds());
  return 0;
}

int forces(gr::State s, unsigned long seed, double shift, double speed, const std::string& out) {
  perturb(s, seed, shift, speed);
  if (!out.empty()) {
    gr::H5File file = gr::H5File::create();
    gr::write_state(file.id(), s);
    gr::write_atomic(out, file.image(), true);
  }
  gr::Neighbours nl(gr::default_skin);
  nl.build(s, true);
  gr::Forces f;
  const gr::ForceConfig config = gr::ForceConfig::of(s);
  gr::ForceField(s, config).compute(s, nl, f);
  std::printf("# walls left right bottom piston dt g gamma_n gamma_s\n# %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
              s.walls.left, s.walls.right, s.walls.bottom, s.piston.y, s.dt, s.model.hertz_g, s.model.gamma_n,
              s.model.gamma_s);
  // The force of the grains on each wall, so that a test compares those too.
  std::printf("# on_left on_right on_bottom on_top (x, y)\n# %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
              f.on_left.x, f.on_left.y, f.on_right.x, f.on_right.y, f.on_bottom.x, f.on_bottom.y, f.on_top.x,
              f.on_top.y);
  std::printf("# i x y vx vy spin diameter mass fx fy torque\n");
  for (size_t i = 0; i < s.size(); ++i)
    std::printf("%zu\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", i, s.x[i], s.y[i],
                s.vx[i], s.vy[i], s.spin[i], s.diameter[i], s.mass[i], f.fx[i], f.fy[i], f.torque[i]);
  return 0;
}

int tones(const std::string& in, const std::string& out, double w, double at, double pt, double ab, double pb) {
  gr::DriveRecord r;
  r.state = gr::load_state(in);
  r.complete = true;
  gr::FrequencyRecord f;
  f.omega = w;
  f.steps_per_sample = 1;
  const size_t ns = static_cast<size_t>(r.cycles * r.samples_per_cycle);
  f.dt = 2 * M_PI / w / static_cast<double>(r.samples_per_cycle);
  for (size_t j = 0; j < ns; ++j) {
    const double t = (static_cast<double>(j) + 0.5) * f.dt;
    f.time.push_back(t);
    f.top_x.push_back(0.0);
    f.bottom_x.push_back(0.0);
    f.top_y.push_back(0.005 + at * std::sin(w * t + pt) + 0.3 * at * std::sin(2 * w * t) + 0.1 * at * std::cos(5 * w * t));
    f.bottom_y.push_back(0.004 + ab * std::sin(w * t + pb) + 0.2 * ab * std::sin(3 * w * t));
    f.piston_x.push_back(0.0);
    f.piston_y.push_back(0.0);
    f.contacts.push_back(4.0);
  }
  const size_t n = r.state.size();
  f.mean_x = r.state.x;
  f.mean_y = r.state.y;
  f.max_displacement.assign(n, 0.0);
  r.sweep.push_back(f);
  gr::write_atomic(out, gr::record_image(r), true);
  return 0;
}

int bumps(const std::string& in, const std::string& out, double x1, double y1, double x2, double y2) {
  gr::DriveRecord r;
  r.state = gr::load_state(in);
  r.complete = true;
  gr::FrequencyRecord f;
  f.omega = 0.1;
  f.steps_per_sample = 1;
  f.dt = 2 * M_PI / f.omega / static_cast<double>(r.samples_per_cycle);
  const size_t ns = static_cast<size_t>(r.cycles * r.samples_per_cycle);
  for (auto* v : {&f.time, &f.top_x, &f.top_y, &f.bottom_x, &f.bottom_y, &f.piston_x, &f.piston_y, &f.contacts})
    v->assign(ns, 1.0);
  f.mean_x = r.state.x;
  f.mean_y = r.state.y;
  for (size_t i = 0; i < r.state.size(); ++i) {
    const double a = std::pow(r.state.x[i] - x1, 2) + std::pow(r.state.y[i] - y1, 2);
    const double b = std::pow(r.state.x[i] - x2, 2) + std::pow(r.state.y[i] - y2, 2);
    f.max_displacement.push_back(0.01 + std::exp(-a / 8) + 0.7 * std::exp(-b / 8));
  }
  r.sweep.push_back(f);
  gr::write_atomic(out, gr::record_image(r), true);
  return 0;
}

// Opens a copy of in as out, read-write, on disk (the library's image of a
// file open for writing has a wrong superblock checksum), and applies what.
int damage(const std::string& in, const std::string& out, const std::string& what, const std::string& a,
           const std::string& b) {
  gr::write_atomic(out, gr::read_all(in), true);
  hid_t file = H5Fopen(out.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) throw gr::data_error(in, "cannot open");
  // PATH as an object and the name of an attribute on it.
  auto split = [](const std::string& path, std::string& object, std::string& name) {
    const size_t slash = path.rfind('/');
    object = slash == 0 ? "/" : path.substr(0, slash);
    name = path.substr(slash + 1);
  };
  std::string object, name;
  if (what == "format" || what == "version" || what == "attr" || what == "text") {
    if (what == "format" || what == "version") split(what == "format" ? "/format" : "/format_version", object, name);
    else split(a, object, name);
    const std::string& value = what == "format" || what == "version" ? a : b;
    hid_t loc = H5Oopen(file, object.c_str(), H5P_DEFAULT);
    H5Adelete(loc, name.c_str());
    if (what == "format" || what == "text") gr::h5::write_attr(loc, name, value);
    else {
      std::vector<double> numbers;  // "v" or "v1,v2,..."
      for (size_t at = 0; at <= value.size();) {
        const size_t comma = std::min(value.find(',', at), value.size());
        numbers.push_back(std::strtod(value.substr(at, comma - at).c_str(), nullptr));
        at = comma + 1;
      }
      gr::h5::write_attr(loc, name, numbers);
    }
    H5Oclose(loc);
  } else if (what == "drop") {
    if (H5Ldelete(file, a.c_str(), H5P_DEFAULT) < 0) throw gr::data_error(in, "no " + a);
  } else if (what == "element") {
    // DATASET INDEX=VALUE: one element, by its index in the flattened data.
    hid_t set = H5Dopen2(file, a.c_str(), H5P_DEFAULT);
    if (set < 0) throw gr::data_error(in, "no dataset " + a);
    hid_t space = H5Dget_space(set);
    std::vector<double> data(static_cast<size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
    const size_t eq = b.find('=');
    data.at(std::stoul(b.substr(0, eq))) = std::strtod(b.c_str() + eq + 1, nullptr);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
    H5Sclose(space);
    H5Dclose(set);
  } else {
    throw gr::usage_error(what, "unknown damage");
  }
  H5Fclose(file);
  return 0;
}

// The generalised forces on every coordinate of lib/linearise (grains' x, y,
// angle; piston y, and x when shearing) and the measured component of the
// grains' force on the top and bottom walls.
struct Generalised {
  std::vector<double> q;
  double top = 0.0, bottom = 0.0;
};

Generalised generalised(const gr::State& s, const gr::Linearised& L, bool damped) {
  gr::ForceConfig config = gr::ForceConfig::of(s);
  if (!damped) config = config.conservative();
  gr::Neighbours nl(0.0);
  nl.build(s, true);
  gr::Forces f;
  gr::ForceField(s, config).compute(s, nl, f);
  Generalised g;
  g.q.assign(static_cast<size_t>(L.size()), 0.0);
  for (size_t i = 0; i < s.size(); ++i) {
    g.q[3 * i] = f.fx[i];
    g.q[3 * i + 1] = f.fy[i];
    g.q[3 * i + 2] = f.torque[i];
  }
  g.q[static_cast<size_t>(L.piston_y)] = f.on_top.y;
  if (L.piston_x >= 0) g.q[static_cast<size_t>(L.piston_x)] = f.on_top.x;
  g.top = L.component == 0 ? f.on_top.x : f.on_top.y;
  g.bottom = L.component == 0 ? f.on_bottom.x : f.on_bottom.y;
  return g;
}

// The position (velocity) of coordinate a, for perturbing it.
double& coordinate(gr::State& s, const gr::Linearised& L, int a, bool velocity) {
  if (a == L.piston_y) return velocity ? s.piston.vy : s.piston.y;
  if (a == L.piston_x) return velocity ? s.piston.vx : s.piston.x;
  const size_t i = static_cast<size_t>(a) / 3;
  switch (a % 3) {
    case 0: return velocity ? s.vx[i] : s.x[i];
    case 1: return velocity ? s.vy[i] : s.y[i];
    default: return velocity ? s.spin[i] : s.angle[i];
  }
}

int jacobian(gr::State s, const std::string& mode) {
  const gr::Linearised L = gr::linearise(s, mode == "shear");
  const Eigen::MatrixXd K(L.stiffness), C(L.damping);
  const int n = static_cast<int>(L.size());
  double dk = 0, dc = 0, dt = 0, db = 0;
  const double h = 1e-7;
  for (int a = 0; a < n; ++a)
    for (bool velocity : {false, true}) {
      double& x = coordinate(s, L, a, velocity);
      const double x0 = x;
      x = x0 + h;
      const Generalised plus = generalised(s, L, velocity);
      x = x0 - h;
      const Generalised minus = generalised(s, L, velocity);
      x = x0;
      const Eigen::MatrixXd& M = velocity ? C : K;
      double& d = velocity ? dc : dk;
      for (int b = 0; b < n; ++b)
        d = std::max(d, std::fabs(-(plus.q[b] - minus.q[b]) / (2 * h) - M(b, a)));
      const gr::WallResponse& w = L.top;
      dt = std::max(dt, std::fabs((plus.top - minus.top) / (2 * h) - (velocity ? w.c[a] : w.k[a])));
      db = std::max(db, std::fabs((plus.bottom - minus.bottom) / (2 * h) - (velocity ? L.bottom.c[a] : L.bottom.k[a])));
    }
  const double ks = K.cwiseAbs().maxCoeff(), cs = C.cwiseAbs().maxCoeff();
  const double ts = std::max(L.top.k.cwiseAbs().maxCoeff(), L.top.c.cwiseAbs().maxCoeff());
  const double bs = std::max(L.bottom.k.cwiseAbs().maxCoeff(), L.bottom.c.cwiseAbs().maxCoeff());
  std::printf("# k_error c_error top_error bottom_error\n%.3g\t%.3g\t%.3g\t%.3g\n", dk / ks, dc / cs, dt / ts, db / bs);
  return 0;
}

}  // namespace

int table_row(const std::string& which) {
  gr::Table t({{"a", "1", "first"}, {"b", "a0", "second"}, {"c", "t0", "third"}});
  try {
    if (which == "ok") t.add({{"c", 3}, {"a", 1}, {"b", 2}});
    else if (which == "missing") t.add({{"a", 1}, {"b", 2}});
    else if (which == "repeated") t.add({{"a", 1}, {"b", 2}, {"a", 3}});
    else if (which == "unknown") t.add({{"a", 1}, {"b", 2}, {"d", 3}});
    else return 2;
  } catch (const std::logic_error& e) {
    std::printf("refused: %s\n", e.what());
    return 4;
  }
  std::fputs(gr::format_tsv(t).c_str(), stdout);
  return 0;
}

int main(int argc, char** argv) {
  try {
    const std::string what = argc > 2 ? argv[1] : "";
    if (what == "row" && argc == 3) return table_row(argv[2]);
    if (what == "collide" && argc == 5)
      return collide(gr::load_state(argv[2]), std::atof(argv[3]), std::atof(argv[4]));
    if (what == "run" && argc >= 5 && argc <= 8)
      return run_for(gr::load_state(argv[2]), std::atof(argv[3]), std::atof(argv[4]), argc >= 6 ? std::atol(argv[5]) : -1,
                     argc >= 7 ? std::atof(argv[6]) : 0.0, argc == 8 && std::string(argv[7]) == "fallback");
    if (what == "energy" && (argc == 6 || argc == 7))
      return energy(gr::load_state(argv[2]), std::atol(argv[3]), std::strtoul(argv[4], nullptr, 10),
                    std::atof(argv[5]), argc == 7 ? std::atof(argv[6]) : 1.0);
    if (what == "tones" && argc == 9)
      return tones(argv[2], argv[3], std::atof(argv[4]), std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7]),
                   std::atof(argv[8]));
    if (what == "bumps" && argc == 8)
      return bumps(argv[2], argv[3], std::atof(argv[4]), std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7]));
    if (what == "damage" && (argc == 6 || argc == 7))
      return damage(argv[2], argv[3], argv[4], argv[5], argc == 7 ? argv[6] : "");
    if (what == "steps" && argc >= 4 && argc <= 7 && argc != 5)
      return time_steps(gr::load_state(argv[2]), std::atol(argv[3]), argc >= 6 ? std::atof(argv[4]) : 0.0,
                        argc >= 6 ? std::atof(argv[5]) : 0.0, argc == 7 ? std::atol(argv[6]) : -1);
    if (what == "forces" && (argc == 6 || argc == 7))
      return forces(gr::load_state(argv[2]), std::strtoul(argv[3], nullptr, 10), std::atof(argv[4]),
                    std::atof(argv[5]), argc == 7 ? argv[6] : "");
    if (what == "jacobian" && argc == 4) return jacobian(gr::load_state(argv[2]), argv[3]);
    std::cerr << "usage: see the comment at the top of tests/probe.cpp\n";
    return 2;
  } catch (const gr::Error& e) {
    std::cerr << "gr-probe: " << e.subject() << ": " << e.what() << "\n";
    return e.code();
  }
}
