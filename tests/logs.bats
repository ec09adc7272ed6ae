#!/usr/bin/env bats
# What the long tools say on standard error when it is a file (a batch log):
# --progress always, one line per stage or frequency; the end summaries; -q.
load helpers

setup_file() {
  cd "$BATS_FILE_TMPDIR" || return 1
  PATH="${GR_BIN:-$ROOT/bin}:$PATH"
  gr-pack -q -n 30 --seed 2 -o packed.h5
  gr-load -q packed.h5 -o loaded.h5
}

setup() {
  cd "$BATS_FILE_TMPDIR" || return 1
}

@test "--progress always to a file: one line per frequency with elapsed and remaining time, then the summary" {
  gr-drive --progress always --omega 0.1,0.2,0.3 --cycles 4 --transient 2 loaded.h5 -o r.h5 2> log.txt
  cat log.txt >&2
  [ "$(grep -c '^gr-drive: omega ' log.txt)" -eq 3 ]
  [ "$(grep '^gr-drive: omega ' log.txt | awk '{ print $3 }' | tr '\n' ' ')" = "0.1: 0.2: 0.3: " ]
  # From the second frequency on, the time left is estimated.
  grep '^gr-drive: omega 0.2: [0-9.]*% done, elapsed [0-9]* s, left ~[0-9]* s$' log.txt
  grep -q '^gr-drive: done in [0-9]* s$' log.txt
  # The summary counts the steps the record says were run: (transient + cycles) x samples x steps per sample.
  steps=0
  for k in 0000 0001 0002; do
    steps=$((steps + 6 * 64 * $(h5dump -a /sweep/$k/steps_per_sample r.h5 | awk '/\(0\)/ { print $2 }')))
  done
  tail -1 log.txt | grep "^gr-drive: 3 frequencies, omega 0.1 to 0.3, compress, A = 0.025; 2 + 4 cycles each, $steps steps in [0-9.]* s$"
}

@test "a falling sweep's summary says its frequencies in the order swept" {
  gr-drive --omega 0.3,0.2,0.1 --cycles 2 --transient 1 loaded.h5 -o down.h5 2> down.txt
  grep -q '^gr-drive: 3 frequencies, omega 0.3 to 0.1, falling, compress, A = 0.025; 1 + 2 cycles each, ' down.txt ||
    { cat down.txt >&2; false; }
  gr-drive --omega 0.1:0.3:3 --cycles 2 --transient 1 loaded.h5 -o up.h5 2> up.txt
  grep -q '^gr-drive: 3 frequencies, omega 0.1 to 0.3, compress, ' up.txt
}

@test "--progress always: gr-load one line per increment, gr-pack one per stage" {
  gr-load --progress always --increments 4 packed.h5 -o l.h5 2> load.txt
  [ "$(grep -c '^gr-load: load [1-4]/4: ' load.txt)" -eq 4 ]
  grep -q '^gr-load: 30 grains' load.txt
  gr-pack --progress always -n 20 -o p.h5 2> pack.txt
  for stage in "pouring (gravity +x)" "coming to rest (gravity +x)" "settling (gravity -y)" "coming to rest (gravity -y)"; do
    [ "$(grep -cF "gr-pack: $stage: " pack.txt)" -eq 1 ]
  done
}

@test "by default a log gets no progress, only the summary; -q nothing; --progress with -q is a usage error" {
  gr-drive --omega 0.1,0.2 --cycles 2 --transient 1 loaded.h5 -o r.h5 2> log.txt
  [ "$(wc -l < log.txt)" -eq 1 ] && grep -q '^gr-drive: 2 frequencies' log.txt
  gr-drive --progress never --omega 0.1 --cycles 2 --transient 1 loaded.h5 -o r.h5 2> never.txt
  [ "$(wc -l < never.txt)" -eq 1 ]
  gr-drive -q --omega 0.1 --cycles 2 --transient 1 loaded.h5 -o r.h5 2> quiet.txt
  [ ! -s quiet.txt ]
  run gr-drive -q --progress always --omega 0.1 loaded.h5 -o x.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "--progress: does not combine with --quiet" ]]
  run gr-load --progress sometimes packed.h5 -o x.h5
  [ "$status" -eq 2 ] && [[ "$output" =~ "--progress: must be auto, always or never" ]]
  [ ! -e x.h5 ]
}

@test "the studies pass PROGRESS to the long runs: -q unless PROGRESS=always" {
  make -s -C "$ROOT" -n figure2 PRESET=tiny STUDY=/nonexistent PROGRESS=always > always.txt
  make -s -C "$ROOT" -n figure2 PRESET=tiny STUDY=/nonexistent > default.txt
  for tool in gr-pack gr-load gr-drive; do
    grep -q "bin/$tool --progress always " always.txt
    ! grep -q "bin/$tool -q " always.txt
    grep -q "bin/$tool -q " default.txt
  done
}
