#!/usr/bin/env bats
# gr-modes: the linearisation against the engine's forces, the modes and the
# response of a chain against an independent transfer recurrence, the
# response against a driven sweep, the piston mass, zero modes, the outputs'
# promises and the errors.
load helpers

# chain N D P: N grains of diameter D stacked between the floor and the
# piston of a box two diameters wide (no side-wall contact), loaded to P.
chain() {
  awk -v n="$1" -v d="$2" 'BEGIN { print "x\ty\tdiameter"; for (i = 0; i < n; i++) print d "\t" d / 2 + i * d "\t" d }' > chain.tsv
  gr-pack -q --import chain.tsv --box "0,$(awk -v d="$2" 'BEGIN{print 2 * d}'),0,$(awk -v n="$1" -v d="$2" 'BEGIN{print n * d}')" \
    --gravity 0 -o chain.h5
  gr-load -q -p "$3" chain.h5 > loaded.h5
}

# A table's header and rows, its '#' comments (histories, units) left out.
body() { grep -v '^#' "$@"; }

attr() { h5dump -m %.17g -a "$2" "$1" | awk '/\(0\)/ { print $2; exit }'; }

# The longitudinal chain from the state's own numbers, solved apart from
# lib/: grain i (bottom first) at y_i with mass D^2, contacts of the Hertz
# tangent stiffness 1.5 g delta^(1/2) and damping gamma_n m_eff r (the floor
# and the piston through the image grain: twice the stiffness of overlap
# 2(R - d), damping 2 gamma_n (m/2)(2d)). chain_truth modes STATE prints the
# n + 1 omega of K u = omega^2 M u (the zeros of the transfer recurrence's
# residual on the piston, bisected); chain_truth response STATE W... prints
# omega eta S_t phase for the drive A/10 = 0.0025 on the piston.
chain_truth() {
  local what=$1 s=$2; shift 2
  gr-contacts -q "$s" | grep -v '^#' | awk -v what="$what" -v ws="$*" -v yp="$(attr "$s" /walls/piston_y)" \
    -v M="$(attr "$s" /walls/piston_mass)" -v g="$(attr "$s" /hertz_g)" -v gn="$(attr "$s" /gamma_n)" '
    function cmul(ar, ai, br, bi) { RE = ar * br - ai * bi; IM = ar * bi + ai * br }
    function cdiv(ar, ai, br, bi,  q) { q = br * br + bi * bi; RE = (ar * br + ai * bi) / q; IM = (ai * br - ar * bi) / q }
    NR > 1 { n++; y[n] = $3; d[n] = $4; m[n] = $4 * $4 }
    END {
      # k[i], c[i]: the contact below grain i (k[1] the floor), k[n+1] the piston
      k[1] = 2 * 1.5 * g * sqrt(2 * (d[1] / 2 - y[1])); c[1] = 2 * gn * (m[1] / 2) * (2 * y[1])
      for (i = 2; i <= n; i++) {
        r = y[i] - y[i - 1]; del = (d[i] + d[i - 1]) / 2 - r
        k[i] = 1.5 * g * sqrt(del); c[i] = gn * m[i] * m[i - 1] / (m[i] + m[i - 1]) * r }
      top = yp - y[n]; k[n + 1] = 2 * 1.5 * g * sqrt(2 * (d[n] / 2 - top)); c[n + 1] = 2 * gn * (m[n] / 2) * (2 * top)
      m[n + 1] = M
      if (what == "modes") {
        hi = 0; for (i = 1; i <= n + 1; i++) hi += 4 * k[i] / m[(i <= n) ? i : n]
        steps = 200000; prev = residual(0); found = 0
        for (s = 1; s <= steps; s++) {
          w2 = hi * s / steps; cur = residual(w2)
          if (cur * prev < 0) { a = hi * (s - 1) / steps; b = w2; fa = prev
            for (it = 0; it < 100; it++) { mid = (a + b) / 2; fm = residual(mid); if (fm * fa <= 0) b = mid; else { a = mid; fa = fm } }
            printf "%.15g\n", sqrt((a + b) / 2); found++ }
          prev = cur }
        if (found != n + 1) { print "found " found " modes" > "/dev/stderr"; exit 1 }
      } else {
        nw = split(ws, w, " ")
        for (q = 1; q <= nw; q++) {
          om = w[q]
          # u[0] = 0 (the floor), u[1] = 1; grain i: m w^2 u_i = z_i (u_i - u_{i-1}) - z_{i+1} (u_{i+1} - u_i)
          ur[0] = 0; ui[0] = 0; ur[1] = 1; ui[1] = 0
          for (i = 1; i <= n; i++) {
            cmul(k[i], om * c[i], ur[i] - ur[i - 1], ui[i] - ui[i - 1]); fr = RE - m[i] * om * om * ur[i]; fi = IM - m[i] * om * om * ui[i]
            cdiv(fr, fi, k[i + 1], om * c[i + 1]); ur[i + 1] = ur[i] + RE; ui[i + 1] = ui[i] + IM }
          cmul(k[1], om * c[1], ur[1], ui[1]); br = RE; bi = IM                       # f_b = z_1 u_1
          cmul(k[n + 1], om * c[n + 1], ur[n] - ur[n + 1], ui[n] - ui[n + 1]); tr = RE; ti = IM   # f_t = z_top (u_n - u_p)
          # the piston: -M w^2 u_p = F + f_t fixes the scale of F = A/10
          Fr = -M * om * om * ur[n + 1] - tr; Fi = -M * om * om * ui[n + 1] - ti
          cdiv(0.0025, 0, Fr, Fi); sr = RE; si = IM
          cmul(tr, ti, sr, si); St = (RE * RE + IM * IM) / 2
          cdiv(br, bi, tr, ti)
          printf "%.10g\t%.15g\t%.15g\t%.15g\n", om, (RE * RE + IM * IM), St, atan2(IM, RE) } } }
    function residual(w2,  i, u0, u1, u2) {
      u0 = 0; u1 = 1
      for (i = 1; i <= n; i++) { u2 = u1 + (k[i] * (u1 - u0) - m[i] * w2 * u1) / k[i + 1]; u0 = u1; u1 = u2 }
      return -M * w2 * u1 + k[n + 1] * (u1 - u0) }'
}

