#!/usr/bin/env bats
# The man pages agree with the tools: section 1 pages are generated from the
# option tables (make man), section 5 pages name what the files hold.
load helpers

@test "each tool's man page is what the tool prints from its option table (run make man)" {
  for page in "$ROOT"/man/*.1; do
    tool=$(basename "$page" .1)
    "$tool" --man > generated.1
    diff -u "$page" generated.1
  done
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit gr-contacts gr-softspots gr-modes; do [ -e "$ROOT/man/$tool.1" ]; done
}

@test "--help lists every option the man page documents, and no other" {
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit gr-contacts gr-softspots gr-modes; do
    sed -n '/^\.SH OPTIONS/,/^\.SH [^O]/p' "$ROOT/man/$tool.1" | grep -A1 '^\.TP' | grep '^\.B' | sed 's/\\-/-/g' | grep -o -- '--[a-z][a-z-]*' | sort > man.txt
    "$tool" --help | grep -o '^  \(-., \)\?--[a-z][a-z-]*' | grep -o -- '--[a-z-]*' | sort > help.txt
    [ "$(wc -l < man.txt)" -ge 5 ]
    diff man.txt help.txt
  done
}

@test "gr-tools(7) lists every tool the Makefile builds, each with the purpose its --help gives, and each page" {
  page="$ROOT/man/gr-tools.7"
  tools=$(make -s -C "$ROOT" -pRrqn 2>/dev/null | sed -n 's/^TOOLS = //p')
  [ -n "$tools" ]
  [ "$(echo $tools | tr ' ' '\n' | sort)" = "$(ls "$ROOT"/tools/gr-*.cpp | xargs -n1 basename | sed 's/\.cpp$//' | sort)" ]
  # THE TOOLS: a tag per tool, its purpose on the next line as --help's first line says it
  listed=$(sed -n '/^\.SH THE TOOLS/,/^\.SH [^T]/p' "$page" | grep -A1 '^\.TP' | sed -n 's/^\.B //p' | sort)
  [ "$listed" = "$(echo $tools | tr ' ' '\n' | sort)" ] || { echo "listed: $listed" >&2; false; }
  for tool in $tools; do
    purpose=$(sed -n "/^\.B $tool\$/{n;p}" "$page" | sed 's/\\-/-/g')
    [ "$tool - $purpose" = "$("$tool" --help | head -1)" ] || { echo "$tool: '$purpose'" >&2; false; }
  done
  # SEE ALSO: every page of the manual
  for m in "$ROOT"/man/*.[15]; do
    name=$(basename "$m"); grep -q "${name%.*}(${name##*.})" "$page" || { echo "gr-tools(7) does not name $name" >&2; false; }
  done
  MANWIDTH=80 man -l "$page" > /dev/null
}

@test "make help names every target a user runs, and only variables make knows" {
  run make -s -C "$ROOT" help
  assert_success
  echo "$output" | grep -q '^Studies'
  db=$(make -s -C "$ROOT" -pRrqn 2>/dev/null || true)
  for t in $(echo "$db" | sed -n 's/^\.PHONY: //p' | tr ' ' '\n' | sort -u); do
    case $t in params-changed|\$*) continue ;; esac  # internal (a parameter changed under make -n), or a macro's
    echo "$output" | grep -q "^  make \(.* \)\?$t\b" || { echo "make help does not name $t" >&2; false; }
  done
  # the names at the start of each line of Variables, not their values
  for v in $(echo "$output" | sed -n '/^Variables:/,$p' | sed '1d; s/   .*//; s/=[^ ,]*//g' | grep -o '\b[A-Z][A-Z0-9_]*[A-Z0-9]\b' | sort -u); do
    echo "$db" | grep -q "^$v :\?= " || { echo "make help names $v, which no Makefile sets" >&2; false; }
  done
}

@test "a plain make builds gr-probe too: the bats files that run it (exchange, engine, modes) need no other target" {
  files=$(grep -l 'gr-probe ' "$ROOT"/tests/*.bats | xargs -n1 basename | tr '\n' ' ')
  [[ "$files" == *exchange.bats* ]]
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} -n -B all > plan.txt
  grep -q -- '-o build/\(san/\)\?tests/gr-probe$' plan.txt || { grep gr-probe plan.txt >&2; false; }
}

@test "gr-state(5) names every dataset and attribute a state holds" {
  gr-pack -q -n 10 -o s.h5
  names=$(h5dump -H s.h5 | sed -n 's/.*\(DATASET\|ATTRIBUTE\|GROUP\) "\([^"]*\)".*/\2/p' | sort -u)
  [ -n "$names" ]
  for name in $names; do
    name=${name%_units}  # the unit of attribute NAME (the pages say so once)
    [ "$name" = / ] && continue
    grep -q "$name" "$ROOT/man/gr-state.5" || { echo "'$name' is not in gr-state.5" >&2; false; }
  done
}

@test "gr-record(5) names every dataset and attribute a drive record holds" {
  gr-pack -q -n 10 | gr-load -q | gr-drive -q --omega 0.2 --cycles 2 --transient 1 -o r.h5
  names=$(h5dump -H r.h5 | sed -n 's/.*\(DATASET\|ATTRIBUTE\|GROUP\) "\([^"]*\)".*/\2/p' | sort -u)
  for name in $names; do
    name=${name%_units}  # the unit of attribute NAME (the pages say so once)
    case "$name" in /|0000) continue ;; esac
    grep -q "$name" "$ROOT/man/gr-record.5" || grep -q "$name" "$ROOT/man/gr-state.5" ||
      { echo "'$name' is in neither gr-record.5 nor gr-state.5" >&2; false; }
  done
}

