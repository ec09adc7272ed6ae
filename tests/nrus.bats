#!/usr/bin/env bats
# The experimentalists' analysis (issue 19): the dynamic strain and stress,
# gr-nrus against a grain whose backbone is known and against laws it must
# recover, resonance tracking (gr-track) against a sweep's readout,
# conditioning and recovery (gr-recover), and make nrus PRESET=tiny.
load helpers

# One grain of diameter 1 between the bottom wall and a light piston
# (mass 0.01), loaded to p = 0.005: a preloaded Hertz oscillator (gr-nrus(1),
# ONE GRAIN BETWEEN THE WALLS).
one_grain() {
  printf 'x\ty\tdiameter\n0.6\t0.5\t1\n' > one.tsv
  gr-pack -q --import one.tsv --box 0,1.2,0,0.999 --piston-mass 0.01 -o packed.h5
  gr-load -q -p 0.005 packed.h5 --report loaded.tsv -o loaded.h5
}

# The amplitudes of the analytic test: a reference at 1e-5 (its own shift,
# 2e-7, below the errors) and four giving overlap amplitudes X / delta0 of
# 0.04 to 0.17, where the next order of the backbone adds at most 0.7% to
# the coefficient and the response is single valued.
GRAIN_AMPLITUDES="0.00001 0.0002 0.0004 0.0006 0.0008"
# The sweeps about the peak (it moves from 1.5415 to 1.5397): 40 transient
# cycles (the ring-down of Q = 15.5 leaves 3e-4 of a step's change) and 4
# steps a sample (the light piston's own contact frequency needs them:
# omega_0 moved by 4e-4 between 1 and 4 steps, by 3e-5 between 4 and 8).
GRAIN_SWEEP="--omega 1.532:1.550:10 --transient 40 --steps-per-sample 4"

setup_file() {
  cd "$BATS_FILE_TMPDIR" || return 1
  one_grain
  [ -z "${GR_MAKEFLAGS:-}" ] || return 0  # the sweeps in the plain pass only (plain_pass_only below)
  for a in $GRAIN_AMPLITUDES; do
    gr-drive -q -A "$a" $GRAIN_SWEEP loaded.h5 -o "sweep-$a.h5"
    gr-spectrum -q "sweep-$a.h5" -o "eta-$a.tsv"
    gr-fit -q --peak --readout local "eta-$a.tsv" -o "peak-$a.tsv"
  done
}

# The NRUS coefficient of the grain: alpha2 = (1/6) (H / delta0)^2, H the
# column's height (the piston's height), delta0 = (p / g)^(2/3) its preload.
grain_alpha2() {
  awk -v h="$(col "$BATS_FILE_TMPDIR/loaded.tsv" height)" 'BEGIN { d0 = (0.005 / 10) ^ (2 / 3); print (h / d0) ^ 2 / 6 }'
}

@test "one grain between the walls comes to rest under the load: the bottom carries p, the overlap is (p / g)^(2/3)" {
  one_grain
  close_to "$(col loaded.tsv bottom_force)" 0.005 2e-4
  close_to "$(col loaded.tsv piston_force)" 0.005 2e-4
  # The image grain's overlap 2 (R - d) carries p by g delta^(3/2).
  close_to "$(col loaded.tsv max_overlap)" "$(awk 'BEGIN { print (0.005 / 10) ^ (2 / 3) }')" 2e-4
  [ "$(col loaded.tsv mean_z)" = 0 ]
}