@test "the linearisation is the engine's: K, C and the wall forces against central differences of ForceField" {
  gr-pack -q -n 40 --seed 4 | gr-load -q -p 0.01 > s.h5
  for mode in compress shear; do
    gr-probe jacobian s.h5 "$mode" > j.tsv
    cat j.tsv >&2
    less_than "$(col j.tsv k_error)" 1e-4      # finite differences of delta^1.5 at the smallest overlaps
    less_than "$(col j.tsv c_error)" 1e-9      # the damping is linear in the velocities
    less_than "$(col j.tsv top_error)" 1e-4
    less_than "$(col j.tsv bottom_error)" 1e-4
  done
}

@test "a chain of 5 grains: its modes against the transfer recurrence, to 1e-6" {
  chain 5 1 0.005
  chain_truth modes loaded.h5 > truth.txt
  # above zero: the chain's uniform sideways slide has omega^2 ~ 1e-16; the
  # other sideways modes buckle (omega^2 < 0: the pre-stress term)
  gr-modes -q loaded.h5 | grep -v '^#' | awk 'NR > 1 { w[NR] = $2; w2[NR] = $3; if ($3 > m) m = $3 }
    END { for (r = 2; r <= NR; r++) if (w2[r] > 1e-7 * m) print w[r] }' > modes.txt
  [ "$(wc -l < modes.txt)" -eq 6 ]
  paste modes.txt truth.txt | while read -r a b; do close_to "$a" "$b" 1e-6; done
}

@test "a chain of 4 large grains: eta, S_t and the phase of the response against the damped transfer recurrence, to 1e-6" {
  chain 4 1.4 0.02
  w="0.05 0.2 0.3 0.35 0.4 0.45 0.6 1.2"
  chain_truth response loaded.h5 $w > truth.tsv
  gr-modes -q --response --omega "$(echo $w | tr ' ' ',')" loaded.h5 > r.tsv
  for row in 1 2 3 4 5 6 7 8; do
    close_to "$(col r.tsv eta "$row")" "$(awk -v r="$row" 'NR == r { print $2 }' truth.tsv)" 1e-6
    close_to "$(col r.tsv S_t "$row")" "$(awk -v r="$row" 'NR == r { print $3 }' truth.tsv)" 1e-6
    close_to "$(col r.tsv phase "$row")" "$(awk -v r="$row" 'NR == r { print $4 }' truth.tsv)" 1e-6
  done
}

