#!/usr/bin/env bats
# The frequency sweep: spectra, fits, an analytic chain resonance, time-step
# convergence, softening, pipes and errors.
load helpers

@test "gr-spectrum: known sinusoids give their power ratio and phase at the drive bin, and nothing leaks" {
  gr-pack -q -n 10 -o s.h5
  # f_t: 0.002 sin(wt + 0.3) plus DC and harmonics; f_b: 0.005 sin(wt + 1.1) plus DC and a harmonic.
  gr-probe tones s.h5 tones.h5 0.1 0.002 0.3 0.005 1.1
  gr-spectrum tones.h5 > eta.tsv
  close_to "$(col eta.tsv eta)" 6.25 1e-9                 # (0.005 / 0.002)^2
  close_to "$(col eta.tsv phase)" 0.8 1e-9
  close_to "$(col eta.tsv S_t)" 2e-6 1e-9                 # a^2 / 2
  close_to "$(col eta.tsv nu)" "$(awk 'BEGIN{printf "%.15g", 0.1 / (8 * atan2(1, 1))}')" 1e-11
  # The bins next to the drive line (bin 50 of 3200 samples) hold only round-off.
  gr-spectrum --full tones.h5 > full.tsv
  "$ROOT/pipelines/tsv-awk" 'data { k = n++; if (k == 49 || k == 51) { if (v("S_t") > 1e-20 * 2e-6 * 1e6 || v("S_b") > 1e-14) exit 1; m++ } }
       END { exit m == 2 ? 0 : 1 }' full.tsv
}

@test "gr-spectrum --harmonics: box-car samples of known harmonics give S(2 nu)/S(nu) and S(3 nu)/S(nu) of each wall exactly" {
  gr-pack -q -n 10 -o s.h5
  # f_t: harmonics 0.3 and 0.1 of its line, f_b: 0.1 and 0.3; the samples means over their intervals, as gr-drive's
  gr-probe boxcar s.h5 h.h5 0.1 16 0.002 0.0006 0.0002 0.005 0.0005 0.0015
  gr-spectrum -q --harmonics h.h5 -o h.tsv
  [ "$(header h.tsv)" = "$(gr-spectrum -q h.h5 | header /dev/stdin) h2_t h2_t_sem h3_t h3_t_sem h2_b h2_b_sem h3_b h3_b_sem" ]
  close_to "$(col h.tsv h2_t)" 0.09 1e-9
  close_to "$(col h.tsv h3_t)" 0.01 1e-9
  close_to "$(col h.tsv h2_b)" 0.01 1e-9
  close_to "$(col h.tsv h3_b)" 0.09 1e-9
  less_than "$(col h.tsv h2_t_sem)" 1e-12     # no noise: the blocks agree
  close_to "$(col h.tsv eta)" 6.25 1e-9       # the drive line as without --harmonics
  # 6 samples a cycle: the third harmonic at the Nyquist frequency is not resolved, the second is
  gr-probe boxcar s.h5 six.h5 0.1 6 0.002 0.0006 0.0002 0.005 0.0005 0.0015
  gr-spectrum -q --harmonics six.h5 -o six.tsv
  [ "$(col six.tsv h3_t)" = nan ] && [ "$(col six.tsv h3_b_sem)" = nan ]
  close_to "$(col six.tsv h2_b)" 0.01 1e-9
  fails 2 '^gr-spectrum: --harmonics: does not combine with --full$' gr-spectrum --harmonics --full h.h5 -o f.tsv
  [ ! -e f.tsv ]
}

