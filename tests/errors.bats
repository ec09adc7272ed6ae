#!/usr/bin/env bats
# Bad input: one line naming the tool, the input and the fault; exit 2 for
# usage, 1 for data; never an output file, partial or temporary.
load helpers

@test "bad options: N <= 0, p < 0, unknown, repeated, non-numeric; exit 2, no output" {
  fails 2 '^gr-pack: --grains: must be positive, got 0$' gr-pack -n 0 -o out.h5
  fails 2 '^gr-pack: --grains: must be positive' gr-pack -n -3 -o out.h5
  gr-pack -q -n 20 -o in.h5
  fails 2 '^gr-load: --pressure: must not be negative, got -1$' gr-load -p -1 in.h5 -o out.h5
  fails 2 '^gr-load: --pressure: must not be negative' gr-load --pressure=-0.5 in.h5 -o out.h5
  fails 2 "^gr-load: unrecognised option '--presure'" gr-load --presure 1 in.h5 -o out.h5
  fails 2 "^gr-load: option '--pressure' cannot be specified more than once" gr-load -p 1 -p 2 in.h5 -o out.h5
  fails 2 "^gr-load: --pressure: 'abc' is not a number$" gr-load -p abc in.h5 -o out.h5
  fails 2 "^gr-pack: --grains: '1.5' is not an integer$" gr-pack -n 1.5 -o out.h5
  fails 2 "^gr-load: --gravity: must be on or off" gr-load --gravity maybe in.h5 -o out.h5
  fails 2 "^gr-load: takes at most 1 input file" gr-load in.h5 in.h5 -o out.h5
  fails 2 "^gr-pack: --seed: does not combine with --import$" gr-pack --import x.tsv --seed 3 -o out.h5
  only_files in.h5
}

