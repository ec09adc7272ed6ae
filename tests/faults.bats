#!/usr/bin/env bats
# The fault catalogue: every bad input, edge value and interruption found so
# far, each with its exit code, its one-line message, and what is on disk
# afterwards (good files untouched, no partial or temporary file).
load helpers

# A small loaded packing and a short sweep of it, made once per test.
small_state() { gr-pack -q -n 40 --seed 3 | gr-load -q -p 0.005 > s.h5; }
short_sweep() { gr-drive -q --omega 0.2,0.3 --cycles 4 --transient 1 s.h5 -o "${1:-r.h5}"; }

@test "outputs: a failing run leaves an existing good output as it was" {
  small_state
  short_sweep r.h5
  cp r.h5 out.h5
  fails 2 '^gr-drive: --omega: omega = 1e-300 would take .* steps' gr-drive --omega 0.05,1e-300 s.h5 -o out.h5
  cmp r.h5 out.h5
  # a run that fails while it runs (the piston pulled off the packing) replaces nothing either
  fails 3 '^gr-drive: at omega = 0.2: the piston lost the packing' gr-drive -q -A 1e6 --omega 0.2 s.h5 -o out.h5
  cmp r.h5 out.h5
  only_files s.h5 r.h5 out.h5
}

@test "outputs: a device, a FIFO or a directory is refused, a symlink written through" {
  gr-pack -q -n 20 -o good.h5
  fails 2 '^gr-pack: /dev/full: is a device: an output replaces only regular files' gr-pack -q -n 20 -o /dev/full
  [ -c /dev/full ]
  mkfifo fifo
  fails 2 '^gr-pack: fifo: is a FIFO' gr-pack -q -n 20 -o fifo
  [ -p fifo ]
  mkdir d
  fails 2 '^gr-pack: d: is a directory' gr-pack -q -n 20 -o d
  # through a symlink: the link stays, its target gets the state; so for a link not yet pointing anywhere
  ln -s target.h5 link.h5
  gr-load -q good.h5 -o link.h5
  [ -L link.h5 ] && [ -f target.h5 ]
  h5dump -a /walls/static_load target.h5 | grep -q 0.005
  ln -s d/inner.h5 deep.h5
  gr-load -q good.h5 -o deep.h5
  [ -L deep.h5 ] && [ -f d/inner.h5 ]
  only_files good.h5 fifo d link.h5 target.h5 deep.h5
}

@test "outputs: the null device takes any output and discards it; nothing appears beside it" {
  gr-pack -q -n 20 -o good.h5
  gr-load -q -p 0.005 good.h5 -o loaded.h5
  before=$(ls -l --time-style=+ /dev/null)
  gr-load -q good.h5 -o /dev/null --report /dev/null
  # a sweep runs to the end (its summary), its checkpoint and its trajectory's sidecar discarded too
  gr-drive --omega 0.1,0.2 --cycles 2 --transient 1 loaded.h5 -o /dev/null --trajectory /dev/null 2> err.txt
  grep -q '^gr-drive: 2 frequencies, omega 0.1 to 0.2, ' err.txt
  ln -s /dev/null sink
  gr-pack -q -n 20 -o sink
  [ -L sink ] && [ -c /dev/null ]
  [ "$(ls -l --time-style=+ /dev/null)" = "$before" ]
  [ "$(ls -d /dev/null* /dev/.null* 2> /dev/null)" = /dev/null ]
  # nothing to go on from there
  fails 2 '^gr-drive: --resume: needs a checkpoint to go on from' gr-drive --resume --omega 0.1 loaded.h5 -o /dev/null
  only_files good.h5 loaded.h5 err.txt sink
}