# The box-car correction as a second method sees it: the same trajectory
# (one step, 2 pi / (omega 128)) sampled 64 and 128 times a cycle. Corrected,
# the ratios agree to 1e-4 (what aliasing leaves); raw, as the spectra give
# them, they differ by the box-car, 0.18% (k = 2) and 0.48% (k = 3).
@test "gr-spectrum --harmonics of a driven packing: the same at 64 and at 128 samples a cycle, where the raw spectra differ" {
  gr-pack -q -n 40 --seed 5 | gr-load -q -p 0.005 > l.h5
  for s in 64:2 128:1; do
    gr-drive -q -A 0.04 --omega 0.15 --cycles 20 --transient 5 --samples ${s%:*} --steps-per-sample ${s#*:} l.h5 -o r${s%:*}.h5
    gr-spectrum -q --blocks 4 --harmonics r${s%:*}.h5 -o h${s%:*}.tsv
    # raw: bins 40 and 60 (harmonics 2 and 3 of 20 cycles) over bin 20 of the top wall's spectrum
    gr-spectrum -q --full r${s%:*}.h5 | "$ROOT/pipelines/tsv-awk" 'data { p[n++] = v("S_t") } END { printf "%.17g %.17g\n", p[40] / p[20], p[60] / p[20] }' > raw${s%:*}.txt
  done
  less_than 0.01 "$(col h64.tsv h2_t)"   # a drive this strong makes harmonics
  for k in 2 3; do
    for w in t b; do close_to "$(col h64.tsv h${k}_$w)" "$(col h128.tsv h${k}_$w)" 5e-4; done
    raw64=$(awk -v k=$k '{ print $(k - 1) }' raw64.txt) raw128=$(awk -v k=$k '{ print $(k - 1) }' raw128.txt)
    ! close_to "$raw64" "$raw128" 1.5e-3 2> /dev/null || false
    # and the raw ratio of 64 samples is the corrected one times the box-car's sinc^2 ratio
    close_to "$raw64" "$(awk -v h="$(col h64.tsv h${k}_t)" -v k=$k 'BEGIN { pi = 3.141592653589793; \
      a = sin(pi / 64) / (pi / 64); b = sin(k * pi / 64) / (k * pi / 64); printf "%.17g", h * (b / a) ^ 2 }')" 1e-9
  done
}

# A Lorentzian of known centre 0.0937 and width 0.018 on a baseline, sampled
# with uniform noise of +-0.2 (awk's rand, seeded).
lorentz_table() {
  awk -v seed="$1" 'BEGIN { srand(seed); print "omega\teta"
    for (w = 0.05; w <= 0.15001; w += 0.004) {
      u = 2 * (w - 0.0937) / 0.018
      printf "%.6f\t%.8g\n", w, 0.8 + 12 / (1 + u * u) + 0.2 * (2 * rand() - 1) } }'
}

# The standard errors are tested as what they claim to be: over 40 noisy
# resonances the truth lies within one error about 68% of the time and within
# two about 95% (a t distribution with 5 degrees of freedom: 64% and 90%).
@test "gr-fit --peak recovers omega_0 and the width of noisy resonances within their standard errors" {
  for seed in $(seq 1 40); do
    lorentz_table "$seed" > peak.tsv
    gr-fit --peak --readout lorentzian peak.tsv | "$ROOT/pipelines/tsv-awk" 'data { print v("omega0"), v("omega0_err"), v("width"), v("width_err"), v("Q") }'
  done > fits.txt
  awk '{ d0 = $1 - 0.0937; dw = $3 - 0.018; if (d0 < 0) d0 = -d0; if (dw < 0) dw = -dw
         one0 += d0 < $2; two0 += d0 < 2 * $2; onew += dw < $4; twow += dw < 2 * $4; far += d0 > 0.002
         q += $5; n++ }
       END { printf "omega0 within 1, 2 errors: %.2f %.2f; width: %.2f %.2f; mean Q %.3f\n", one0/n, two0/n, onew/n, twow/n, q/n > "/dev/stderr"
             exit !(n == 40 && far == 0 && one0/n > 0.5 && one0/n < 0.85 && two0/n >= 0.85 &&
                    onew/n > 0.5 && onew/n < 0.85 && twow/n >= 0.85 && q/n > 0.95 * 0.0937/0.018 && q/n < 1.05 * 0.0937/0.018) }' fits.txt
}

@test "gr-fit --power-law recovers a known exponent; labels travel with the fit" {
  awk 'BEGIN { srand(7); print "p\tomega0\tamplitude"
    for (p = 0.005; p < 0.0145; p += 0.001) printf "%.4f\t%.8g\t0.025\n", p, 2.5 * p ^ 0.35 * (1 + 0.01 * (2 * rand() - 1)) }' > w.tsv
  gr-fit --power-law --x p --y omega0 w.tsv > fit.tsv
  b=$(col fit.tsv beta); e=$(col fit.tsv beta_err)
  awk -v b="$b" -v e="$e" 'BEGIN { d = b - 0.35; if (d < 0) d = -d; exit !(d < 3 * e && e > 0 && e < 0.02) }'
  close_to "$(col fit.tsv c)" 2.5 0.05
  [ "$(col fit.tsv amplitude)" = 0.025 ]
}

