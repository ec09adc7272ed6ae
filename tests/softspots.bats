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