@test "epsilon and stress are the drive lines of the piston's position and the bottom force, as numpy reads them from the record" {
  gr-drive -q -A 0.0005 --omega 1.52,1.54 --cycles 20 --transient 5 --samples 32 --steps-per-sample 8 "$BATS_FILE_TMPDIR/loaded.h5" -o r.h5
  gr-spectrum -q r.h5 -o eta.tsv
  /usr/bin/python3 - r.h5 > numpy.tsv <<'EOF'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
left, right, bottom = (f["state/walls"].attrs[k] for k in ("left", "right", "bottom"))
cycles, samples = int(f.attrs["measured_cycles"]), int(f.attrs["samples_per_cycle"])
for k in range(len(f["sweep/omega"])):
    g = f["sweep/%04d" % k]
    y, fb = g["piston"][:, 1], g["bottom_force"][:, 1]
    line = lambda s: 2 * abs(np.fft.rfft(s)[cycles]) / len(s)   # a sine's amplitude in its bin
    x = np.pi / samples                                          # the box-car of the sample means
    print("%.12g\t%.12g" % (line(y) / (y.mean() - bottom), line(fb) / (np.sin(x) / x) / (right - left)))
EOF
  for row in 1 2; do
    close_to "$(col eta.tsv epsilon $row)" "$(sed -n ${row}p numpy.tsv | cut -f1)" 1e-9
    close_to "$(col eta.tsv stress $row)" "$(sed -n ${row}p numpy.tsv | cut -f2)" 1e-9
  done
  # And the sizes are the physics': the grain's overlap swings by X = 2 epsilon H (the piston follows the grain), and
  # the bottom force's amplitude is k X, k = 1.5 g delta0^(1/2) the stiffness of the bottom contact (to 1 / Q^2).
  awk -v e="$(col eta.tsv epsilon 2)" -v h="$(col "$BATS_FILE_TMPDIR/loaded.tsv" height)" -v s="$(col eta.tsv stress 2)" \
    'BEGIN { d0 = (0.005 / 10) ^ (2 / 3); k = 1.5 * 10 * sqrt(d0); X = 2 * e * h; F = s * 1.2
      r = X * k / F; if (r < 0.97 || r > 1.03) { print "X k / F_b = " r > "/dev/stderr"; exit 1 } }'
}

@test "the linear response's epsilon and stress are those a drive of A = 1e-5 gives" {
  gr-drive -q -A 0.00001 --omega 1.50,1.54,1.58 --transient 40 --steps-per-sample 4 "$BATS_FILE_TMPDIR/loaded.h5" -o r.h5
  gr-spectrum -q r.h5 -o driven.tsv
  gr-modes -q --response -A 0.00001 --omega 1.50,1.54,1.58 "$BATS_FILE_TMPDIR/loaded.h5" -o linear.tsv
  for row in 1 2 3; do
    close_to "$(col driven.tsv epsilon $row)" "$(col linear.tsv epsilon $row)" 3e-3
    close_to "$(col driven.tsv stress $row)" "$(col linear.tsv stress $row)" 3e-3
  done
}

@test "gr-fit --peak writes the phase, epsilon and stress at omega0: a measured row's own at max, interpolated between rows otherwise" {
  printf 'omega\teta\tphase\tepsilon\tstress\n1\t1\t3.0\t0.1\t1\n2\t5\t2.0\t0.3\t3\n3\t4\t-3.0\t0.2\t2\n4\t1\t-2.5\t0.1\t1\n' > t.tsv
  gr-fit -q --peak t.tsv -o max.tsv
  [ "$(col max.tsv omega0)" = 2 ] && [ "$(col max.tsv epsilon)" = 0.3 ] && [ "$(col max.tsv stress)" = 3 ] && [ "$(col max.tsv phase)" = 2 ]
  gr-fit -q --peak --readout local t.tsv -o local.tsv
  # The vertex of the parabola through (1, 1), (2, 5), (3, 4): 2.3.
  close_to "$(col local.tsv omega0)" 2.3 1e-12
  close_to "$(col local.tsv epsilon)" 0.27 1e-12
  # The phase the shorter way round, from 2.0 towards -3.0 = 3.28: 2.0 + 0.3 (3.28 - 2.0) = 2.385.
  close_to "$(col local.tsv phase)" "$(awk 'BEGIN { printf "%.15g", 2.0 + 0.3 * (2 * atan2(0, -1) - 5.0) }')" 1e-10
}

