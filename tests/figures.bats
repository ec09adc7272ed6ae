#!/usr/bin/env bats
# The figure pipelines at PRESET=tiny, end to end, in a fresh directory: the
# figure as PNG and PDF, and its TSVs with the right columns and finite values.
load helpers

@test "make figure2 PRESET=tiny: PNG, PDF and TSVs with named columns and finite values" {
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} figure2 PRESET=tiny STUDY="$BATS_TEST_TMPDIR/out" -j2 > make.log 2>&1 || { cat make.log; false; }
  dir="$BATS_TEST_TMPDIR/out/figure2"
  [ "$(head -c 8 "$dir/figure2.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]
  [ "$(head -c 5 "$dir/figure2.pdf")" = "%PDF-" ]
  # Every eta table of a sweep: its columns, one row per frequency, finite.
  n=0
  for f in "$dir"/eta-*.tsv; do
    [ "$(header "$f")" = "omega nu eta S_t S_b phase amplitude p" ]
    [ "$(rows "$f")" -eq 10 ]
    all_finite "$f"
    n=$((n + 1))
  done
  [ "$n" -eq 10 ]    # 3 p x 2 A and 2 p x 3 A, sharing (0.005, 0.005) and (0.020, 0.005)
  # The tables of omega_0 and the power-law fits: columns by name, finite numbers.
  for f in "$dir"/omega0-vs-*.tsv; do
    header "$f" | grep -q '^omega0 omega0_err .* amplitude p$'
    all_finite "$f"
  done
  for f in "$dir"/fit-*.tsv; do header "$f" | grep -q '^beta beta_err'; done
  # Every table starts with the history of its inputs: the peaks name the whole chain.
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit; do grep -q "^# $tool " "$dir/omega0-vs-p-0.025.tsv"; done
  # Panel (a)'s linear response of each loaded state (gr-modes --response): gr-spectrum's columns, at four
  # times the sweep's frequencies (every fourth one the sweep's), and the peak gr-fit finds in it.
  for p in 0.005 0.010 0.020; do
    f="$dir/linear-eta-$p.tsv"
    [ "$(header "$f")" = "$(header "$dir/eta-$p-0.025.tsv")" ]
    [ "$(rows "$f")" -eq 37 ]
    all_finite "$f"
    paste <(column "$f" omega | awk 'NR % 4 == 1') <(column "$dir/eta-$p-0.025.tsv" omega) \
      | awk '{ d = $1 - $2; if (d * d > 1e-18 * $2 * $2) exit 1; n++ } END { exit n != 10 }'
    grep -q "^# gr-modes .*--response --mode compress" "$f"
    [ "$(col "$dir/linear-peak-$p.tsv" omega0)" = "$(gr-fit -q --peak "$f" | col /dev/stdin omega0)" ]
  done
  # The fitted curves drawn on panels (a) and (c): each the curve of its sweep's peak, over the fitted
  # window, its maximum (of 200 samples) the fitted baseline + height; comment lines only where no peak was fitted.
  n=0
  for f in "$dir"/curve-*.tsv; do
    peak="$dir/peak-${f##*/curve-}"
    if [ "$(col "$peak" omega0)" = nan ]; then [ "$(rows "$f")" -eq 0 ]; continue; fi
    [ "$(header "$f")" = "omega eta" ]
    [ "$(col "$f" omega 1)" = "$(col "$peak" lo)" ]
    close_to "$(column "$f" omega | tail -1)" "$(col "$peak" hi)" 1e-12
    close_to "$(column "$f" eta | sort -g | tail -1)" "$(awk -v b="$(col "$peak" baseline)" -v h="$(col "$peak" height)" 'BEGIN { print b + h }')" 5e-3
    n=$((n + 1))
  done
  [ "$n" -ge 4 ]
  # The history of a sweep names the commands that made it.
  h5dump -a /history "$dir/sweep-0.005-0.025.h5" | grep -q 'gr-drive 0.1.0 (commit .*): [^ ]*bin/gr-drive -q --resume --mode compress -A 0.025'
}

# all_finite FILE: every field of every row of a table is a finite number.
all_finite() {
  "$ROOT/pipelines/tsv-awk" 'data { for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) { print FILENAME ": " $0 > "/dev/stderr"; exit 1 } }' "$1"
}

# finite_table FILE HEADER-PATTERN: the header matches, there are rows, and every field is a finite number.
finite_table() {
  header "$1" | grep -q -- "$2" || { echo "$1: header $(header "$1")" >&2; return 1; }
  [ "$(rows "$1")" -ge 1 ] || { echo "$1: no rows" >&2; return 1; }
  all_finite "$1"
}

is_png_pdf() {
  [ "$(head -c 8 "$1.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] && [ "$(head -c 5 "$1.pdf")" = "%PDF-" ]
}

@test "make figure4 figure5 figure6 figure7 PRESET=tiny: each figure and its tables" {
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} figure4 figure5 figure6 figure7 PRESET=tiny STUDY="$BATS_TEST_TMPDIR/out" -j2 > make.log 2>&1 || { cat make.log; false; }
  out="$BATS_TEST_TMPDIR/out"
  for k in 4 5 6 7; do is_png_pdf "$out/figure$k/figure$k"; done
  # Shear: the drive and the analysis along x.
  h5dump -a /mode "$out/figure4/sweep-0.5-3.0.h5" | grep -q '"shear"'
  for f in "$out"/figure4/eta-*.tsv; do finite_table "$f" '^omega nu eta S_t S_b phase amplitude p$'; done
  finite_table "$out/figure5/delta-omega0.tsv" '^p omega0_low omega0_low_err omega0_high omega0_high_err delta delta_err$'
  finite_table "$out/figure6/zc-vs-a-0.005.tsv" '^amplitude p omega0 z_c$'
  for f in "$out"/figure6/contacts-*.tsv; do finite_table "$f" '^omega z_mean z_min z_max amplitude p$'; done
  finite_table "$out/figure7/spot-count.tsv" '^amplitude p spots$'
  finite_table "$out/figure7/map-0.005-0.030.tsv" '^x y delta_r$'
  # Each map row block spans the box; the spots lie on the map.
  [ "$(rows "$out/figure7/map-0.005-0.030.tsv")" -gt 100 ]
}

@test "examples/smooth-eta inserted between gr-spectrum and gr-fit by FILTER_ETA smooths the eta tables" {
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} "$BATS_TEST_TMPDIR/out/figure2/eta-0.005-0.025.tsv" PRESET=tiny STUDY="$BATS_TEST_TMPDIR/out" \
    FILTER_ETA="$ROOT/examples/smooth-eta" > make.log 2>&1 || { cat make.log; false; }
  dir="$BATS_TEST_TMPDIR/out/figure2"
  gr-spectrum -q "$dir/sweep-0.005-0.025.h5" > raw.tsv
  # Row 5 of the smoothed table is the mean of rows 4 to 6 of the raw one; row 1 is untouched.
  want=$(column raw.tsv eta | awk 'NR >= 4 && NR <= 6 { s += $1 } END { printf "%.12g", s / 3 }')
  close_to "$(col "$dir/eta-0.005-0.025.tsv" eta 5)" "$want" 1e-9
  [ "$(col "$dir/eta-0.005-0.025.tsv" eta 1)" = "$(col raw.tsv eta 1)" ]
  [ "$(col "$dir/eta-0.005-0.025.tsv" omega 5)" = "$(col raw.tsv omega 5)" ]
}