# The drive opens the near force-free contacts that gr-load leaves (Hertz
# stiffness goes as f^(1/3): at f = 1e-4 of the mean force a contact keeps a
# twentieth of a typical contact's stiffness), so the state the sweep measures
# is the state after a few cycles: both sides start from it. The sweep runs
# at 8 steps per sample (the default step leaves ~1.5% near the peak here).
@test "a driven sweep at A = 1e-5 of 60 grains: omega_0 within 0.5% and eta within 2% of the prediction at every frequency" {
  plain_pass_only "long sweeps or relaxations; the shorter tests run these code paths sanitized"
  gr-pack -q -n 60 --seed 3 | gr-load -q -p 0.005 > l.h5
  gr-drive -q -A 1e-5 --omega 0.1 --transient 0 --cycles 10 l.h5 -o state.h5
  w0=$(gr-modes -q --response --omega 0.02:0.4:77 state.h5 | gr-fit --peak --readout lorentzian | col /dev/stdin omega0)
  window=$(awk -v w="$w0" 'BEGIN { printf "%.6g:%.6g:13", 0.55 * w, 1.45 * w }')
  gr-drive -q -A 1e-5 --steps-per-sample 8 --omega "$window" state.h5 | gr-spectrum > driven.tsv
  gr-modes -q --response -A 1e-5 --omega "$window" state.h5 > predicted.tsv
  for row in $(seq 1 13); do close_to "$(col driven.tsv eta "$row")" "$(col predicted.tsv eta "$row")" 0.02; done
  close_to "$(gr-fit --peak --readout lorentzian driven.tsv | col /dev/stdin omega0)" "$(gr-fit --peak --readout lorentzian predicted.tsv | col /dev/stdin omega0)" 0.005
}

@test "compressional eta does not depend on the piston mass; shear eta does" {
  gr-pack -q -n 50 --seed 6 | gr-load -q -p 0.01 > s.h5
  for mode in compress shear; do
    gr-modes -q --mode "$mode" --response --piston-mass 1 --omega 0.05:0.3:11 s.h5 > light-$mode.tsv
    gr-modes -q --mode "$mode" --response --piston-mass 1000 --omega 0.05:0.3:11 s.h5 > heavy-$mode.tsv
  done
  for row in $(seq 1 11); do
    close_to "$(col light-compress.tsv eta "$row")" "$(col heavy-compress.tsv eta "$row")" 1e-9
    # the forces themselves do depend on it
    ! close_to "$(col light-compress.tsv S_t "$row")" "$(col heavy-compress.tsv S_t "$row")" 0.1 2>/dev/null
  done
  # In shear the piston's y, free and undriven, moves with a mass-dependent amplitude.
  ! close_to "$(col light-shear.tsv eta 6)" "$(col heavy-shear.tsv eta 6)" 0.01 2>/dev/null
}

@test "zero modes: one per angle and per free translation of the rattlers (gr-contacts' count), one more for the piston's x in shear" {
  # Three grains in a row pressed into the floor and one far away: exactly
  # zero, the 4 angles, the loose grain's 2 translations and the piston's y
  # (it touches nothing); and the row's slide along the floor (no tangential
  # spring, no side wall): 8 zero modes, 2 of them "more" than angles and rattlers.
  printf 'x\ty\tdiameter\n1\t0.49\t1\n1.99\t0.49\t1\n2.98\t0.49\t1\n8\t3\t1\n' > g.tsv
  gr-pack -q --import g.tsv --box 0,10,0,5 --gravity 0 -o row.h5
  gr-modes row.h5 2> err.txt > m.tsv
  cat err.txt >&2
  [ "$(body m.tsv | awk 'NR > 1 && $3 == 0 { n++ } END { print n + 0 }')" -eq 7 ]
  [[ "$(cat err.txt)" =~ "8 zero (4 angles, 2 rattler translations, 0 piston x, 2 more)" ]]
  # A loaded packing: the angles plus the rattlers' missing contacts.
  gr-pack -q -n 60 --seed 3 | gr-load -q -p 0.005 > l.h5
  n=60
  loose=$(gr-contacts -q l.h5 | grep -v '^#' | awk 'NR > 1 && $7 == 1 { s += 2 - $5 - $6 } END { print s + 0 }')
  for mode in compress shear; do
    gr-modes --mode "$mode" l.h5 2> err.txt > m.tsv
    largest=$(body m.tsv | awk 'NR > 1 { v = $3 < 0 ? -$3 : $3; if (v > m) m = v } END { print m }')
    zero=$(body m.tsv | awk -v l="$largest" 'NR > 1 && ($3 < 0 ? -$3 : $3) <= 1e-7 * l { n++ } END { print n }')
    piston=$([ "$mode" = shear ] && echo 1 || echo 0)
    [ "$zero" -eq $((n + loose + piston)) ]
    # every angle is a mode of its own: rotation share 1
    [ "$(body m.tsv | awk 'NR > 1 && $6 == 1 { n++ } END { print n }')" -eq "$n" ]
    [[ "$(cat err.txt)" =~ "$zero zero ($n angles, $loose rattler translations, $piston piston x, 0 more)" ]]
  done
}

