#!/usr/bin/env bats
# The figure pipelines at PRESET=tiny, end to end, in a fresh directory: the
# figure as PNG and PDF, and its TSVs with the right columns and finite values;
# and the plans make makes of a finished study (nothing stale, nothing twice).
load helpers

FIGURES="figure2 figure4 figure5 figure6 figure7"

setup() {
  cd "$BATS_TEST_TMPDIR" || return 1
  plain_pass_only "the studies run the tools the other tests run sanitized"
}

# One study of every figure, made once for the file (the tests below read it,
# or plan on it with make -n, or copy it before they change it).
setup_file() {
  [ -z "${GR_MAKEFLAGS:-}" ] || return 0  # each test skips (plain_pass_only)
  export STUDY_DIR="$BATS_FILE_TMPDIR/out"
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} $FIGURES PRESET=tiny STUDY="$STUDY_DIR" -j2 > "$BATS_FILE_TMPDIR/make.log" 2>&1 ||
    { cat "$BATS_FILE_TMPDIR/make.log" >&2; return 1; }
}

# sweep_file P A [MODE]: the store's sweep of the tiny study at load P, amplitude A.
sweep_file() {
  ls "$STUDY_DIR"/runs/n40-s1/p$1/${3:-compress}-a$2-w*.sweep.h5
}

