#!/usr/bin/env bats
# The fault catalogue, continued (tests/faults.bats is its first part): what
# gave wrong numbers with exit 0, lost or blocked work, or named the wrong
# fault, each with its exit code and its one-line message.
load helpers

PY=/usr/bin/python3

small_state() { gr-pack -q -n 40 --seed 3 | gr-load -q -p 0.005 > s.h5; }
short_sweep() { gr-drive -q --omega 0.2,0.3 --cycles 4 --transient 1 s.h5 -o "${1:-r.h5}"; }

# h5py_edit FILE CODE: runs CODE with f the file open read-write in h5py, a
# writer that keeps HDF5's checksums valid.
h5py_edit() {
  "$PY" -c "import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], 'r+')
$2
f.close()" "$1"
}

@test "a column name given twice is refused by every table reader, not read as its first" {
  printf 'omega\teta\teta\n0.1\t1\t5\n0.2\t2\t6\n0.3\t3\t9\n0.4\t4\t9.5\n0.5\t3\t6\n0.6\t2\t5\n0.7\t1\t5\n' > dup.tsv
  fails 1 "^gr-fit: dup.tsv: column 'eta' is named twice \(columns 2 and 3\): which one is meant cannot be told$" gr-fit --peak dup.tsv
  printf 'x\ty\tdiameter\tx\n1\t1\t1\t2\n' > dupx.tsv
  fails 1 "^gr-pack: dupx.tsv: column 'x' is named twice \(columns 1 and 4\)" gr-pack --import dupx.tsv --box 0,5,0,5 -o p.h5
  printf 'p\tomega0\tomega0\n0.005\t0.1\t0.2\n' > d1.tsv
  printf 'p\tomega0\n0.005\t0.3\n' > d2.tsv
  fails 1 "^gr-ensemble: d1.tsv: column 'omega0' is named twice \(columns 2 and 3\)" gr-ensemble --of omega0 d1.tsv d2.tsv
  only_files dup.tsv dupx.tsv d1.tsv d2.tsv
}

@test "gr-ensemble: one packing given twice (the same file, a copy of it) or a label given twice is refused" {
  printf '# gr-pack --seed 1\np\tomega0\n0.005\t0.1\n' > a.tsv
  printf '# gr-pack --seed 2\np\tomega0\n0.005\t0.3\n' > b.tsv
  cp a.tsv c.tsv
  fails 1 '^gr-ensemble: a.tsv: is given twice: one packing would count twice in the mean$' gr-ensemble --of omega0 --labels 1,2 a.tsv a.tsv
  fails 1 '^gr-ensemble: c.tsv: is the same table as a.tsv \(the same history and rows\): one packing would count twice in the mean$' \
    gr-ensemble --of omega0 a.tsv b.tsv c.tsv
  ln -s a.tsv link.tsv
  fails 1 '^gr-ensemble: link.tsv: names the same file as a.tsv: one packing would count twice in the mean$' gr-ensemble --of omega0 a.tsv link.tsv
  # tables without a history (a count, a hand-made table) may repeat one another
  printf 'p\tomega0\n0.005\t0.1\n' > h1.tsv; cp h1.tsv h2.tsv
  gr-ensemble -q --of omega0 h1.tsv h2.tsv -o h.tsv
  fails 2 "^gr-ensemble: --labels: '1' is given twice \(tables 1 and 2\): each packing needs its own label$" gr-ensemble --of omega0 --labels 1,1 a.tsv b.tsv
  fails 2 "^gr-ensemble: --labels: '1.0' is given twice" gr-ensemble --of omega0 --labels 1,1.0 a.tsv b.tsv
  # two packings: their mean, from the tables as given
  gr-ensemble -q --of omega0 --summary a.tsv b.tsv -o s.tsv
  close_to "$(col s.tsv omega0_mean)" 0.2 1e-12
  only_files a.tsv b.tsv c.tsv link.tsv h1.tsv h2.tsv h.tsv s.tsv
}