@test "outputs: two outputs of one run may not name one file, nor an output an input" {
  gr-pack -q -n 20 -o packed.h5
  cp packed.h5 keep.h5
  mkdir d
  fails 2 '^gr-pack: d: is a directory' gr-pack -q -n 20 -o out.h5 --report d
  [ ! -e out.h5 ]
  fails 2 '^gr-load: packed.h5: is also an input \(packed.h5\)' gr-load -q packed.h5 --report packed.h5 -o packed.h5
  fails 2 '^gr-load: ./packed.h5: is also an input \(packed.h5\)' gr-load -q packed.h5 -o ./packed.h5
  ln -s packed.h5 alias.h5
  fails 2 '^gr-load: alias.h5: is also an input' gr-load -q packed.h5 -o alias.h5
  fails 2 '^gr-load: -: two outputs go to standard output' gr-load -q packed.h5 --report - -o -
  fails 2 '^gr-load: r.tsv: names the same file as another output \(r.tsv\)' gr-load -q packed.h5 --report r.tsv -o r.tsv
  printf 'omega\teta\n' > x.tsv
  fails 2 '^gr-fit: x.tsv: is also an input' gr-fit --peak --curve x.tsv x.tsv -o fit.tsv
  fails 2 '^gr-fit: x.tsv: names the same file as another output' gr-fit --peak --curve x.tsv -o x.tsv y.tsv
  cmp packed.h5 keep.h5
  only_files packed.h5 keep.h5 d alias.h5 x.tsv
}

@test "outputs: a temporary left by a killed run is cleaned by the next run of the same target, a live one kept" {
  host=$(hostname)
  # pid 4194303 is above Linux's largest (pid_max is at most 2^22): no process has it
  : > ".out.h5.gr-tmp-$host-4194303-Ab12Cd"
  : > ".out.h5.gr-tmp-$host-$$-Ef34Gh"
  : > ".other.h5.gr-tmp-$host-4194303-Ij56Kl"
  # a writer killed and not yet reaped is gone too: a zombie, its parent asleep
  python3 -c 'import os, sys, time
pid = os.fork()
if pid == 0: os._exit(0)
print(pid, flush=True); time.sleep(60)' > zombie.pid &
  parent=$!
  for _ in $(seq 1 100); do [ -s zombie.pid ] && break; sleep 0.05; done
  zombie=$(cat zombie.pid)
  # Z, or ZN and the like under nice
  for _ in $(seq 1 100); do [[ "$(ps -o stat= -p "$zombie")" == Z* ]] && break; sleep 0.05; done
  [[ "$(ps -o stat= -p "$zombie")" == Z* ]]
  : > ".out.h5.gr-tmp-$host-$zombie-Mn78Op"
  gr-pack -q -n 20 -o out.h5
  kill "$parent"; rm zombie.pid
  only_files out.h5 ".out.h5.gr-tmp-$host-$$-Ef34Gh" ".other.h5.gr-tmp-$host-4194303-Ij56Kl"
}

