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
//   gr-probe relax STATE SHIFT LOAD PARALLEL_MIN [fallback] [ITERATIONS]   FIRE (lib/engine/minimise)
//       from the state with its grains moved by Gaussian steps of scale SHIFT,
//       the piston free under LOAD if LOAD > 0 (else held): iterations, whether
//       at rest, then the grains and the piston, with threads from
//       PARALLEL_MIN grains up (-1 the tools'), kept on unless "fallback"; at
//       most ITERATIONS iterations (default the tools'); on stderr the
//       microseconds per iteration
//   gr-probe steps STATE STEPS [OMEGA A [PARALLEL_MIN [SKIN]]]   microseconds per step,
//       loaded piston (driven at OMEGA with amplitude A, the tools' A/10
//       convention, if given; threads from PARALLEL_MIN grains up; the
//       neighbour lists' skin, default the drive's)
//   gr-probe skin STATE STEPS SPEED OMEGA A SKIN   STEPS steps of the driven,
//       loaded piston with neighbour lists of skin SKIN, from the state with
//       Gaussian velocities and spins of scale SPEED: the grains, the piston,
//       the wall forces and the touching contacts' history, every digit (what
//       must not depend on the skin); on stderr the number of list builds
//   gr-probe forces STATE SEED SHIFT SPEED [OUT]   one force evaluation,
//       per grain, after moving the grains by Gaussian steps of scale SHIFT and
//       setting Gaussian velocities and spins of scale SPEED (0: none); the
//       state so moved to OUT, if given (for gr-export to hand it to LAMMPS)
//   gr-probe tones STATE OUT OMEGA AT PT AB PB   a drive record of known sinusoids:
//       f_t = 0.005 + AT sin(w t + PT) + 0.3 AT sin(2 w t) + 0.1 AT cos(5 w t),
//       f_b = 0.004 + AB sin(w t + PB) + 0.2 AB sin(3 w t), 50 cycles x 64 samples
//   gr-probe boxcar STATE OUT OMEGA SAMPLES T1 T2 T3 B1 B2 B3   a drive record whose
//       samples are the exact means over their intervals (as gr-drive's are) of
//       f_t = T1 sin(w t) + T2 sin(2 w t + 0.4) + T3 sin(3 w t + 1.3) and
//       f_b = B1 sin(w t + 0.7) + B2 sin(2 w t + 2.1) + B3 sin(3 w t + 0.2),
//       40 cycles x SAMPLES: S(k nu) / S(nu) of f_t is (Tk / T1)^2, of f_b (Bk / B1)^2
//   gr-probe noisy STATE OUT OMEGA AT AB SIGMA SEED COUNT CYCLES   COUNT
//       frequencies OMEGA (1 + k / 1000), each CYCLES cycles x 16 samples of
//       f_t = AT sin(w t) + n_t, f_b = AB sin(w t + 0.7) + n_b, n_t and n_b
//       independent Gaussian white noise of standard deviation SIGMA (GSL's
//       generator, seeded): eta = (AB / AT)^2 at each, with standard deviation
//       eta sqrt(8 / n) sqrt(SIGMA^2 / AT^2 + SIGMA^2 / AB^2) for n samples
//   gr-probe fits peak|power-law SEED COUNT SCALE [TABLE]   COUNT replicas of
//       data of known truth and known Gaussian noise sigma (GSL's generator,
//       seeded), each fitted by lib/analysis/fit weighted by SCALE sigma (the errors
//       the table states): one line a replica, the two fitted parameters and
//       their errors (omega0, width of a split Lorentzian with both half
//       widths 0.009 at 0.0937, height 12 on 0.8, sampled every 0.002 from
//       0.05 to 0.15, sigma = 0.1 + 0.03 y; or beta, c of y = 2.5 p^0.35 at
//       p = 0.002 1.5^i, i < 8, sigma = y (0.01 + 0.005 i)); with TABLE, the
//       first replica's table too (omega, eta, eta_sem or p, omega0,
//       omega0_err) for gr-fit to fit
//   gr-probe duffing OUT FORCE NOISE SEED COUNT   an up and a down sweep of a
//       softening oscillator of known backbone, as gr-spectrum writes them
//       (omega, eta, eta_sem, branch, amplitude, p): the steady amplitude a
//       of x'' + 2 z x' + w_b(a)^2 x = FORCE cos(W t) by harmonic balance,
//       a^2 [(w_b^2 - W^2)^2 + (2 z W)^2] = FORCE^2, w_b(a)^2 = 1 - 0.85 u /
//       (1 + u), u = a^2, z = 0.1 (a backbone that softens to 0.15 of its
//       linear stiffness; no escape to infinity), at COUNT frequencies W
//       from 0.4 to 1.6, each branch following the root it came from (up:
//       the smallest of three, down: the largest); omega = 0.02 W, eta =
//       u / FORCE^2 times (1 + NOISE x a standard normal) and eta_sem =
//       NOISE x the true eta. Prints the truth: where the up branch ends
//       (omega_up) and the down branch (omega_down), the top of the upper
//       branch (omega_top), the area between the two (integral of eta_down
//       - eta_up), the grid frequency of each branch's largest true eta
//       (max_up, max_down) and the grid spacing
//   gr-probe spikes STATE OUT SEED NOISE COUNT HEIGHT   a one-frequency record whose
//       delta r_i are a smooth field times (1 + NOISE x a standard normal), at least 0, and
//       COUNT grains apart raised by HEIGHT x NOISE x the field; prints their positions
//   gr-probe bumps STATE OUT X1 Y1 X2 Y2   a one-frequency record whose delta r_i
//       are two Gaussian bumps (width 2, heights 1 and 0.7) on 0.01, at the grains
//   gr-probe softspot-selection RECORD sigmas|threshold|prominence|outliers LEVEL
//       lib/analysis/softspot_selection on RECORD (complete) as gr-softspots
//       runs it with that criterion and its defaults: the spot table, without
//       history, then "# frequency K: CRITERION"
//   gr-probe fit-table peak|jumps|hysteresis|power-law TABLE [X Y]
//       lib/analysis/fit_modes on TABLE as gr-fit runs that mode with its
//       defaults (columns X and Y if given): the table, without history
//   gr-probe drive-run STATE OUT LIST [updown]   lib/io/drive_run as gr-drive -q
//       runs it: LIST (its --omega) at 2 cycles, 1 transient, 8 samples, its
//       checkpoint OUT.partial; swept as given or up and down
//   gr-probe row CASE   a table of columns a, b, c and one row given by name
//       out of order (CASE ok), or with a name missing, repeated or unknown:
//       the table, or "refused: ..." and exit 4
//   gr-probe jacobian STATE compress|shear   the linearisation of lib/linear/linearise
//       against central differences of the engine's forces (ForceField): the
//       largest difference of K, C and the top and bottom wall functionals,
//       each relative to the largest entry of what it checks
//   gr-probe damage FILE OUT WHAT ARGS   a broken copy, for the error tests:
//       format NAME (the layout's name), version NUMBER, drop PATH (remove a
//       dataset or group), attr PATH NUMBER[,NUMBER...] (an attribute, e.g.
//       /hertz_g or /walls/piston_mass, set to doubles), text PATH STRING, element
//       DATASET INDEX=NUMBER (one element of a dataset, flattened), legacy
//       VERSION (a state or record as older tools wrote it, to test that
//       they still read: 3, a record without /sweep/branch and a state whose law is not named; 2, also
//       texts fixed-length ASCII and neither units nor
//       /sweep/omega; 1, also counts and format_version as doubles and no
//       frequencies, input_digest or sweep_settings; a modes file to 1)
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <hdf5_hl.h>