# The linearised Hertz chain: contacts of stiffness k = 1.5 g^(2/3) f^(1/3),
# the wall image twice that, masses m. eta = |f_b / f_t|^2 diverges where the
# force on the piston vanishes: the mode of the chain with a force-free top.
# The first zero of the top grain's force balance, by the transfer recurrence.
chain_mode() {
  awk -v n="$1" -v m="$2" -v f="$3" 'BEGIN { g = 10; k = 1.5 * g ^ (2/3) * f ^ (1/3); kw = 2 * k; prev = 0
    for (w = 0.001; w < 5; w += 0.00001) {
      u0 = 0; u1 = 1; kb = kw
      for (i = 1; i < n; i++) { u2 = u1 + (kb * (u1 - u0) - m * w * w * u1) / k; u0 = u1; u1 = u2; kb = k }
      r = -m * w * w * u1 + (n > 1 ? k * (u1 - u0) : kw * u1)
      if (prev != 0 && r * prev < 0) { printf "%.6f\n", w; exit } prev = r } }'
}

# chain_resonance N D P A: N grains of diameter D stacked between the bottom
# wall and the piston, loaded to P, swept at amplitude A over +-10% of the
# predicted mode; the fitted omega_0 must lie within 1% of the prediction.
chain_resonance() {
  local n=$1 d=$2 p=$3 a=$4 w
  awk -v n="$n" -v d="$d" 'BEGIN { print "x\ty\tdiameter"; for (i = 0; i < n; i++) print d, d / 2 + i * d, d }' > chain.tsv
  gr-pack -q --import chain.tsv --box "0,$(awk -v d="$d" 'BEGIN{print 2 * d}'),0,$(awk -v n="$n" -v d="$d" 'BEGIN{print n * d}')" \
    --gravity 0 -o chain.h5
  gr-load -q -p "$p" chain.h5 > loaded.h5
  w=$(chain_mode "$n" "$(awk -v d="$d" 'BEGIN{print d * d}')" "$p")
  gr-drive -q -A "$a" --omega "$(awk -v w="$w" 'BEGIN{print 0.9 * w ":" 1.1 * w ":21"}')" loaded.h5 |
    gr-spectrum | gr-fit --peak > fit.tsv
  close_to "$(col fit.tsv omega0)" "$w" 0.01
}

@test "a chain of 5 small grains resonates where the linearised Hertz chain predicts, within 1%" {
  chain_resonance 5 1 0.005 0.0002
}

@test "a chain of 3 large grains under a larger load: the prediction holds, within 1%" {
  chain_resonance 3 1.4 0.02 0.0008
}

# Gravity stays on here: without it, free rattlers make eta depend on any
# perturbation at the per-cent level (see gr-drive(1), NOISE), which would
# hide the integration error this test measures.
@test "time step: eta at the default dt and dt/2 differs by less than 1% at three frequencies around the peak" {
  plain_pass_only "long sweeps or relaxations; the shorter tests run these code paths sanitized"
  gr-pack -q -n 40 --seed 2 | gr-load -q -p 0.02 --gravity on > s.h5
  gr-drive -q -A 0.001 --omega 0.1:0.4:16 s.h5 | gr-spectrum > coarse.tsv
  peak=$("$ROOT/pipelines/tsv-awk" 'data && v("eta") > m { m = v("eta"); w = v("omega") } END { print w }' coarse.tsv)
  for f in 0.92 1 1.08; do
    w=$(awk -v w="$peak" -v f="$f" 'BEGIN { printf "%.5f", f * w }')
    # The default step gives K steps per sample; 2K halves it exactly.
    gr-drive -q --transient 40 -A 0.001 --omega "$w" s.h5 -o a.h5
    k=$(h5dump -a /sweep/0000/steps_per_sample a.h5 | awk '/\(0\)/ { print $2 }')
    gr-drive -q --transient 40 --steps-per-sample $((2 * k)) -A 0.001 --omega "$w" s.h5 -o b.h5
    close_to "$(gr-spectrum a.h5 | col /dev/stdin eta)" "$(gr-spectrum b.h5 | col /dev/stdin eta)" 0.01
  done
}