@test "options: counts and their products checked before use, no overflow" {
  small_state
  fails 2 '^gr-drive: --cycles: must be at most 1000000, got 4294967296$' gr-drive --cycles 4294967296 --samples 4294967296 --omega 0.1 s.h5 -o r.h5
  fails 2 '^gr-drive: --steps-per-sample: must be at most 1000000000, got 9223372036854775807$' gr-drive --steps-per-sample 9223372036854775807 --omega 0.1 s.h5 -o r.h5
  fails 2 "^gr-drive: --steps-per-sample: '99999999999999999999' is not an integer$" gr-drive --steps-per-sample 99999999999999999999 --omega 0.1 s.h5 -o r.h5
  fails 2 '^gr-drive: --cycles: CYCLES x SAMPLES = 200000000 samples per frequency, more than 100000000$' gr-drive --cycles 1000000 --samples 200 --omega 0.1 s.h5 -o r.h5
  fails 2 '^gr-drive: --cycles: the positions of 40 grains over 100000000 samples need 32 GB \(at most 8\)' gr-drive --cycles 1000000 --samples 100 --omega 0.1 s.h5 -o r.h5
  fails 2 '^gr-drive: --omega: omega = 0.1 would take .* steps at a step of 1e-300 \(at most 1e11\)$' gr-drive --dt 1e-300 --omega 0.1 s.h5 -o r.h5
  fails 2 '^gr-drive: --dt: 50 exceeds the stability limit T/pi' gr-drive --dt 50 --omega 0.1 s.h5 -o r.h5
  fails 2 '^gr-drive: --samples: must be at least 3, so that the drive line lies below the Nyquist frequency$' gr-drive --samples 1 --omega 0.1 s.h5 -o r.h5
  fails 2 '^gr-drive: --omega: omega = 1e\+300 is more than 100 times the contact frequency' gr-drive --omega 1e300 s.h5 -o r.h5
  fails 2 '^gr-pack: --seed: must be at most 4294967295, got 4294967297$' gr-pack --seed 4294967297 -o p.h5
  fails 2 '^gr-pack: --grains: must be at most 100000000' gr-pack -n 100000001 -o p.h5
  fails 2 '^gr-load: --pressure: p = 0 with gravity off leaves nothing to hold the packing together' gr-load -p 0 s.h5 -o l.h5
  fails 2 "^gr-load: --pressure: 'nan' is not a number$" gr-load -p nan s.h5 -o l.h5
  fails 2 "^gr-drive: --amplitude: 'inf' is not a number$" gr-drive -A inf --omega 0.1 s.h5 -o r.h5
  only_files s.h5
}

@test "options: a sweep rises or falls throughout, no frequency twice; a falling sweep runs downward" {
  small_state
  fails 2 '^gr-drive: --omega: a sweep must rise or fall throughout, but 0.25 follows 0.2' gr-drive --omega 0.3,0.2,0.25 s.h5 -o r.h5
  fails 2 '^gr-drive: --omega: 0.2 is given twice$' gr-drive --omega 0.2,0.3,0.2 --independent s.h5 -o r.h5
  fails 2 '^gr-drive: --omega: 0.2 is given twice$' gr-drive --omega 0.2:0.2:3 s.h5 -o r.h5
  gr-drive -q --omega 0.3,0.25,0.2 --cycles 2 --transient 1 s.h5 -o down.h5
  [ "$(h5dump -a /sweep/0000/omega down.h5 | awk '/\(0\)/ { print $2 }')" = 0.3 ]
  [ "$(h5dump -a /sweep/0002/omega down.h5 | awk '/\(0\)/ { print $2 }')" = 0.2 ]
  only_files s.h5 down.h5
}

@test "gr-drive refuses an unloaded packing before any step: exit 1, gr-load named, no output" {
  gr-pack -q -n 40 --seed 3 -o packed.h5
  fails 1 '^gr-drive: packed.h5: the piston carries no static load \(p = 0\), as in the unloaded packing gr-pack writes: .*load the packing first \(gr-load -p P, then gr-drive\)$' \
    gr-drive --omega 0.05:0.1:20 --cycles 1000 packed.h5 -o r.h5
  fails 1 '^gr-drive: standard input: the piston carries no static load' gr-drive --omega auto -o r.h5 < packed.h5
  # so is p = 0 with the preparation's gravity: nothing presses the piston down
  gr-load -q -p 0 --gravity on packed.h5 -o zero.h5
  fails 1 '^gr-drive: zero.h5: the piston carries no static load' gr-drive --omega 0.05 zero.h5 -o r.h5
  only_files packed.h5 zero.h5
}

