#!/usr/bin/env bats
# gr-softspots: the map and its local maxima, on fields of known shape and
# on a real sweep.
load helpers

@test "two displacement bumps of known place give two soft spots there, the higher first" {
  gr-pack -q -n 300 --seed 4 -o s.h5
  gr-probe bumps s.h5 r.h5 8 6 20 9
  gr-softspots r.h5 --map map.tsv > spots.tsv
  [ "$(rows spots.tsv)" -eq 2 ]
  awk -v x="$(col spots.tsv x 1)" -v y="$(col spots.tsv y 1)" 'BEGIN { d = (x - 8) ^ 2 + (y - 6) ^ 2; exit !(d < 1) }'
  awk -v x="$(col spots.tsv x 2)" -v y="$(col spots.tsv y 2)" 'BEGIN { d = (x - 20) ^ 2 + (y - 9) ^ 2; exit !(d < 1) }'
  # The map of a kernel average stays between the lowest and highest delta r.
  column map.tsv delta_r | awk '{ if ($1 < 0.01 - 1e-12 || $1 > 1.01 + 1e-12) exit 1; n++ } END { exit !(n > 100) }'
}

@test "a flat field has no soft spot; a threshold above the peaks leaves none" {
  gr-pack -q -n 100 --seed 4 -o s.h5
  gr-probe bumps s.h5 r.h5 1000 1000 2000 2000       # bumps far outside: delta r = 0.01 everywhere
  gr-softspots -q r.h5 > spots.tsv
  [ "$(rows spots.tsv)" -eq 0 ]
  gr-probe bumps s.h5 r2.h5 5 4 12 5
  gr-softspots -q --threshold 2 r2.h5 > none.tsv
  [ "$(rows none.tsv)" -eq 0 ]
}

@test "on a real sweep: the frequency chosen by --peak, --omega and --index agree, and spots lie in the box" {
  gr-pack -q -n 80 --seed 3 | gr-load -q | gr-drive -q -A 0.02 --omega 0.05:0.2:7 -o r.h5
  gr-spectrum r.h5 | gr-fit --peak > peak.tsv
  gr-softspots -q --peak peak.tsv r.h5 > a.tsv
  w=$(col a.tsv omega)
  gr-softspots -q --omega "$w" r.h5 > b.tsv
  cmp <(data_of a.tsv) <(data_of b.tsv)
  k=$(awk -v w="$w" 'BEGIN { printf "%d", (w - 0.05) / 0.025 + 0.5 }')
  gr-softspots -q --index "$k" r.h5 > c.tsv
  cmp <(data_of a.tsv) <(data_of c.tsv)
  [ "$(rows a.tsv)" -ge 1 ]
  width=$(h5dump -a /state/walls/right r.h5 | awk '/\(0\)/ { print $2 }')
  "$ROOT/pipelines/tsv-awk" -v w="$width" 'data { if (v("x") < 0 || v("x") > w || v("delta_r") <= 0) exit 1 }' a.tsv
  run gr-softspots --index 7 r.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "the record has 7 frequencies" ]]
  run gr-softspots --index 1 --omega 0.1 r.h5
  [ "$status" -eq 2 ]
}

@test "gr-softspots and lib/analysis/softspot_selection (gr-probe softspot-selection) find the same spots by every criterion" {
  gr-pack -q -n 300 --seed 4 -o s.h5
  gr-probe bumps s.h5 bumps.h5 8 6 20 9
  gr-probe spikes s.h5 spikes.h5 1 0.1 3 10 > /dev/null
  for r in bumps spikes; do
    for c in "sigmas 1.5" "threshold 0.3" "prominence 0" "outliers 5.5"; do
      set -- $c
      gr-softspots "--$1" "$2" $r.h5 -o tool.tsv 2> said.txt
      gr-probe softspot-selection $r.h5 "$1" "$2" > lib.tsv
      diff <(data_of tool.tsv) <(data_of lib.tsv)
      # the frequency and the criterion's text, as the tool says them
      said=$(sed -n 's/.*(frequency \([0-9]*\) of [0-9]*): [0-9]* soft spots \(.*\) (map [0-9]* x [0-9]*)$/\1: \2/p' said.txt)
      [ -n "$said" ] && [ "# frequency $said" = "$(tail -n 1 lib.tsv)" ]
    done
  done
}