@test "the drive's default step is a tenth of the stiffest contact period: four times gr-load's T/40" {
  gr-pack -q -n 30 --seed 5 | gr-load -q -p 0.01 > s.h5
  gr-drive -q --transient 1 --cycles 1 --omega 0.05,0.2 s.h5 -o r.h5
  dt=$(h5dump -a /dt s.h5 | awk '/\(0\)/ { print $2 }')
  for f in 0 1; do
    k=$(h5dump -a /sweep/000$f/steps_per_sample r.h5 | awk '/\(0\)/ { print $2 }')
    w=$(h5dump -a /sweep/000$f/omega r.h5 | awk '/\(0\)/ { print $2 }')
    # the fewest whole steps per sample whose step is at most 4 dt
    expected=$(awk -v w="$w" -v dt="$dt" 'BEGIN { k = 8 * atan2(1, 1) / w / 64 / (4 * dt); print (k == int(k) ? k : int(k) + 1) }')
    [ "$k" -eq "$expected" ]
  done
}

@test "softening: omega_0 rises with p and falls with A, by margins well beyond the fit errors" {
  plain_pass_only "long sweeps or relaxations; the shorter tests run these code paths sanitized"
  gr-pack -q -n 150 --seed 2 -o packed.h5
  # Unweighted: at A = 0.04 the split Lorentzian misses the lopsided peak by some 24 eta_sem (chi2_dof
  # near 600 with 4 degrees of freedom), and the weighted fit's error, scaled by sqrt(chi2_dof), is then
  # 0.0047, beside a softening of 0.011: this checks the trend against the errors of the scatter, as before.
  sweep() { gr-load -q -p "$1" packed.h5 | gr-drive -q -A "$2" --omega 0.03:0.3:28 | gr-spectrum | gr-fit --peak --readout lorentzian --y-err none > "$3"; }
  sweep 0.005 0.005 base.tsv
  sweep 0.02 0.005 hard.tsv
  sweep 0.005 0.04 soft.tsv
  # The fit errors, omega0_stat (omega0_err adds half the grid spacing where a half width is narrower than it).
  awk -v a="$(col base.tsv omega0)" -v ea="$(col base.tsv omega0_stat)" \
      -v b="$(col hard.tsv omega0)" -v eb="$(col hard.tsv omega0_stat)" \
      -v c="$(col soft.tsv omega0)" -v ec="$(col soft.tsv omega0_stat)" 'BEGIN {
    printf "omega0: base %g +- %g, p x4 %g +- %g, A x8 %g +- %g\n", a, ea, b, eb, c, ec > "/dev/stderr"
    up = b - a; down = a - c
    exit !(up > 3 * sqrt(ea * ea + eb * eb) && down > 3 * sqrt(ea * ea + ec * ec) && up > 0.1 * a && down > 0.05 * a) }'
}

@test "gr-pack -n 60 | gr-load -p 0.005 | gr-drive ... | gr-spectrum | gr-fit --peak works through pipes" {
  gr-pack -n 60 -q | gr-load -p 0.005 -q | gr-drive -q -A 0.01 --omega 0.03:0.2:18 | gr-spectrum | gr-fit --peak > fit.tsv
  less_than 0.03 "$(col fit.tsv omega0)"
  less_than "$(col fit.tsv omega0)" 0.2
}

@test "gr-drive and lib/io/drive_run (gr-probe drive-run) record the same sweep, bit for bit" {
  gr-pack -q -n 40 --seed 2 | gr-load -q -o l.h5
  for d in "" updown; do
    gr-drive -q --omega 0.05,0.1 --cycles 2 --transient 1 --samples 8 ${d:+--direction $d} l.h5 -o tool.h5
    gr-probe drive-run l.h5 lib.h5 0.05,0.1 $d
    [ ! -e tool.h5.partial ] && [ ! -e lib.h5.partial ]
    h5diff tool.h5 lib.h5 /sweep /sweep
    # updown: both branches, the top measured twice
    [ -z "$d" ] || h5dump -d /sweep/0003/time lib.h5 > /dev/null
  done
}

@test "a drive record's /state is driven again, continuing in time; --independent starts each frequency afresh" {
  gr-pack -q -n 30 | gr-load -q > s.h5
  gr-drive -q -A 0.01 --omega 0.1,0.12 s.h5 -o first.h5
  gr-drive -q -A 0.01 --omega 0.14 first.h5 -o second.h5
  t1=$(h5dump -a /state/time first.h5 | awk '/\(0\)/ { print $2 }')
  t2=$(h5dump -a /state/time second.h5 | awk '/\(0\)/ { print $2 }')
  less_than "$t1" "$t2"
  h5dump -a /state/history second.h5 | grep -q 'gr-drive -q -A 0.01 --omega 0.14 first.h5'
  # With --independent the second frequency does not depend on the first.
  gr-drive -q --independent -A 0.01 --omega 0.1,0.12 s.h5 | gr-spectrum > both.tsv
  gr-drive -q -A 0.01 --omega 0.12 s.h5 | gr-spectrum > alone.tsv
  [ "$(col both.tsv eta 2)" = "$(col alone.tsv eta)" ]
  gr-drive -q -A 0.01 --omega 0.1,0.12 s.h5 | gr-spectrum > chained.tsv
  [ "$(col chained.tsv eta 2)" != "$(col alone.tsv eta)" ]
}