@test "states checked on read: NaN or negative constants, infinite sizes, coincident grains, a NaN version" {
  gr-pack -q -n 30 --seed 2 -o p.h5
  gr-probe damage p.h5 g-nan.h5 attr /hertz_g nan
  gr-probe damage p.h5 g-neg.h5 attr /hertz_g -10
  gr-probe damage p.h5 gamma.h5 attr /gamma_n -0.1
  gr-probe damage p.h5 gravity.h5 attr /gravity 0,nan
  gr-probe damage p.h5 load.h5 attr /walls/static_load nan
  gr-probe damage p.h5 mass.h5 attr /walls/piston_mass 0
  gr-probe damage p.h5 diam.h5 element /grains/diameter 4=inf
  gr-probe damage p.h5 vel.h5 element /grains/velocity 7=nan
  gr-probe damage p.h5 far.h5 element /grains/position 0=1e9
  read -r x0 y0 <<< "$(h5dump -d /grains/position -s 0,0 -c 1,2 p.h5 | awk '/\(0,0\)/ { gsub(",", ""); print $2, $3 }')"
  gr-probe damage p.h5 one.h5 element /grains/position 2="$x0"
  gr-probe damage one.h5 same.h5 element /grains/position 3="$y0"
  gr-probe damage p.h5 version.h5 version nan
  fails 1 '^gr-load: g-nan.h5: hertz_g is nan: it must be positive$' gr-load g-nan.h5 -o out.h5
  fails 1 '^gr-load: g-neg.h5: hertz_g is -10: it must be positive$' gr-load g-neg.h5 -o out.h5
  fails 1 '^gr-load: gamma.h5: gamma_n is -0.1: it must not be negative$' gr-load gamma.h5 -o out.h5
  fails 1 '^gr-load: gravity.h5: gravity is not finite$' gr-load gravity.h5 -o out.h5
  fails 1 '^gr-load: load.h5: static_load is nan: it must not be negative$' gr-load load.h5 -o out.h5
  fails 1 '^gr-drive: mass.h5: piston_mass is 0: it must be positive$' gr-drive --omega 0.1 mass.h5 -o out.h5
  fails 1 '^gr-load: diam.h5: the diameter of grain 4 is inf: it must be positive and finite$' gr-load diam.h5 -o out.h5
  fails 1 '^gr-contacts: vel.h5: vy of grain 3 is not finite$' gr-contacts vel.h5 -o out.tsv
  fails 1 '^gr-load: far.h5: grain 0 lies outside the box$' gr-load far.h5 -o out.h5
  fails 1 '^gr-load: same.h5: grains 0 and 1 lie on top of each other \(centres [0-9.e+-]+ apart, less than half' gr-load same.h5 -o out.h5
  fails 1 '^gr-load: version.h5: gr-state format_version nan is not supported' gr-load version.h5 -o out.h5
  # the same checks on an imported table
  printf 'x\ty\tdiameter\n1\t1\t1\n1\t1\t1\n' > twin.tsv
  fails 1 '^gr-pack: twin.tsv: grains 0 and 1 lie on top of each other' gr-pack --import twin.tsv --box 0,5,0,5 -o out.h5
  [ ! -e out.h5 ] && [ ! -e out.tsv ]
}

@test "records checked on read: a missing frequency, a non-finite sample, other sweeps mixed, a directory" {
  small_state
  short_sweep r.h5
  gr-drive -q --omega 0.25 --cycles 4 --transient 1 -A 0.01 s.h5 -o other-a.h5
  gr-drive -q --omega 0.25 --cycles 4 --transient 1 --mode shear s.h5 -o shear.h5
  gr-drive -q --omega 0.25 --cycles 4 --transient 1 s.h5 -o same.h5
  gr-probe damage r.h5 gap.h5 drop /sweep/0001
  gr-probe damage r.h5 nan.h5 element /sweep/0000/top_force 5=nan
  gr-probe damage r.h5 mode.h5 text /mode twist
  fails 1 '^gr-spectrum: gap.h5: missing group /sweep/0001$' gr-spectrum gap.h5 -o eta.tsv
  fails 1 '^gr-spectrum: nan.h5: /sweep/0000 holds a value that is not finite$' gr-spectrum nan.h5 -o eta.tsv
  fails 1 "^gr-contacts: mode.h5: mode 'twist' is neither compress nor shear$" gr-contacts mode.h5 -o z.tsv
  fails 1 '^gr-spectrum: other-a.h5: amplitude 0.01 where the first record has 0.025: not the same sweep \(--mix reads them together anyway\)$' gr-spectrum r.h5 other-a.h5 -o eta.tsv
  fails 1 '^gr-contacts: shear.h5: mode shear where the first record has compress' gr-contacts r.h5 shear.h5 -o z.tsv
  gr-spectrum r.h5 same.h5 -o eta.tsv
  gr-spectrum --mix r.h5 other-a.h5 -o mixed.tsv
  [ "$(grep -c '^[0-9]' mixed.tsv)" -eq 3 ]
  mkdir dir
  fails 1 '^gr-spectrum: dir: is a directory, not a file$' gr-spectrum dir -o x.tsv
  only_files s.h5 r.h5 other-a.h5 shear.h5 same.h5 gap.h5 nan.h5 mode.h5 eta.tsv mixed.tsv dir
}