#include "base/byte_stream.hpp"
#include "protocol/drive.hpp"
#include "base/error.hpp"
#include "analysis/fit.hpp"
#include "analysis/fit_modes.hpp"
#include "analysis/softspot_selection.hpp"
#include "io/drive_run.hpp"
#include "io/h5file.hpp"
#include "engine/diagnostics.hpp"
#include "engine/frame.hpp"
#include "engine/instability.hpp"
#include "engine/integrator.hpp"
#include "engine/minimise.hpp"
#include "engine/step_size.hpp"
#include "linear/linearise.hpp"
#include "io/record.hpp"
#include "io/state_io.hpp"
#include "table/tsv.hpp"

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

// The tools' threads; with parallel_min >= 0, threads from that many grains
// up, kept on whatever they cost (the probe tests and times them).
gr::ThreadSettings threads_for(long parallel_min) {
  gr::ThreadSettings threads;
  if (parallel_min >= 0) {
    threads.parallel_min = static_cast<size_t>(parallel_min);
    threads.serial_fallback = false;
  }
  return threads;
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
  gr::ThreadSettings threads = threads_for(parallel_min);
  threads.serial_fallback = threads.serial_fallback || fallback;
  gr::Integrator run(s, gr::ForceConfig::of(s), gr::PistonLoad{}, gr::PistonFreedom{}, gr::default_skin, threads);
  run.run(static_cast<long>(duration / dt));
  std::printf("i\tx\ty\tvx\tvy\tspin\tradius\n");
  for (size_t i = 0; i < s.size(); ++i)
    std::printf("%zu\t%.12g\t%.12g\t%.12g\t%.12g\t%.12g\t%.12g\n", i, s.x[i], s.y[i], s.vx[i], s.vy[i], s.spin[i],
                0.5 * s.diameter[i]);
  std::printf("# neighbour list builds %ld\n", run.neighbours().builds());
  return 0;
}