@test "the modes' promises: v^T M v = 1 in the HDF5 shapes, the DOS integrates to 1, --count agrees with the dense modes" {
  gr-pack -q -n 40 --seed 2 | gr-load -q -p 0.01 > s.h5
  gr-modes -q s.h5 --vectors v.h5 --dos dos.tsv --bins 20 > m.tsv
  [ "$(attr v.h5 /format)" = '"gr-modes"' ]
  [ "$(attr v.h5 /format_version)" = 2 ]
  coords=$((3 * 40 + 1))
  k=$(body m.tsv | awk 'NR > 1 && $2 > 0 { print $1; exit }')
  for mode in "$k" $((coords - 1)); do
    h5dump -m %.17g -d shapes -s "$mode,0" -c "1,$coords" -y -w 0 v.h5 | awk '/DATA \{/ { getline; print; exit }' | tr ',' '\n' | grep . > v.txt
    h5dump -m %.17g -d mass -y -w 0 v.h5 | awk '/DATA \{/ { getline; print; exit }' | tr ',' '\n' | grep . > mass.txt
    [ "$(wc -l < v.txt)" -eq "$coords" ]
    close_to "$(paste v.txt mass.txt | awk '{ s += $1 * $1 * $2 } END { printf "%.15g", s }')" 1 1e-10
  done
  nonzero=$(body m.tsv | awk 'NR > 1 && $2 > 0 { n++ } END { print n }')
  [ "$(body dos.tsv | awk 'NR > 1 { n += $2 } END { print n }')" -eq "$nonzero" ]
  close_to "$(body dos.tsv | awk 'NR == 2 { w = 2 * $1 } NR > 1 { s += $3 * w } END { printf "%.12g", s }')" 1 1e-9
  # The 6 modes nearest omega = 0.5 by shift-invert, against the dense list.
  gr-modes -q --count 6 --near 0.5 s.h5 > near.tsv
  body m.tsv | awk 'NR > 1 { d = $2 - 0.5; print (d < 0 ? -d : d), $2 }' | sort -g | head -6 | awk '{ print $2 }' | sort -g > dense.txt
  body near.tsv | awk 'NR > 1 { print $2 }' | sort -g > sparse.txt
  paste dense.txt sparse.txt | while read -r a b; do close_to "$b" "$a" 1e-9; done
}

@test "gr-modes --response writes gr-spectrum's table: the same header, and gr-fit --peak --readout lorentzian reads it" {
  gr-pack -q -n 30 --seed 5 | gr-load -q -p 0.01 > s.h5
  gr-drive -q -A 0.001 --transient 1 --cycles 2 --omega 0.1 s.h5 | gr-spectrum > driven.tsv
  gr-modes -q --response -A 0.001 --omega 0.02:0.4:60 s.h5 > predicted.tsv
  [ "$(grep -v '^#' driven.tsv | head -1)" = "$(grep -v '^#' predicted.tsv | head -1)" ]
  [ "$(col predicted.tsv amplitude)" = 0.001 ] && [ "$(col predicted.tsv p)" = 0.01 ]
  # A prediction has no measured cycles: eta_sem nan, and gr-fit fits it unweighted.
  [ "$(column predicted.tsv eta_sem | sort -u)" = nan ]
  gr-fit --peak --readout lorentzian predicted.tsv 2> said.txt > fit.tsv
  grep -q 'unweighted (eta_sem is not a finite positive number' said.txt
  less_than 0.02 "$(col fit.tsv omega0)" && less_than "$(col fit.tsv omega0)" 0.4
  # A scales the forces, not eta: ten times A, a hundred times S_t
  gr-modes -q --response -A 0.01 --omega 0.02:0.4:60 s.h5 > tenfold.tsv
  for row in 1 30 60; do
    close_to "$(col tenfold.tsv eta "$row")" "$(col predicted.tsv eta "$row")" 1e-12
    close_to "$(col tenfold.tsv S_t "$row")" "$(awk -v s="$(col predicted.tsv S_t "$row")" 'BEGIN { printf "%.17g", 100 * s }')" 1e-12
  done
}