@test "prominence: of two bumps, the lower's is its height above the saddle the map's level sets give; the highest's, above the lowest node" {
  gr-pack -q -n 300 --seed 4 -o s.h5
  gr-probe bumps s.h5 r.h5 8 6 20 9
  gr-softspots -q --prominence 0 r.h5 --map map.tsv > spots.tsv
  [ "$(rows spots.tsv)" -eq 2 ]
  # A second method: the saddle is the highest level t at which the lower peak's
  # node still reaches a higher node through nodes above t (bisection, flood fill).
  saddle=$("$ROOT/pipelines/tsv-awk" -v px="$(col spots.tsv x 2)" -v py="$(col spots.tsv y 2)" '
    data { k = n++; X[k] = v("x"); Y[k] = v("y"); V[k] = v("delta_r"); if (X[k] == px && Y[k] == py) start = k }
    END {
      h = X[1] - X[0]; lo = 0; hi = V[start]
      for (it = 0; it < 50; it++) {
        t = (lo + hi) / 2; delete seen; delete q; qh = qt = 0; q[qt++] = start; seen[start] = 1; up = 0
        while (qh < qt && !up) {
          k = q[qh++]
          for (j = 0; j < n; j++)
            if (!(j in seen) && V[j] > t && (X[j] - X[k]) ^ 2 + (Y[j] - Y[k]) ^ 2 < 2.5 * h * h) {
              seen[j] = 1; q[qt++] = j; if (V[j] > V[start]) up = 1 }
        }
        if (up) lo = t; else hi = t
      }
      printf "%.12g\n", lo }' map.tsv)
  close_to "$(col spots.tsv prominence 2)" "$(awk -v a="$(col spots.tsv delta_r 2)" -v s="$saddle" 'BEGIN { printf "%.12g", a - s }')" 1e-6
  lowest=$(column map.tsv delta_r | sort -g | head -1)
  close_to "$(col spots.tsv prominence 1)" "$(awk -v a="$(col spots.tsv delta_r 1)" -v s="$lowest" 'BEGIN { printf "%.12g", a - s }')" 1e-9
  # a criterion above the lower's prominence keeps the higher only
  spread=$(gr-softspots --prominence 0 r.h5 2>&1 > /dev/null | sed -n 's/.*the spread \([0-9.e+-]*\)).*/\1/p')
  k=$(awk -v p="$(col spots.tsv prominence 2)" -v s="$spread" 'BEGIN { print 1.01 * p / s }')
  gr-softspots -q --prominence "$k" r.h5 > one.tsv
  [ "$(rows one.tsv)" -eq 1 ]
  [ "$(col one.tsv x)" = "$(col spots.tsv x 1)" ]
  # a field flat but for rounding has none at any K
  gr-probe bumps s.h5 flat.h5 1000 1000 2000 2000
  gr-softspots -q --prominence 0 flat.h5 > flat.tsv
  [ "$(rows flat.tsv)" -eq 0 ]
}

@test "--null: the same displacements dealt out at random, reproducibly; one criterion at a time" {
  gr-pack -q -n 300 --seed 4 -o s.h5
  gr-probe bumps s.h5 r.h5 8 6 20 9
  gr-softspots -q --null 1 --map a.tsv r.h5 > /dev/null
  gr-softspots -q --null 1 --map b.tsv r.h5 > /dev/null
  gr-softspots -q --null 2 --map c.tsv r.h5 > /dev/null
  gr-softspots -q --map real.tsv r.h5 > /dev/null
  cmp <(data_of a.tsv) <(data_of b.tsv)
  ! cmp -s <(data_of a.tsv) <(data_of c.tsv)
  # the bumps are spread out: the null map's largest value is below the real one's
  less_than "$(column a.tsv delta_r | sort -g | tail -1)" "$(column real.tsv delta_r | sort -g | tail -1)"
  fails 2 '^gr-softspots: give at most one of --sigmas, --threshold, --prominence and --outliers$' gr-softspots --prominence 2 --threshold 1 r.h5
  fails 2 '^gr-softspots: give at most one of --sigmas, --threshold, --prominence and --outliers$' gr-softspots --prominence 2 --sigmas 1 r.h5
  fails 2 '^gr-softspots: give at most one of --sigmas, --threshold, --prominence and --outliers$' gr-softspots --outliers 5.5 --threshold 1 r.h5
  fails 2 '^gr-softspots: --radius: needs --outliers K$' gr-softspots --radius 3 r.h5
}

@test "--outliers 5.5: planted single grains are found, exactly they, on a noisy field; noise alone seldom gives a spot" {
  gr-pack -q -n 700 --seed 4 -o s.h5
  # three grains raised by 10 noise standard deviations on a smooth field with 10% noise: exactly those three
  for seed in 1 2 3; do
    gr-probe spikes s.h5 r.h5 $seed 0.1 3 10 > planted.txt
    gr-softspots -q --outliers 5.5 r.h5 > spots.tsv
    [ "$(rows spots.tsv)" -eq 3 ]
    "$ROOT/pipelines/tsv-awk" 'FNR == NR { px[++n] = $1; py[n] = $2; next }
      data { for (i = 1; i <= n; i++) if ((v("x") - px[i]) ^ 2 + (v("y") - py[i]) ^ 2 < 1e-18) { hit[i]++; ok++ } }
      END { for (i = 1; i <= n; i++) if (hit[i] != 1) exit 1; exit ok != 3 }' planted.txt spots.tsv
    # the same field scaled: the same spots (the criterion is in units of the map's own spread)
    gr-probe spikes s.h5 r5.h5 $seed 0.5 3 10 > /dev/null
    [ "$(gr-softspots -q --outliers 5.5 r5.h5 | column /dev/stdin x | sort)" = "$(column spots.tsv x | sort)" ]
  done
  # spikes of 3 noise standard deviations are noise: not found
  gr-probe spikes s.h5 weak.h5 1 0.1 3 3 > /dev/null
  [ "$(gr-softspots -q --outliers 5.5 weak.h5 | rows /dev/stdin)" -eq 0 ]
  # 20 maps of noise alone: at most 2 with a spot (the calibration: fewer than 1 in 20)
  n=0
  for seed in $(seq 11 30); do
    gr-probe spikes s.h5 noise.h5 $seed 0.1 0 0 > /dev/null
    [ "$(gr-softspots -q --outliers 5.5 noise.h5 | rows /dev/stdin)" -eq 0 ] || n=$((n + 1))
  done
  [ "$n" -le 2 ]
  # a looser criterion finds spots in the same noise: the test can tell
  [ "$(gr-softspots -q --outliers 2 noise.h5 | rows /dev/stdin)" -gt 0 ]
}