@test "make figure2 PRESET=tiny: PNG, PDF and TSVs with named columns and finite values" {
  fig="$STUDY_DIR/figure2"
  dir="$fig/s1"    # the tables of the one packing (seed 1); the figure's own are the ensemble's
  [ "$(head -c 8 "$fig/figure2.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]
  [ "$(head -c 5 "$fig/figure2.pdf")" = "%PDF-" ]
  # Every eta table of a sweep: its columns, one row per frequency, finite.
  n=0
  for f in "$dir"/eta-*.tsv; do
    [ "$(header "$f")" = "omega nu eta S_t S_b phase amplitude p eta_sem branch epsilon stress" ]
    [ "$(rows "$f")" -eq 10 ]
    all_finite "$f"
    n=$((n + 1))
  done
  [ "$n" -eq 10 ]    # 3 p x 2 A and 2 p x 3 A, sharing (0.005, 0.005) and (0.020, 0.005)
  # The packing's tables of omega_0 (a row for every p, nan where no peak was fitted) and the power-law fits.
  for f in "$dir"/omega0-vs-p-*.tsv; do
    header "$f" | grep -q '^omega0 omega0_err .* amplitude p branch phase epsilon stress$'
    [ "$(rows "$f")" -eq 3 ]
    "$ROOT/pipelines/tsv-awk" 'data && v("omega0") != "nan"' "$f" | grep -q .
  done
  for f in "$dir"/fit-*.tsv "$fig"/fit-*.tsv; do header "$f" | grep -q '^beta beta_err'; done
  # The ensemble of one packing: its means are the packing's values, with the packing's own errors.
  paste <(column "$fig/omega0-vs-p-0.025.tsv" omega0_mean) <(column "$dir/omega0-vs-p-0.025.tsv" omega0) | awk '$1 != $2 { exit 1 }'
  [ "$(column "$fig/omega0-vs-p-0.025.tsv" omega0_sem | sort -u)" = nan ]
  [ "$(col "$fig/fit-p-0.025.tsv" beta)" = "$(col "$dir/fit-p-0.025.tsv" beta)" ]
  # Every table starts with the history of its inputs: the peaks name the whole chain.
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit gr-ensemble; do grep -q "^# $tool " "$fig/omega0-vs-p-0.025.tsv"; done
  # Panel (a)'s linear response of each loaded state (gr-modes --response): gr-spectrum's columns, at four
  # times the sweep's frequencies (every fourth one the sweep's), and the peak gr-fit finds in it.
  for p in 0.005 0.010 0.020; do
    f="$dir/linear-eta-$p.tsv"
    [ "$(header "$f")" = "$(header "$dir/eta-$p-0.025.tsv")" ]
    [ "$(rows "$f")" -eq 37 ]
    # finite, but for eta_sem: a prediction has no cycles to spread
    "$ROOT/pipelines/tsv-awk" 'data { for (i = 1; i <= NF; i++) if (i != col["eta_sem"] && $i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) exit 1 }' "$f"
    [ "$(column "$f" eta_sem | sort -u)" = nan ]
    paste <(column "$f" omega | awk 'NR % 4 == 1') <(column "$dir/eta-$p-0.025.tsv" omega) \
      | awk '{ d = $1 - $2; if (d * d > 1e-18 * $2 * $2) exit 1; n++ } END { exit n != 10 }'
    grep -q "^# gr-modes .*--response --mode compress" "$f"
    [ "$(col "$dir/linear-peak-$p.tsv" omega0)" = "$(gr-fit -q --peak "$f" | col /dev/stdin omega0)" ]
  done
  # The curves drawn on panels (a) and (c), the curve each sweep's omega_0 is read off: none for the
  # default readout, max (the largest eta), so no rows; comment lines only where no peak was fitted.
  n=0
  for f in "$dir"/curve-*.tsv; do
    [ "$(rows "$f")" -eq 0 ]
    n=$((n + 1))
  done
  [ "$n" -ge 4 ]
  # The lorentzian's (FIT_PEAK as the curve rule calls it): the fitted curve over the fitted window, its
  # maximum (of 200 samples) the fitted baseline + height.
  n=0
  for e in "$dir"/eta-*.tsv; do
    gr-fit -q --peak --readout lorentzian "$e" --curve curve.tsv -o peak.tsv 2> /dev/null || continue
    [ "$(header curve.tsv)" = "omega eta branch" ]
    [ "$(col curve.tsv omega 1)" = "$(col peak.tsv lo)" ]
    close_to "$(column curve.tsv omega | tail -1)" "$(col peak.tsv hi)" 1e-12
    close_to "$(column curve.tsv eta | sort -g | tail -1)" "$(awk -v b="$(col peak.tsv baseline)" -v h="$(col peak.tsv height)" 'BEGIN { print b + h }')" 5e-3
    n=$((n + 1))
  done
  [ "$n" -ge 4 ]
  # The history of a sweep names the commands that made it.
  h5dump -a /history "$(sweep_file 0.005 0.025)" | grep -q 'gr-drive 0.1.0 (commit .*): [^ ]*bin/gr-drive -q --resume --mode compress -A 0.025'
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
  out="$STUDY_DIR"
  for k in 4 5 6 7; do is_png_pdf "$out/figure$k/figure$k"; done
  # Shear: the drive and the analysis along x.
  h5dump -a /mode "$(sweep_file 0.5 3.0 shear)" | grep -q '"shear"'
  for f in "$out"/figure4/s1/eta-*.tsv; do finite_table "$f" '^omega nu eta S_t S_b phase amplitude p eta_sem branch epsilon stress$'; done
  finite_table "$out/figure5/s1/delta-omega0.tsv" '^p omega0_low omega0_low_err omega0_high omega0_high_err delta delta_err$'
  finite_table "$out/figure6/s1/zc-vs-a-0.005.tsv" '^amplitude p omega0 z_c$'
  for f in "$out"/figure6/s1/contacts-*.tsv; do finite_table "$f" '^omega z_mean z_min z_max amplitude p branch$'; done
  finite_table "$out/figure7/s1/spot-count.tsv" '^amplitude p spots$'
  finite_table "$out/figure7/s1/map-0.005-0.030.tsv" '^x y delta_r$'
  # Each map row block spans the box; the spots lie on the map.
  [ "$(rows "$out/figure7/s1/map-0.005-0.030.tsv")" -gt 100 ]
  # The ensembles (of one packing here): a row per p or A, the mean and its count.
  header "$out/figure5/delta-omega0.tsv" | grep -q '^p .*delta_mean delta_sem delta_mean_err delta_sd packings$'
  header "$out/figure6/zc-vs-a-0.005.tsv" | grep -q '^amplitude p .*z_c_mean z_c_sem z_c_sd packings$'
  header "$out/figure7/spot-count.tsv" | grep -q '^amplitude p spots_mean spots_sem spots_sd packings$'
  [ "$(column "$out/figure7/spot-count.tsv" spots_mean)" = "$(column "$out/figure7/s1/spot-count.tsv" spots)" ]
}

