#!/usr/bin/env bats
# A short run of the fuzz harnesses (bench/fuzz runs them for longer): the
# readers of states, records and tables, under AddressSanitizer and
# UndefinedBehaviorSanitizer, from seeds the tools made, find nothing.
load helpers

@test "fuzzing the state, record and table readers for 20 s each finds no crash and no sanitizer report" {
  plain_pass_only "the harnesses are sanitized builds already"
  command -v clang++ > /dev/null || skip "clang++ is not installed (make deps installs it)"
  make -s -C "$ROOT" fuzz > build.log 2>&1 || { cat build.log; false; }
  "$ROOT/bench/fuzz" 20 > fuzz.tsv 2> fuzz.log || { cat fuzz.log; false; }
  cat fuzz.tsv >&2
  # every reader ran many inputs and none crashed
  [ "$(awk '!/^#/' fuzz.tsv | wc -l)" -eq 3 ]
  awk -F '\t' '!/^#/ { if ($3 < 1000 || $6 != 0) bad = 1 } END { exit bad }' fuzz.tsv
}