@test "analytic: one grain's softening has slope 2 and alpha2 = (1/6) (H / delta0)^2, from the sweeps and gr-nrus; a wrong coefficient fails" {
  plain_pass_only "25 single-grain sweeps of 900 cycles; the analysis is tested sanitized below"
  gr-nrus "$BATS_FILE_TMPDIR"/peak-*.tsv --fit fit.tsv -o shift.tsv
  truth=$(grain_alpha2)
  alpha2=$(col fit.tsv alpha2)
  slope=$(col fit.tsv slope)
  err=$(col fit.tsv slope_err)
  echo "alpha2 $alpha2 +- $(col fit.tsv alpha2_err) against $truth; slope $slope +- $err" >&2
  [ "$(col fit.tsv points)" = 4 ]
  close_to "$alpha2" "$truth" 0.05
  awk -v s="$slope" -v e="$err" 'BEGIN { d = s - 2; exit !(d * d <= e * e && e < 0.05) }'
  # Softening throughout, and the reference is the smallest amplitude's row.
  [ "$(column shift.tsv used | tr '\n' ' ')" = "0 1 1 1 1 " ] && [ "$(col shift.tsv reference)" = 1 ]
  # The check fails for a wrong coefficient: the Duffing term alone (-1/64, no a2^2 term: 3/8 of it) and 1/24
  # taken 8% too large or too small (what a coefficient of 1/22 or 1/26 would give).
  for wrong in $(awk -v t="$truth" 'BEGIN { print t * 3 / 8, t * 24 / 22, t * 24 / 26 }'); do
    run close_to "$alpha2" "$wrong" 0.05
    [ "$status" -ne 0 ]
  done
}

@test "analytic: the same grain tracked at fixed phase (gr-track) gives the same alpha2, and its tracking meets the sweeps' peaks" {
  # The phase to hold: the linear response's at its peak, read as the sweeps are (local readout).
  gr-modes -q --response -A 0.00001 --omega 1.52:1.56:21 "$BATS_FILE_TMPDIR/loaded.h5" | gr-fit -q --peak --readout local -o linear.tsv
  gr-track -q -A "$(echo $GRAIN_AMPLITUDES | tr ' ' ,)" --omega 1.54 --phase "$(col linear.tsv phase)" --transient 40 \
    --steps-per-sample 4 --tolerance 1e-5 "$BATS_FILE_TMPDIR/loaded.h5" --steps steps.tsv -o tracked.tsv
  [ "$(column tracked.tsv converged | sort -u)" = 1 ]
  gr-nrus -q tracked.tsv --fit fit.tsv -o shift.tsv
  close_to "$(col fit.tsv alpha2)" "$(grain_alpha2)" 0.05
  # The next order of the backbone (a factor 1 + 0.23 (X / delta0)^2) steepens the slope by less than 0.013 here;
  # the tracking's errors are small enough to see it, so the check is against that bound, not its error.
  awk -v s="$(col fit.tsv slope)" 'BEGIN { exit !(s > 2 && s < 2.013) }'
  [ -n "${GR_MAKEFLAGS:-}" ] && return 0
  # The tracked omega0 and the sweeps' local readout, amplitude by amplitude, within two combined errors and
  # 3e-5 of omega0: the tracking holds the phase of the linear response's eta peak, the sweeps read the driven eta
  # peak off a parabola through grid points 0.13% apart, and the two lie up to 1.8e-5 apart (at A = 1e-5).
  k=0
  for a in $GRAIN_AMPLITUDES; do
    k=$((k + 1))
    awk -v w="$(col tracked.tsv omega0 $k)" -v e="$(col tracked.tsv omega0_err $k)" \
      -v W="$(col "$BATS_FILE_TMPDIR/peak-$a.tsv" omega0)" -v E="$(col "$BATS_FILE_TMPDIR/peak-$a.tsv" omega0_err)" \
      'BEGIN { d = w - W; if (d < 0) d = -d; s = sqrt(e * e + E * E)
        if (d > 2 * s + 3e-5 * W) { print "A '$a': " w " against " W " +- " s > "/dev/stderr"; exit 1 } }'
  done
  # What it cost: a few steps of 60 cycles each, against the 10 x 90 of a sweep.
  for c in $(column tracked.tsv cycles); do [ "$c" -le 360 ]; done
}

