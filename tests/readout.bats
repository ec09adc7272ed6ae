#!/usr/bin/env bats
# The readouts of a driven peak, its jumps and hysteresis, on responses of
# known answer: a softening oscillator of known backbone swept up and down
# (gr-probe duffing: its jump frequencies, the top of its upper branch and
# the area between its branches solved for independently of gr-fit), a
# split Lorentzian fitted again by gnuplot, and the linear limit. Each
# readout's check fails for the other readouts. Then the sweep directions of
# gr-drive, the branches of gr-spectrum, and the study's fits: a fit that
# fails is not a peak that is missing.
load helpers

# truth NAME: a value of gr-probe duffing's line of truths (truth.tsv).
truth() { col truth.tsv "$1"; }
# near A B TOL: |A - B| <= TOL (absolute).
near() {
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d
    if (d <= t) exit 0; printf "expected %s within %s of %s (off by %.3g)\n", a, t, b, d > "/dev/stderr"; exit 1 }'
}

# The softening response swept up and down: 31 frequencies, noise 0.5%.
softening() { gr-probe duffing soft.tsv 0.2 0.005 1 31 > truth.tsv; }

# check_max PEAKS: the rows of gr-fit --peak on soft.tsv as max defines its
# omega_0: the grid frequency of each branch's largest true eta, its grid
# error half the spacing.
check_max() {
  near "$(col "$1" omega0 1)" "$(truth max_up)" 1e-12 &&
    near "$(col "$1" omega0 2)" "$(truth max_down)" 1e-12 &&
    near "$(col "$1" omega0_grid 1)" "$(awk -v s="$(truth spacing)" 'BEGIN { print s / 2 }')" 1e-12
}
# check_local PEAKS: as local defines it: swept up, the sweep jumped onto
# its largest eta, so omega_0 is the middle of the grid interval that holds
# the known jump, with half of it as the grid error; swept down, the top of
# the upper branch within omega0_err.
check_local() {
  local lo mid
  lo=$(awk -v w="$(truth omega_up)" -v s="$(truth spacing)" 'BEGIN { printf "%.12g", 0.008 + s * int((w - 0.008) / s) }')
  mid=$(awk -v a="$lo" -v s="$(truth spacing)" 'BEGIN { printf "%.12g", a + s / 2 }')
  near "$(col "$1" omega0 1)" "$mid" 1e-12 &&
    near "$(col "$1" omega0 1)" "$(truth omega_up)" "$(col "$1" omega0_err 1)" &&
    near "$(col "$1" omega0_grid 1)" "$(awk -v s="$(truth spacing)" 'BEGIN { print s / 2 }')" 1e-12 &&
    near "$(col "$1" omega0 2)" "$(truth omega_top)" "$(col "$1" omega0_err 2)"
}
# check_lorentzian PEAKS TABLE: as lorentzian defines it: the maximum of the
# split Lorentzian fitted, weighted, to the window it names, as gnuplot's fit
# finds it too (from a start 1% off), with a chi^2 of that fit.
check_lorentzian() {
  local w
  w=$(gnuplot -e "file='$2'; lo=$(col "$1" lo); hi=$(col "$1" hi); w=$(col "$1" omega0)*1.01; l=$(col "$1" half_left)*0.99;
    r=$(col "$1" half_right)*1.01; h=$(col "$1" height); b=$(col "$1" baseline)" - <<'EOF'
set print "-"
set datafile columnheaders
f(x) = b + h / (1 + ((x - w) / (x < w ? l : r))**2)
set fit quiet; set fit logfile '/dev/null'
fit [lo:hi] f(x) file using "omega":"eta":"eta_sem" yerror via w, l, r, h, b
print sprintf("%.12g", w)
EOF
)
  close_to "$(col "$1" omega0)" "$w" 1e-4 && less_than 0.3 "$(col "$1" chi2_dof)" && less_than "$(col "$1" chi2_dof)" 3
}