@test "gr-pack --import refuses what it would drop: a column it does not read, vx without vy, an atom the Velocities lack" {
  printf 'x\ty\tdiameter\tvx\n1\t1\t1\t0.5\n' > vx.tsv
  fails 1 '^gr-pack: vx.tsv: column vx without vy: give both components of the velocity, or neither$' gr-pack --import vx.tsv --box 0,5,0,5 -o p.h5
  printf 'x\ty\tdiameter\tvz\n1\t1\t1\t0.5\n' > vz.tsv
  fails 1 "^gr-pack: vz.tsv: column 'vz' is not read \(an import reads x, y, diameter, and optionally vx with vy, spin and angle\)" \
    gr-pack --import vz.tsv --box 0,5,0,5 -o p.h5
  lammps_data() {  # the Velocities lines
    printf 't\n\n2 atoms\n1 atom types\n\n0 5 xlo xhi\n0 5 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n'
    printf '1 1 1 1.9 1 1 0\n2 1 1 1.9 3 3 0\n'
    [ -z "$1" ] || printf '\nVelocities\n\n%b' "$1"
  }
  lammps_data '1 0.1 0 0 0 0 0.2\n' > short.data
  fails 1 '^gr-pack: short.data: the Velocities section lacks atom 2 \(it holds 1 of 2\): a Velocities section gives every atom.s velocity$' \
    gr-pack --import short.data -o p.h5
  # what is read is kept: every velocity, the spin, the angle
  lammps_data '1 0.1 0 0 0 0 0.2\n2 0 -0.3 0 0 0 0\n' > full.data
  gr-pack -q --import full.data --gravity 0 -o full.h5
  [ "$(h5dump -d /grains/velocity -s 1,1 -c 1,1 full.h5 | awk '/\(1,1\)/ { print $2 }')" = -0.3 ]
  printf 'x\ty\tdiameter\tangle\tspin\n1\t1\t1\t0.7\t0.2\n' > angle.tsv
  gr-pack -q --import angle.tsv --box 0,5,0,5 -o angle.h5
  [ "$(h5dump -d /grains/angle angle.h5 | awk '/\(0\)/ { print $2; exit }')" = 0.7 ]
  # a negative atom count is named as such, not as a missing line
  printf 't\n\n-5 atoms\n\nAtoms # sphere\n\n' > neg.data
  fails 1 "^gr-pack: neg.data: line 3: '-5 atoms': the count must be a whole number from 1 to 100000000$" gr-pack --import neg.data -o p.h5
  [ ! -e p.h5 ]
}

@test "records checked on read: a negative contact number or displacement, a frequency twice, a time base not its omega's" {
  small_state
  short_sweep r.h5
  cp r.h5 negz.h5; h5py_edit negz.h5 'f["sweep/0000/contacts"][3] = -5'
  fails 1 '^gr-contacts: negz.h5: /sweep/0000: contacts\[3\] is -5: a contact number is not negative$' gr-contacts negz.h5 -o z.tsv
  cp r.h5 negd.h5; h5py_edit negd.h5 'f["sweep/0000/max_displacement"][3] = -1'
  fails 1 '^gr-softspots: negd.h5: /sweep/0000: max_displacement of grain 3 is -1: a displacement is not negative$' gr-softspots negd.h5 -o sp.tsv
  # a record of one frequency twice (a group copied whole): every group agrees with itself, and still
  cp r.h5 twice.h5; h5py_edit twice.h5 'del f["sweep/0001"]; f.copy(f["sweep/0000"], f["sweep"], "0001"); f["sweep/omega"][1] = f["sweep/omega"][0]'
  fails 1 '^gr-spectrum: twice.h5: /sweep/0000 and /sweep/0001 both hold omega = 0.2 on one branch: a sweep measures each frequency once a branch$' gr-spectrum twice.h5 -o e.tsv
  # the time base: constant, reversed, or of another omega
  cp r.h5 constant.h5; h5py_edit constant.h5 'd = f["sweep/0000/time"]; d[...] = d[0]'
  fails 1 '^gr-spectrum: constant.h5: /sweep/0000: time\[1\] = [0-9.]+ where omega 0.2 and start_time [0-9.]+ put sample 1 at [0-9.]+: the time base is not that of the frequency$' \
    gr-spectrum constant.h5 -o e.tsv
  cp r.h5 reversed.h5; h5py_edit reversed.h5 'd = f["sweep/0000/time"]; d[...] = d[...][::-1]'
  fails 1 '^gr-spectrum: reversed.h5: /sweep/0000: time\[0\] = .* the time base is not that of the frequency$' gr-spectrum reversed.h5 -o e.tsv
  cp r.h5 omega.h5; h5py_edit omega.h5 'f["sweep/0000"].attrs["omega"] = 0.21; f["sweep/omega"][0] = 0.21'
  fails 1 '^gr-spectrum: omega.h5: /sweep/0000: dt x steps_per_sample x samples_per_cycle = 31.4159 is not the period 2 pi / omega = 29.9199$' \
    gr-spectrum omega.h5 -o e.tsv
  # and the record as written passes every check
  gr-spectrum -q r.h5 -o e.tsv
  [ "$(rows e.tsv)" -eq 2 ]
}