@test "examples/smooth-eta inserted between gr-spectrum and gr-fit by FILTER_ETA smooths the eta tables and their errors, and says so in their histories" {
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} "$BATS_TEST_TMPDIR/out/figure2/s1/peak-0.005-0.025.tsv" PRESET=tiny STUDY="$BATS_TEST_TMPDIR/out" \
    FILTER_ETA="$ROOT/examples/smooth-eta" > make.log 2>&1 || { cat make.log; false; }
  dir="$BATS_TEST_TMPDIR/out/figure2/s1"
  # the step in the history of the table it made and of the fit of that table, after gr-spectrum's line;
  # not in a study without it
  for f in eta peak; do
    grep '^# ' "$dir/$f-0.005-0.025.tsv" | grep -A1 '^# gr-spectrum ' | tail -1 |
      grep -qxF "# pipelines/study.mk: FILTER_ETA=$ROOT/examples/smooth-eta (a step between gr-spectrum and gr-fit)"
  done
  ! grep -q 'FILTER_ETA' "$STUDY_DIR"/figure2/s1/eta-0.005-0.025.tsv || false
  gr-spectrum -q "$BATS_TEST_TMPDIR"/out/runs/n40-s1/p0.005/compress-a0.025-w*.sweep.h5 > raw.tsv
  # Row 5 of the smoothed table is the mean of rows 4 to 6 of the raw one; row 1 is untouched.
  want=$(column raw.tsv eta | awk 'NR >= 4 && NR <= 6 { s += $1 } END { printf "%.12g", s / 3 }')
  close_to "$(col "$dir/eta-0.005-0.025.tsv" eta 5)" "$want" 1e-9
  # its error: the standard error of the mean of three
  want=$(column raw.tsv eta_sem | awk 'NR >= 4 && NR <= 6 { s += $1 * $1 } END { printf "%.12g", sqrt(s) / 3 }')
  close_to "$(col "$dir/eta-0.005-0.025.tsv" eta_sem 5)" "$want" 1e-9
  [ "$(col "$dir/eta-0.005-0.025.tsv" eta_sem 1)" = "$(col raw.tsv eta_sem 1)" ]
  [ "$(col "$dir/eta-0.005-0.025.tsv" eta 1)" = "$(col raw.tsv eta 1)" ]
  [ "$(col "$dir/eta-0.005-0.025.tsv" omega 5)" = "$(col raw.tsv omega 5)" ]
}

@test "examples/README.md's command, on a finished study, simulates nothing: the sweeps it says are kept are" {
  cmd=$(grep -m1 '^    make figure2 .*FILTER_ETA=' "$ROOT/examples/README.md")
  [ -n "$cmd" ]
  # its words, each path the example names taken from the source tree, and a STUDY it names under this test's
  # directory; without one, the finished study's (the default store of its PRESET)
  args=() study=STUDY="$STUDY_DIR"
  for w in ${cmd#*make }; do
    case $w in
      STUDY=*) study="STUDY=$BATS_TEST_TMPDIR/${w#STUDY=}" ;;
      FILTER_ETA=*) args+=("FILTER_ETA=$ROOT/${w#FILTER_ETA=}") ;;
      *) args+=("$w") ;;
    esac
  done
  make -n -C "$ROOT" ${GR_MAKEFLAGS:-} "${args[@]}" "$study" > plan.txt
  grep -q 'bin/gr-spectrum ' plan.txt
  ! grep -q 'bin/gr-\(pack\|load\|drive\) ' plan.txt || { grep 'bin/gr-drive ' plan.txt | head -3 >&2; false; }
}