@test "each readout recovers its own definition of the peak of a softening response swept up and down, and not another's" {
  softening
  # the truth: the up branch ends above where the down branch ends, and the top of the upper branch lies between
  less_than "$(truth omega_down)" "$(truth omega_top)" && less_than "$(truth omega_top)" "$(truth omega_up)"
  for r in max local lorentzian; do gr-fit -q --peak --readout "$r" soft.tsv -o "$r.tsv"; done
  [ "$(column max.tsv branch | tr '\n' ' ')" = "1 -1 " ]
  check_max max.tsv
  check_local local.tsv
  # a split Lorentzian of known truth (gr-probe fits), weighted by its errors
  gr-probe fits peak 1 1 1 L.tsv > /dev/null
  for r in max local lorentzian; do gr-fit -q --peak --readout "$r" L.tsv -o "L-$r.tsv"; done
  check_lorentzian L-lorentzian.tsv L.tsv
  # Swapped, each check fails.
  for r in local lorentzian; do run check_max "$r.tsv"; assert_failure; done
  for r in max lorentzian; do run check_local "$r.tsv"; assert_failure; done
  for r in max local; do run check_lorentzian "L-$r.tsv" L.tsv; assert_failure; done
  # The three differ on the rising sweep: the grid point after the jump, the middle of the jump, and the
  # lorentzian's, which jumps with the fitted curve to the foot of the jump, its chi^2 rejecting the model.
  less_than "$(col lorentzian.tsv omega0 1)" "$(col local.tsv omega0 1)" && less_than "$(col local.tsv omega0 1)" "$(col max.tsv omega0 1)"
  less_than 10 "$(col lorentzian.tsv chi2_dof 1)"
  # The same table, the same numbers (the resamplings are seeded).
  diff <(data_of max.tsv) <(gr-fit -q --peak soft.tsv | data_of /dev/stdin)
}

@test "gr-fit and lib/analysis/fit_modes (gr-probe fit-table) write the same table in every mode" {
  softening
  for mode in peak jumps hysteresis; do
    gr-fit -q --$mode soft.tsv -o tool.tsv
    gr-probe fit-table $mode soft.tsv > lib.tsv
    diff <(data_of tool.tsv) <(data_of lib.tsv)
  done
  gr-probe fits power-law 1 1 1 P.tsv > /dev/null
  gr-fit -q --power-law --x p --y omega0 P.tsv -o tool.tsv
  gr-probe fit-table power-law P.tsv p omega0 > lib.tsv
  diff <(data_of tool.tsv) <(data_of lib.tsv)
  # the peak's table holds the copied labels and the branch, so the comparison covers them
  gr-probe fit-table peak soft.tsv > lib.tsv
  [ "$(column lib.tsv branch | tr '\n' ' ')" = "1 -1 " ]
  [ "$(column lib.tsv amplitude | sort -u | wc -l)" -eq 1 ]
}