@test "tracking a packing at the phase of a sweep's peak finds that peak within their errors (40 grains, A = 0.001)" {
  gr-pack -q -n 40 --seed 1 | gr-load -q -p 0.005 -o l.h5
  gr-drive -q -A 0.001 --omega 0.15:0.20:11 l.h5 -o s.h5
  gr-spectrum -q s.h5 | gr-fit -q --peak --readout local -o peak.tsv
  gr-track -q -A 0.001 --phase "$(col peak.tsv phase)" l.h5 -o tracked.tsv
  awk -v w="$(col tracked.tsv omega0)" -v e="$(col tracked.tsv omega0_err)" -v W="$(col peak.tsv omega0)" -v E="$(col peak.tsv omega0_err)" \
    'BEGIN { d = w - W; s = sqrt(e * e + E * E); print w, W, d / s > "/dev/stderr"; exit !(d * d <= 4 * s * s && s < 0.003 * W) }'
  # With --phase auto the linear response's peak and phase; the history says what they were.
  gr-track -A 0.001 l.h5 -o auto.tsv 2> err.txt
  grep -q "the linear response's peak: omega0 .*, phase .*; --omega auto starts there; --phase auto holds it" err.txt
  grep -q "^# gr-track .*the linear response's peak" auto.tsv
}

@test "gr-track: a tracking that does not converge writes omega0 nan and converged 0, says so, and the run goes on" {
  gr-pack -q -n 40 --seed 1 | gr-load -q -p 0.005 -o l.h5
  run gr-track -A 0.001,0.002 --omega 0.12 --max-steps 1 l.h5 -o t.tsv
  assert_success
  assert_line --partial "A = 0.001: not converged: the frequency still moved by more than 0.001 of itself after 1 steps"
  [ "$(column t.tsv converged | tr '\n' ' ')" = "0 0 " ] && [ "$(col t.tsv omega0)" = nan ]
  fails 2 "^gr-track: --amplitude: amplitudes must be positive, got 0$" gr-track -A 0.001,0 l.h5
  fails 2 "^gr-track: --cycles: must be at least twice --blocks \(5\)" gr-track --cycles 8 l.h5
  fails 2 "^gr-track: --phase: must be a number or auto, got 'x'$" gr-track --phase x l.h5
}

# Shifts of a known law -shift = c eps^s as peak tables, each shift with a
# Gaussian error of 1% of itself drawn (seeded) and stated.
law_tables() {  # SLOPE C [KNOT SLOPE2]
  awk -v s="$1" -v c="$2" -v k="${3:-0}" -v s2="${4:-0}" 'BEGIN { srand(7); w0 = 1.0
    for (i = 0; i < 9; i++) { a = 0.001 * 2 ^ i; e = 1e-5 * 2 ^ i
      soft = (k > 0 && e > k) ? c * k ^ s * (e / k) ^ s2 : c * e ^ s
      if (i == 0) soft = 0
      g = sqrt(-2 * log(1 - rand())) * cos(2 * atan2(0, -1) * rand())
      f = sprintf("law-%02d.tsv", i)
      printf "omega0\tomega0_err\tamplitude\tp\tepsilon\n%.12g\t%.6g\t%s\t0.005\t%.6g\n", w0 * (1 - soft * (1 + 0.01 * g)), 0.01 * soft * w0 + 1e-9, a, e > f } }'
}

@test "gr-nrus recovers a law's slope and coefficients, and a crossover where the slope changes, and none where it does not" {
  law_tables 1 30
  gr-nrus -q law-*.tsv --fit fit.tsv -o shift.tsv
  # Within 3 errors (the draws make the truth a 3-sigma event at worst), the errors those of 1%.
  awk -v s="$(col fit.tsv slope)" -v e="$(col fit.tsv slope_err)" 'BEGIN { exit !((s - 1) ^ 2 <= 9 * e * e && e < 0.02) }'
  awk -v s="$(col fit.tsv alpha)" -v e="$(col fit.tsv alpha_err)" 'BEGIN { exit !((s - 30) ^ 2 <= 9 * e * e && e < 0.3) }'
  less_than 3 "$(col fit.tsv alpha2_chi2_dof)"
  [ "$(col fit.tsv crossover)" = nan ] && less_than 0.01 "$(col fit.tsv crossover_prob)"
  [ "$(col fit.tsv points)" = 8 ] && [ "$(col fit.tsv p)" = 0.005 ]
  # Slope 2 up to epsilon = 2e-4, slope 1 above: the crossover near 2e-4, both slopes.
  rm law-*.tsv
  law_tables 2 1e5 2e-4 1
  gr-nrus -q law-*.tsv --fit fit.tsv -o shift.tsv
  close_to "$(col fit.tsv crossover)" 2e-4 0.1
  close_to "$(col fit.tsv slope_low)" 2 0.02 && close_to "$(col fit.tsv slope_high)" 1 0.02
  less_than "$(col fit.tsv crossover_prob)" 0.001
  less_than 0 "$(col fit.tsv crossover_err)"
}