@test "an unknown option: every tool names its nearest options (a typo, an abbreviation), none where nothing is near" {
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit gr-contacts gr-softspots gr-modes gr-ensemble gr-export; do
    # each long option of the tool's --help, its middle two letters swapped, then cut to its first 4 letters
    for name in $("$tool" --help | grep -o '^  \(-., \)\?--[a-z][a-z-]*' | grep -o -- '--[a-z-]*' | sed 's/^--//'); do
      [ ${#name} -ge 5 ] || continue
      k=$(( ${#name} / 2 - 1 ))
      typo="${name:0:k}${name:k+1:1}${name:k:1}${name:k+2}"
      [ "$typo" != "$name" ] || continue
      run "$tool" "--$typo" 1
      [ "$status" -eq 2 ] && [[ "$output" == *"unrecognised option '--$typo'; did you mean "*"--$name"*"? (see --help)" ]] ||
        { echo "$tool --$typo: $output" >&2; false; }
    done
  done
  fails 2 "^gr-drive: unrecognised option '--amp'; did you mean --amplitude\? \(see --help\)$" gr-drive --amp 0.01
  fails 2 "^gr-drive: unrecognised option '--trajectry=t.h5'; did you mean --trajectory\? \(see --help\)$" gr-drive --trajectry=t.h5
  fails 2 "^gr-drive: unrecognised option '--zzzzzz' \(see --help\)$" gr-drive --zzzzzz
  [ -z "$(ls -A)" ]
}

@test "an input that is not HDF5, empty, truncated: exit 1, no output" {
  gr-pack -q -n 20 -o good.h5
  echo "hello" > text.h5
  : > empty.h5
  head -c 2000 good.h5 > cut.h5
  fails 1 '^gr-load: text.h5: not an HDF5 file$' gr-load text.h5 -o out.h5
  fails 1 '^gr-load: empty.h5: empty input' gr-load empty.h5 -o out.h5
  fails 1 '^gr-load: cut.h5: HDF5 file is truncated or damaged$' gr-load cut.h5 -o out.h5
  fails 1 '^gr-load: standard input: not an HDF5 file$' gr-load -o out.h5 < text.h5
  fails 1 '^gr-load: missing.h5: No such file or directory$' gr-load missing.h5 -o out.h5
  only_files good.h5 text.h5 empty.h5 cut.h5
}

@test "another layout, another version, a missing dataset or group: exit 1, no output" {
  gr-pack -q -n 20 -o good.h5
  gr-probe damage good.h5 other.h5 format gr-record
  gr-probe damage good.h5 future.h5 version 5
  gr-probe damage good.h5 nan.h5 version nan
  gr-probe damage good.h5 nomass.h5 drop /grains/mass
  gr-probe damage good.h5 nowalls.h5 drop /walls
  fails 1 "^gr-load: other.h5: layout 'gr-record' where a gr-state was expected$" gr-load other.h5 -o out.h5
  fails 1 '^gr-load: future.h5: gr-state format_version 5 is not supported \(this build reads 1 to 4\)$' gr-load future.h5 -o out.h5
  fails 1 '^gr-load: nan.h5: gr-state format_version nan is not supported' gr-load nan.h5 -o out.h5
  fails 1 '^gr-load: nomass.h5: missing dataset /grains/mass$' gr-load nomass.h5 -o out.h5
  fails 1 '^gr-load: nowalls.h5: missing group /walls$' gr-load nowalls.h5 -o out.h5
  [ ! -e out.h5 ]
}

@test "an unwritable output: exit 1, the input untouched, nothing left behind" {
  gr-pack -q -n 20 -o good.h5
  mkdir locked && chmod 555 locked
  fails 1 '^gr-load: /nonexistent/out.h5: cannot create' gr-load good.h5 -o /nonexistent/out.h5
  if [ "$(id -u)" -ne 0 ]; then
    fails 1 '^gr-load: locked/out.h5: cannot create' gr-load good.h5 -o locked/out.h5
  fi
  fails 1 '^gr-pack: /nonexistent/r.tsv: cannot create' gr-pack -q -n 20 --report /nonexistent/r.tsv -o p.h5
  [ -z "$(ls -A locked)" ]
  only_files good.h5 locked
}

@test "a bad import table: missing column, non-number, grain outside the box" {
  printf 'x\ty\n1 1\n' > nodiam.tsv
  printf 'x\ty\tdiameter\n1 1 one\n' > word.tsv
  printf 'x\ty\tdiameter\n9 1 1\n' > outside.tsv
  fails 1 "^gr-pack: nodiam.tsv: no column 'diameter'" gr-pack --import nodiam.tsv -o out.h5
  fails 1 "^gr-pack: word.tsv: line 2: 'one' is not a number$" gr-pack --import word.tsv -o out.h5
  fails 1 "^gr-pack: outside.tsv: grain 0 has its centre outside the box$" gr-pack --import outside.tsv --box 0,5,0,5 -o out.h5
  fails 2 "^gr-pack: --box: expected L,R,B,T" gr-pack --import outside.tsv --box 0,5,0 -o out.h5
  [ ! -e out.h5 ]
}

@test "HDF5 is not written to a terminal, and a terminal is not read as input" {
  command -v script >/dev/null || skip "script(1) not installed"
  gr-pack -q -n 20 -o good.h5
  run script -qec "${GR_BIN:-$ROOT/bin}/gr-load -q good.h5" /dev/null
  [ "$status" -eq 2 ]
  [[ "$output" =~ "refusing to write HDF5 to a terminal" ]]
  run script -qec "${GR_BIN:-$ROOT/bin}/gr-load -q -o out.h5" /dev/null
  [ "$status" -eq 2 ]
  [[ "$output" =~ "no input file given and standard input is a terminal" ]]
}

@test "a packing that cannot come to rest: exit 3, the residuals against their targets, no output" {
  plain_pass_only "long sweeps or relaxations; the shorter tests run these code paths sanitized"
  gr-pack -q -n 30 --seed 2 -o in.h5
  # No force of a real packing falls below 1e-300 of the mean contact force.
  fails 3 '^gr-load: .*increment 1 \(p = 0.005\): the packing did not come to rest in [0-9]+ FIRE iterations \(largest grain force [0-9.e+-]+, piston [0-9.e+-]+; at rest below [0-9.e+-]+ and' \
    gr-load --increments 1 --ftol 1e-300 in.h5 -o out.h5
  # the residual in significant digits, not rounded to 0.000000
  residual=$(echo "$output" | sed 's/.*largest grain force \([^,]*\),.*/\1/')
  less_than 0 "$residual"
  only_files in.h5
}
