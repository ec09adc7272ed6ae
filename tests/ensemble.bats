#!/usr/bin/env bats
# gr-ensemble: one row per packing, the mean of a column and its standard
# error, against the same statistics computed by awk from the inputs.
load helpers

# peak_table FILE OMEGA0 P [ERR]: a one-row table of gr-fit --peak's columns
# (the nan row of --columns, with omega0, p and omega0_err set).
peak_table() {
  printf '# units: omega [rad/t0] eta [1] amplitude [f0] p [f0]\nomega\teta\tamplitude\tp\n0.1\t1\t0.02\t1\n0.2\t2\t0.02\t1\n' | gr-fit --peak --columns |
    awk -v w="$2" -v p="$3" -v e="${4:-nan}" -F '\t' 'BEGIN { OFS = "\t" } /^#/ { print; next }
      !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; print; next }
      { $c["omega0"] = w; $c["omega0_err"] = e; if ("p" in c) $c["p"] = p; print }' > "$1"
}

@test "gr-ensemble: every packing's row, its label, and the mean, sd and standard error of the column" {
  peak_table a.tsv 0.0213 0.005
  peak_table b.tsv 0.0198 0.005
  peak_table c.tsv 0.0224 0.005
  peak_table d.tsv 0.0201 0.005
  gr-ensemble -q --of omega0 --labels 3,5,7,11 a.tsv b.tsv c.tsv d.tsv -o e.tsv
  [ "$(rows e.tsv)" -eq 4 ]
  # each row is its packing's, unchanged, with its label
  for k in 1 2 3 4; do
    f=$(echo a b c d | cut -d' ' -f$k).tsv
    [ "$(col e.tsv omega0 $k)" = "$(col $f omega0)" ]
    [ "$(col e.tsv seed $k)" = "$(echo 3 5 7 11 | cut -d' ' -f$k)" ]
  done
  read -r mean sd < <(for f in a b c d; do col $f.tsv omega0; done |
    awk '{ x[NR] = $1; s += $1 } END { m = s / NR; for (i = 1; i <= NR; i++) q += (x[i] - m) ^ 2; printf "%.17g %.17g\n", m, sqrt(q / (NR - 1)) }')
  close_to "$(col e.tsv omega0_mean 4)" "$mean" 1e-12
  close_to "$(col e.tsv omega0_sd 2)" "$sd" 1e-10
  close_to "$(col e.tsv omega0_sem 3)" "$(awk -v s="$sd" 'BEGIN { printf "%.17g", s / 2 }')" 1e-10
  [ "$(col e.tsv packings)" -eq 4 ]
  # the summary: one row, the columns common to all (p), the same statistics
  gr-ensemble -q --of omega0 --summary a.tsv b.tsv c.tsv d.tsv -o s.tsv
  [ "$(rows s.tsv)" -eq 1 ]
  [ "$(col s.tsv p)" = 0.005 ]
  [ "$(col s.tsv omega0_mean)" = "$(col e.tsv omega0_mean)" ]
  ! header s.tsv | grep -qw omega0
  # the statistics in the unit of the column
  unit=$(grep '^# units:' a.tsv | grep -o 'omega0 \[[^]]*\]' | cut -d' ' -f2)
  for c in omega0_mean omega0_sem omega0_sd; do grep '^# units:' s.tsv | grep -qF "$c $unit"; done
}