@test "gr-contacts: exact contact numbers and rattlers of an imported configuration; <Z_c> of a record" {
  # Three grains touching in a row, pressed into the floor (overlaps 0.01), one far away.
  printf 'x\ty\tdiameter\n1 0.49 1\n1.99 0.49 1\n2.98 0.49 1\n8 3 1\n' > g.tsv
  gr-pack -q --import g.tsv --box 0,10,0,5 --gravity 0 -o s.h5
  gr-contacts s.h5 > z.tsv
  [ "$(column z.tsv z | tr '\n' ' ')" = "1 2 1 0 " ]         # grain-grain
  [ "$(column z.tsv walls | tr '\n' ' ')" = "1 1 1 0 " ]     # walls: the floor
  [ "$(column z.tsv rattler | tr '\n' ' ')" = "0 0 0 1 " ]   # rattler: fewer than 2 contacts
  # A loaded packing at a tiny amplitude keeps the contacts of its state.
  gr-pack -q -n 60 --seed 3 | gr-load -q -p 0.02 --gravity on > l.h5
  z0=$(gr-contacts -q l.h5 | column /dev/stdin z | awk '{ s += $1; n++ } END { print s / n }')
  gr-drive -q -A 0.0001 --omega 0.1 l.h5 | gr-contacts > zr.tsv
  close_to "$(col zr.tsv z_mean)" "$z0" 0.01
}

@test "bad inputs: no frequencies, omega <= 0, A < 0, a state for a record, a missing column; clear errors, no output" {
  gr-pack -q -n 20 | gr-load -q > s.h5
  run gr-drive s.h5 -o r.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "--omega: is required" ]]
  run gr-drive --omega "" s.h5 -o r.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "--omega" ]]
  run gr-drive --omega 0.1,0,0.2 s.h5 -o r.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "frequencies must be positive, got 0" ]]
  run gr-drive --omega -0.1:0.2:3 s.h5 -o r.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "must be positive" ]]
  run gr-drive --omega 0.1:0.2:0 s.h5 -o r.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "count must be a positive integer" ]]
  run gr-drive -A -0.01 --omega 0.1 s.h5 -o r.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "--amplitude: must not be negative" ]]
  run gr-drive --mode twist --omega 0.1 s.h5 -o r.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "--mode: must be compress or shear" ]]
  run gr-spectrum s.h5 -o e.tsv
  [ "$status" -eq 1 ] && [[ "$output" =~ "gr-spectrum: s.h5: a state, where a drive record was expected" ]]
  printf 'omega\tS_t\n0.1 1\n0.2 2\n' > t.tsv
  run gr-fit --peak t.tsv -o f.tsv
  [ "$status" -eq 1 ] && [[ "$output" =~ "gr-fit: t.tsv: no column 'eta' (columns: omega, S_t)" ]]
  printf 'omega\teta\n0.1 1\n0.2 2\n0.3 3\n0.4 4\n0.5 5\n0.6 6\n' > edge.tsv
  run gr-fit --peak edge.tsv -o f.tsv
  [ "$status" -eq 1 ] && [[ "$output" =~ "maximum is at the edge of the sweep" ]]
  run gr-fit --peak --power-law edge.tsv
  [ "$status" -eq 2 ]
  only_files s.h5 t.tsv edge.tsv
}

@test "an unstable run stops with the frequency and time, and leaves no garbage" {
  gr-pack -q -n 20 | gr-load -q > s.h5
  run gr-drive -A 0.02 --omega 0.05 --steps-per-sample 1 --samples 8 s.h5 -o r.h5
  [ "$status" -eq 3 ]
  [[ "$output" =~ ^gr-drive:\ at\ omega\ =\ 0.05:\ unstable\ run:\ grain\ [0-9]+\ .*\ at\ t\ =\  ]]
  [ ! -e r.h5 ]
}