@test "a dataset stored without its Fletcher32 checksum (rewritten by h5py) is refused, so a flipped bit in it cannot pass" {
  small_state
  cp s.h5 plain.h5
  h5py_edit plain.h5 'g = f["grains"]; p = g["position"][...]; u = g["position"].attrs["units"]; del g["position"]
d = g.create_dataset("position", data=p); d.attrs["units"] = u'
  # a mantissa bit of grain 5's x flipped, where no checksum sees it
  "$PY" -c 'import sys, h5py
f = h5py.File(sys.argv[1], "r"); at = f["grains/position"].id.get_offset() + 5 * 16 + 5; f.close()
b = bytearray(open(sys.argv[1], "rb").read()); b[at] ^= 0x10; open(sys.argv[1], "wb").write(b)' plain.h5
  fails 1 '^gr-contacts: plain.h5: dataset /grains/position is stored without its Fletcher32 checksum \(rewritten by another program\?\): its numbers cannot be checked$' \
    gr-contacts plain.h5 -o z.tsv
  fails 1 '^gr-load: plain.h5: dataset /grains/position is stored without' gr-load -q plain.h5 -o l.h5
  # in a record too
  short_sweep r.h5
  h5py_edit r.h5 'g = f["sweep/0001"]; c = g["contacts"][...]; del g["contacts"]; g.create_dataset("contacts", data=c)'
  fails 1 '^gr-spectrum: r.h5: dataset /sweep/0001/contacts is stored without its Fletcher32 checksum' gr-spectrum r.h5 -o e.tsv
  only_files s.h5 plain.h5 r.h5
}

# A sweep interrupted once the checkpoint of its first frequency is there
# (the first takes milliseconds, the second seconds).
interrupted_sweep() {  # OUT [gr-drive options]
  local out=$1
  shift
  gr-drive -q --omega 0.4,0.0003,0.0002 --transient 1 "$@" s4.h5 -o "$out" &
  local pid=$!
  for _ in $(seq 1 600); do [ -e "$out.partial" ] && break; sleep 0.02; done
  kill -INT "$pid"
  wait "$pid" || true
  [ -e "$out.partial" ]
}

@test "a checkpoint edited with valid checksums (forces scaled, a grain moved, the time changed) is not resumed" {
  gr-pack -q -n 60 --seed 4 | gr-load -q -p 0.005 > s4.h5
  interrupted_sweep sw.h5 --cycles 3
  mv sw.h5.partial good.partial
  for edit in 'd = f["sweep/0000/top_force"]; d[...] = 2 * d[...]' 'f["state/grains/position"][5, 0] += 0.1' \
              'f["state"].attrs["time"] = f["state"].attrs["time"] + 1'; do
    cp good.partial sw.h5.partial
    h5py_edit sw.h5.partial "$edit"
    fails 1 "^gr-drive: sw.h5.partial: its numbers do not give its content_digest: the checkpoint was changed after gr-drive wrote it \(its HDF5 checksums still hold\), and is not resumed or read$" \
      gr-drive --resume -q --omega 0.4,0.0003,0.0002 --transient 1 --cycles 3 s4.h5 -o sw.h5
    fails 1 '^gr-spectrum: sw.h5.partial: its numbers do not give its content_digest' gr-spectrum --allow-incomplete sw.h5.partial -o e.tsv
  done
  # the checkpoint as written is read, and resumed (tests/faults.bats: to the uninterrupted record)
  cp good.partial sw.h5.partial
  gr-spectrum -q --allow-incomplete sw.h5.partial -o e.tsv
  [ "$(rows e.tsv)" -eq 1 ]
  # one without a digest (an older gr-drive's) is not resumed either
  h5py_edit sw.h5.partial 'del f.attrs["content_digest"]'
  fails 1 '^gr-drive: sw.h5.partial: carries no content_digest \(a checkpoint of an older gr-drive\), so its content cannot be checked: remove it to start the sweep afresh$' \
    gr-drive --resume -q --omega 0.4,0.0003,0.0002 --transient 1 --cycles 3 s4.h5 -o sw.h5
  [ ! -e sw.h5 ]
}