# figure_text FIGURE [SCRIPT]: the figure's gnuplot run as make runs it
# (SCRIPT, default powerlaw), drawn in the dumb terminal to FIGURE.txt here,
# so that its titles and keys can be read, its panels' layout to FIGURE.layout.
figure_text() {
  make -n -s -C "$ROOT" ${GR_MAKEFLAGS:-} "$1" PRESET=tiny STUDY="$STUDY_DIR" -W "pipelines/${2:-powerlaw}.gp" |
    grep "^gnuplot .*name='$1'" | sed "s|out='[^']*'|out='$PWD/$1'; terminals='dumb'; layout='$PWD/$1.layout'|" > draw.sh
  [ -s draw.sh ]
  local here=$PWD
  (cd "$ROOT" && bash "$here/draw.sh") 2> /dev/null
  [ -s "$1.txt" ]
}

@test "figures 2 and 4 write omega_0 ~ A^beta with the tables' beta, its sign included, as the summaries do" {
  for fig in figure2 figure4; do
    figure_text $fig
    grep -qF '(d) {/Symbol w}_0 against A (log-log), fits {/Symbol w}_0 ∝ A^{/Symbol b}' $fig.txt
    ! grep -qF 'A^{-' $fig.txt || false
    n=0
    for f in "$STUDY_DIR"/$fig/fit-a-*.tsv; do
      p=${f##*/fit-a-}; p=${p%.tsv}
      [ "$(col "$f" beta)" != nan ] || continue
      key=$(grep -o "p = $p: {/Symbol b} = [-0-9.]* ± [0-9.]*" $fig.txt | head -1 | awk '{ print $7 }')
      [ -n "$key" ] || { echo "$fig: no key for p = $p" >&2; false; }
      # the key's beta is the table's, to the key's digits (within its error), and of its sign (a beta of 0,
      # omega_0 the same grid point at every A, is written 0)
      awk -v k="$key" -v b="$(col "$f" beta)" -v e="$(col "$f" beta_err)" 'BEGIN { d = k - b; exit !(d * d <= e * e && (k * b > 0 || k == 0 && b == 0)) }' ||
        { echo "$fig p = $p: key $key, table $(col "$f" beta)" >&2; false; }
      n=$((n + 1))
    done
    [ "$n" -ge 1 ]
  done
  # the summary of make figure2 writes the same signed beta
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} figure2 PRESET=tiny STUDY="$STUDY_DIR" > summary.txt
  b=$(col "$STUDY_DIR/figure2/fit-a-0.005.tsv" beta)
  grep "fit-a-0.005.tsv: omega_0 ~ A^beta, beta = " summary.txt | awk -v b="$b" '{ sub(/.*beta = /, ""); exit !($1 * b > 0 || $1 == 0 && b == 0) }'
}

@test "figure 7: its maps fill the canvas's rows, and each map's axes span the map and no more" {
  figure_text figure7 figure7
  read -r _ rows cols _ count < figure7.layout
  [ "$count" -eq 2 ]                                   # the tiny preset's two amplitudes
  [ $((rows * cols)) -ge "$count" ] && [ $((rows * cols - count)) -lt "$cols" ]
  [ "$rows" -eq 1 ]                                    # up to three maps: one row
  # one range for all maps, theirs together (the piston's height differs a little from map to map)
  read -r mx0 mx1 my0 my1 < <("$ROOT/pipelines/tsv-awk" 'data { x = v("x"); y = v("y"); if (!n++) { a = b = x; c = d = y }
    if (x < a) a = x; if (x > b) b = x; if (y < c) c = y; if (y > d) d = y } END { printf "%.17g %.17g %.17g %.17g\n", a, b, c, d }' \
    "$STUDY_DIR"/figure7/s1/map-*.tsv)
  n=0
  while read -r _ a _ x0 x1 _ y0 y1; do
    for pair in "$x0 $mx0" "$x1 $mx1" "$y0 $my0" "$y1 $my1"; do close_to $pair 1e-6; done
    n=$((n + 1))
  done < <(grep '^panel ' figure7.layout)
  [ "$n" -eq "$count" ]
}