@test "gr-modes errors: usage (exit 2), bad data (exit 1), one line each, no output" {
  gr-pack -q -n 20 | gr-load -q > s.h5
  run gr-modes --response s.h5 -o r.tsv
  [ "$status" -eq 2 ] && [[ "$output" =~ "--response: needs --omega LIST" ]]
  run gr-modes --response --omega 0.1:0.2:0 s.h5 -o r.tsv
  [ "$status" -eq 2 ] && [[ "$output" =~ "count must be a positive integer" ]]
  run gr-modes --mode sideways s.h5 -o r.tsv
  [ "$status" -eq 2 ] && [[ "$output" =~ "--mode: must be compress or shear" ]]
  run gr-modes --response --omega 0.1 --count 3 s.h5 -o r.tsv
  [ "$status" -eq 2 ] && [[ "$output" =~ "--count: does not combine with --response" ]]
  run gr-modes --omega 0.1 s.h5 -o r.tsv
  [ "$status" -eq 2 ] && [[ "$output" =~ "--omega: needs --response" ]]
  run gr-modes --near 0.1 s.h5 -o r.tsv
  [ "$status" -eq 2 ] && [[ "$output" =~ "--near: needs --count" ]]
  run gr-modes --count 100000 s.h5 -o r.tsv
  [ "$status" -eq 2 ] && [[ "$output" =~ "--count: must be below" ]]
  printf 'not hdf5\n' > bad.h5
  run gr-modes bad.h5 -o r.tsv
  [ "$status" -eq 1 ] && [ "${#lines[@]}" -eq 1 ]
  only_files s.h5 bad.h5
}