@test "gr-nrus: the reference's error enters every fit's error; a reference table; rows of nan stay; what it refuses" {
  law_tables 2 1e5
  gr-nrus -q law-*.tsv --fit fit.tsv -o shift.tsv
  # Against a reference 1e-4 higher, every row softens by 1e-4 more, the smallest amplitude's too: the slope
  # flattens (an independent check of the sign), and no row is the reference.
  printf 'omega0\tomega0_err\n1.0001\t0.00002\n' > ref.tsv
  gr-nrus -q --reference ref.tsv law-*.tsv --fit high.tsv -o high-shift.tsv
  less_than "$(col high.tsv slope)" "$(col fit.tsv slope)"
  [ "$(column high-shift.tsv reference | sort -u)" = 0 ] && [ "$(col high.tsv points)" = 9 ]
  # The reference's error of 2e-5 moves the slope by more than the points' own errors do.
  printf 'omega0\tomega0_err\n1.0\t0\n' > exact.tsv
  gr-nrus -q --reference exact.tsv law-0[1-8].tsv --fit exact-fit.tsv -o exact-shift.tsv
  printf 'omega0\tomega0_err\n1.0\t0.00002\n' > loose.tsv
  gr-nrus -q --reference loose.tsv law-0[1-8].tsv --fit loose-fit.tsv -o loose-shift.tsv
  less_than "$(col exact-fit.tsv slope_err)" "$(col loose-fit.tsv slope_err)"
  close_to "$(col exact-fit.tsv slope)" "$(col loose-fit.tsv slope)" 1e-12
  # A row without a resonance stays as nan.
  printf 'omega0\tomega0_err\tamplitude\tp\tepsilon\nnan\tnan\t0.7\t0.005\tnan\n' > none.tsv
  run gr-nrus law-*.tsv none.tsv -o with-nan.tsv
  assert_success
  assert_output --partial "none.tsv: A = 0.7: no omega0; a row of nan"
  [ "$(rows with-nan.tsv)" = 10 ] && [ "$(col with-nan.tsv shift 10)" = nan ] && [ "$(col with-nan.tsv used 10)" = 0 ]
  # Refused: a missing column, two loads, both branches, one row, a bad --branch.
  printf 'omega0\tamplitude\n1\t0.1\n' > bad.tsv
  fails 1 "^gr-nrus: bad.tsv: .*omega0_err" gr-nrus bad.tsv
  sed 's/\t0.005\t/\t0.010\t/' law-03.tsv > other-p.tsv
  fails 1 "^gr-nrus: input: rows of different p: one packing at one load at a time$" gr-nrus law-0[1-2].tsv other-p.tsv
  printf 'omega0\tomega0_err\tamplitude\tepsilon\tbranch\n1\t0.1\t0.1\t0.1\t1\n1\t0.1\t0.1\t0.1\t-1\n' > both.tsv
  fails 1 "^gr-nrus: both.tsv: holds rows of both branches: give --branch up or down$" gr-nrus both.tsv
  fails 1 "^gr-nrus: input: 1 rows with omega0: at least 2 are needed$" gr-nrus law-03.tsv
  fails 2 "^gr-nrus: --branch: must be up or down, got 'x'$" gr-nrus --branch x law-03.tsv
  fails 2 "gr-nrus: .*ref.tsv" gr-nrus --reference ref.tsv law-03.tsv law-04.tsv -o ref.tsv
}

@test "gr-recover: a conditioning as weak as the probe leaves omega0 where it was; the first probe is gr-track's" {
  gr-pack -q -n 40 --seed 1 | gr-load -q -p 0.005 -o l.h5
  gr-recover -q -A 0.001 --condition-amplitude 0.001 --wait 100,3000 l.h5 -o weak.tsv
  for row in 1 2; do
    [ "$(col weak.tsv converged $row)" = 1 ]
    awk -v s="$(col weak.tsv shift $row)" -v e="$(col weak.tsv shift_err $row)" 'BEGIN { exit !(s * s <= 9 * e * e && e > 0) }'
  done
  # The probe of the input state is a tracking of it: the same numbers as gr-track's.
  gr-track -q -A 0.001 l.h5 -o tracked.tsv
  [ "$(col weak.tsv omega0_before)" = "$(col tracked.tsv omega0)" ]
  [ "$(col weak.tsv wait 2)" = 3000 ] && less_than 0 "$(col weak.tsv probe_time)"
  fails 2 "^gr-recover: --wait: the waiting times must rise, but 10 follows 100$" gr-recover --wait 100,10 l.h5
  fails 2 "^gr-recover: --condition-omega: must be a positive number or auto, got '-1'$" gr-recover --condition-omega -1 l.h5
}