@test "the jump detector finds the known jumps of each branch, and none in a linear response or in noise" {
  softening
  gr-fit --jumps soft.tsv -o marked.tsv
  [ "$(rows marked.tsv)" -eq 62 ]
  "$ROOT/pipelines/tsv-awk" 'data && v("jump") == 1 { print v("branch"), v("omega") }' marked.tsv > jumps.txt
  [ "$(wc -l < jumps.txt)" -eq 2 ]
  s=$(truth spacing)
  # each marked row is the first frequency past its branch's known jump
  read -r b w < <(sed -n 1p jumps.txt); [ "$b" = 1 ]
  less_than "$(truth omega_up)" "$w" && less_than "$(awk -v w="$w" -v s="$s" 'BEGIN { print w - s }')" "$(truth omega_up)"
  read -r b w < <(sed -n 2p jumps.txt); [ "$b" = -1 ]
  less_than "$(truth omega_down)" "$w" && less_than "$(awk -v w="$w" -v s="$s" 'BEGIN { print w - s }')" "$(truth omega_down)"
  # gr-fit --peak names the same brackets
  gr-fit -q --peak soft.tsv -o peak.tsv
  near "$(col peak.tsv jump_hi 1)" "$(sed -n 1p jumps.txt | cut -d' ' -f2)" 1e-12
  near "$(col peak.tsv jump_hi 2)" "$(sed -n 2p jumps.txt | cut -d' ' -f2)" 1e-12
  # a linear response (A -> 0): no jump; 1% noise on a flat curve without errors: none either
  gr-probe duffing linear.tsv 0.001 0.005 2 31 > /dev/null
  [ "$(gr-fit --jumps linear.tsv | "$ROOT/pipelines/tsv-awk" 'data { n += v("jump") } END { print n + 0 }')" -eq 0 ]
  awk 'BEGIN { srand(3); print "omega\tz_mean"; for (i = 0; i < 40; i++) printf "%.4f\t%.6f\n", 0.01 + 0.001 * i, 3.5 * (1 + 0.01 * (2 * rand() - 1)) }' > flat.tsv
  [ "$(gr-fit --jumps --y z_mean flat.tsv | "$ROOT/pipelines/tsv-awk" 'data { n += v("jump") } END { print n + 0 }')" -eq 0 ]
  # and the same curve with a step of 20% in it: that one
  awk '! /^o/ && $1 >= 0.025 { $2 = $2 * 0.8 } { print $1 "\t" $2 }' flat.tsv > step.tsv
  [ "$(gr-fit --jumps --y z_mean step.tsv | "$ROOT/pipelines/tsv-awk" 'data && v("jump") { print v("omega") }')" = 0.025 ]
}

@test "gr-fit --hysteresis: the known jump frequencies, their difference and the area between the branches, within the stated errors" {
  softening
  gr-fit -q --hysteresis soft.tsv -o h.tsv
  near "$(col h.tsv jump_up)" "$(truth omega_up)" "$(col h.tsv jump_up_err)"
  near "$(col h.tsv jump_down)" "$(truth omega_down)" "$(col h.tsv jump_down_err)"
  known=$(awk -v u="$(truth omega_up)" -v d="$(truth omega_down)" 'BEGIN { printf "%.12g", u - d }')
  near "$(col h.tsv hysteresis)" "$known" "$(col h.tsv hysteresis_err)"
  near "$(col h.tsv area)" "$(truth area)" "$(awk -v e="$(col h.tsv area_err)" 'BEGIN { print 2 * e }')"
  # the errors say something: the width to a grid spacing, the area to a third of itself
  less_than "$(col h.tsv hysteresis_err)" "$(truth spacing)"
  less_than "$(col h.tsv area_err)" "$(awk -v a="$(truth area)" 'BEGIN { print a / 3 }')"
  # a grid twice as fine halves the width's error and still covers the truth
  gr-probe duffing fine.tsv 0.2 0.005 1 61 > /dev/null
  gr-fit -q --hysteresis fine.tsv -o hf.tsv
  near "$(col hf.tsv hysteresis)" "$known" "$(col hf.tsv hysteresis_err)"
  close_to "$(col hf.tsv hysteresis_err)" "$(awk -v e="$(col h.tsv hysteresis_err)" 'BEGIN { printf "%.12g", e / 2 }')" 1e-9
  near "$(col hf.tsv area)" "$(truth area)" "$(awk -v e="$(col hf.tsv area_err)" 'BEGIN { print 2 * e }')"
  # one branch alone has no hysteresis
  "$ROOT/pipelines/tsv-awk" '!data || v("branch") == 1' soft.tsv > up.tsv
  fails 1 "^gr-fit: up.tsv: has no down branch: --hysteresis needs both" gr-fit --hysteresis up.tsv
}

