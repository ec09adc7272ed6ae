#!/usr/bin/env bats
# The rules declared in the option tables (lib/cli/options.hpp: choices, bounds,
# needs, also of values, excludes, required, groups) are enforced by the parser: each refused command
# exits 2 with one line naming the tool, the option and the rule, before any
# input is opened (none.h5 does not exist: a command the parser let through
# fails on it with exit 1 instead). Each case pairs with one the rule allows.
load helpers

# reaches_input CMD...: the parser lets CMD through; it fails on the missing input (exit 1).
reaches_input() {
  run "$@"
  [ "$status" -eq 1 ] || { echo "exit $status, expected 1 (the missing input): $output" >&2; return 1; }
  [[ "$output" =~ (none\.h5|none\.tsv|a\.tsv):\ No\ such\ file ]] || { echo "not the missing input: $output" >&2; return 1; }
}

@test "choices: a value not listed is refused with the values allowed; each listed value passes" {
  fails 2 "^gr-load: --gravity: must be on or off, got 'maybe'$" gr-load --gravity maybe none.h5
  for v in on off; do reaches_input gr-load --gravity $v none.h5; done
  fails 2 "^gr-pack: --tangential: must be surface or centre, got 'x'$" gr-pack --tangential x -o p.h5
  for v in surface centre; do reaches_input gr-pack --tangential $v --import none.tsv -o p.h5; done
  fails 2 "^gr-drive: --mode: must be compress or shear, got 'twist'$" gr-drive --omega 1 --mode twist none.h5
  fails 2 "^gr-modes: --mode: must be compress or shear, got 'twist'$" gr-modes --mode twist none.h5
  fails 2 "^gr-track: --mode: must be compress or shear, got 'twist'$" gr-track --mode twist none.h5
  for t in gr-drive gr-modes gr-track; do reaches_input $t --omega 1 --mode shear $( [ $t = gr-modes ] && echo --response ) none.h5; done
  fails 2 "^gr-drive: --direction: must be up, down or updown, got 'sideways'$" gr-drive --omega 1 --direction sideways none.h5
  for v in up down updown; do reaches_input gr-drive --omega 1 --direction $v none.h5; done
  fails 2 "^gr-drive: --progress: must be auto, always or never, got 'often'$" gr-drive --omega 1 --progress often none.h5
  for v in auto always never; do reaches_input gr-load --progress $v none.h5; done
  fails 2 "^gr-export: --format: must be xyz or lammps, got 'vtk'$" gr-export --format vtk none.h5 -o x
  reaches_input gr-export --format lammps none.h5 -o x.lmp
  fails 2 "^gr-spectrum: --component: must be auto, x or y, got 'z'$" gr-spectrum --component z none.h5
  for v in auto x y; do reaches_input gr-spectrum --component $v none.h5; done
  fails 2 "^gr-fit: --readout: must be max, local or lorentzian, got 'top'$" gr-fit --peak --readout top none.tsv
  for v in max local lorentzian; do reaches_input gr-fit --peak --readout $v none.tsv; done
  fails 2 "^gr-fit: --branch: must be up or down, got 'both'$" gr-fit --peak --branch both none.tsv
  fails 2 "^gr-fit: --no-fit: must be fail or nan, got 'skip'$" gr-fit --peak --no-fit skip none.tsv
  reaches_input gr-fit --peak --branch down --no-fit nan none.tsv
  fails 2 "^gr-nrus: --branch: must be up or down, got 'x'$" gr-nrus --branch x none.tsv
  reaches_input gr-nrus --branch up none.tsv
  fails 2 "^gr-load: --completion: must be bash, got 'zsh'$" gr-load --completion zsh
}

@test "required: a tool refuses to run without its required option" {
  fails 2 '^gr-drive: --omega: is required$' gr-drive none.h5 -o r.h5
  reaches_input gr-drive --omega 0.1 none.h5 -o r.h5
  fails 2 '^gr-ensemble: --of: is required$' gr-ensemble a.tsv b.tsv
  reaches_input gr-ensemble --of eta a.tsv b.tsv
}