@test "gr-track and gr-recover: SIGINT and SIGTERM end the run at once, exit 130 and 143, writing nothing" {
  gr-pack -q -n 40 --seed 1 | gr-load -q -p 0.005 -o l.h5
  for sig in INT TERM; do
    for cmd in "gr-track -q -A 0.001 --omega 0.17 --phase 1.6 --transient 1000000 l.h5 -o out.tsv" \
               "gr-recover -q -A 0.001 --wait 1e9 --omega 0.17 --phase 1.6 l.h5 -o out.tsv"; do
      $cmd &
      pid=$!
      sleep 1
      kill -s $sig $pid
      status=0
      wait $pid || status=$?
      [ "$status" -eq $([ $sig = INT ] && echo 130 || echo 143) ] || { echo "$cmd: exit $status on $sig" >&2; false; }
      [ ! -e out.tsv ]
    done
  done
  only_files l.h5
}

@test "make nrus PRESET=tiny: the figure, each packing's shifts and fits, the tracking, the recovery, and their ensembles" {
  plain_pass_only "the study runs the tools the other tests run sanitized"
  out="$BATS_TEST_TMPDIR/out"
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} nrus PRESET=tiny SEEDS="1 2" STUDY="$out" -j2 > make.log 2>&1 || { cat make.log >&2; false; }
  [ "$(head -c 8 "$out/nrus/nrus.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]
  [ "$(head -c 5 "$out/nrus/nrus.pdf")" = "%PDF-" ]
  for s in 1 2; do for p in 0.005 0.010; do
    [ "$(header "$out/nrus/s$s/shift-$p.tsv")" = "amplitude epsilon stress omega0 omega0_err shift shift_err reference used p" ]
    [ "$(rows "$out/nrus/s$s/shift-$p.tsv")" = 4 ] && [ "$(rows "$out/nrus/s$s/fit-$p.tsv")" = 1 ]
    header "$out/nrus/s$s/peak-$p-0.005.tsv" | grep -q ' epsilon stress$'
    grep -q '^# gr-fit .*--readout local' "$out/nrus/s$s/peak-$p-0.005.tsv"
    [ "$(rows "$out/nrus/s$s/tracked-$p.tsv")" = 4 ] && [ "$(rows "$out/nrus/s$s/agree-$p.tsv")" = 4 ]
  done; done
  [ "$(header "$out/nrus/nrus-sweep-0.005.tsv")" = "p slope slope_err alpha alpha_err alpha2 alpha2_err packings" ]
  [ "$(col "$out/nrus/nrus-track-0.010.tsv" p)" = 0.010 ]
  # The ensemble of the recovery: each wait's mean shift over the two packings.
  [ "$(column "$out/nrus/recovery.tsv" wait | tr '\n' ' ')" = "100 10000 " ]
  awk -v a="$(col "$out/nrus/s1/recovery.tsv" shift)" -v b="$(col "$out/nrus/s2/recovery.tsv" shift)" \
    -v m="$(col "$out/nrus/recovery.tsv" shift_mean)" 'BEGIN { d = (a + b) / 2 - m; exit !(d * d < 1e-20) }'
  grep -q "recovery at p = 0.005: wait 100: shift" make.log
  # The sweeps are the store's, shared: the same file names as every other figure's.
  ls "$out"/runs/n40-s1/p0.005/compress-a0.010-w0.0525_0.33_10.sweep.h5
  # Made again, no tool runs.
  [ -z "$(make -n -C "$ROOT" ${GR_MAKEFLAGS:-} nrus PRESET=tiny SEEDS="1 2" STUDY="$out" | grep -E 'bin/gr-[a-z]+ |^gnuplot ')" ]
}