@test "make modes: the figure as PNG and PDF, its tables with their columns and finite values, the low modes' shapes, the localised modes and the soft spots" {
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} modes DEMO_N=60 DEMO_DIR="$BATS_TEST_TMPDIR/demo" MODES_DIR="$BATS_TEST_TMPDIR/modes" > make.log 2>&1 ||
    { cat make.log; false; }
  dir="$BATS_TEST_TMPDIR/modes"
  [ "$(head -c 8 "$dir/modes.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]
  [ "$(head -c 5 "$dir/modes.pdf")" = "%PDF-" ]
  [ "$(grep -v '^#' "$dir/modes.tsv" | head -1 | tr '\t' ' ')" = "mode omega omega2 participation piston rotation drive top bottom" ]
  [ "$(grep -v '^#' "$dir/dos.tsv" | head -1 | tr '\t' ' ')" = "omega count dos" ]
  [ "$(grep -v '^#' "$dir/shapes.tsv" | head -1 | tr '\t' ' ')" = "mode omega i x y diameter dx dy" ]
  [ "$(header "$dir/localised.tsv")" = "i x y diameter share" ]
  [ "$(header "$dir/spots.tsv")" = "x y delta_r prominence omega amplitude p" ]
  # the shapes are the N/5 = 12 lowest modes above zero of the modes table
  [ "$(body "$dir/shapes.tsv" | wc -l)" -eq $((12 * 60 + 1)) ]
  [ "$(body "$dir/shapes.tsv" | awk 'NR > 1 { print $1 }' | uniq | tr '\n' ' ')" = \
    "$(body "$dir/modes.tsv" | awk 'NR > 1 { v = $3 < 0 ? -$3 : $3; if (v > m) m = v; w[NR] = $3; k[NR] = $1 } END { for (r = 2; r <= NR && n < 12; r++) if (w[r] > 1e-7 * m) { printf "%s ", k[r]; n++ } }')" ]
  for f in modes dos shapes localised; do
    body "$dir/$f.tsv" | awk 'NR > 1 { for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) exit 1 }'
  done
  # the localised modes: the 5 of those 12 with the lowest participation ratio (from the modes table), and
  # every grain's share of each mode's energy summing to 1 over the grains: to 5 in all
  [ "$(grep '^# localised mode' "$dir/localised.tsv" | awk '{ sub(":", "", $4); print $4 }' | sort -n | tr '\n' ' ')" = \
    "$(body "$dir/shapes.tsv" | awk 'NR > 1 { print $1 }' | uniq | awk 'NR == FNR { low[$1]; next } FNR > 1 && ($1 in low) { print $4, $1 }' - <(body "$dir/modes.tsv") | sort -g | head -5 | awk '{ print $2 }' | sort -n | tr '\n' ' ')" ]
  [ "$(rows "$dir/localised.tsv")" -eq 60 ]
  close_to "$(column "$dir/localised.tsv" share | awk '{ s += $1 } END { print s }')" 5 1e-4
  # the figure: every row of one width, the pictures of the box over one range; each mode named by its
  # rank above zero, the number of modes.tsv beside it
  (cd "$ROOT" && gnuplot -e "dir='$dir'; out='$dir/check'; terminals='pngcairo dumb'; layout='$dir/layout.txt'; p='0.005'; n='60'; A='0.025'; tsv='pipelines/tsv-awk'" pipelines/modes.gp)
  [ "$(grep -c ' width ' "$dir/layout.txt")" -eq 16 ]
  head -8 "$dir/layout.txt" | awk '{ w = $NF; if (!n++) a = w; d = w - a; if (d * d > (0.01 * a) ^ 2) exit 1 }'
  [ "$(head -8 "$dir/layout.txt" | awk '$1 == "picture" { print $4, $5, $7, $8 }' | sort -u | wc -l)" -eq 1 ]
  first=$(body "$dir/shapes.tsv" | awk 'NR == 2 { print $1 }')
  grep -qF "the 1st mode above zero (modes.tsv: mode $first)" "$dir/check.txt"
  grep -qF "the 2nd mode above zero (modes.tsv: mode $((first + 1)))" "$dir/check.txt"
  # a table as the tools write them: the history of its input, its own line, a unit for every column
  for tool in gr-pack gr-load gr-modes; do grep -q "^# $tool " "$dir/localised.tsv"; done
  grep -q '^# pipelines/modes.mk: .*localised.tsv, .*MODES_LOCALISED=5 modes of lowest participation ratio' "$dir/localised.tsv"
  [ "$(grep '^# units:' "$dir/localised.tsv" | sed 's/^# units: //; s/ \[[^]]*\]//g')" = "$(header "$dir/localised.tsv")" ]
  # the soft spots of a sweep of the same loaded state around its predicted peak (--omega auto:9), at its largest eta
  [ "$(gr-spectrum "$dir/sweep.h5" | rows /dev/stdin)" -eq 9 ]
  [ "$(rows "$dir/spots.tsv")" -ge 1 ]
  close_to "$(col "$dir/spots.tsv" omega)" "$(gr-spectrum "$dir/sweep.h5" | "$ROOT/pipelines/tsv-awk" 'data && v("eta") > m { m = v("eta"); w = v("omega") } END { print w }')" 1e-9
}

# Shear through the tangential damping alone: two grains side by side
# between the floor and the piston, walls on both sides (no buckling
# direction, no weak contact). The engine's driven eta is the truth.
@test "shear: a two-grain cell's predicted eta and phase agree with a driven shear sweep within 1%" {
  printf 'x\ty\tdiameter\n0.5\t0.5\t1\n1.49\t0.5\t1\n' > two.tsv
  gr-pack -q --import two.tsv --box 0,1.99,0,1 --gravity 0 -o two.h5
  gr-load -q -p 0.005 two.h5 > loaded.h5
  w=0.05,0.2,0.5,1
  gr-drive -q --mode shear -A 1e-5 --steps-per-sample 8 --transient 200 --omega "$w" loaded.h5 | gr-spectrum > driven.tsv
  gr-modes -q --mode shear --response -A 1e-5 --omega "$w" loaded.h5 > predicted.tsv
  for row in 1 2 3 4; do
    close_to "$(col driven.tsv eta "$row")" "$(col predicted.tsv eta "$row")" 0.01
    close_to "$(col driven.tsv S_t "$row")" "$(col predicted.tsv S_t "$row")" 0.01
    close_to "$(col driven.tsv phase "$row")" "$(col predicted.tsv phase "$row")" 0.01
  done
}