@test "gr-ensemble --err: the packings' own errors in the mean's error, where the spread is zero and where it is not" {
  # Four packings read at one grid point: a spread of 0, the error their own.
  for k in 1 2 3 4; do peak_table g$k.tsv 0.0261 0.005 "$(echo 0.0006 0.0005 0.0007 0.0008 | cut -d' ' -f$k)"; done
  run gr-ensemble --of omega0 --err omega0_err --summary g1.tsv g2.tsv g3.tsv g4.tsv -o g.tsv
  own=$(awk 'BEGIN { printf "%.17g", sqrt(0.0006^2 + 0.0005^2 + 0.0007^2 + 0.0008^2) / 4 }')
  [ "$(col g.tsv omega0_sem)" = 0 ]
  close_to "$(col g.tsv omega0_mean_err)" "$own" 1e-12
  [ "$output" = "gr-ensemble: omega0 = 0.0261 +- $(awk -v e="$own" 'BEGIN { printf "%.2g", e }') over 4 of 4 packings" ]
  # A spread: the standard error and their own errors in quadrature.
  peak_table a.tsv 0.0213 0.005 0.0004
  peak_table b.tsv 0.0198 0.005 0.0009
  peak_table c.tsv 0.0224 0.005 0.0002
  gr-ensemble -q --of omega0 --err omega0_err a.tsv b.tsv c.tsv -o e.tsv
  read -r sem own < <(awk 'BEGIN { m = (0.0213 + 0.0198 + 0.0224) / 3; q = (0.0213 - m)^2 + (0.0198 - m)^2 + (0.0224 - m)^2
    printf "%.17g %.17g\n", sqrt(q / 2) / sqrt(3), sqrt(0.0004^2 + 0.0009^2 + 0.0002^2) / 3 }')
  close_to "$(col e.tsv omega0_sem 2)" "$sem" 1e-10
  close_to "$(col e.tsv omega0_mean_err 3)" "$(awk -v s="$sem" -v o="$own" 'BEGIN { printf "%.17g", sqrt(s * s + o * o) }')" 1e-10
  grep '^# units:' e.tsv | grep -qF "omega0_mean_err $(grep '^# units:' a.tsv | grep -o 'omega0 \[[^]]*\]' | cut -d' ' -f2)"
  # A packing left out takes its error with it; an unknown error among those in the mean makes the error unknown.
  peak_table n.tsv nan 0.005 nan
  gr-ensemble -q --of omega0 --err omega0_err a.tsv b.tsv c.tsv n.tsv -o en.tsv 2> /dev/null
  [ "$(col en.tsv omega0_mean_err)" = "$(col e.tsv omega0_mean_err)" ]
  peak_table u.tsv 0.0205 0.005 nan
  gr-ensemble -q --of omega0 --err omega0_err a.tsv b.tsv u.tsv -o eu.tsv
  [ "$(col eu.tsv omega0_mean_err)" = nan ] && [ "$(col eu.tsv omega0_sem)" != nan ]
  # Without --err no such column; an --err column no table has is refused, named.
  gr-ensemble -q --of omega0 a.tsv b.tsv -o plain.tsv
  ! header plain.tsv | grep -qw omega0_mean_err
  fails 1 "no column 'width_error'" gr-ensemble --of omega0 --err width_error a.tsv b.tsv
}

@test "gr-ensemble: a packing with no fitted peak is named, kept in the table and left out of the mean" {
  peak_table a.tsv 0.0213 0.005
  peak_table b.tsv nan 0.005
  peak_table c.tsv 0.0224 0.005
  run gr-ensemble -q --of omega0 --labels 1,2,3 a.tsv b.tsv c.tsv -o e.tsv
  [ "$status" -eq 0 ]
  [ "$output" = "gr-ensemble: b.tsv (seed 2): omega0 is nan: not in the mean" ]
  [ "$(rows e.tsv)" -eq 3 ]
  [ "$(col e.tsv omega0 2)" = nan ]
  [ "$(col e.tsv packings)" -eq 2 ]
  close_to "$(col e.tsv omega0_mean)" 0.02185 1e-12
  # one packing: a mean, no standard error
  gr-ensemble -q --of omega0 a.tsv b.tsv -o one.tsv 2> /dev/null
  [ "$(col one.tsv omega0_mean)" = "$(col a.tsv omega0)" ]
  [ "$(col one.tsv omega0_sem)" = nan ]
}

@test "gr-ensemble: tables that do not make an ensemble are refused" {
  peak_table a.tsv 0.0213 0.005
  peak_table b.tsv 0.0198 0.010
  printf 'x\tomega0\n1\t2\n' > other.tsv
  cat a.tsv > two.tsv; grep -v '^#' a.tsv | tail -1 >> two.tsv
  fails 2 '^gr-ensemble: --of: is required' gr-ensemble a.tsv b.tsv
  printf 'x\ty\n1\t2\n' > nocolumn.tsv
  fails 1 '^gr-ensemble: nocolumn.tsv: .*omega0' gr-ensemble --of omega0 a.tsv nocolumn.tsv
  fails 1 '^gr-ensemble: two.tsv: has 2 rows: an ensemble takes one row per packing' gr-ensemble --of omega0 a.tsv two.tsv
  fails 2 '^gr-ensemble: --labels: gives 1 label for 2 tables$' gr-ensemble --of omega0 --labels 1 a.tsv b.tsv
  fails 2 "^gr-ensemble: --labels: 'x' is not a number$" gr-ensemble --of omega0 --labels 1,x a.tsv b.tsv
  fails 1 '^gr-ensemble: a.tsv: .*eta_max' gr-ensemble --of eta_max a.tsv b.tsv
  # p differs: the summary leaves it out, the rows keep it
  gr-ensemble -q --of omega0 --summary a.tsv b.tsv -o s.tsv
  ! header s.tsv | grep -qw p
}