@test "byte-flipped states and records (120 variants each) are refused or give the same numbers, and never crash" {
  small_state
  short_sweep r.h5
  # the numbers, not the comments (whose history names the file read)
  gr-contacts -q s.h5 | grep -v '^#' > state-ref.tsv
  gr-spectrum -q r.h5 | grep -v '^#' > record-ref.tsv
  for kind in state record; do
    if [ $kind = state ]; then file=s.h5; tool=gr-contacts; else file=r.h5; tool=gr-spectrum; fi
    size=$(stat -c %s "$file")
    refused=0 same=0
    for k in $(seq 1 120); do
      # a deterministic spread of offsets and bits over the whole file
      offset=$(( (k * 7919 + 13) % size )); bit=$(( k % 8 ))
      cp "$file" v.h5
      byte=$(od -An -tu1 -j "$offset" -N1 v.h5 | tr -d ' ')
      printf "$(printf '\\%03o' $(( byte ^ (1 << bit) )))" | dd of=v.h5 bs=1 seek="$offset" conv=notrunc status=none
      status=0
      $tool -q v.h5 -o out.tsv 2> err.txt || status=$?
      if [ $status -eq 0 ]; then
        grep -v '^#' out.tsv | cmp -s - "$kind-ref.tsv" || { echo "$kind offset $offset bit $bit: exit 0 with other numbers" >&2; false; }
        same=$((same + 1))
      else
        [ $status -eq 1 ] || { echo "$kind offset $offset bit $bit: exit $status: $(cat err.txt)" >&2; false; }
        [ "$(wc -l < err.txt)" -eq 1 ] || { echo "$kind offset $offset: $(cat err.txt)" >&2; false; }
        refused=$((refused + 1))
      fi
    done
    echo "$kind: $refused refused, $same unchanged" >&2
    [ $refused -gt 20 ]
  done
}

@test "incomplete records are read only with --allow-incomplete" {
  small_state
  short_sweep r.h5
  gr-probe damage r.h5 part.h5 attr /complete 0
  fails 1 '^gr-spectrum: part.h5: an incomplete record \(the checkpoint of an interrupted sweep\): resume it with gr-drive --resume, or read it anyway with --allow-incomplete$' gr-spectrum part.h5 -o eta.tsv
  fails 1 '^gr-contacts: part.h5: an incomplete record' gr-contacts part.h5 -o z.tsv
  fails 1 '^gr-softspots: part.h5: an incomplete record' gr-softspots part.h5 -o spots.tsv
  run gr-spectrum --allow-incomplete --blocks 2 part.h5 -o eta.tsv   # 4 cycles: 2 blocks for eta_sem
  assert_success
  assert_output "gr-spectrum: part.h5: incomplete record (an interrupted sweep), 2 frequencies"
  gr-softspots -q --allow-incomplete part.h5 -o spots.tsv
  only_files s.h5 r.h5 part.h5 eta.tsv spots.tsv
}