@test "needs: an option given without what it needs is refused, naming what it needs" {
  fails 2 '^gr-drive: --every: needs --trajectory FILE$' gr-drive --omega 1 --every 4 none.h5 -o r.h5
  reaches_input gr-drive --omega 1 --every 4 --trajectory t.h5 none.h5 -o r.h5
  fails 2 '^gr-export: --lammps-input: needs --format lammps$' gr-export --lammps-input x.in none.h5 -o x.xyz
  fails 2 '^gr-export: --lammps-input: needs --format lammps$' gr-export --format xyz --lammps-input x.in none.h5 -o x.xyz
  reaches_input gr-export --format lammps --lammps-input x.in none.h5 -o x.lmp
  fails 2 '^gr-fit: --power-law: needs --x NAME and --y NAME$' gr-fit --power-law --x p none.tsv
  fails 2 '^gr-fit: --power-law: needs --x NAME and --y NAME$' gr-fit --power-law --y p none.tsv
  reaches_input gr-fit --power-law --x p --y omega0 none.tsv
  fails 2 '^gr-fit: --readout: needs --peak$' gr-fit --jumps --readout local none.tsv
  fails 2 '^gr-fit: --curve: needs --peak$' gr-fit --hysteresis --curve c.tsv none.tsv
  reaches_input gr-fit --peak --readout local --curve c.tsv none.tsv
  fails 2 '^gr-fit: --branch: needs --peak or --jumps$' gr-fit --hysteresis --branch up none.tsv
  for m in --peak --jumps; do reaches_input gr-fit $m --branch up none.tsv; done
  fails 2 '^gr-modes: --response: needs --omega LIST$' gr-modes --response none.h5
  fails 2 '^gr-modes: --omega: needs --response$' gr-modes --omega 0.1 none.h5
  fails 2 '^gr-modes: --amplitude: needs --response$' gr-modes -A 0.1 none.h5
  reaches_input gr-modes --response --omega 0.1 -A 0.1 none.h5
  fails 2 '^gr-modes: --near: needs --count K above 0$' gr-modes --near 0.1 none.h5
  fails 2 '^gr-modes: --compress: needs --vectors FILE$' gr-modes --compress none.h5
  reaches_input gr-modes --count 3 --near 0.1 --vectors v.h5 --compress none.h5
  fails 2 '^gr-pack: --box: needs --import FILE$' gr-pack --box 0,1,0,1 -o p.h5
  reaches_input gr-pack --box 0,1,0,1 --import none.tsv -o p.h5
  fails 2 '^gr-softspots: --radius: needs --outliers K$' gr-softspots --radius 3 none.h5
  reaches_input gr-softspots --radius 3 --outliers 5.5 none.h5
  fails 2 '^gr-pack: --stiffness-ratio: needs --friction MU$' gr-pack --stiffness-ratio 0.5 -o p.h5
  fails 2 '^gr-load: --stiffness-ratio: needs --friction MU$' gr-load --stiffness-ratio 0.5 none.h5
  reaches_input gr-load --friction 0.3 --stiffness-ratio 0.5 none.h5
}

@test "excludes: two options that do not combine are refused, naming both" {
  fails 2 '^gr-drive: --direction: does not combine with --independent$' gr-drive --omega 1 --independent --direction up none.h5
  reaches_input gr-drive --omega 1 --independent none.h5
  fails 2 '^gr-drive: --trajectory: does not combine with --resume$' gr-drive --omega 1 --resume --trajectory t.h5 none.h5 -o r.h5
  reaches_input gr-drive --omega 1 --resume none.h5 -o r.h5
  fails 2 '^gr-drive: --progress: does not combine with --quiet$' gr-drive -q --progress never --omega 1 none.h5
  fails 2 '^gr-load: --progress: does not combine with --quiet$' gr-load --quiet --progress always none.h5
  reaches_input gr-load --quiet none.h5
  fails 2 '^gr-spectrum: --harmonics: does not combine with --full$' gr-spectrum --harmonics --full none.h5
  reaches_input gr-spectrum --harmonics none.h5
  fails 2 '^gr-fit: --curve: does not combine with --columns$' gr-fit --peak --columns --curve c.tsv none.tsv
  reaches_input gr-fit --peak --columns none.tsv
  for o in "--count 3" "--vectors v.h5" "--dos d.tsv" "--bins 9" "--shapes s.tsv" "--shape-count 2"; do
    fails 2 "^gr-modes: ${o%% *}: does not combine with --response\$" gr-modes --response --omega 0.1 $o none.h5
  done
  for o in "-n 30" "--ratio 1.2" "--large-fraction 0.3" "--seed 3" "--aspect 1" "--gas-speed 0.1"; do
    long=$o
    [ "${o%% *}" = -n ] && long="--grains ${o#* }"
    fails 2 "^gr-pack: ${long%% *}: does not combine with --import\$" gr-pack --import none.tsv $o -o p.h5
  done
}

@test "bounds: at most (--large-fraction), at least (--blocks), below (--first-step), as the tables say" {
  fails 2 '^gr-pack: --large-fraction: must be at most 1, got 1.5$' gr-pack --large-fraction 1.5 -o p.h5
  gr-pack --help | grep -A2 -- '^  --large-fraction F$' | tr '\n' ' ' | grep -q 'At most 1\.'
  fails 2 '^gr-spectrum: --blocks: must be at least 2, got 1$' gr-spectrum --blocks 1 none.h5
  reaches_input gr-spectrum --blocks 2 none.h5
  gr-spectrum --help | grep -A1 -- '^  --blocks B$' | grep -q 'At least 2\.'
  fails 2 '^gr-track: --first-step: must be below 1, got 1$' gr-track --first-step 1 none.h5
  reaches_input gr-track --first-step 0.99 none.h5
  gr-track --help | grep -A2 -- '^  --first-step F$' | tr -s '\n ' ' ' | grep -q 'Below 1\.'
}