@test "gr-ensemble: the columns that every table has (a fit's constant columns differ between packings)" {
  peak_table a.tsv 0.0213 0.005
  printf 'x\tomega0\n1\t0.0199\n' > other.tsv
  gr-ensemble -q --of omega0 a.tsv other.tsv -o e.tsv
  [ "$(header e.tsv)" = "omega0 seed omega0_mean omega0_sem omega0_sd packings" ]
  close_to "$(col e.tsv omega0_mean)" 0.0206 1e-12
}

# delta_table FILE D1 D2 D3: a packing's Delta omega_0 at p = 0.002, 0.005, 0.010.
delta_table() {
  { echo "# units: p [f0] delta [rad/t0] n [1]"; printf 'p\tdelta\tn\n'
    printf '0.002\t%s\t%s\n0.005\t%s\t7\n0.010\t%s\t7\n' "$2" "${1%.tsv}" "$3" "$4"; } > "$1"
}

@test "gr-ensemble --by: tables of a row per key, each row averaged with the same row of the other packings" {
  delta_table 1.tsv 0.0031 0.0020 0.0012
  delta_table 2.tsv 0.0027 nan 0.0015
  delta_table 3.tsv 0.0040 0.0024 0.0011
  run gr-ensemble -q --of delta --by p --labels 4,5,6 1.tsv 2.tsv 3.tsv -o e.tsv
  [ "$status" -eq 0 ]
  [ "$output" = "gr-ensemble: 2.tsv (seed 5, p 0.005): delta is nan: not in the mean" ]
  [ "$(rows e.tsv)" -eq 9 ]
  # every packing's rows, in order, with its label and its row's statistics (awk's)
  for r in 1 2 3; do
    read -r mean sd k < <(for f in 1 2 3; do col $f.tsv delta $r; done |
      awk '$1 != "nan" { x[++n] = $1; s += $1 } END { m = s / n; for (i = 1; i <= n; i++) q += (x[i] - m) ^ 2; printf "%.17g %.17g %d\n", m, sqrt(q / (n - 1)), n }')
    for f in 1 2 3; do
      row=$(( (f - 1) * 3 + r ))
      close_to "$(col e.tsv p $row)" "$(col 1.tsv p $r)" 1e-15
      [ "$(col e.tsv seed $row)" = "$(( f + 3 ))" ]
      close_to "$(col e.tsv delta_mean $row)" "$mean" 1e-11
      close_to "$(col e.tsv delta_sd $row)" "$sd" 1e-10
      [ "$(col e.tsv packings $row)" -eq "$k" ]
    done
  done
  # the summary: a row per p, the columns common to every packing (p; not n, which differs at p = 0.002)
  gr-ensemble -q --of delta --by p --summary 1.tsv 2.tsv 3.tsv -o s.tsv 2> /dev/null
  [ "$(header s.tsv)" = "p delta_mean delta_sem delta_sd packings" ]
  [ "$(rows s.tsv)" -eq 3 ]
  for r in 1 2 3; do [ "$(col s.tsv delta_mean $r)" = "$(col e.tsv delta_mean $r)" ]; done
  close_to "$(col s.tsv delta_sem 2)" "$(awk -v s="$(col s.tsv delta_sd 2)" 'BEGIN { printf "%.17g", s / sqrt(2) }')" 1e-11
  # a packing without a row for some p is refused (write the row with nan)
  grep -v '^0.010' 3.tsv > short.tsv
  fails 1 '^gr-ensemble: short.tsv: its p values differ from those of 1.tsv' gr-ensemble --of delta --by p 1.tsv short.tsv
  fails 1 '^gr-ensemble: 1.tsv: .*amplitude' gr-ensemble --of delta --by amplitude 1.tsv 2.tsv
}
