# Shared by the bats files: each test runs the real tools in a fresh
# temporary directory (GMT's model), with the built tools first on PATH.
ROOT="$(cd "$(dirname "${BATS_TEST_FILENAME}")/.." && pwd)"
# make test sets GR_BIN and GR_PROBE_DIR (the sanitized build's with SANITIZE=1).
PATH="${GR_BIN:-$ROOT/bin}:${GR_PROBE_DIR:-$ROOT/build/tests}:$PATH"
load '/usr/lib/bats/bats-support/load'
load '/usr/lib/bats/bats-assert/load'

setup() {
  cd "$BATS_TEST_TMPDIR" || return 1
}

# plain_pass_only WHY: skipped in the sanitized pass (make test SANITIZE=1,
# which sets GR_MAKEFLAGS), for a test that runs long, or runs the studies,
# on code paths the other tests run under the sanitizers already: CI's time.
plain_pass_only() {
  [ -z "${GR_MAKEFLAGS:-}" ] || skip "in the plain pass only: $1"
}

# col FILE NAME [ROW]: the value in column NAME of a gr-tools table (row 1 by
# default), read by name with the pipelines' awk helper.
col() {
  "$ROOT/pipelines/tsv-awk" -v name="$2" -v row="${3:-1}" '
    data && ++n == row { print v(name); found = 1; exit }
    END { if (!found) { print "no row " row > "/dev/stderr"; exit 1 } }
  ' "$1"
}

# rows FILE: the number of data rows of a table.
rows() {
  "$ROOT/pipelines/tsv-awk" 'data { n++ } END { print n + 0 }' "$1"
}

# column FILE NAME: every value of column NAME, one per line.
column() {
  "$ROOT/pipelines/tsv-awk" -v name="$2" 'data { print v(name) }' "$1"
}

# header FILE: the column names of a table, separated by single spaces.
header() {
  grep -v '^#' "$1" | head -1 | tr '\t' ' '
}

# data_of FILE: the header and rows of a table without its comment lines
# (the history names the command, which differs between equivalent runs).
data_of() {
  grep -v '^#' "$1"
}

# close_to A B REL: |A - B| <= REL * |B|, with the numbers shown on failure.
close_to() {
  awk -v a="$1" -v b="$2" -v rel="$3" 'BEGIN {
    d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b
    if (d <= rel * m) exit 0
    printf "expected %s within %s (relative) of %s; off by %.3g relative\n", a, rel, b, (m > 0 ? d / m : d) > "/dev/stderr"
    exit 1 }'
}

# less_than A B: A < B numerically.
less_than() {
  awk -v a="$1" -v b="$2" 'BEGIN { if (a + 0 < b + 0) exit 0; printf "expected %s < %s\n", a, b > "/dev/stderr"; exit 1 }'
}

# fails CODE PATTERN CMD...: CMD exits with CODE and prints one line matching PATTERN.
fails() {
  local code=$1 pattern=$2
  shift 2
  run "$@"
  [ "$status" -eq "$code" ] || { echo "exit $status, expected $code: $output" >&2; return 1; }
  [ "${#lines[@]}" -eq 1 ] || { echo "expected one line, got: $output" >&2; return 1; }
  [[ "$output" =~ $pattern ]] || { echo "message '$output' does not match '$pattern'" >&2; return 1; }
}

# only_files: nothing but the listed files in the directory (no partial or temporary output).
only_files() {
  local have want
  have=$(ls -A | sort | tr '\n' ' ')
  want=$(printf '%s\n' "$@" | sort | tr '\n' ' ')
  [ "$have" = "$want" ] || { echo "files here: $have; expected: $want" >&2; return 1; }
}

# same_record A B: every dataset and attribute equal, bit for bit, but the
# histories (h5diff's listing in diff.txt).
same_record() {
  local status=0
  h5diff -v "$1" "$2" > diff.txt || status=$?
  [ $status -le 1 ] || { echo "h5diff failed" >&2; return 1; }
  awk '/^(attribute|dataset): </ { what = $0 } /differences found/ && $1 > 0 && what !~ /<history of/ { print what ": " $0; bad = 1 }
       END { exit bad }' diff.txt
  grep -q '^dataset: </sweep/0000/top_force>' diff.txt
}