# A sweep whose first frequency takes milliseconds and whose second takes
# seconds: interrupted once the checkpoint of the first is there.
interrupt_sweep() {  # SIGNAL
  gr-pack -q -n 60 --seed 4 | gr-load -q -p 0.005 > s.h5
  sweep_args=(-q --omega 0.4,0.0003,0.0002 --cycles 3 --transient 1 s.h5 -o sweep.h5)
  gr-drive "${sweep_args[@]}" &
  pid=$!
  for _ in $(seq 1 600); do [ -e sweep.h5.partial ] && break; sleep 0.02; done
  [ -e sweep.h5.partial ]
  kill -s "$1" "$pid"
  status=0
  wait "$pid" || status=$?
}

@test "SIGINT and SIGTERM end a sweep with its finished frequencies in the checkpoint; --resume gives the same record" {
  for sig in INT TERM; do
    rm -f sweep.h5 sweep.h5.partial
    interrupt_sweep $sig
    [ "$status" -eq $([ $sig = INT ] && echo 130 || echo 143) ]
    [ ! -e sweep.h5 ]
    [ "$(h5dump -a /complete sweep.h5.partial | awk '/\(0\)/ { print $2 }')" = 0 ]
    [ "$(h5dump -a /frequencies sweep.h5.partial | awk '/\(0\)/ { print $2 }')" = 1 ]
    gr-drive --resume "${sweep_args[@]}"
    [ ! -e sweep.h5.partial ]
    mv sweep.h5 resumed-$sig.h5
  done
  gr-drive "${sweep_args[@]}"
  same_record sweep.h5 resumed-INT.h5
  same_record sweep.h5 resumed-TERM.h5
}

@test "SIGTERM after the last frequency, while a long trajectory is written: the tool ends at once, writing nothing; the checkpoint holds every frequency and --resume writes the record" {
  gr-pack -q -n 30 --seed 2 | gr-load -q -p 0.005 > s.h5
  # 16000 frames: the sweep takes a moment, writing its trajectory seconds
  args=(-A 0.02 --omega 0.1,0.2 --cycles 4 --transient 1 --samples 2000 s.h5 -o sweep.h5)
  gr-drive --progress always "${args[@]}" --trajectory t.h5 --every 1 2> err.txt &
  pid=$!
  for _ in $(seq 1 3000); do grep -q 'done in' err.txt && break; sleep 0.02; done
  grep -q 'done in' err.txt
  kill -TERM "$pid"
  start=$(date +%s.%N)
  status=0
  wait "$pid" || status=$?
  less_than "$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')" 2
  [ "$status" -eq 143 ]
  [ ! -e sweep.h5 ] && [ ! -e t.h5 ] && [ ! -e t.xdmf ]
  [ "$(h5dump -a /frequencies sweep.h5.partial | awk '/\(0\)/ { print $2 }')" = 2 ]
  gr-drive -q --resume "${args[@]}"
  [ ! -e sweep.h5.partial ]
  mv sweep.h5 resumed.h5
  gr-drive -q "${args[@]}"
  same_record sweep.h5 resumed.h5
}