@test "needs of values: a comparison of another option's value, and of the option's own (a conditional rule)" {
  # --near needs --count above 0, not just given.
  fails 2 '^gr-modes: --near: needs --count K above 0$' gr-modes --near 0.1 --count 0 none.h5
  gr-modes --help | grep -A2 -- '^  --near W$' | tr -s '\n ' ' ' | grep -q 'Needs --count K above 0\.'
  gr-modes --man | grep -A1 '^\.B \\-\\-near W$' | grep -q 'Needs \\-\\-count K above 0\.'
  # != on a text: the LAMMPS input names the data file, so not standard output; with its reason.
  fails 2 '^gr-export: --lammps-input: reads the data file by its name: give -o FILE other than -$' gr-export --format lammps --lammps-input x.in none.h5
  gr-export --help | grep -A3 -- '^  --lammps-input FILE$' | tr -s '\n ' ' ' | grep -q 'Needs --format lammps and -o FILE other than -\.'
  # On the option itself: p = 0 needs --gravity on; pouring (no --import) a gravity above 0.
  fails 2 '^gr-load: --pressure: p = 0 with gravity off leaves nothing to hold the packing together: give P above 0 or --gravity on$' gr-load -p 0 none.h5
  reaches_input gr-load -p 0 --gravity on none.h5
  gr-load --help | grep -A2 -- '^  -p, --pressure P$' | tr -s '\n ' ' ' | grep -q 'Needs P above 0 or --gravity on\.'
  fails 2 '^gr-pack: --gravity: pouring needs a positive gravity: give G_G above 0 or --import FILE$' gr-pack --gravity 0 -o p.h5
  reaches_input gr-pack --gravity 0 --import none.tsv -o p.h5
  reaches_input gr-drive --omega 1 --resume --checkpoint c.h5 none.h5
  fails 2 '^gr-drive: --resume: needs a checkpoint to go on from: give -o FILE other than - or --checkpoint CHECKPOINT$' gr-drive --omega 1 --resume none.h5
}

@test "groups: exactly one of gr-fit's four, at most one of gr-softspots' frequencies and criteria" {
  fails 2 '^gr-fit: give exactly one of --peak, --jumps, --hysteresis and --power-law$' gr-fit none.tsv
  fails 2 '^gr-fit: give exactly one of --peak, --jumps, --hysteresis and --power-law$' gr-fit --peak --jumps none.tsv
  fails 2 '^gr-fit: give exactly one of --peak, --jumps, --hysteresis and --power-law$' gr-fit --hysteresis --power-law --x a --y b none.tsv
  for m in --peak --jumps --hysteresis; do reaches_input gr-fit $m none.tsv; done
  fails 2 '^gr-softspots: give at most one of --index, --omega and --peak$' gr-softspots --index 0 --omega 1 none.h5
  fails 2 '^gr-softspots: give at most one of --index, --omega and --peak$' gr-softspots --omega 1 --peak f.tsv none.h5
  reaches_input gr-softspots --omega 1 none.h5
  reaches_input gr-softspots none.h5
  fails 2 '^gr-softspots: give at most one of --sigmas, --threshold, --prominence and --outliers$' gr-softspots --sigmas 2 --outliers 5 none.h5
  reaches_input gr-softspots --outliers 5 none.h5
}

@test "--help, the man page and the completion print the declared choices and rules" {
  # Under the option, in --help and the man page.
  gr-drive --help | grep -A2 -- '^  --every K$' | tr '\n' ' ' | grep -q 'Needs --trajectory FILE\.'
  gr-drive --help | grep -A6 -- '^  --trajectory FILE$' | tr -s '\n ' ' ' | grep -q 'Not with --resume\.'
  gr-drive --help | grep -q -- '^  --direction up|down|updown$'
  gr-drive --help | grep -A5 -- '^  --omega LIST$' | tr '\n' ' ' | grep -q 'Required\.'
  gr-drive --man | grep -A1 '^\.B \\-\\-every K$' | grep -q 'Needs \\-\\-trajectory FILE\.'
  # The groups, in Rules and RULES.
  gr-fit --help | sed -n '/^Rules:/,/^$/p' | grep -q 'Give exactly one of --peak, --jumps, --hysteresis and --power-law\.'
  gr-softspots --man | sed -n '/^\.SH RULES/,/^\.SH [^R]/p' | grep -c 'Give at most one of' | grep -qx 2
  # The choices, completed from the same list.
  source "$ROOT/completions/gr-fit"
  COMP_WORDS=(gr-fit --readout l); COMP_CWORD=2; _gr_fit
  [ "${COMPREPLY[*]}" = "local lorentzian" ]
  source "$ROOT/completions/gr-drive"
  COMP_WORDS=(gr-drive --direction u); COMP_CWORD=2; _gr_drive
  [ "${COMPREPLY[*]}" = "up updown" ]
}