@test "gr-drive learns before the sweep that it cannot write its output: a missing directory, a read-only file system, a name too long" {
  small_state
  fails 1 '^gr-drive: /nonexistent/r.h5: cannot create: No such file or directory$' \
    gr-drive -q --omega 0.2,0.3 --cycles 4 --transient 1 --checkpoint c.partial s.h5 -o /nonexistent/r.h5
  # the sweep did not run: it would have left its checkpoint
  [ ! -e c.partial ]
  fails 1 '^gr-drive: /nonexistent/c.partial: cannot create' gr-drive -q --omega 0.2 --checkpoint /nonexistent/c.partial s.h5 -o r.h5
  mkdir ro
  if mount -t tmpfs -o ro,size=64k tmpfs ro 2> /dev/null; then
    status=0
    run gr-drive -q --omega 0.2,0.3 --cycles 4 --transient 1 s.h5 -o ro/r.h5
    umount ro
    [ "$status" -eq 1 ] && [[ "$output" =~ ^gr-drive:\ ro/r.h5:\ cannot\ create:\ Read-only\ file\ system$ ]]
  elif [ "$(id -u)" -ne 0 ]; then
    chmod 555 ro
    fails 1 '^gr-drive: ro/r.h5: cannot create: Permission denied$' gr-drive -q --omega 0.2,0.3 --cycles 4 --transient 1 s.h5 -o ro/r.h5
  fi
  long=$(printf 'a%.0s' $(seq 1 250)).h5
  fails 1 '^gr-drive: a+.h5.partial: cannot create: the name is longer than 255 bytes$' gr-drive -q --omega 0.2 s.h5 -o "$long"
  only_files s.h5 ro
}

@test "an output name of 240 characters is written: its temporary's name fits, and none is left" {
  name=$(printf 'a%.0s' $(seq 1 237)).h5
  gr-pack -q -n 20 -o "$name"
  gr-load -q "$name" -o "$name.tsv.h5" --report "$name.tsv"
  only_files "$name" "$name.tsv.h5" "$name.tsv"
}

