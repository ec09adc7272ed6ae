#!/usr/bin/env bats
# The tables every tool writes, read by name by other programs (pandas,
# gnuplot, awk), against values known from the run that made them; the
# columns each man page lists; gr-fit --columns; and the first layout
# ("# name name ..."), still read for one version with a warning.
load helpers

setup_file() {
  cd "$BATS_FILE_TMPDIR" || return 1
  PATH="${GR_BIN:-$ROOT/bin}:$PATH"
  gr-pack -q -n 30 --seed 2 --report packed.tsv -o packed.h5
  gr-load -q -p 0.005 --report loaded.tsv packed.h5 -o loaded.h5
  gr-drive -q -A 0.02 --omega 0.1:0.4:8 --cycles 4 --transient 2 loaded.h5 -o sweep.h5
  gr-spectrum -q sweep.h5 -o eta.tsv
  gr-spectrum -q --full sweep.h5 -o full.tsv
  gr-contacts -q sweep.h5 -o contacts.tsv
  gr-contacts -q loaded.h5 -o grains.tsv
  gr-softspots -q --index 2 --threshold 0 sweep.h5 --map map.tsv -o spots.tsv
  # A resonance of known centre 0.0937 (width 0.018) on a baseline, with no other column.
  awk 'BEGIN { print "omega\teta"; for (w = 0.05; w <= 0.15001; w += 0.004) { u = 2 * (w - 0.0937) / 0.018
    printf "%.6f\t%.8g\n", w, 0.8 + 12 / (1 + u * u) } }' > lorentz.tsv
  gr-fit -q --peak --readout lorentzian lorentz.tsv -o peak.tsv
  awk 'BEGIN { print "p\tomega0"; for (p = 0.005; p < 0.0145; p += 0.001) printf "%.4f\t%.10g\n", p, 2.5 * p ^ 0.35 }' > w.tsv
  gr-fit -q --power-law --x p --y omega0 w.tsv -o powerlaw.tsv
}

setup() {
  cd "$BATS_FILE_TMPDIR" || return 1
}