@test "gr-modes(5) names every dataset and attribute a modes file holds" {
  gr-pack -q -n 10 | gr-load -q | gr-modes -q --vectors v.h5 > /dev/null
  names=$(h5dump -H v.h5 | sed -n 's/.*\(DATASET\|ATTRIBUTE\|GROUP\) "\([^"]*\)".*/\2/p' | sort -u)
  [ -n "$names" ]
  for name in $names; do
    name=${name%_units}  # the unit of attribute NAME (the pages say so once)
    [ "$name" = / ] && continue
    grep -q "$name" "$ROOT/man/gr-modes.5" || grep -q "$name" "$ROOT/man/gr-state.5" ||
      { echo "'$name' is in neither gr-modes.5 nor gr-state.5" >&2; false; }
  done
}

@test "--version and --help exit 0 and say who they are" {
  # The commit it was built from, and the library versions as their own tools report them.
  commit=$(git -C "$ROOT" describe --always --dirty 2>/dev/null || echo "none: not built from a git checkout")
  hdf5=$(h5dump --version | sed 's/.*Version //')
  boost=$(dpkg-query -W -f='${Version}' libboost-program-options-dev | cut -d. -f1-3)
  libs="HDF5 $hdf5, FFTW $(pkg-config --modversion fftw3), GSL $(gsl-config --version), Boost $boost"
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit gr-contacts gr-softspots; do
    run "$tool" --version
    assert_success
    assert_output "$tool 0.1.0 (commit $commit; $libs)"
  done
  # The same in every history line.
  gr-pack -q -n 10 -o s.h5
  h5dump -a /history s.h5 | grep -qF "gr-pack 0.1.0 (commit $commit; $libs): gr-pack -q -n 10 -o s.h5"
  run gr-load --help
  assert_success
  assert_line --index 0 "gr-load - load a granular packing to a static piston force"
}

@test "each tool's bash completion is what the tool prints from its option table (run make completion)" {
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit gr-contacts gr-softspots; do
    "$tool" --completion bash > generated
    diff -u "$ROOT/completions/$tool" generated
  done
  run gr-pack --completion zsh
  [ "$status" -eq 2 ]
}

# complete TOOL WORD...: what bash completion offers for the last word.
complete_words() {
  local tool=$1
  shift
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _${1//-/_}; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$ROOT/completions/$tool" "$tool" "$@" | sort
}

@test "bash completion offers every option --help lists, the listed values, and files where a file goes" {
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit gr-contacts gr-softspots; do
    "$tool" --help | grep -o '^  \(-., \)\?--[a-z][a-z-]*' | grep -o -- '-[-a-zA-Z]*' | sort > help.txt
    complete_words "$tool" - > offered.txt
    diff help.txt offered.txt
  done
  [ "$(complete_words gr-load --gravity '' | tr '\n' ' ')" = "off on " ]
  [ "$(complete_words gr-drive --mode s)" = shear ]
  [ "$(complete_words gr-drive --progress a | tr '\n' ' ')" = "always auto " ]
  touch sweep.h5 spots.tsv
  [ "$(complete_words gr-softspots --map sp)" = spots.tsv ]
  [ "$(complete_words gr-spectrum sw)" = sweep.h5 ]
  # A number is not completed; gr-pack takes no file argument.
  [ -z "$(complete_words gr-load -p '')" ]
  [ -z "$(complete_words gr-pack sw)" ]
}

@test "gr-trajectory(5) names every dataset and attribute a trajectory holds" {
  gr-pack -q -n 10 | gr-load -q | gr-drive -q --omega 0.2 --cycles 2 --transient 1 --samples 8 --every 8 --trajectory t.h5 > /dev/null
  names=$(h5dump -H t.h5 | sed -n 's/.*\(DATASET\|ATTRIBUTE\|GROUP\) "\([^"]*\)".*/\2/p' | sort -u)
  [ -n "$names" ]
  for name in $names; do
    name=${name%_units}
    case "$name" in /|0000*) continue ;; esac
    grep -q "$name" "$ROOT/man/gr-trajectory.5" || grep -q "$name" "$ROOT/man/gr-state.5" ||
      { echo "'$name' is in neither gr-trajectory.5 nor gr-state.5" >&2; false; }
  done
}