int energy(gr::State s, long steps, unsigned long seed, double speed, double dt_scale) {
  s.model.law = gr::conservative(s.model.law);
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
  s.dt = dt_scale * gr::stable_dt(s, std::visit([&](const auto& law) { return law.impact_depth(0.5, v); }, s.model.law));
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

gr::PistonLoad driven(const gr::State& s, double omega, double amplitude) {
  gr::PistonLoad load;
  load.p = s.piston.static_load;
  load.omega = omega;
  load.amplitude = gr::drive_force_per_amplitude * amplitude;
  load.t0 = s.time;
  return load;
}

int time_steps(gr::State s, long steps, double omega, double amplitude, long parallel_min, double skin) {
  gr::PistonFreedom free;
  free.y = true;
  gr::Integrator run(s, gr::ForceConfig::of(s), driven(s, omega, amplitude), free, skin, threads_for(parallel_min));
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

int skin_run(gr::State s, long steps, double speed, double omega, double amplitude, double skin) {
  perturb(s, 1, 0.0, speed);
  gr::PistonFreedom free;
  free.y = true;
  gr::Integrator run(s, gr::ForceConfig::of(s), driven(s, omega, amplitude), free, skin);
  run.run(steps);
  std::fprintf(stderr, "gr-probe skin: %ld neighbour list builds\n", run.neighbours().builds());
  std::printf("# i x y vx vy spin angle fx fy torque\n");
  const gr::Forces& f = run.forces();
  for (size_t i = 0; i < s.size(); ++i)
    std::printf("%zu\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", i, s.x[i], s.y[i], s.vx[i],
                s.vy[i], s.spin[i], s.angle[i], f.fx[i], f.fy[i], f.torque[i]);
  std::printf("# piston x y vx vy, on top, on bottom\n%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n",
              s.piston.x, s.piston.y, s.piston.vx, s.piston.vy, f.on_top.x, f.on_top.y, f.on_bottom.x, f.on_bottom.y);
  // The history as a file keeps it: a longer list also holds pairs apart,
  // whose entries are 0.
  const gr::ContactHistory h = s.contacts.kept();
  const size_t w = static_cast<size_t>(h.width);
  std::printf("# contact history: pairs i j, then walls wall grain; its numbers\n");
  for (size_t e = 0; e < h.pair_i.size(); ++e) {
    std::printf("%d\t%d", h.pair_i[e], h.pair_j[e]);
    for (size_t a = 0; a < w; ++a) std::printf("\t%.17g", h.pair[e * w + a]);
    std::printf("\n");
  }
  for (int wall = 0; wall < 4; ++wall)
    for (size_t e = 0; e < h.wall_grain[wall].size(); ++e) {
      std::printf("wall %d\t%d", wall, h.wall_grain[wall][e]);
      for (size_t a = 0; a < w; ++a) std::printf("\t%.17g", h.wall[wall][e * w + a]);
      std::printf("\n");
    }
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
  std::printf("# walls left right bottom piston dt\n# %.17g %.17g %.17g %.17g %.17g\n# law %s", s.walls.left,
              s.walls.right, s.walls.bottom, s.piston.y, s.dt, gr::law_name(s.model.law).c_str());
  std::visit([](const auto& law) {
    law.parameters(law, [](const char* name, const char*, double v) { std::printf(" %s %.17g", name, v); });
  }, s.model.law);
  std::printf("\n");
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

// A grain on the bottom wall, pressed onto it by the state's gravity (its
// normal load N = m |g_y|) and set at the overlap that carries it, pushed
// along it by a force m PUSH at its centre and started at SPEED along +x;
// "block" keeps it from turning (an inertia of 1e30), "disc" lets it roll.
// Runs DURATION at the state's step and prints what the contact did: the
// steps it slid (its tangential force at the Coulomb limit) and stuck, the
// mean tangential force over the sliding steps over mu N, the grain's
// acceleration over the middle half of the run, its shift, its last
// velocity and spin, and the energy lost against the work the sliding
// contact dissipated (|F_t| times the slip of the contact point, summed over
// the steps it slid); for a grain started along +x, when and where it
// first stopped (vx <= 0), with the energy lost and the work until then
// (nan if it did not).
int slide(gr::State s, double push, double speed, double duration, const std::string& kind) {
  if (s.size() != 1) throw gr::usage_error("slide", "needs a state of one grain");
  const double mu = std::visit([](const auto& law) {
    if constexpr (std::is_same_v<std::decay_t<decltype(law)>, gr::FrictionLaw>) return law.mu;
    else return 0.0;
  }, s.model.law);
  if (!(mu > 0)) throw gr::usage_error("slide", "needs a state of the friction law");
  if (kind == "block") s.inertia[0] = 1e30;
  else if (kind != "disc") throw gr::usage_error("slide", "block or disc, got '" + kind + "'");
  const double radius = 0.5 * s.diameter[0], load = -s.mass[0] * s.model.gravity_y;
  // The image pair's overlap that carries the load, by bisection on the law.
  double lo = 0.0, hi = radius;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    const double f = std::visit([&](const auto& law) { return law.normal_force(mid); }, s.model.law);
    (f < load ? lo : hi) = mid;
  }
  s.y[0] = s.walls.bottom + radius - 0.5 * lo;
  s.x[0] = 0.5 * (s.walls.left + s.walls.right);
  s.vx[0] = speed;
  s.vy[0] = s.spin[0] = 0.0;
  s.model.gravity_x = push;
  s.contacts = gr::ContactHistory();
  gr::Integrator run(s, gr::ForceConfig::of(s), gr::PistonLoad{}, gr::PistonFreedom{});
  const double e0 = run.total_energy(), x0 = s.x[0];
  const long steps = static_cast<long>(duration / s.dt);
  long slid = 0, stuck = 0;
  double ft_slid = 0.0, work = 0.0, normal = 0.0, v_early = 0.0, t_early = 0.0, v_late = 0.0, t_late = 0.0;
  double stop_time = NAN, stop_shift = NAN, stop_lost = NAN, stop_work = NAN;
  for (long k = 0; k < steps; ++k) {
    const double x = s.x[0], angle = s.angle[0];
    run.step();
    if (speed > 0 && std::isnan(stop_time) && s.vx[0] <= 0) {
      stop_time = s.time;
      stop_shift = s.x[0] - x0;
      stop_lost = e0 - run.total_energy();
      stop_work = work;
    }
    const gr::WallContacts& c = run.forces().wall[gr::bottom_wall];
    const auto at = std::find(run.neighbours().near_bottom.begin(), run.neighbours().near_bottom.end(), 0);
    if (at == run.neighbours().near_bottom.end()) continue;
    const size_t e = static_cast<size_t>(at - run.neighbours().near_bottom.begin());
    if (!(c.delta[e] > 0)) continue;
    const double ft = c.fx[e], fn = c.fy[e];
    normal += fn;
    if (std::fabs(ft) >= mu * std::fabs(fn) * (1 - 1e-12)) {
      ++slid;
      ft_slid += std::fabs(ft);
      work += std::fabs(ft) * std::fabs(s.x[0] - x + radius * (s.angle[0] - angle));
    } else {
      ++stuck;
    }
    if (k == steps / 4) v_early = s.vx[0], t_early = s.time;
    if (k == 3 * steps / 4) v_late = s.vx[0], t_late = s.time;
  }
  gr::check_bounded(s, true);
  const long touching = slid + stuck;
  std::printf("slid\tstuck\tft_over_mu_n\tnormal_over_load\taccel\tshift\tvx\tspin\tenergy_lost\twork\t"
              "stop_time\tstop_shift\tstop_lost\tstop_work\n");
  std::printf("%ld\t%ld\t%.15g\t%.15g\t%.15g\t%.15g\t%.15g\t%.15g\t%.15g\t%.15g\t%.15g\t%.15g\t%.15g\t%.15g\n", slid,
              stuck, slid ? ft_slid / static_cast<double>(slid) / (mu * load) : 0.0,
              touching ? normal / static_cast<double>(touching) / load : 0.0, (v_late - v_early) / (t_late - t_early),
              s.x[0] - x0, s.vx[0], s.spin[0], e0 - run.total_energy(), work, stop_time, stop_shift, stop_lost,
              stop_work);
  return 0;
}

// Gaussian velocities and spins of scale speed (seeded) on the state (with
// "blocks", no spin and grains that cannot turn), the state so started to OUT (for gr-export to hand it to LAMMPS), then STEPS
// steps of its model with the walls and the piston held; the forces of the
// last step per grain as gr-probe forces prints them, then each torque as
// LAMMPS takes it (the force at the contact point, R - delta/2 from the
// centre), and on stderr the neighbour list builds and the contacts at
// their Coulomb limit.
int stepped(gr::State s, long steps, unsigned long seed, double speed, const std::string& out, bool blocks) {
  perturb(s, seed, 0.0, speed);
  if (blocks)  // grains that do not turn (LAMMPS: fix nve for nve/sphere)
    for (size_t i = 0; i < s.size(); ++i) {
      s.spin[i] = 0.0;
      s.inertia[i] = 1e30;
    }
  gr::H5File file = gr::H5File::create();
  gr::write_state(file.id(), s);
  gr::write_atomic(out, file.image(), true);
  gr::Integrator run(s, gr::ForceConfig::of(s), gr::PistonLoad{}, gr::PistonFreedom{});
  run.run(steps);
  const gr::Forces& f = run.forces();
  const double mu = std::visit([](const auto& law) {
    if constexpr (std::is_same_v<std::decay_t<decltype(law)>, gr::FrictionLaw>) return law.mu;
    else return 0.0;
  }, s.model.law);
  const gr::Neighbours& nl = run.neighbours();
  // LAMMPS' granular styles turn a grain by its tangential force at the
  // contact point, R - delta/2 from its centre (a wall's penetration being
  // half our image pair's overlap), ours at R: its torques, from our forces.
  std::vector<double> arm_torque(s.size(), 0.0);
  long sliding = 0, touching = 0;
  for (size_t k = 0; k < f.pair_delta.size(); ++k) {
    if (!(f.pair_delta[k] > 0)) continue;
    ++touching;
    const double all = f.pair_fx[k] * f.pair_fx[k] + f.pair_fy[k] * f.pair_fy[k];
    const double fn = std::sqrt(std::max(0.0, all - f.pair_ft[k] * f.pair_ft[k]));
    if (mu > 0 && std::fabs(f.pair_ft[k]) >= mu * fn * (1 - 1e-9)) ++sliding;
    for (int g : {nl.pair_i[k], nl.pair_j[k]}) arm_torque[g] -= (0.5 * s.diameter[g] - 0.5 * f.pair_delta[k]) * f.pair_ft[k];
  }
  for (int w = 0; w < 4; ++w)
    for (size_t k = 0; k < nl.near(w).size(); ++k) {
      const int g = nl.near(w)[k];
      const double* n = gr::wall_normal(w);
      const double ft = -n[1] * f.wall[w].fx[k] + n[0] * f.wall[w].fy[k];
      arm_torque[g] -= 0.5 * s.diameter[g] * ft;
    }
  std::fprintf(stderr, "gr-probe stepped: %ld steps, %ld neighbour list builds, %ld of %ld grain contacts sliding\n",
               steps, nl.builds(), sliding, touching);
  std::printf("# i x y vx vy spin diameter mass fx fy torque torque_at_contact\n");
  for (size_t i = 0; i < s.size(); ++i)
    std::printf("%zu\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", i, s.x[i],
                s.y[i], s.vx[i], s.vy[i], s.spin[i], s.diameter[i], s.mass[i], f.fx[i], f.fy[i], f.torque[i],
                arm_torque[i]);
  return 0;
}

int relax_from(gr::State s, double shift, double load, long parallel_min, bool fallback, long iterations) {
  perturb(s, 1, shift, 0.0);
  gr::RelaxSettings settings;
  if (iterations > 0) settings.max_iterations = iterations;
  settings.threads = threads_for(parallel_min);
  settings.threads.serial_fallback = settings.threads.serial_fallback || fallback;
  const auto start = std::chrono::steady_clock::now();
  const gr::RelaxResult r = gr::relax(s, gr::ForceConfig::of(s), load, load > 0, settings);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  std::printf("# iterations %ld at_rest %d max_residual %.17g mean_contact_force %.17g\n", r.iterations,
              r.converged ? 1 : 0, r.max_residual, r.mean_contact_force);
  std::fprintf(stderr, "us_per_iteration %.6g\n", us / static_cast<double>(r.iterations + 1));
  std::printf("i\tx\ty\tangle\n");
  for (size_t i = 0; i < s.size(); ++i) std::printf("%zu\t%.17g\t%.17g\t%.17g\n", i, s.x[i], s.y[i], s.angle[i]);
  std::printf("piston\t%.17g\t%.17g\t0\n", s.piston.x, s.piston.y);
  const gr::ContactHistory kept = s.contacts.kept();
  for (size_t k = 0; k < kept.pair.size(); ++k) std::printf("# history %zu %.17g\n", k, kept.pair[k]);
  return 0;
}

// The same state run STEPS steps twice from the same start (Gaussian
// velocities of scale SPEED): once alone, once with every one-off
// evaluation the tools make between the steps (a frame with its own force
// evaluation, the energy, the step size, the linearisation, a summary).
// Prints "identical" when the two end bit for bit alike, contact history
// included, else the largest difference of a position.
int untouched(gr::State s, long steps, double speed) {
  perturb(s, 2, 0.0, speed);
  gr::State a = s, b = s;
  gr::Integrator plain(a, gr::ForceConfig::of(a), gr::PistonLoad{}, gr::PistonFreedom{});
  plain.run(steps);
  gr::Integrator looked_at(b, gr::ForceConfig::of(b), gr::PistonLoad{}, gr::PistonFreedom{});
  double sink = 0.0;
  for (long k = 0; k < steps; ++k) {
    looked_at.step();
    sink += gr::frame_of(b).force[0] + looked_at.total_energy() + gr::contact_period(b, 0.0);
    if (k % 50 == 0) sink += gr::linearise(b, false).stiffness.sum() + gr::summarise(b).mean_contact_force;
  }
  double worst = 0.0;
  for (size_t i = 0; i < s.size(); ++i) worst = std::max({worst, std::fabs(a.x[i] - b.x[i]), std::fabs(a.y[i] - b.y[i])});
  const bool same = worst == 0.0 && a.vx == b.vx && a.spin == b.spin && a.contacts.kept().pair == b.contacts.kept().pair &&
                    a.contacts.kept().wall[gr::bottom_wall] == b.contacts.kept().wall[gr::bottom_wall];
  size_t kept = a.contacts.kept().pair_i.size();
  std::printf("%s\t%.3g\t%zu\t%d\n", same ? "identical" : "different", worst, kept, std::isfinite(sink) ? 1 : 0);
  return 0;
}

// A synthetic frequency of a record: samples of f_t = top(t) and f_b =
// bottom(t) (y components; top first at each sample) over the record's
// cycles, the grains at rest where the state has them.
template <class Top, class Bottom>
gr::FrequencyRecord synthetic(const gr::DriveRecord& r, double w, Top top, Bottom bottom) {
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
    f.top_y.push_back(top(t));
    f.bottom_y.push_back(bottom(t));
    f.piston_x.push_back(0.0);
    f.piston_y.push_back(0.0);
    f.contacts.push_back(4.0);
  }
  f.mean_x = r.state.x;
  f.mean_y = r.state.y;
  f.max_displacement.assign(r.state.size(), 0.0);
  return f;
}

int tones(const std::string& in, const std::string& out, double w, double at, double pt, double ab, double pb) {
  gr::DriveRecord r;
  r.state = gr::load_state(in);
  r.complete = true;
  r.sweep.push_back(synthetic(
      r, w,
      [&](double t) { return 0.005 + at * std::sin(w * t + pt) + 0.3 * at * std::sin(2 * w * t) + 0.1 * at * std::cos(5 * w * t); },
      [&](double t) { return 0.004 + ab * std::sin(w * t + pb) + 0.2 * ab * std::sin(3 * w * t); }));
  gr::write_atomic(out, gr::record_image(r), true);
  return 0;
}

int boxcar(const std::string& in, const std::string& out, double w, long samples, const double (&t)[3], const double (&b)[3]) {
  gr::DriveRecord r;
  r.state = gr::load_state(in);
  r.complete = true;
  r.cycles = 40;
  r.samples_per_cycle = samples;
  // The mean of sin(k w t + p) over [t - h, t + h], h half a sample: sinc(k w h) sin(k w t + p).
  const double h = M_PI / w / static_cast<double>(samples);
  auto mean = [&](const double (&a)[3], const double (&phase)[3], double time) {
    double v = 0;
    for (int k = 1; k <= 3; ++k) v += a[k - 1] * std::sin(k * w * h) / (k * w * h) * std::sin(k * w * time + phase[k - 1]);
    return v;
  };
  const double pt[3] = {0, 0.4, 1.3}, pb[3] = {0.7, 2.1, 0.2};
  r.sweep.push_back(synthetic(r, w, [&](double time) { return mean(t, pt, time); }, [&](double time) { return mean(b, pb, time); }));
  gr::write_atomic(out, gr::record_image(r), true);
  return 0;
}

int noisy(const std::string& in, const std::string& out, double w0, double at, double ab, double sigma,
          unsigned long seed, long count, long cycles) {
  gr::DriveRecord r;
  r.state = gr::load_state(in);
  r.complete = true;
  r.cycles = cycles;
  r.samples_per_cycle = 16;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  for (long k = 0; k < count; ++k) {
    const double w = w0 * (1 + static_cast<double>(k) / 1000);
    r.sweep.push_back(synthetic(
        r, w, [&](double t) { return at * std::sin(w * t) + gsl_ran_gaussian(rng, sigma); },
        [&](double t) { return ab * std::sin(w * t + 0.7) + gsl_ran_gaussian(rng, sigma); }));
  }
  gsl_rng_free(rng);
  gr::write_atomic(out, gr::record_image(r), true);
  return 0;
}

int fits(const std::string& kind, unsigned long seed, long count, double scale, const std::string& table) {
  const bool peak = kind == "peak";
  if (!peak && kind != "power-law") throw gr::usage_error("fits", "peak or power-law, got '" + kind + "'");
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  gr::PeakFit truth;
  truth.omega0 = 0.0937;
  truth.half_left = truth.half_right = 0.009;
  truth.height = 12;
  truth.baseline = 0.8;
  for (long k = 0; k < count; ++k) {
    std::vector<double> x, y, sigma, stated;
    for (int i = 0; i < (peak ? 51 : 8); ++i) {
      x.push_back(peak ? 0.05 + 0.002 * i : 0.002 * std::pow(1.5, i));
      const double exact = peak ? gr::lorentzian(truth, x.back()) : 2.5 * std::pow(x.back(), 0.35);
      sigma.push_back(peak ? 0.1 + 0.03 * exact : exact * (0.01 + 0.005 * i));
      y.push_back(exact + gsl_ran_gaussian(rng, sigma.back()));
      stated.push_back(scale * sigma.back());
    }
    if (k == 0 && !table.empty()) {
      gr::Table t({{peak ? "omega" : "p", "", ""}, {peak ? "eta" : "omega0", "", ""},
                   {peak ? "eta_sem" : "omega0_err", "", ""}});
      for (size_t i = 0; i < x.size(); ++i) t.rows.push_back({x[i], y[i], stated[i]});
      gr::write_atomic(table, gr::format_tsv(t), false);
    }
    if (peak) {
      const gr::PeakFit f = gr::fit_peak(x, y, stated, "replica");
      std::printf("%.17g\t%.17g\t%.17g\t%.17g\n", f.omega0, f.omega0_err, f.width, f.width_err);
    } else {
      const gr::PowerLawFit f = gr::fit_power_law(x, y, stated, "replica");
      std::printf("%.17g\t%.17g\t%.17g\t%.17g\n", f.beta, f.beta_err, f.c, f.c_err);
    }
  }
  gsl_rng_free(rng);
  return 0;
}

// A record of one frequency at state `in` whose delta r_i are `delta` (the
// other series constant), written to `out`.
int one_frequency_record(const gr::DriveRecord& base, const std::vector<double>& delta, const std::string& out) {
  gr::DriveRecord r = base;
  r.complete = true;
  gr::FrequencyRecord f;
  f.omega = 0.1;
  f.steps_per_sample = 1;
  f.dt = 2 * M_PI / f.omega / static_cast<double>(r.samples_per_cycle);
  const size_t ns = static_cast<size_t>(r.cycles * r.samples_per_cycle);
  for (auto* v : {&f.top_x, &f.top_y, &f.bottom_x, &f.bottom_y, &f.piston_x, &f.piston_y, &f.contacts})
    v->assign(ns, 1.0);
  // The time base of the frequency, which readers check.
  for (size_t j = 0; j < ns; ++j) f.time.push_back((static_cast<double>(j) + 0.5) * f.dt);
  f.mean_x = r.state.x;
  f.mean_y = r.state.y;
  f.max_displacement = delta;
  r.sweep.push_back(f);
  gr::write_atomic(out, gr::record_image(r), true);
  return 0;
}

int bumps(const std::string& in, const std::string& out, double x1, double y1, double x2, double y2) {
  gr::DriveRecord r;
  r.state = gr::load_state(in);
  std::vector<double> delta;
  for (size_t i = 0; i < r.state.size(); ++i) {
    const double a = std::pow(r.state.x[i] - x1, 2) + std::pow(r.state.y[i] - y1, 2);
    const double b = std::pow(r.state.x[i] - x2, 2) + std::pow(r.state.y[i] - y2, 2);
    delta.push_back(0.01 + std::exp(-a / 8) + 0.7 * std::exp(-b / 8));
  }
  return one_frequency_record(r, delta, out);
}

// delta r_i = b(x_i) (1 + noise g_i): b a smooth field (0.01, rising to 0.02
// in a bump of width 5 at the box's middle), g_i standard normal (GSL's
// mt19937, seeded); then `count` grains, each more than 4 from the others
// and from the walls, raised by height * noise * b(x_i): known single-grain
// spots. Their mean positions go to standard output, one "x y" line each.
int spikes(const std::string& in, const std::string& out, unsigned long seed, double noise, int count, double height) {
  gr::DriveRecord r;
  r.state = gr::load_state(in);
  const auto& w = r.state.walls;
  const double xc = 0.5 * (w.left + w.right), yc = 0.5 * (w.bottom + r.state.piston.y);
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  std::vector<double> delta, field;
  for (size_t i = 0; i < r.state.size(); ++i) {
    const double d2 = std::pow(r.state.x[i] - xc, 2) + std::pow(r.state.y[i] - yc, 2);
    field.push_back(0.01 * (1 + std::exp(-d2 / 50)));
    // A displacement is not negative (readers refuse one that is): strong
    // noise (0.5: 2% of the grains below -1) is clipped at 0.
    delta.push_back(std::max(0.0, field.back() * (1 + noise * gsl_ran_gaussian(rng, 1.0))));
  }
  std::vector<size_t> chosen;
  for (size_t tries = 0; static_cast<int>(chosen.size()) < count && tries < 100000; ++tries) {
    const size_t i = gsl_rng_uniform_int(rng, r.state.size());
    const double x = r.state.x[i], y = r.state.y[i];
    bool apart = x - w.left > 4 && w.right - x > 4 && y - w.bottom > 4 && r.state.piston.y - y > 4;
    for (size_t j : chosen) apart = apart && std::hypot(x - r.state.x[j], y - r.state.y[j]) > 4;
    if (!apart) continue;
    chosen.push_back(i);
    delta[i] += height * noise * field[i];
    std::printf("%.17g %.17g\n", x, y);
  }
  gsl_rng_free(rng);
  if (static_cast<int>(chosen.size()) < count) return 1;
  return one_frequency_record(r, delta, out);
}

// The older layouts' text: a fixed-length ASCII string, NUL-padded.
void write_fixed_text(hid_t loc, const std::string& name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  H5Awrite(attr, type, padded.data());
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

herr_t collect_attribute(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}

// Rewrites the attributes of the object at loc, and of everything below
// it, as layout version had them.
void to_legacy(hid_t loc, const std::string& in, int version) {
  std::vector<std::string> names;
  H5Aiterate2(loc, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute, &names);
  const bool root = H5Aexists(loc, "format") > 0;
  for (const std::string& name : names) {
    const bool units = name == "units" || (name.size() > 6 && name.compare(name.size() - 6, 6, "_units") == 0);
    hid_t attr = H5Aopen(loc, name.c_str(), H5P_DEFAULT);
    hid_t type = H5Aget_type(attr);
    const H5T_class_t kind = H5Tget_class(type);
    H5Tclose(type);
    H5Aclose(attr);
    if (version >= 3) {  // version 3: a state's law not named (read as the paper's), a record's branches not kept
      if (name == "contact_law") H5Adelete(loc, name.c_str());
      if (root && name == "format_version") {
        H5Adelete(loc, name.c_str());
        gr::h5::write_count(loc, name, version);
      }
    } else if (units || name == "contact_law" ||
               (version < 2 && (name == "frequencies" || name == "input_digest" || name == "sweep_settings"))) {
      H5Adelete(loc, name.c_str());
    } else if (kind == H5T_STRING) {
      const std::string text = gr::h5::read_attr_string(loc, name, in);
      H5Adelete(loc, name.c_str());
      write_fixed_text(loc, name, text);
    } else if (kind == H5T_INTEGER && (version < 2 || (root && name == "format_version"))) {
      // Version 1 stored every count as a double.
      const double v = root && name == "format_version" ? version : gr::h5::read_attr_double(loc, name, in);
      H5Adelete(loc, name.c_str());
      if (version < 2) gr::h5::write_attr(loc, name, v);
      else gr::h5::write_count(loc, name, static_cast<long>(v));
    }
  }
  if (H5Iget_type(loc) != H5I_GROUP && H5Iget_type(loc) != H5I_FILE) return;
  H5G_info_t info;
  H5Gget_info(loc, &info);
  std::vector<std::string> children;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char buf[256];
    H5Lget_name_by_idx(loc, ".", H5_INDEX_NAME, H5_ITER_INC, k, buf, sizeof buf, H5P_DEFAULT);
    children.push_back(buf);
  }
  for (const std::string& child : children) {
    if (version < 4 && child == "contacts" && root &&
        gr::h5::read_attr_string(loc, "format", in) == gr::state_format) {  // a state's contact history, new in version 4
      H5Ldelete(loc, child.c_str(), H5P_DEFAULT);
      continue;
    }
    // /sweep/omega, new in version 3, and /sweep/branch, new in version 4
    if (((version < 3 && child == "omega") || (version < 4 && child == "branch")) && H5Aexists(loc, "omega") <= 0) {
      H5Ldelete(loc, child.c_str(), H5P_DEFAULT);
      continue;
    }
    hid_t object = H5Oopen(loc, child.c_str(), H5P_DEFAULT);
    to_legacy(object, in, version);
    H5Oclose(object);
  }
}

// The synthetic softening resonance of "duffing" (see the top of the file).
struct Duffing {
  double force;
  static constexpr double z = 0.1, kappa = 0.85;
  double g(double u, double w) const {
    const double b = 1 - kappa * u / (1 + u);
    return u * ((b - w * w) * (b - w * w) + 4 * z * z * w * w) - force * force;
  }
  // Every root u > 0 of g at w, rising.
  std::vector<double> roots(double w) const {
    std::vector<double> r;
    double a = 1e-14, ga = g(a, w);
    for (int i = 1; i <= 1500; ++i) {
      const double b = 1e-14 * std::pow(10.0, 18.0 * i / 1500.0), gb = g(b, w);
      if ((ga < 0) != (gb < 0)) {
        double lo = a, hi = b;
        for (int k = 0; k < 200; ++k) {
          const double m = 0.5 * (lo + hi);
          ((g(m, w) < 0) == (ga < 0) ? lo : hi) = m;
        }
        r.push_back(0.5 * (lo + hi));
      }
      a = b;
      ga = gb;
    }
    return r;
  }
  double up(double w) const { return roots(w).front(); }
  double down(double w) const { return roots(w).back(); }
  bool bistable(double w) const { return roots(w).size() >= 3; }
};

int duffing(const std::string& out, double force, double noise, unsigned long seed, long count) {
  const Duffing d{force};
  const double w0 = 0.02, lo = 0.4, hi = 1.6;
  // The bistable band [down, up], found on a fine scan, its edges bisected.
  double band_lo = NAN, band_hi = NAN;
  const int fine = 3000;
  auto at = [&](int i) { return lo + (hi - lo) * i / fine; };
  auto edge = [&](double a, double b) {
    const bool in_a = d.bistable(a);
    for (int k = 0; k < 60; ++k) {
      const double m = 0.5 * (a + b);
      (d.bistable(m) == in_a ? a : b) = m;
    }
    return 0.5 * (a + b);
  };
  for (int i = 0; i < fine; ++i) {
    const bool now = d.bistable(at(i)), next = d.bistable(at(i + 1));
    if (!now && next) band_lo = edge(at(i), at(i + 1));
    if (now && !next) band_hi = edge(at(i), at(i + 1));
  }
  // The top of the upper branch (the down sweep's curve), and the area
  // between the branches over the band.
  double top = lo, top_u = 0;
  for (int i = 0; i <= fine; ++i)
    if (d.down(at(i)) > top_u) {
      top_u = d.down(at(i));
      top = at(i);
    }
  for (double step = (hi - lo) / fine; step > 1e-12; step /= 2)
    for (double c : {top - step, top + step})
      if (d.down(c) > top_u) {
        top_u = d.down(c);
        top = c;
      }
  double area = 0;
  if (std::isfinite(band_lo)) {
    const int m = 20000;
    for (int i = 0; i <= m; ++i) {
      const double w = band_lo + (band_hi - band_lo) * i / m;
      const std::vector<double> r = d.roots(w);
      area += (i == 0 || i == m ? 0.5 : 1.0) * (r.back() - r.front()) * (band_hi - band_lo) / m;
    }
  }
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  gr::Table t({{"omega", "rad/t0", ""}, {"eta", "1", ""}, {"eta_sem", "1", ""}, {"branch", "1", ""},
               {"amplitude", "f0", ""}, {"p", "f0", ""}});
  double best[2] = {0, 0}, where[2] = {0, 0};
  for (int b = 0; b < 2; ++b)
    for (long k = 0; k < count; ++k) {
      const double w = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(count - 1);
      const double eta = (b == 0 ? d.up(w) : d.down(w)) / (force * force);
      if (eta > best[b]) {
        best[b] = eta;
        where[b] = w0 * w;
      }
      t.add({{"omega", w0 * w}, {"eta", eta * (1 + noise * gsl_ran_gaussian(rng.get(), 1.0))}, {"eta_sem", noise * eta},
             {"branch", b == 0 ? 1.0 : -1.0}, {"amplitude", force}, {"p", 0.0}});
    }
  t.add_history({"gr-probe duffing " + std::to_string(force) + " " + std::to_string(noise)});
  gr::write_atomic(out, gr::format_tsv(t), false);
  std::printf("omega_up\tomega_down\tomega_top\tarea\tmax_up\tmax_down\tspacing\n%.12g\t%.12g\t%.12g\t%.12g\t%.12g\t%.12g\t%.12g\n",
              w0 * band_hi, w0 * band_lo, w0 * top, w0 * area / (force * force), where[0], where[1],
              w0 * (hi - lo) / static_cast<double>(count - 1));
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
  } else if (what == "legacy") {
    to_legacy(file, in, std::atoi(a.c_str()));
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

// The generalised forces on every coordinate of lib/linear/linearise (grains' x, y,
// angle; piston y, and x when shearing) and the measured component of the
// grains' force on the top and bottom walls.
struct Generalised {
  std::vector<double> q;
  double top = 0.0, bottom = 0.0;
};

// Coordinate `moved` of s was moved by shift from where the state's contact
// history holds: under a law with history the evaluation advances a copy
// of it by that motion, as a step would (a one-off evaluation never does).
Generalised generalised(const gr::State& s, const gr::Linearised& L, bool damped, int moved, double shift) {
  gr::ForceConfig config = gr::ForceConfig::of(s);
  if (!damped) config = config.conservative();
  gr::Neighbours nl(0.0);
  nl.build(s, true);
  gr::Forces f;
  const gr::ForceField field(s, config);
  if (field.keeps_history() && moved >= 0) {
    gr::State step = s;
    gr::fit_history(step.contacts, config.law);
    nl.align(step.contacts);
    std::vector<double> u(3 * s.size(), 0.0);
    double piston_x = 0.0;
    if (moved == L.piston_x) piston_x = shift;
    else if (moved < static_cast<int>(3 * s.size())) u[static_cast<size_t>(moved)] = shift;
    std::vector<double> ux(s.size()), uy(s.size()), turn(s.size());
    for (size_t i = 0; i < s.size(); ++i) {
      ux[i] = u[3 * i];
      uy[i] = u[3 * i + 1];
      turn[i] = u[3 * i + 2];
    }
    field.compute(step, nl, f, gr::Motion{ux.data(), uy.data(), turn.data(), 1.0, piston_x, 0.0});
  } else {
    field.compute(s, nl, f);
  }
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
      const Generalised plus = generalised(s, L, velocity, velocity ? -1 : a, h);
      x = x0 - h;
      const Generalised minus = generalised(s, L, velocity, velocity ? -1 : a, -h);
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

// The library's gr-softspots, for a test to hold against the tool.
int softspot_selection(const std::string& path, const std::string& criterion, double level) {
  gr::SoftSpotSettings s;
  if (criterion == "threshold") s.criterion = gr::SpotCriterion::threshold;
  else if (criterion == "prominence") s.criterion = gr::SpotCriterion::prominence;
  else if (criterion == "outliers") s.criterion = gr::SpotCriterion::outliers;
  else if (criterion != "sigmas") throw gr::usage_error(criterion, "not a criterion");
  s.level = level;
  const gr::SoftSpotSelection found = gr::select_soft_spots(gr::load_record(path), s, path);
  std::cout << gr::format_tsv(found.spot_table) << "# frequency " << found.index << ": " << found.criterion << "\n";
  return 0;
}

// The library's gr-fit, for a test to hold against the tool.
int fit_table(const std::string& mode, const std::string& path, const std::string& x, const std::string& y) {
  gr::FitSettings s;
  if (mode == "jumps") s.mode = gr::FitMode::jumps;
  else if (mode == "hysteresis") s.mode = gr::FitMode::hysteresis;
  else if (mode == "power-law") s.mode = gr::FitMode::power_law;
  else if (mode != "peak") throw gr::usage_error(mode, "not a mode of gr-fit");
  if (!x.empty()) s.x = x;
  if (!y.empty()) s.y = y;
  const gr::FitResult r = gr::fit_table(gr::read_table(path, "gr-probe"), s, path, [](const std::string&) {});
  std::cout << gr::format_tsv(r.table);
  return 0;
}

// The library's gr-drive, for a test to hold against the tool.
int drive_run(const std::string& in, const std::string& out, const std::string& omegas, bool updown) {
  gr::DriveRunSettings s;
  s.sweep.omegas = gr::parse_frequencies(omegas);
  s.sweep.transient = 1;
  s.sweep.cycles = 2;
  s.sweep.samples = 8;
  s.sweep.amplitude = 0.025;
  if (updown) s.direction = gr::Direction::updown;
  s.input = in;
  s.output = out;
  s.checkpoint = out + ".partial";
  s.quiet = true;
  gr::run_drive(s, gr::load_state(in), "gr-probe drive-run", "gr-probe");
  return 0;
}

int main(int argc, char** argv) {
  try {
    const std::string what = argc > 2 ? argv[1] : "";
    if (what == "softspot-selection" && argc == 5) return softspot_selection(argv[2], argv[3], std::atof(argv[4]));
    if (what == "fit-table" && (argc == 4 || argc == 6))
      return fit_table(argv[2], argv[3], argc == 6 ? argv[4] : "", argc == 6 ? argv[5] : "");
    if (what == "drive-run" && (argc == 5 || (argc == 6 && std::string(argv[5]) == "updown")))
      return drive_run(argv[2], argv[3], argv[4], argc == 6);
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
    if (what == "boxcar" && argc == 12) {
      const double t[3] = {std::atof(argv[6]), std::atof(argv[7]), std::atof(argv[8])},
                   b[3] = {std::atof(argv[9]), std::atof(argv[10]), std::atof(argv[11])};
      return boxcar(argv[2], argv[3], std::atof(argv[4]), std::atol(argv[5]), t, b);
    }
    if (what == "noisy" && argc == 11)
      return noisy(argv[2], argv[3], std::atof(argv[4]), std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7]),
                   std::strtoul(argv[8], nullptr, 10), std::atol(argv[9]), std::atol(argv[10]));
    if (what == "fits" && (argc == 6 || argc == 7))
      return fits(argv[2], std::strtoul(argv[3], nullptr, 10), std::atol(argv[4]), std::atof(argv[5]),
                  argc == 7 ? argv[6] : "");
    if (what == "duffing" && argc == 7)
      return duffing(argv[2], std::atof(argv[3]), std::atof(argv[4]), std::strtoul(argv[5], nullptr, 10), std::atol(argv[6]));
    if (what == "spikes" && argc == 8)
      return spikes(argv[2], argv[3], std::strtoul(argv[4], nullptr, 10), std::atof(argv[5]), std::atoi(argv[6]),
                    std::atof(argv[7]));
    if (what == "bumps" && argc == 8)
      return bumps(argv[2], argv[3], std::atof(argv[4]), std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7]));
    if (what == "damage" && (argc == 6 || argc == 7))
      return damage(argv[2], argv[3], argv[4], argv[5], argc == 7 ? argv[6] : "");
    if (what == "relax" && argc >= 6 && argc <= 8) {
      const bool fallback = argc >= 7 && std::string(argv[6]) == "fallback";
      const int last = fallback ? 7 : 6;
      if (argc > last + 1) throw std::invalid_argument("relax: too many arguments");
      return relax_from(gr::load_state(argv[2]), std::atof(argv[3]), std::atof(argv[4]), std::atol(argv[5]), fallback,
                        argc == last + 1 ? std::atol(argv[last]) : 0);
    }
    if (what == "steps" && argc >= 4 && argc <= 8 && argc != 5)
      return time_steps(gr::load_state(argv[2]), std::atol(argv[3]), argc >= 6 ? std::atof(argv[4]) : 0.0,
                        argc >= 6 ? std::atof(argv[5]) : 0.0, argc >= 7 ? std::atol(argv[6]) : -1,
                        argc == 8 ? std::atof(argv[7]) : gr::default_skin);
    if (what == "skin" && argc == 8)
      return skin_run(gr::load_state(argv[2]), std::atol(argv[3]), std::atof(argv[4]), std::atof(argv[5]),
                      std::atof(argv[6]), std::atof(argv[7]));
    if (what == "forces" && (argc == 6 || argc == 7))
      return forces(gr::load_state(argv[2]), std::strtoul(argv[3], nullptr, 10), std::atof(argv[4]),
                    std::atof(argv[5]), argc == 7 ? argv[6] : "");
    if (what == "jacobian" && argc == 4) return jacobian(gr::load_state(argv[2]), argv[3]);
    if (what == "slide" && argc == 7)
      return slide(gr::load_state(argv[2]), std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]), argv[6]);
    if (what == "stepped" && (argc == 7 || (argc == 8 && std::string(argv[7]) == "blocks")))
      return stepped(gr::load_state(argv[2]), std::atol(argv[3]), std::strtoul(argv[4], nullptr, 10),
                     std::atof(argv[5]), argv[6], argc == 8);
    if (what == "untouched" && argc == 5)
      return untouched(gr::load_state(argv[2]), std::atol(argv[3]), std::atof(argv[4]));
    std::cerr << "usage: see the comment at the top of tests/probe.cpp\n";
    return 2;
  } catch (const gr::Error& e) {
    std::cerr << "gr-probe: " << e.subject() << ": " << e.what() << "\n";
    return e.code();
  }
}