# by_name FILE NAME ROW WANT [EVERY]: pandas, gnuplot and awk read column NAME
# of data row ROW (1 the first) by its name, and all three give WANT (relative
# 1e-9). EVERY selects the row for gnuplot, when it is not point ROW - 1 of
# the first block.
by_name() {
  local file=$1 name=$2 row=$3 want=$4 every=${5:-::$(($3 - 1))::$(($3 - 1))} got
  got=$(/usr/bin/python3 -c 'import sys, pandas
d = pandas.read_csv(sys.argv[1], sep="\t", comment="#")
print("%.17g" % d[sys.argv[2]].iloc[int(sys.argv[3]) - 1])' "$file" "$name" "$row")
  close_to "$got" "$want" 1e-9 || { echo "pandas: $file $name" >&2; return 1; }
  got=$(gnuplot -e "set datafile columnheaders; stats '$file' using '$name' every $every nooutput; print sprintf('%.17g', STATS_min)" 2>&1)
  close_to "$got" "$want" 1e-9 || { echo "gnuplot: $file $name: $got" >&2; return 1; }
  got=$(col "$file" "$name" "$row")
  close_to "$got" "$want" 1e-9 || { echo "awk: $file $name" >&2; return 1; }
}

# pandas_rows FILE: the number of rows pandas reads (comments are no rows, the header no row).
pandas_rows() {
  /usr/bin/python3 -c 'import sys, pandas; print(len(pandas.read_csv(sys.argv[1], sep="\t", comment="#")))' "$1"
}

@test "gr-pack and gr-load --report: read by name, the grains and the load as given" {
  by_name packed.tsv n 1 30
  by_name loaded.tsv n 1 30
  by_name loaded.tsv static_load 1 0.005
  # The piston carries the load (within the settle criterion).
  close_to "$(col loaded.tsv piston_force)" 0.005 0.01
  [ "$(pandas_rows loaded.tsv)" -eq 1 ]
}

@test "gr-spectrum: read by name, the frequencies, amplitude and load of the sweep; --full too" {
  [ "$(pandas_rows eta.tsv)" -eq 8 ]
  by_name eta.tsv omega 1 0.1
  by_name eta.tsv omega 8 0.4
  by_name eta.tsv amplitude 3 0.02
  by_name eta.tsv p 5 0.005
  by_name eta.tsv nu 1 "$(awk 'BEGIN { printf "%.17g", 0.1 / (8 * atan2(1, 1)) }')"
  # eta is S_b / S_t, each read by name.
  by_name eta.tsv eta 4 "$(awk -v a="$(col eta.tsv S_b 4)" -v b="$(col eta.tsv S_t 4)" 'BEGIN { printf "%.17g", a / b }')"
  # --full: 4 cycles x 64 samples give 129 bins per frequency; bin 4 is the drive line.
  [ "$(pandas_rows full.tsv)" -eq $((8 * 129)) ]
  by_name full.tsv nu 5 "$(col eta.tsv nu 1)"
  by_name full.tsv S_t 5 "$(col eta.tsv S_t 1)"
}

@test "gr-contacts: per frequency and per grain, read by name" {
  [ "$(pandas_rows contacts.tsv)" -eq 8 ]
  by_name contacts.tsv omega 2 "$(awk 'BEGIN { printf "%.17g", 0.1 + 0.3 / 7 }')"
  by_name contacts.tsv p 2 0.005
  [ "$(pandas_rows grains.tsv)" -eq 30 ]
  by_name grains.tsv i 30 29
  # <Z_c> of the state: the mean of z per grain is twice the contacts over N, as gr-load's summary says.
  want=$(column grains.tsv z | awk '{ s += $1 } END { printf "%.17g", s / NR }')
  close_to "$want" "$(col loaded.tsv mean_z)" 1e-9
  by_name grains.tsv diameter 1 "$(/usr/bin/python3 -c 'import sys, pandas
print(pandas.read_csv(sys.argv[1], sep="\t", comment="#")["diameter"].iloc[0])' grains.tsv)"
}

@test "gr-softspots: spots and map read by name; the map in gnuplot's blocks" {
  n=$(rows spots.tsv)
  [ "$n" -ge 1 ] && [ "$(pandas_rows spots.tsv)" -eq "$n" ]
  by_name spots.tsv omega 1 "$(col eta.tsv omega 3)"
  by_name spots.tsv p 1 0.005
  # The highest spot is the map's maximum.
  by_name spots.tsv delta_r 1 "$(column map.tsv delta_r | sort -g | tail -1)"
  # Every node, in grid rows of nx nodes (blank lines between them, for gnuplot's pm3d):
  # node nx + 1 starts the second row, one grid spacing (0.5) higher (in gnuplot:
# point 0 of block 1).
  nodes=$(rows map.tsv)
  [ "$(pandas_rows map.tsv)" -eq "$nodes" ]
  nx=$(column map.tsv y | uniq -c | head -1 | awk '{ print $1 }')
  [ "$nx" -gt 1 ] && [ $((nodes % nx)) -eq 0 ]
  [ "$(grep -c '^$' map.tsv)" -eq $((nodes / nx)) ]
  by_name map.tsv y "$((nx + 1))" "$(awk -v a="$(col map.tsv y 1)" 'BEGIN { printf "%.17g", a + 0.5 }')" ::0:1:0:1
}

@test "gr-fit: the peak and the power law read by name, against the known curve" {
  by_name peak.tsv points 1 "$(col peak.tsv points)"
  close_to "$(/usr/bin/python3 -c 'import pandas; print(pandas.read_csv("peak.tsv", sep="\t", comment="#")["omega0"][0])')" 0.0937 1e-4
  close_to "$(gnuplot -e "set datafile columnheaders; stats 'peak.tsv' using 'width' nooutput; print STATS_min" 2>&1)" 0.018 1e-3
  by_name powerlaw.tsv beta 1 0.35
  by_name powerlaw.tsv c 1 2.5
}

@test "every table starts with the history of its inputs and this command, and the units" {
  for f in eta.tsv contacts.tsv spots.tsv map.tsv; do
    for tool in gr-pack gr-load gr-drive; do grep -q "^# $tool 0.1.0 (commit .*): .*$tool " "$f"; done
  done
  grep -q '^# gr-spectrum .*gr-spectrum -q sweep.h5 -o eta.tsv' eta.tsv
  grep -q '^# gr-softspots .*--map map.tsv' map.tsv
  grep -q '^# units: omega \[rad/t0\] nu \[1/t0\] eta \[1\] S_t \[f0^2\]' eta.tsv
  # The fit's history is its input's plus its own.
  gr-fit -q --peak eta.tsv -o p.tsv || gr-fit --peak --columns eta.tsv -o p.tsv
  [ "$(grep -c '^# gr-' p.tsv)" -eq 5 ]
  # Comment lines are never the header, whatever words they hold.
  { echo "# omega0 eta omega"; cat lorentz.tsv; } > commented.tsv
  gr-fit -q --peak --readout lorentzian commented.tsv -o again.tsv
  [ "$(col again.tsv omega0)" = "$(col peak.tsv omega0)" ]
}

@test "gr-fit --columns: the header of the fit, nan where fitted, the copied columns kept" {
  gr-fit --peak --columns eta.tsv -o nan.tsv
  gr-fit --peak --readout lorentzian lorentz.tsv -o fit.tsv
  # The fitted columns, then the input's constant ones (amplitude, p), then the branch, then the phase,
  # strain and stress at the peak.
  [ "$(header nan.tsv)" = "$(header fit.tsv) amplitude p branch phase epsilon stress" ]
  [ "$(rows nan.tsv)" -eq 1 ]
  for name in $(header fit.tsv); do [ "$(col nan.tsv "$name")" = nan ]; done
  [ "$(col nan.tsv amplitude)" = 0.02 ] && [ "$(col nan.tsv p)" = 0.005 ]
  # A peak at the edge: the fit fails, --columns still gives its table.
  printf 'omega\teta\tp\n0.1 1 7\n0.2 2 7\n0.3 3 7\n0.4 4 7\n0.5 5 7\n0.6 6 7\n' > edge.tsv
  run gr-fit --peak edge.tsv -o e.tsv
  [ "$status" -eq 1 ]
  gr-fit --peak --columns edge.tsv -o e.tsv
  [ "$(header e.tsv)" = "$(header fit.tsv) p" ] && [ "$(col e.tsv p)" = 7 ]
  gr-fit --power-law --columns --x p --y omega0 w.tsv -o pl.tsv
  [ "$(header pl.tsv)" = "$(header powerlaw.tsv)" ] && [ "$(col pl.tsv beta)" = nan ]
  run gr-fit --peak --columns --curve c.tsv eta.tsv
  [ "$status" -eq 2 ]
}

# old_layout FILE: the same table in the first layout, "# name name ..." then rows.
old_layout() {
  { printf '# %s\n' "$(header "$1")"; grep -v '^#' "$1" | tail -n +2; }
}

@test "the first layout ('# name ...' header) still reads, with one warning, to the same numbers" {
  old_layout lorentz.tsv > old.tsv
  run gr-fit --peak --readout lorentzian old.tsv -o oldpeak.tsv
  assert_success
  assert_output "gr-fit: old.tsv: warning: old table layout ('# name ...' header), read for this version only; write the names as a plain first line instead
gr-fit: old.tsv: unweighted (no errors of Y); errors from the scatter about the fit"
  cmp <(data_of oldpeak.tsv) <(data_of peak.tsv)
  # gr-softspots --peak and gr-pack --import read it too.
  old_layout peak.tsv > oldfit.tsv
  run gr-softspots -q --peak oldfit.tsv sweep.h5 -o s1.tsv
  assert_success
  [ "${#lines[@]}" -eq 1 ] && [[ "${lines[0]}" =~ "oldfit.tsv: warning: old table layout" ]]
  gr-softspots -q --peak peak.tsv sweep.h5 -o s2.tsv
  cmp <(data_of s1.tsv) <(data_of s2.tsv)
  printf '# x y diameter\n5 0.6 1\n' > oldgrain.tsv
  run gr-pack -q --import oldgrain.tsv --box 0,10,0,10 -o g.h5
  assert_success
  [[ "$output" =~ "warning: old table layout" ]]
  # An old table with no rows still names its columns.
  printf '# omega eta\n' > empty.tsv
  run gr-fit --peak --columns empty.tsv
  assert_success
  [[ "$output" =~ "omega0	omega0_err" ]]
}

@test "every column each tool writes is in its man page, with the unit of the units line" {
  check() {  # tool, table
    local units name
    units=$(grep '^# units:' "$2" | sed 's/^# units: //')
    [ -n "$units" ]
    for name in $(header "$2"); do
      unit=$(echo "$units" | tr ' ' '\n' | awk -v n="$name" 'prev == n { print; exit } { prev = $0 }')
      # A unit the input did not give is left out of the units line; the name is still listed.
      if [ -n "$unit" ]; then grep -qxF ".B $name $unit" "$ROOT/man/$1.1"; else grep -q "^\.B $name \[" "$ROOT/man/$1.1"; fi ||
        { echo "$1(1) has no '.B $name $unit' for $2" >&2; return 1; }
    done
  }
  check gr-pack packed.tsv
  check gr-load loaded.tsv
  check gr-spectrum eta.tsv
  check gr-spectrum full.tsv
  gr-spectrum -q --harmonics sweep.h5 -o harmonics.tsv
  check gr-spectrum harmonics.tsv
  check gr-contacts contacts.tsv
  check gr-contacts grains.tsv
  check gr-softspots spots.tsv
  check gr-softspots map.tsv
  check gr-fit powerlaw.tsv
  # Units X and Y are those of the input; the man page says X and Y.
  sed 's/\[rad\/t0\]/[X]/g; s/\(height\|baseline\) \[1\]/\1 [Y]/g' peak.tsv > generic.tsv
  check gr-fit generic.tsv
  { echo '# units: p [f0] omega0 [rad/t0]'; cat w.tsv; } | gr-fit -q --power-law --x p --y omega0 - -o units.tsv
  sed 's|\[(rad/t0)/f0^beta\]|[Y/X^beta]|g' units.tsv > generic.tsv
  check gr-fit generic.tsv
}

@test "gr-fit --power-law: c and c_err in the unit of Y over X^beta, from the input's units; unknown, left out" {
  fit_units() {  # the units line of the fit of w.tsv under the units line $1
    { echo "# units: $1"; cat w.tsv; } | gr-fit -q --power-law --x p --y omega0 - | sed -n 's/^# units: //p'
  }
  [ "$(fit_units 'p [f0] omega0 [rad/t0]')" = 'beta [1] beta_err [1] c [(rad/t0)/f0^beta] c_err [(rad/t0)/f0^beta] points [1] chi2_dof [1]' ]
  [ "$(fit_units 'p [f0] omega0 [1]')" = 'beta [1] beta_err [1] c [1/f0^beta] c_err [1/f0^beta] points [1] chi2_dof [1]' ]
  # X a pure number: c is in Y's unit
  [ "$(fit_units 'p [1] omega0 [rad/t0]')" = 'beta [1] beta_err [1] c [rad/t0] c_err [rad/t0] points [1] chi2_dof [1]' ]
  [ "$(fit_units 'omega0 [rad/t0]')" = 'beta [1] beta_err [1] points [1] chi2_dof [1]' ]
}

@test "a row is filled by name: out of order it lands under its names; a missing, repeated or unknown name is refused" {
  gr-probe row ok > ok.tsv
  [ "$(header ok.tsv)" = "a b c" ]
  [ "$(col ok.tsv a)" = 1 ] && [ "$(col ok.tsv b)" = 2 ] && [ "$(col ok.tsv c)" = 3 ]
  grep -qx '# units: a \[1\] b \[a0\] c \[t0\]' ok.tsv
  for bad in missing repeated unknown; do
    run gr-probe row "$bad"
    [ "$status" -eq 4 ] && [[ "$output" =~ ^refused: ]]
  done
}

@test "the pipelines' tables (tsv.awk's table_start) have the tools' layout: a tool's table rebuilt through it is the same byte for byte" {
  tsv="$ROOT/pipelines/tsv-awk"
  for t in eta.tsv full.tsv contacts.tsv grains.tsv; do
    # Every column of these has a unit, so that the units line spells the whole header.
    "$tsv" 'comment && /^# units: / { n = split($0, w, " ") } header { exit (n - 2) / 2 != NF }' "$t"
    "$tsv" 'comment && sub(/^# units: /, "") { spec = $0; next } comment { print } header { table_start(spec) } data { $1 = $1; print }' "$t" > rebuilt.tsv
    cmp "$t" rebuilt.tsv
  done
  # And what table_start writes, a tool reads with its units: the power law's c in omega0's unit over p's.
  awk 'NR > 1' w.tsv | "$tsv" 'BEGIN { table_start("p [f0] omega0 [rad/t0]") } { $1 = $1; print }' > started.tsv
  [ "$(gr-fit -q --power-law --x p --y omega0 started.tsv | sed -n 's/^# units: //p')" = 'beta [1] beta_err [1] c [(rad/t0)/f0^beta] c_err [(rad/t0)/f0^beta] points [1] chi2_dof [1]' ]
  # A SPEC that is not NAME [UNIT] pairs is refused.
  run "$tsv" 'BEGIN { table_start("p [f0] omega0") }'
  [ "$status" -eq 2 ] && [[ "$output" == *"not NAME [UNIT]"* ]]
}