@test "SIGKILL mid-sweep: the checkpoint stands, the record does not; --resume finishes it identically" {
  interrupt_sweep KILL
  [ "$status" -eq 137 ]
  [ ! -e sweep.h5 ]
  # a checkpoint is not the record: it is refused by its readers
  fails 1 '^gr-spectrum: sweep.h5.partial: an incomplete record' gr-spectrum sweep.h5.partial -o eta.tsv
  # a resume of other settings (a study rerun with other DRIVE_FLAGS) sets it aside, said even with -q, and runs its own
  run gr-drive --resume -q --omega 0.4,0.5 --cycles 3 --transient 1 s.h5 -o sweep.h5
  assert_success
  [[ "$output" =~ ^gr-drive:\ sweep.h5.partial:\ was\ made\ with\ other\ settings\ \(omega\ 0.4,0.0003,0.0002,\ not\ 0.4,0.5\):\ set\ aside\ as\ sweep.h5.partial.[0-9a-f]{16},\ where\ its\ own\ sweep\ with\ --resume\ goes\ on\ from\ it\;\ this\ sweep\ starts\ afresh$ ]]
  mv sweep.h5 other.h5
  # its own sweep takes it back and goes on from it to the record of an uninterrupted run
  run gr-drive --resume "${sweep_args[@]}"
  assert_success
  [[ "$output" =~ ^gr-drive:\ sweep.h5.partial.[0-9a-f]{16}:\ this\ sweep\'s\ checkpoint,\ set\ aside\ by\ a\ run\ of\ other\ settings:\ going\ on\ from\ its\ 1\ frequency$ ]]
  mv sweep.h5 resumed.h5
  gr-drive "${sweep_args[@]}"
  same_record sweep.h5 resumed.h5
  only_files s.h5 sweep.h5 resumed.h5 other.h5 diff.txt
}

@test "an interrupted sweep says in one line what it kept and how to go on; a log's progress ends with it, no 'done'" {
  gr-pack -q -n 60 --seed 4 | gr-load -q -p 0.005 > s.h5
  for progress in auto always; do
    rm -f sweep.h5.partial
    gr-drive --progress $progress --omega 0.4,0.0003 --cycles 3 --transient 1 s.h5 -o sweep.h5 2> err.txt &
    pid=$!
    for _ in $(seq 1 600); do [ -e sweep.h5.partial ] && break; sleep 0.02; done
    kill -INT "$pid"
    status=0
    wait "$pid" || status=$?
    [ "$status" -eq 130 ]
    # auto, to a file: that line alone; always: the progress lines, then that line
    [ $progress = always ] || [ "$(grep -c . err.txt)" -eq 1 ]
    ! grep -q 'done in' err.txt || false
    tail -1 err.txt | grep -q '^gr-drive: interrupted by SIGINT: during omega = 0.0003: 1 of 2 frequencies finished and kept in sweep.h5.partial; the same command with --resume goes on$' ||
      { cat err.txt >&2; false; }
  done
}

# The data rows of the tables of a study (histories name the directory).
study_rows() {
  for f in "$1"/figure5/*.tsv "$1"/figure5/s1/*.tsv; do echo "== ${f#$1/}"; grep -v "^#" "$f"; done
}

@test "make never trusts a partial result: kill -9 of the whole make at several moments, then make again, gives the uninterrupted study" {
  plain_pass_only "studies killed and made again: the tools' interrupts are tested sanitized above"
  run_study() { make -s -C "$ROOT" ${GR_MAKEFLAGS:-} figure5 PRESET=tiny STUDY="$1" -j2 > /dev/null 2>> make.log; }
  run_study "$BATS_TEST_TMPDIR/whole"
  for delay in 0.3 0.8 1.5 2.5 4; do
    # its own process group, killed whole, as a scheduler or the OOM killer would
    setsid bash -c "make -s -C '$ROOT' ${GR_MAKEFLAGS:-} figure5 PRESET=tiny STUDY='$BATS_TEST_TMPDIR/killed' -j2 > /dev/null 2>&1" &
    leader=$!
    sleep "$delay"
    kill -KILL -- "-$leader" 2> /dev/null || true
    wait "$leader" 2> /dev/null || true
  done
  # what a killed run leaves is never taken for a result: make again finishes the study, the same numbers
  run_study "$BATS_TEST_TMPDIR/killed"
  [ -s "$BATS_TEST_TMPDIR/killed/figure5/figure5.png" ]
  diff <(study_rows "$BATS_TEST_TMPDIR/whole") <(study_rows "$BATS_TEST_TMPDIR/killed")
  # and nothing is left behind but the study's own files
  left=$(find "$BATS_TEST_TMPDIR/killed" -name '*.part' -o -name '.*gr-tmp*' -o -name '*.partial')
  [ -z "$left" ] || { echo "left behind: $left" >&2; false; }
}