# digits_agree PRINTED VALUE ERROR: "V +- E" as pm prints it: V and E to the
# same decimal place, E to one significant digit (two from 1 to 1.9), V the
# value rounded there and E the error.
digits_agree() {
  awk -v s="$1" -v x="$2" -v e="$3" 'BEGIN { split(s, w, " [+]- "); dv = index(w[1], ".") ? length(w[1]) - index(w[1], ".") : 0
    de = index(w[2], ".") ? length(w[2]) - index(w[2], ".") : 0; f = 10 ^ -de; lead = w[2]; sub(/^[0.]*/, "", lead)
    ok = dv == de && (x - w[1]) ^ 2 <= (0.5 * f) ^ 2 * (1 + 1e-9) && (e - w[2]) ^ 2 <= (0.5 * f) ^ 2 * (1 + 1e-9) && length(lead) == (lead ~ /^1/ ? 2 : 1)
    if (!ok) printf "printed %s for %s +- %s\n", s, x, e > "/dev/stderr"; exit !ok }'
}

@test "make demo: eta as PNG and PDF, a key that says how large its error bars are, values to the digits of their errors" {
  d="$BATS_TEST_TMPDIR/demo"
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} demo DEMO_N=60 DEMO_OMEGA=auto:9 DEMO_DIR="$d" > demo.txt 2> demo.log || { cat demo.log demo.txt; false; }
  is_png_pdf "$d/eta"
  # the summary: the driven and the linear omega_0 by one rule
  digits_agree "$(sed -n 's/^omega_0 = \(.*\) (Q = .*/\1/p' demo.txt)" "$(col "$d/peak.tsv" omega0)" "$(col "$d/peak.tsv" omega0_err)"
  digits_agree "$(sed -n 's/^linear response .*: omega_0 = \(.*\) (Q = .*/\1/p' demo.txt)" "$(col "$d/linear-peak.tsv" omega0)" "$(col "$d/linear-peak.tsv" omega0_err)"
  # the key, drawn in text: the largest error bar, and the same values
  (cd "$ROOT" && gnuplot -e "dir='$d'; out='$d/key'; terminals='dumb'; A='0.025'; p='0.005'; n='60'; readout='max'; tsv='pipelines/tsv-awk'" pipelines/demo.gp) 2> /dev/null
  top=$(column "$d/eta.tsv" eta_sem | sort -g | tail -1)
  grep -qF "error bars: eta_sem, at most $(awk -v t="$top" 'BEGIN { printf "%.2g", t }'), most within the points" "$d/key.txt" ||
    grep -qF "error bars: eta\_sem, at most $(awk -v t="$top" 'BEGIN { printf "%.2g", t }')" "$d/key.txt"
  grep -qF "{/Symbol w}_0 = $(sed -n 's/^omega_0 = \(.*\) +- \(.*\) (Q = .*/\1 ± \2/p' demo.txt)" "$d/key.txt"
}

# mean_of: the mean of the finite numbers on standard input, one per line, and how many.
mean_of() { awk '$1 != "nan" { s += $1; n++ } END { if (n) printf "%.17g %d\n", s / n, n; else print "nan 0" }'; }

