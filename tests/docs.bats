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

@test "gr-state(5) names every dataset and attribute a state holds" {
  gr-pack -q -n 10 -o s.h5
  names=$(h5dump -H s.h5 | sed -n 's/.*\(DATASET\|ATTRIBUTE\|GROUP\) "\([^"]*\)".*/\2/p' | sort -u)
  [ -n "$names" ]
  for name in $names; do
    [ "$name" = / ] && continue
    grep -q "$name" "$ROOT/man/gr-state.5" || { echo "'$name' is not in gr-state.5" >&2; false; }
  done
}

@test "gr-record(5) names every dataset and attribute a drive record holds" {
  gr-pack -q -n 10 | gr-load -q | gr-drive -q --omega 0.2 --cycles 2 --transient 1 -o r.h5
  names=$(h5dump -H r.h5 | sed -n 's/.*\(DATASET\|ATTRIBUTE\|GROUP\) "\([^"]*\)".*/\2/p' | sort -u)
  for name in $names; do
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
    [ "$name" = / ] && continue
    grep -q "$name" "$ROOT/man/gr-modes.5" || grep -q "$name" "$ROOT/man/gr-state.5" ||
      { echo "'$name' is in neither gr-modes.5 nor gr-state.5" >&2; false; }
  done
}

@test "--version and --help exit 0 and say who they are" {
  run gr-pack --version
  assert_success
  assert_output "gr-pack 0.1.0"
  run gr-load --help
  assert_success
  assert_line --index 0 "gr-load - load a granular packing to a static piston force"
}