# gr-drive --omega auto: N frequencies from 0.4 to 1.6 times the peak that
# gr-modes --response predicts (here fitted on a grid of its own), the grid
# in the record's history to 17 digits, and the driven peak inside the
# window, away from its ends, at a small and at a paper amplitude.
@test "gr-drive --omega auto:N sweeps N frequencies around the predicted peak, and the driven peak lies inside at A = 1e-5 and 0.025" {
  gr-pack -q -n 60 --seed 1 | gr-load -q -p 0.005 > l.h5
  w0=$(gr-modes -q --response --omega 0.02:0.4:77 l.h5 | gr-fit --peak --readout lorentzian | col /dev/stdin omega0)
  for A in 1e-5 0.025; do
    gr-drive -A "$A" --omega auto:13 --transient 10 --cycles 20 l.h5 -o sweep.h5 2> err.txt
    grep -q '^gr-drive: --omega auto: the linear response predicts omega_0 = ' err.txt
    gr-spectrum sweep.h5 > eta.tsv
    [ "$(rows eta.tsv)" -eq 13 ]
    close_to "$(col eta.tsv omega 1)" "$(awk -v w="$w0" 'BEGIN { print 0.4 * w }')" 0.01
    close_to "$(col eta.tsv omega 13)" "$(awk -v w="$w0" 'BEGIN { print 1.6 * w }')" 0.01
    # evenly spaced, and the grid the history names (gr-spectrum prints 12 digits)
    column eta.tsv omega | awk 'NR > 1 { d = $1 - p; if (NR > 2 && (d - d0 > 1e-9 * $1 || d0 - d > 1e-9 * $1)) exit 1; d0 = d } { p = $1 }'
    h5dump -a /history sweep.h5 | grep -o 'omega auto:13 = [^]]*' | sed 's/.*= //' | tr ',' '\n' > grid.txt
    [ "$(wc -l < grid.txt)" -eq 13 ]
    paste grid.txt <(column eta.tsv omega) | awk '{ d = $1 - $2; if (d < 0) d = -d; if (d > 1e-10 * $1) exit 1 }'
    # the driven peak: fitted (gr-fit refuses a maximum at an end), inside the second to the twelfth frequency
    peak=$(gr-fit --peak --readout lorentzian eta.tsv | col /dev/stdin omega0)
    less_than "$(col eta.tsv omega 2)" "$peak"
    less_than "$peak" "$(col eta.tsv omega 12)"
  done
  # the history's 17-digit grid, given as a list, sweeps the same record (settings, every number)
  gr-drive -q -A 0.025 --omega auto:5 --transient 0 --cycles 2 l.h5 -o auto.h5
  list=$(h5dump -a /history auto.h5 | grep -o 'omega auto:5 = [^]]*' | sed 's/.*= //')
  [ "$(echo "$list" | tr , "\n" | wc -l)" -eq 5 ]
  gr-drive -q -A 0.025 --omega "$list" --transient 0 --cycles 2 l.h5 -o list.h5
  [ "$(h5dump -a /sweep_settings auto.h5 | grep '(0)')" = "$(h5dump -a /sweep_settings list.h5 | grep '(0)')" ]
  [ "$(data_of <(gr-spectrum auto.h5))" = "$(data_of <(gr-spectrum list.h5))" ]
  # --omega auto alone gives the documented default count, 31
  gr-drive -q -A 1e-5 --omega auto --transient 0 --cycles 1 l.h5 | gr-spectrum > all.tsv
  [ "$(rows all.tsv)" -eq 31 ]
}