@test "a linear response (A -> 0): up and down agree, max and local cover the top, the lorentzian lies above it by its model's bias" {
  gr-probe duffing linear.tsv 0.001 0.005 2 31 > truth.tsv
  for r in max local lorentzian; do gr-fit -q --peak --readout "$r" linear.tsv -o "$r.tsv"; done
  for r in max local lorentzian; do
    # the two branches agree within their errors
    near "$(col "$r.tsv" omega0 1)" "$(col "$r.tsv" omega0 2)" \
      "$(awk -v a="$(col "$r.tsv" omega0_err 1)" -v b="$(col "$r.tsv" omega0_err 2)" 'BEGIN { print 2 * sqrt(a * a + b * b) }')"
    [ "$(col "$r.tsv" jump_lo 1)" = nan ] && [ "$(col "$r.tsv" jump_lo 2)" = nan ]
  done
  for row in 1 2; do
    for r in max local; do near "$(col "$r.tsv" omega0 $row)" "$(truth omega_top)" "$(col "$r.tsv" omega0_err $row)"; done
    # max and local agree; local resolves the top to a tenth of the spacing
    near "$(col max.tsv omega0 $row)" "$(col local.tsv omega0 $row)" "$(col max.tsv omega0_err $row)"
    less_than "$(col local.tsv omega0_err $row)" "$(awk -v s="$(truth spacing)" 'BEGIN { print s / 10 }')"
    # A split Lorentzian is not the peak of a damped oscillator (Q = 5): its maximum lies 0.2-0.8% above the top.
    d=$(awk -v a="$(col lorentzian.tsv omega0 $row)" -v t="$(truth omega_top)" 'BEGIN { print (a - t) / t }')
    less_than 0.002 "$d" && less_than "$d" 0.008
  done
}

@test "gr-fit --peak: no peak is a row of nan only when asked (--no-fit nan), said so; bad options fail" {
  softening
  # the up branch cut below its peak: its largest eta is its last point
  "$ROOT/pipelines/tsv-awk" '!data || (v("branch") == 1 && v("omega") < 0.0135)' soft.tsv > cut.tsv
  fails 1 '^gr-fit: cut.tsv: the maximum is at the edge of the sweep \(x = 0.0128\): extend the sweep past the peak$' gr-fit --peak cut.tsv -o p.tsv
  [ ! -e p.tsv ]
  run gr-fit --peak --no-fit nan cut.tsv -o p.tsv
  assert_success
  assert_output "gr-fit: cut.tsv: no peak: the maximum is at the edge of the sweep (x = 0.0128): extend the sweep past the peak; a row of nan (--no-fit nan)"
  [ "$(col p.tsv omega0)" = nan ] && [ "$(col p.tsv amplitude)" = 0.2 ] && [ "$(col p.tsv branch)" = 1 ]
  grep -q '^# gr-fit --peak: no peak: the maximum is at the edge' p.tsv
  # one branch of two without a peak: its row of nan, the other's fitted
  cat cut.tsv <("$ROOT/pipelines/tsv-awk" 'data && v("branch") == -1' soft.tsv) > half.tsv
  gr-fit -q --peak --no-fit nan half.tsv -o h.tsv
  [ "$(col h.tsv omega0 1)" = nan ] && [ "$(col h.tsv omega0 2)" = "$(truth max_down)" ]
  # --branch reads one branch
  gr-fit -q --peak --branch down soft.tsv -o d.tsv
  [ "$(rows d.tsv)" -eq 1 ] && [ "$(col d.tsv branch)" = -1 ]
  fails 1 "^gr-fit: cut.tsv: has no rows of the down branch$" gr-fit --peak --branch down cut.tsv
  fails 2 "^gr-fit: --readout: must be max, local or lorentzian, got 'maximum'$" gr-fit --peak --readout maximum soft.tsv
  fails 2 "^gr-fit: --no-fit: must be fail or nan, got 'skip'$" gr-fit --peak --no-fit skip soft.tsv
  fails 2 "^gr-fit: --readout: needs --peak$" gr-fit --hysteresis --readout local soft.tsv
  fails 1 "^gr-fit: soft.tsv: no column 'nonee'" gr-fit --peak --y-err nonee soft.tsv
}