@test "a checkpoint of other settings is set aside and taken back: a study rerun without its DRIVE_FLAGS goes on, nothing lost" {
  plain_pass_only "two studies of a figure's sweep, one killed: the set-aside is tested sanitized in tests/faults.bats"
  study="$BATS_TEST_TMPDIR/study"
  table="$study/figure5/s1/eta-0.005-0.03.tsv"
  made() { make -s -C "$ROOT" ${GR_MAKEFLAGS:-} PRESET=tiny STUDY="$study" "$@" "$table"; }
  # killed while DRIVE_FLAGS was set, once its first frequency is kept
  setsid make -s -C "$ROOT" ${GR_MAKEFLAGS:-} PRESET=tiny STUDY="$study" DRIVE_FLAGS='--cycles 200' "$table" > /dev/null 2>&1 &
  leader=$!
  for _ in $(seq 1 1500); do [ -n "$(find "$study/runs" -name '*.partial' 2> /dev/null)" ] && break; sleep 0.02; done
  kill -KILL -- "-$leader"
  wait "$leader" || true
  partial=$(find "$study/runs" -name '*.sweep.h5.partial')
  [ -n "$partial" ] && [ ! -e "${partial%.partial}" ]
  # rerun without it: the sweep runs, the checkpoint is set aside with a message
  run made
  assert_success
  [[ "$output" =~ was\ made\ with\ other\ settings\ \(cycles\ 200,\ not\ 50\):\ set\ aside\ as ]]
  aside=$(ls "$partial".*)
  [ -e "${partial%.partial}" ] && [ ! -e "$partial" ]
  # with DRIVE_FLAGS again: it goes on from the set-aside checkpoint, to the sweep an uninterrupted run gives
  run made DRIVE_FLAGS='--cycles 200'
  assert_success
  [[ "$output" =~ this\ sweep.s\ checkpoint,\ set\ aside\ by\ a\ run\ of\ other\ settings:\ going\ on\ from ]]
  [ ! -e "$aside" ] && [ ! -e "$partial" ]
  sweep=${partial%.partial}
  grid=$(basename "$sweep" .sweep.h5); grid=${grid##*-w}
  gr-drive -q --cycles 200 -A 0.03 --omega "${grid//_/:}" "$(dirname "$sweep")/loaded.h5" -o whole.h5
  h5diff "$sweep" whole.h5 /sweep /sweep
}

@test "disk full while finishing a record: the message says what the checkpoint holds and how to go on, and --resume does" {
  small_state
  mkdir full
  mount -t tmpfs -o size=48k tmpfs full 2> /dev/null || skip "cannot mount a small file system here"
  status=0
  run gr-drive -q --omega 0.2,0.3 --cycles 4 --transient 1 --checkpoint c.partial s.h5 -o full/r.h5
  umount full
  [ "$status" -eq 1 ] || { echo "exit $status: $output" >&2; false; }
  [[ "$output" =~ ^gr-drive:\ full/r.h5:\ write\ failed:\ No\ space\ left\ on\ device\;\ the\ checkpoint\ c.partial\ holds\ the\ 2\ frequencies\ finished:\ make\ room,\ then\ the\ same\ command\ with\ --resume\ goes\ on$ ]]
  [ -e c.partial ]
  # room made: the same command with --resume writes the record of an uninterrupted run, from the checkpoint alone
  gr-drive -q --resume --omega 0.2,0.3 --cycles 4 --transient 1 --checkpoint c.partial s.h5 -o full/r.h5
  [ ! -e c.partial ]
  short_sweep whole.h5
  h5diff full/r.h5 whole.h5 /sweep /sweep
}

@test "inputs that would fill memory are refused before they do: a million frequencies, /dev/zero, a box 1e308 wide" {
  small_state
  # at most 2 GB of address space: anything that allocated by the size it was given would run out (exit 3).
  # AddressSanitizer reserves terabytes of shadow at start, so a sanitized build gets the same bound from its
  # allocator instead: no allocation above 2 GB, refused as std::bad_alloc would be
  if [[ ${GR_MAKEFLAGS:-} == *SANITIZE=1* ]]; then
    limited() { ASAN_OPTIONS="${ASAN_OPTIONS:-}:allocator_may_return_null=1:max_allocation_size_mb=2000" "$@"; }
  else
    limited() { (ulimit -v 2000000; "$@"); }
  fi
  fails 2 '^gr-drive: --omega: 1000000000 frequencies, more than a record may hold \(100000\)$' limited gr-drive --omega 0.1:0.2:1000000000 s.h5 -o big.h5
  fails 1 '^gr-fit: /dev/zero: byte 0 is NUL: binary data, not text$' limited gr-fit --peak /dev/zero
  fails 1 '^gr-load: /dev/zero: not an HDF5 file$' limited gr-load /dev/zero -o l.h5
  fails 1 '^gr-pack: standard input: byte 0 is NUL: binary data, not text$' limited gr-pack --import - -o p.h5 < /dev/zero
  printf 'x\ty\tdiameter\n1\t1\t1\n3\t3\t1\n' > two.tsv
  fails 1 "^gr-pack: two.tsv: a wall lies at 1e\+308, more than 1e\+06 times the smallest diameter \(1\) from the origin: double precision cannot resolve the grains' overlaps there$" \
    limited gr-pack --import two.tsv --box 0,1e308,0,1e308 -o p.h5
  # a box of 1e5 x 1e5 is summarised in bounded memory: its bulk area fraction (a raster of spacing 0.025 over the
  # box inset by 2 from each wall) counts the nodes inside the one grain there, as many as in a box of 10 x 10
  limited gr-pack --import two.tsv --box 0,1e5,0,1e5 --report big.tsv -o p.h5
  printf 'x\ty\tdiameter\n3\t3\t1\n' > one.tsv
  gr-pack --import one.tsv --box 0,10,0,10 --report small.tsv -o p.h5
  big=$(awk -v f="$(col big.tsv bulk_area_fraction)" 'BEGIN { printf "%.3f", f * 3999840 ^ 2 }')
  small=$(awk -v f="$(col small.tsv bulk_area_fraction)" 'BEGIN { printf "%.3f", f * 240 ^ 2 }')
  [ "$big" = "$small" ] && [ "$small" = 1264.000 ]
  # that is the area of a disk of diameter 1 in nodes of 0.025 x 0.025, to its raster's error
  close_to "$small" "$(awk 'BEGIN { print atan2(0, -1) / 4 / 0.025 ^ 2 }')" 0.01
  only_files s.h5 two.tsv one.tsv big.tsv small.tsv p.h5
}

@test "messages name the fault: an infinite diameter, --ratio 1e308, a subnormal number, a byte order mark, p in six digits" {
  printf 'x\ty\tdiameter\n1\t1\t1\n3\t3\tinf\n' > inf.tsv
  fails 1 '^gr-pack: inf.tsv: the diameter of grain 1 is inf: it must be positive and finite$' gr-pack --import inf.tsv -o p.h5
  fails 1 '^gr-pack: inf.tsv: the diameter of grain 1 is inf' gr-pack --import inf.tsv --box 0,5,0,5 -o p.h5
  fails 2 '^gr-pack: --ratio: grains of diameters 1 and 1e\+308 need a box of area inf' gr-pack --ratio 1e308 -n 20 -o p.h5
  fails 2 '^gr-pack: --ratio: grains of diameters 1 and 1e-300 need a box' gr-pack --ratio 1e-300 -n 20 -o p.h5
  fails 2 '^gr-pack: --aspect: the box is lower than one grain$' gr-pack --aspect 1e-6 -n 20 -o p.h5
  # 1e-320 is a number (a subnormal double), refused for what it means; 1e-400 and 1e400 are out of range, and say so
  gr-pack -q -n 20 | gr-load -q -p 0.005 > s.h5
  fails 2 '^gr-drive: --omega: omega = 0.1 would take inf steps at a step of 9.99989e-321 \(at most 1e11\)$' gr-drive --dt 1e-320 --omega 0.1 s.h5 -o r.h5
  printf 'omega\teta\n1e-320\t1\n' > sub.tsv
  gr-fit --columns --peak sub.tsv > /dev/null
  fails 2 "^gr-load: --pressure: '1e-400' is too small for a double \(it would be 0; the smallest is 4.9e-324\)$" gr-load -p 1e-400 sub.tsv -o l.h5
  fails 2 "^gr-load: --pressure: '1e400' is too large for a double \(beyond 1.8e308\)$" gr-load -p 1e400 sub.tsv -o l.h5
  printf 'omega\teta\n1e400\t1\n' > over.tsv
  fails 1 "^gr-fit: over.tsv: line 2: '1e400' is too large for a double" gr-fit --peak over.tsv
  fails 2 "^gr-drive: --omega: '1e-400' is too small for a double" gr-drive --omega 1e-400 sub.tsv -o r.h5
  # a UTF-8 byte order mark (a spreadsheet's, pandas' utf-8-sig) is not part of the first name
  printf '\xef\xbb\xbfomega\teta\n0.1\t1\n' > bom.tsv
  fails 1 '^gr-fit: bom.tsv: no peak resolved: 1 points, at least 3 are needed$' gr-fit --peak bom.tsv
  printf '\xef\xbb\xbfx\ty\tdiameter\n1\t1\t1\n' > bom-grains.tsv
  gr-pack -q --import bom-grains.tsv --box 0,5,0,5 -o bom.h5
  # a load's value in six digits, not three hundred
  fails 3 '^gr-load: increment 1 \(p = 1e\+307\): the packing did not come to rest' gr-load -q -p 1e308 s.h5 -o l.h5
}

@test "studies: SEEDS naming a packing twice is refused; a summary prints no -2147483647 and no +- nan" {
  plain_pass_only "runs a tiny study"
  study="$BATS_TEST_TMPDIR/study"
  run make -s -C "$ROOT" PRESET=tiny STUDY="$study" SEEDS="1 1" figure5
  [ "$status" -ne 0 ]
  [[ "$output" =~ SEEDS\ =\ 1\ 1\ names\ a\ packing\ twice:\ give\ each\ seed\ once ]]
  [ ! -e "$study" ]
  run make -s -C "$ROOT" ${GR_MAKEFLAGS:-} PRESET=tiny STUDY="$study" figure2 figure5 figure7 -j2
  assert_success
  ! [[ "$output" =~ -2147483647|nan\ \(|\+-\ nan|\+-nan ]]
  # one packing: no standard error over packings, its count said once
  [[ "$output" =~ \(1\ packing\) ]]
}