@test "gr-drive --omega auto: bad forms are usage errors (exit 2); a state whose response has no peak is bad data (exit 1)" {
  gr-pack -q -n 20 --seed 1 | gr-load -q -p 0.005 > l.h5
  for form in auto:0 auto:x auto: auto:-3 auto:2.5 autox auto:13:log; do
    fails 2 "^gr-drive: --omega: expected auto or auto:N, N from 1 to 100000, got '$form'\$" gr-drive -q --omega "$form" l.h5 -o out.h5
  done
  # two grains side by side between the floor and the piston: in shear their eta rises up to the contact frequency
  printf 'x\ty\tdiameter\n0.5\t0.5\t1\n1.49\t0.5\t1\n' > two.tsv
  gr-pack -q --import two.tsv --box 0,1.99,0,1 --gravity 0 -o two.h5
  gr-load -q -p 0.005 two.h5 > two-l.h5
  fails 1 '^gr-drive: two-l.h5: its linear response has no peak between omega = .* and .* \(the largest eta is at omega = .*\): no resonance to sweep around$' \
    gr-drive -q --mode shear --omega auto:5 two-l.h5 -o out.h5
  only_files l.h5 two.tsv two.h5 two-l.h5
}

@test "gr-modes --response --omega auto:N: the window gr-drive --omega auto:N sweeps, at the same frequencies" {
  gr-pack -q -n 20 --seed 1 | gr-load -q -p 0.005 > l.h5
  gr-modes -q --response --omega auto:7 l.h5 -o lin.tsv
  gr-drive -q --omega auto:7 --cycles 1 --transient 0 --samples 8 l.h5 -o r.h5
  grid=$(h5dump -a /history r.h5 | grep -o '\[omega auto:7 = [^]]*\]')
  [ -n "$grid" ]
  grep -qF "$grid" lin.tsv
  [ "$(rows lin.tsv)" -eq 7 ]
  paste <(column lin.tsv omega) <(h5dump -m %.17g -d /sweep/omega r.h5 | awk '/DATA \{/ { d = 1; next } d && /\}/ { exit } d { sub(/.*\): /, ""); sub(/,$/, ""); print }') |
    awk '{ d = $1 - $2; if (d * d > 1e-22 * $2 * $2) exit 1; n++ } END { exit n != 7 }'
  fails 2 "^gr-modes: --omega: expected auto or auto:N, N from 1 to 100000, got 'auto:0'\$" gr-modes --response --omega auto:0 l.h5 -o x.tsv
  [ ! -e x.tsv ]
}

# Which state a shear prediction linearises: the first shear cycles, even at
# A = 1e-5, open weak contacts that the loading left (60 grains, seed 1: 98 + 24
# contacts -> 96 + 23) and the piston slides; linearised about the state
# they leave, the prediction is the driven sweep's; about the loaded state
# it is not.
@test "shear, 60 grains at A = 1e-5: linearised about the state after 10 shear cycles, eta within 2% and omega_0 within 0.5% of the driven sweep; about the loaded state not" {
  plain_pass_only "long sweeps or relaxations; the shorter tests run these code paths sanitized"
  gr-pack -q -n 60 --seed 1 | gr-load -q -p 0.005 > l.h5
  gr-drive -q --mode shear -A 1e-5 --omega 0.05 --transient 0 --cycles 10 l.h5 -o settled.h5
  gr-drive -q --mode shear -A 1e-5 --steps-per-sample 8 --transient 10 --cycles 20 --omega auto:13 settled.h5 | gr-spectrum > driven.tsv
  w=$(column driven.tsv omega | paste -sd,)
  gr-modes -q --mode shear --response -A 1e-5 --omega "$w" settled.h5 > predicted.tsv
  gr-modes -q --mode shear --response -A 1e-5 --omega "$w" l.h5 > loaded.tsv
  worst=0
  for row in $(seq 1 13); do
    close_to "$(col predicted.tsv eta "$row")" "$(col driven.tsv eta "$row")" 0.02
    worst=$(awk -v a="$(col loaded.tsv eta "$row")" -v b="$(col driven.tsv eta "$row")" -v w="$worst" 'BEGIN { d = a / b - 1; if (d < 0) d = -d; print (d > w ? d : w) }')
  done
  # the same fit of both: unweighted (the prediction has no eta_sem)
  close_to "$(gr-fit --peak --readout lorentzian predicted.tsv | col /dev/stdin omega0)" "$(gr-fit --peak --readout lorentzian --y-err none driven.tsv | col /dev/stdin omega0)" 0.005
  less_than 0.1 "$worst"
}