@test "gr-drive --direction: updown holds both branches, each marked, the up branch the rising sweep's bit for bit; gr-spectrum keeps them apart" {
  gr-pack -q -n 24 --seed 2 | gr-load -q -p 0.01 > l.h5
  opts=(-q -A 0.02 --transient 2 --cycles 4 --samples 16)
  gr-drive "${opts[@]}" --omega 0.1:0.25:4 l.h5 -o up.h5
  gr-drive "${opts[@]}" --omega 0.1:0.25:4 --direction updown l.h5 -o ud.h5
  list() { /usr/bin/python3 -c 'import h5py, sys; print(",".join("%g" % w for w in h5py.File(sys.argv[1])[sys.argv[2]][:]))' "$@"; }
  [ "$(list ud.h5 sweep/branch)" = "1,1,1,1,-1,-1,-1,-1" ]
  [ "$(list ud.h5 sweep/omega)" = "0.1,0.15,0.2,0.25,0.25,0.2,0.15,0.1" ]
  [ "$(list up.h5 sweep/branch)" = "1,1,1,1" ]
  for k in 0000 0001 0002 0003; do
    diff <(h5dump -d /sweep/$k/top_force -d /sweep/$k/bottom_force up.h5 | tail -n +2) <(h5dump -d /sweep/$k/top_force -d /sweep/$k/bottom_force ud.h5 | tail -n +2)
  done
  # down: the frequencies sorted falling, the same record as that list given falling
  gr-drive "${opts[@]}" --omega 0.1:0.25:4 --direction down l.h5 -o down.h5
  gr-drive "${opts[@]}" --omega 0.25:0.1:4 l.h5 -o given.h5
  diff <(h5dump -d /sweep/0002/bottom_force -d /sweep/branch down.h5 | tail -n +2) <(h5dump -d /sweep/0002/bottom_force -d /sweep/branch given.h5 | tail -n +2)
  # gr-spectrum: the up rows first, then the down rows, each by omega; gr-contacts alike
  gr-spectrum -q ud.h5 -o eta.tsv
  [ "$(column eta.tsv branch | tr '\n' ' ')" = "1 1 1 1 -1 -1 -1 -1 " ]
  [ "$(column eta.tsv omega | tr '\n' ' ')" = "0.1 0.15 0.2 0.25 0.1 0.15 0.2 0.25 " ]
  [ "$(column <(gr-contacts -q ud.h5) branch | tr '\n' ' ')" = "1 1 1 1 -1 -1 -1 -1 " ]
  # an up and a down record given together: the same two branches; one record twice: refused
  [ "$(gr-spectrum -q up.h5 down.h5 | "$ROOT/pipelines/tsv-awk" 'data { n[v("branch")]++ } END { print n[1], n[-1] }')" = "4 4" ]
  fails 1 '^gr-spectrum: up.h5: omega = 0.1 on the up branch is measured twice \(in up.h5 and in up.h5\): a record given twice\?' gr-spectrum up.h5 up.h5
  fails 1 '^gr-contacts: up.h5: omega = 0.1 on the up branch is measured twice' gr-contacts up.h5 up.h5
  # options: no direction with --independent, no other direction
  fails 2 "^gr-drive: --direction: does not combine with --independent" gr-drive -q --omega 0.1,0.2 --independent --direction up l.h5
  fails 2 "^gr-drive: --direction: must be up, down or updown, got 'both'$" gr-drive -q --omega 0.1,0.2 --direction both l.h5
  fails 2 "^gr-drive: --omega: 0.2 is given twice$" gr-drive -q --omega 0.1,0.2,0.2 --direction updown l.h5
  # the summary names the way the sweep went
  run gr-drive -A 0.02 --transient 1 --cycles 2 --samples 16 --omega 0.1,0.2 --direction updown l.h5 -o s.h5
  assert_output --regexp '^gr-drive: 4 frequencies, omega 0.1 to 0.2, then 0.2 to 0.1, compress'
}