@test "SEEDS=\"1 2 3\": each packing through the same study, ensemble tables of means, errors and counts; check-trends reads them" {
  cp -a "$STUDY_DIR" ens
  S=$PWD/ens
  # seed 1's simulations are found: two new packings, each through the whole study
  make -n -C "$ROOT" ${GR_MAKEFLAGS:-} figure2 figure5 figure6 figure7 PRESET=tiny STUDY="$S" SEEDS="1 2 3" > plan.txt
  [ "$(grep -c 'bin/gr-pack ' plan.txt)" -eq 2 ]
  ! grep -q 'gr-drive .*/n40-s1/' plan.txt
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} figure2 figure5 figure6 figure7 PRESET=tiny STUDY="$S" SEEDS="1 2 3" -j2 > make.log 2>&1 ||
    { cat make.log >&2; false; }
  for k in 2 5 6 7; do is_png_pdf "$S/figure$k/figure$k"; done
  # Each (p, A): every packing's peak with its seed, the mean of the fitted ones (awk's), their count,
  # a standard error where two or more; a packing without a peak is named on standard error.
  n=0
  for f in "$S"/figure2/peak-*.tsv; do
    [ "$(column "$f" seed | tr '\n' ' ')" = "1 2 3 " ]
    read -r mean k < <(for s in 1 2 3; do col "$S/figure2/s$s/${f##*/}" omega0; done | mean_of)
    [ "$(col "$f" packings)" -eq "$k" ]
    for s in 1 2 3; do
      [ "$(col "$f" omega0 $s)" = "$(col "$S/figure2/s$s/${f##*/}" omega0)" ]
      [ "$(col "$f" omega0 $s)" != nan ] || grep -qF "figure2/s$s/${f##*/} (seed $s): omega0 is nan: not in the mean" make.log
    done
    [ "$k" -eq 0 ] || close_to "$(col "$f" omega0_mean)" "$mean" 1e-11
    [ "$k" -lt 2 ] || [ "$(col "$f" omega0_sem)" != nan ]
    # The error of the mean: the spread's and the packings' own (omega0_err), in quadrature.
    if [ "$k" -ge 2 ]; then
      own=$(for s in 1 2 3; do echo "$(col "$S/figure2/s$s/${f##*/}" omega0) $(col "$S/figure2/s$s/${f##*/}" omega0_err)"; done |
        awk '$1 != "nan" { q += $2 * $2; k++ } END { printf "%.17g", sqrt(q) / k }')
      close_to "$(col "$f" omega0_mean_err)" "$(awk -v s="$(col "$f" omega0_sem)" -v o="$own" 'BEGIN { printf "%.17g", sqrt(s * s + o * o) }')" 1e-11
    fi
    [ "$k" -lt 2 ] || n=$((n + 1))
  done
  [ "$n" -ge 6 ]
  # omega_0 against p: each p's row the mean of its (p, A) table; the fit of the means; the packings' exponents.
  f="$S/figure2/omega0-vs-p-0.025.tsv"
  header "$f" | grep -q ' p branch omega0_mean omega0_sem omega0_mean_err omega0_sd packings$'
  for r in 1 2 3; do
    [ "$(col "$f" omega0_mean $r)" = "$(col "$S/figure2/peak-$(col "$f" p $r | awk '{ printf "%.3f", $1 }')-0.025.tsv" omega0_mean)" ]
  done
  header "$S/figure2/fit-p-0.025.tsv" | grep -q '^beta beta_err'
  read -r mean k < <(for s in 1 2 3; do col "$S/figure2/s$s/fit-p-0.025.tsv" beta; done | mean_of)
  [ "$(rows "$S/figure2/beta-p-0.025.tsv")" -eq 3 ]
  [ "$(col "$S/figure2/beta-p-0.025.tsv" packings)" -eq "$k" ]
  [ "$k" -eq 0 ] || close_to "$(col "$S/figure2/beta-p-0.025.tsv" beta_mean)" "$mean" 1e-11
  # Delta omega_0, <Z_c(omega_0)> and the soft spots: the mean over the packings row by row, finite with 2 or more.
  check_rows() {  # ensemble table, column, per-packing table name
    local r m k
    for r in $(seq "$(rows "$1")"); do
      read -r m k < <(for s in 1 2 3; do col "$S/${3/SEED/$s}" "$2" "$r"; done | mean_of)
      [ "$(col "$1" packings "$r")" -eq "$k" ]
      [ "$k" -eq 0 ] || close_to "$(col "$1" "$2_mean" "$r")" "$m" 1e-11
      [ "$k" -lt 2 ] || awk -v e="$(col "$1" "$2_sem" "$r")" 'BEGIN { exit !(e == e + 0) }'
    done
  }
  check_rows "$S/figure5/delta-omega0.tsv" delta figure5/sSEED/delta-omega0.tsv
  check_rows "$S/figure6/zc-vs-a-0.005.tsv" z_c figure6/sSEED/zc-vs-a-0.005.tsv
  check_rows "$S/figure7/spot-count.tsv" spots figure7/sSEED/spot-count.tsv
  [ "$(rows "$S/figure6/zc-vs-a-0.005.tsv")" -eq 2 ]
  [ "$(column "$S/figure7/spot-count.tsv" packings | sort -u)" = 3 ]
  # check-trends: a table of the trends from these tables (exit 0 or 1: signs resolved or not, never 2).
  run "$ROOT/pipelines/check-trends" "$S"
  [ "$status" -le 1 ]
  [ "${lines[0]}" = "| trend | paper | ours | sign at 2 SE | against the paper |" ]
  echo "$output" | grep -q '^| omega_0 ~ p^beta at A = 0.025, fit of the ensemble means | 0.35 | '
  echo "$output" | grep -q "^| omega_0 ~ p^beta at A = 0.025, mean of 3 packings' exponents | 0.35 | " ||
    echo "$output" | grep -q "mean of 2 packings' exponents"
  echo "$output" | grep -q '^| soft spots rise with A: N(0.03) - N(0.01) | > 0 | '
  # The packings' exponents with the error that holds their own fits' errors too.
  b="$S/figure2/beta-p-0.025.tsv"
  [ "$(col "$b" packings)" -lt 2 ] || echo "$output" | grep -qF "exponents | 0.35 | $(awk -v x="$(col "$b" beta_mean)" -v e="$(col "$b" beta_mean_err)" 'BEGIN { printf "%.4g +- %.2g", x, e }') |"
}

# plan [MAKE ARGS]: the tool runs make -n plans for the tiny study's figures,
# one line per run: the tool and its output (gnuplot: its figure; a fit's
# fallback to a row of nan, on the same line, is the same run).
plan() {
  make -n -C "$ROOT" ${GR_MAKEFLAGS:-} $FIGURES PRESET=tiny STUDY="$STUDY_DIR" "$@" |
    awk '/bin\/gr-[a-z]+ / { for (i = 1; i <= NF; i++) { if ($i ~ /bin\/gr-[a-z]+$/ && t == "") t = $i; if (($i == "-o" || $i == ">") && o == "") o = $(i + 1) }
           sub(/.*\//, "", t); print t, o; t = o = "" }
         /^gnuplot / { match($0, /name=\047[a-z0-9]+/); print "gnuplot", substr($0, RSTART + 6, RLENGTH - 6) }'
}
# count TOOL: how many runs of TOOL a plan on standard input holds.
count() { awk -v t="$1" '$1 == t { n++ } END { print n + 0 }'; }

@test "an unchanged study plans no run; a changed parameter plans exactly the files made with it" {
  [ -z "$(plan)" ] || { plan >&2; false; }
  # The command between gr-spectrum and gr-fit: every eta table and what follows, no simulation.
  plan FILTER_ETA="$ROOT/examples/smooth-eta" > p.txt
  [ "$(count gr-spectrum < p.txt)" -eq "$(ls "$STUDY_DIR"/figure*/s1/eta-*.tsv | wc -l)" ]
  [ "$(count gr-fit < p.txt)" -eq "$(ls "$STUDY_DIR"/figure*/s1/peak-*.tsv "$STUDY_DIR"/figure*/s1/fit-*.tsv "$STUDY_DIR"/figure*/s1/curve-*.tsv \
    "$STUDY_DIR"/figure*/fit-*.tsv | wc -l)" ]
  [ "$(count gnuplot < p.txt)" -eq 5 ]
  for t in gr-pack gr-load gr-drive gr-contacts; do [ "$(count $t < p.txt)" -eq 0 ]; done
  # The grid: every sweep again (each once), nothing loaded again.
  plan OMEGA_COUNT=12 > p.txt
  [ "$(count gr-drive < p.txt)" -eq "$(ls "$STUDY_DIR"/runs/*/*/*.sweep.h5 | wc -l)" ]
  [ "$(count gr-load < p.txt)" -eq 0 ]
  # One list of one figure: the packing's fits of omega_0 against p, the ensemble's tables and fits, its figure.
  plan figure2_P="0.005 0.010" > p.txt
  want=$(for a in 0.005 0.025; do echo "gr-fit $STUDY_DIR/figure2/s1/fit-p-$a.tsv"; echo "gr-ensemble $STUDY_DIR/figure2/omega0-vs-p-$a.tsv"
    echo "gr-fit $STUDY_DIR/figure2/fit-p-$a.tsv"; echo "gr-ensemble $STUDY_DIR/figure2/beta-p-$a.tsv"; done; echo "gnuplot figure2")
  [ "$(sort p.txt)" = "$(echo "$want" | sort)" ] || { cat p.txt >&2; false; }
  # The soft-spot criterion: the spots, their ensemble and figure 7 only.
  plan figure7_CRITERION="--outliers 8" > p.txt
  [ "$(count gr-softspots < p.txt)" -eq 2 ]
  grep -qx "gr-ensemble $STUDY_DIR/figure7/spot-count.tsv" p.txt
  [ "$(wc -l < p.txt)" -eq 4 ]
  grep -q "gnuplot figure7" p.txt
  # The protocol choices: every sweep again, each with its option (or under its falling grid's name); states too for gr-load's.
  n_sweeps=$(ls "$STUDY_DIR"/runs/*/*/*.sweep.h5 | wc -l)
  make -n -C "$ROOT" ${GR_MAKEFLAGS:-} $FIGURES PRESET=tiny STUDY="$STUDY_DIR" DRIVE_FLAGS="--transient 30" | grep 'bin/gr-drive ' > d.txt
  [ "$(wc -l < d.txt)" -eq "$n_sweeps" ] || { echo "$n_sweeps sweeps"; cat d.txt; false; }
  [ "$(grep -c -- ' --transient 30 ' d.txt)" -eq "$n_sweeps" ]
  plan SWEEP_DIRECTION=down | awk '$1 == "gr-drive" { print $2 }' > d.txt
  [ "$(wc -l < d.txt)" -eq "$n_sweeps" ]
  awk -F'-w' '{ split($NF, g, "_"); if (!(g[1] + 0 > g[2] + 0)) exit 1 }' d.txt
  plan LOAD_FLAGS="--gravity on" > p.txt
  [ "$(count gr-load < p.txt)" -eq "$(ls "$STUDY_DIR"/runs/*/*/loaded.h5 | wc -l)" ]
  [ "$(count gr-drive < p.txt)" -eq "$n_sweeps" ]
  # A new packing: everything.
  plan STUDY_SEED=2 > p.txt
  [ "$(count gr-pack < p.txt)" -eq 1 ]
  [ "$(count gr-drive < p.txt)" -eq "$(ls "$STUDY_DIR"/runs/*/*/*.sweep.h5 | wc -l)" ]
  # A commit relinks the tools (--version names it) and reruns nothing; a change of a tool's code reruns what it made.
  [ -z "$(plan -W build/lib/base/version.o)" ]
  plan -W build/tools/gr-drive.o > p.txt
  [ "$(count gr-drive < p.txt)" -eq "$(ls "$STUDY_DIR"/runs/*/*/*.sweep.h5 | wc -l)" ]
  [ "$(count gr-load < p.txt)" -eq 0 ]
  # make -n wrote nothing: the study still plans nothing.
  [ -z "$(plan)" ]
}

@test "a parameter changed and changed back remakes its files both times; each sweep is simulated once for all figures" {
  cp -a "$STUDY_DIR" study
  STUDY_DIR=$PWD/study
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} figure2 PRESET=tiny STUDY="$STUDY_DIR" FILTER_ETA="$ROOT/examples/smooth-eta" > /dev/null 2>&1
  [ -z "$(plan figure2 FILTER_ETA="$ROOT/examples/smooth-eta" | grep figure2)" ]
  # back to the default: the smoothed tables are remade (their sweeps are not)
  plan > p.txt
  [ "$(count gr-spectrum < p.txt)" -eq 10 ]
  [ "$(count gr-drive < p.txt)" -eq 0 ]
  # A study planned from nothing: each sweep once, the union of what each figure alone would run.
  STUDY_DIR=$PWD/fresh
  for f in $FIGURES; do make -n -C "$ROOT" ${GR_MAKEFLAGS:-} $f PRESET=tiny STUDY="$STUDY_DIR" | grep -o -- '-o [^ ]*\.sweep\.h5'; done | sort > alone.txt
  plan | awk '$1 == "gr-drive" { print "-o", $2 }' | sort > together.txt
  [ "$(uniq -d together.txt)" = "" ]
  [ "$(sort -u alone.txt)" = "$(cat together.txt)" ]
  [ "$(wc -l < together.txt)" -lt "$(wc -l < alone.txt)" ]
}