@test "a finer sweep across a bracket from the same loaded state repeats the first sweep bit for bit up to the bracket" {
  gr-pack -q -n 24 --seed 2 | gr-load -q -p 0.01 > l.h5
  opts=(-q -A 0.02 --transient 2 --cycles 4 --samples 16)
  gr-drive "${opts[@]}" --omega 0.1,0.15,0.2,0.25 l.h5 -o coarse.h5
  gr-drive "${opts[@]}" --omega 0.1,0.15,0.1625,0.175,0.1875,0.2 l.h5 -o fine.h5
  for k in 0000 0001; do
    diff <(h5dump -d /sweep/$k/bottom_force -d /sweep/$k/max_displacement coarse.h5 | tail -n +2) \
         <(h5dump -d /sweep/$k/bottom_force -d /sweep/$k/max_displacement fine.h5 | tail -n +2)
  done
  # and not past it: the fine steps change the history
  ! diff -q <(h5dump -d /sweep/0002/bottom_force coarse.h5 | tail -n +2) <(h5dump -d /sweep/0005/bottom_force fine.h5 | tail -n +2) > /dev/null
}

# A tiny study's one peak table, made by make (the store and tables under study/).
peak_of_study() {
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} PRESET=tiny STUDY="$PWD/study" "$PWD/study/figure2/s1/peak-0.005-0.020.tsv" "$@"
}

@test "a study: a fit killed or given a wrong option fails the study and is made again next time; no peak is a row of nan" {
  plain_pass_only "runs a study's sweep"
  # FIT_PEAK a wrapper that is killed (as an OOM killer would)
  printf '#!/bin/sh\nkill -9 $$\n' > killed && chmod +x killed
  run peak_of_study FIT_PEAK="$PWD/killed"
  assert_failure
  [ ! -e study/figure2/s1/peak-0.005-0.020.tsv ]
  # a typo in FIT_PEAK's options
  run peak_of_study FIT_PEAK="$ROOT/bin/gr-fit --peak --y-err nonee"
  assert_failure
  assert_output --partial "no column 'nonee'"
  [ ! -e study/figure2/s1/peak-0.005-0.020.tsv ]
  # then the default: the peak, as gr-fit reads it from the same table
  peak_of_study
  [ "$(col study/figure2/s1/peak-0.005-0.020.tsv omega0)" = "$(gr-fit -q --peak study/figure2/s1/eta-0.005-0.020.tsv | col /dev/stdin omega0)" ]
  [ "$(col study/figure2/s1/peak-0.005-0.020.tsv omega0)" != nan ]
  grep -q '^# readout of gr-fit --peak: max' study/figure2/s1/peak-0.005-0.020.tsv
  # a sweep with no peak (its eta cut below the peak by FILTER_ETA): a row of nan, said, and the study goes on
  # (the rows up to the largest eta)
  printf '#!/bin/sh\n%s/pipelines/tsv-awk %s "$@"\n' "$ROOT" "'{ l[++n] = \$0; if (data && (!m++ || v(\"eta\") + 0 > top)) { top = v(\"eta\") + 0; k = n } } !data { k = n } END { for (i = 1; i <= k; i++) print l[i] }'" > cut
  chmod +x cut
  run peak_of_study FILTER_ETA="$PWD/cut"
  assert_success
  assert_output --partial "no peak: the maximum is at the edge of the sweep"
  [ "$(col study/figure2/s1/peak-0.005-0.020.tsv omega0)" = nan ]
}
