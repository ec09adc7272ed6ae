#!/usr/bin/env bats
# The HDF5 files as another program sees them (h5py and h5dump, not
# lib/io/h5file): texts are str, counts integers, every dataset and physical
# attribute has the unit the man pages give, a record's /sweep/omega lists
# its frequencies; --compress gives the same bytes run after run and the
# same numbers, still checksummed; the older layouts still read.
load helpers

PY=/usr/bin/python3

# A small loaded state, a falling sweep of three frequencies and its modes.
make_files() {
  gr-pack -q -n 20 --seed 3 -o s.h5
  gr-load -q s.h5 -o l.h5
  gr-drive -q --omega 0.3,0.25,0.2 --cycles 2 --transient 1 --samples 16 "$@" l.h5 -o r.h5
}

layout() {
  $PY "$ROOT/tests/h5layout.py" "$1" "$ROOT/man/gr-state.5" "$ROOT/man/$2.5"
}

@test "h5py: texts are str, counts integers, every dataset and physical attribute has the man page's unit" {
  make_files
  gr-modes -q --vectors v.h5 l.h5 > /dev/null
  for f in s:gr-state r:gr-record v:gr-modes; do
    run layout ${f%:*}.h5 ${f#*:}
    assert_success
    # it looked at every dataset and attribute that h5dump lists
    h5dump -H ${f%:*}.h5 > header.txt
    assert_output "datasets=$(grep -c 'DATASET "' header.txt) attributes=$(grep -c 'ATTRIBUTE "' header.txt)"
  done
  # h5dump agrees: no fixed-length string, and complete is an integer
  ! h5dump -H r.h5 | grep -q 'STRSIZE [0-9]'
  h5dump -H r.h5 | grep -q 'STRSIZE H5T_VARIABLE'
  h5dump -a /complete r.h5 | grep -q 'H5T_STD_I64LE'
  [ "$(h5dump -a /complete r.h5 | awk '/\(0\)/ { print $2 }')" = 1 ]
}

@test "the checker fails on a file without units or with bytes for text (an older layout)" {
  make_files
  gr-probe damage r.h5 old.h5 legacy 2
  run layout old.h5 gr-record
  assert_failure
  assert_line --partial "old.h5: / attribute format: bytes_, not str"
  assert_line --partial "old.h5: /sweep/0000/time: no units text"
  assert_line --partial "old.h5: /state/walls attribute static_load: no static_load_units text"
  # and on a unit the man page does not give
  gr-probe damage r.h5 wrong.h5 text /state/walls/static_load_units a0
  run layout wrong.h5 gr-record
  assert_failure
  assert_output --partial "/state/walls attribute static_load: unit 'a0' is not what the man pages show"
}

@test "/sweep/omega is the record's frequencies in the order driven, and a reader checks it" {
  make_files
  got=$($PY -c 'import sys, h5py
f = h5py.File(sys.argv[1], "r")
w = f["sweep/omega"][:]
groups = [f["sweep/%04d" % k].attrs["omega"] for k in range(f.attrs["frequencies"])]
assert list(w) == groups, (list(w), groups)
print(",".join(repr(float(x)) for x in w))' r.h5)
  [ "$got" = "0.3,0.25,0.2" ]
  gr-probe damage r.h5 bad.h5 element /sweep/omega 1=0.26
  fails 1 '^gr-spectrum: bad.h5: /sweep/omega\[1\] differs from the omega of /sweep/0001$' gr-spectrum bad.h5
}

@test "--compress: the same bytes twice, smaller, the same numbers, deflated under Fletcher32 (h5dump)" {
  # the same commands (the history names the files) in two directories
  for run in 1 2; do
    mkdir $run
    (cd $run && gr-pack -q -n 20 --seed 3 --compress -o s.h5 && gr-load -q --compress s.h5 -o l.h5 &&
      gr-drive -q --compress --omega 0.3,0.2 --cycles 2 --transient 1 --samples 16 l.h5 -o r.h5 &&
      gr-modes -q --compress --vectors v.h5 l.h5 > /dev/null)
  done
  for f in s l r v; do cmp 1/$f.h5 2/$f.h5; cp 1/$f.h5 $f"1.h5"; done
  gr-pack -q -n 20 --seed 3 -o s.h5
  gr-load -q s.h5 -o l.h5
  gr-drive -q --omega 0.3,0.2 --cycles 2 --transient 1 --samples 16 l.h5 -o r.h5
  less_than "$(stat -c %s r1.h5)" "$(stat -c %s r.h5)"
  # every dataset deflated, shuffled and checksummed
  h5dump -p -H r1.h5 > props.txt
  n=$(grep -c '^ *DATASET "' props.txt)
  [ "$n" -eq 23 ]  # 7 of the state, 7 per frequency, /sweep/omega and /sweep/branch
  [ "$(grep -c 'COMPRESSION DEFLATE { LEVEL 6 }' props.txt)" -eq "$n" ]
  [ "$(grep -c 'PREPROCESSING SHUFFLE' props.txt)" -eq "$n" ]
  [ "$(grep -c 'CHECKSUM FLETCHER32' props.txt)" -eq "$n" ]
  ! h5dump -p -H r.h5 | grep -q DEFLATE
  # the same numbers, and the tools read them alike
  diff <(h5dump -d /sweep/0001/top_force -d /state/grains/position r.h5 | tail -n +2) \
       <(h5dump -d /sweep/0001/top_force -d /state/grains/position r1.h5 | tail -n +2)
  diff <(data_of <(gr-spectrum r.h5)) <(data_of <(gr-spectrum r1.h5))
  diff <(h5dump -d /grains/position l.h5 | tail -n +2) <(h5dump -d /grains/position l1.h5 | tail -n +2)
}

@test "--compress: a damaged byte in a deflated chunk is an error, not a number" {
  gr-pack -q -n 20 --seed 3 | gr-load -q | gr-drive -q --compress --omega 0.2 --cycles 2 --transient 1 --samples 16 -o r.h5
  # flip a byte in the middle of the stored (deflated) chunk of top_force
  $PY -c 'import sys, h5py
f = h5py.File(sys.argv[1], "r")
c = f["sweep/0000/top_force"].id.get_chunk_info(0)
assert c.filter_mask == 0 and c.size < f["sweep/0000/top_force"].id.get_storage_size() + 1
print(c.byte_offset + c.size // 2)' r.h5 > at.txt
  cp r.h5 bad.h5
  $PY -c 'import sys
at = int(open("at.txt").read())
with open(sys.argv[1], "r+b") as f:
    f.seek(at); b = f.read(1); f.seek(at); f.write(bytes([b[0] ^ 0x10]))' bad.h5
  fails 1 '^gr-spectrum: bad.h5: cannot read /sweep/0000/top_force: damaged \(checksum\) or truncated file$' gr-spectrum bad.h5
}

@test "gr-modes --compress needs --vectors and is not for --response" {
  gr-pack -q -n 10 | gr-load -q > l.h5
  fails 2 '^gr-modes: --compress: needs --vectors' gr-modes --compress l.h5
  fails 2 '^gr-modes: --vectors: does not combine with --response$' gr-modes --response --omega 0.1 --vectors v.h5 --compress l.h5
}

@test "a record of version 3 (no /sweep/branch) reads as swept one way: its tables the same, marked down where it falls" {
  make_files  # a falling sweep
  gr-drive -q --omega 0.2,0.25,0.3 --cycles 2 --transient 1 --samples 16 l.h5 -o up.h5
  for f in r up; do
    gr-probe damage $f.h5 ${f}3.h5 legacy 3
    [ "$(h5dump -a /format_version ${f}3.h5 | awk '/\(0\)/ { print $2 }')" = 3 ]
    ! h5dump -H ${f}3.h5 | grep -q 'DATASET "branch"'
    diff <(data_of <(gr-spectrum $f.h5)) <(data_of <(gr-spectrum ${f}3.h5))
    diff <(data_of <(gr-contacts $f.h5)) <(data_of <(gr-contacts ${f}3.h5))
  done
  [ "$(column <(gr-spectrum r3.h5) branch | sort -u)" = -1 ]
  [ "$(column <(gr-spectrum up3.h5) branch | sort -u)" = 1 ]
  # a branch that is neither up nor down is refused
  gr-probe damage r.h5 bad.h5 element /sweep/branch 1=0
  fails 1 '^gr-spectrum: bad.h5: /sweep/branch\[1\] is 0, neither 1 \(up\) nor -1 \(down\)$' gr-spectrum bad.h5
}

@test "older layouts still read: versions 3, 2 and 1 of a state and of a record give the same results" {
  make_files
  for v in 3 2 1; do
    gr-probe damage l.h5 l$v.h5 legacy $v
    gr-probe damage r.h5 r$v.h5 legacy $v
    # they are the old layouts: no law named; from 2 down fixed-length ASCII, no units, no /sweep/omega
    [ "$(h5dump -a /format_version l$v.h5 | awk '/\(0\)/ { print $2 }')" = $v ]
    [ "$(h5dump -a /state/format_version r$v.h5 | awk '/\(0\)/ { print $2 }')" = $v ]
    ! h5dump -H l$v.h5 r$v.h5 | grep -q '"contact_law"'
    if [ $v -lt 3 ]; then
      [ "$(h5dump -a /format_version r$v.h5 | awk '/\(0\)/ { print $2 }')" = $v ]
      h5dump -H r$v.h5 | grep -q 'STRSIZE [0-9]'
      ! h5dump -H r$v.h5 | grep -q 'H5T_VARIABLE\|"units"\|_units"\|DATASET "omega"'
    fi
    # a state: gr-load and gr-drive continue from it as from the new one
    gr-load -q -p 0.006 l$v.h5 -o next$v.h5
    gr-load -q -p 0.006 l.h5 -o next.h5
    diff <(h5dump -d /grains/position -d /grains/velocity next.h5 | tail -n +2) \
         <(h5dump -d /grains/position -d /grains/velocity next$v.h5 | tail -n +2)
    # a record: every reader's table is the same
    diff <(data_of <(gr-spectrum r.h5)) <(data_of <(gr-spectrum r$v.h5))
    diff <(data_of <(gr-contacts r.h5)) <(data_of <(gr-contacts r$v.h5))
    diff <(data_of <(gr-softspots -q --index 1 r.h5)) <(data_of <(gr-softspots -q --index 1 r$v.h5))
    # and its /state drives on
    gr-drive -q --omega 0.2 --cycles 2 --transient 1 --samples 16 r$v.h5 -o again$v.h5
    gr-drive -q --omega 0.2 --cycles 2 --transient 1 --samples 16 r.h5 -o again.h5
    diff <(h5dump -d /sweep/0000/top_force again.h5 | tail -n +2) <(h5dump -d /sweep/0000/top_force again$v.h5 | tail -n +2)
  done
}

@test "a damaged size or index in the texts' global heap (no checksum there) is an error, not a crash" {
  gr-pack -q -n 20 --seed 3 -o s.h5
  heap=$(grep -abo GCOL s.h5 | head -1 | cut -d: -f1)
  # the first object's header follows the collection's 16: index (2 bytes), 6 more, size (8)
  flip() { cp s.h5 "$1"; printf "$(printf '\\%03o' $(( $(od -An -tu1 -j "$2" -N1 s.h5) ^ $3 )))" | dd of="$1" bs=1 seek="$2" conv=notrunc status=none; }
  flip size.h5 $((heap + 16 + 8 + 3)) 16
  flip index.h5 $((heap + 16)) 4
  for f in size index; do
    fails 1 "^gr-load: $f.h5: HDF5 file is damaged \\(its texts' global heap\\)$" gr-load $f.h5 -o out.h5
  done
  gr-load -q s.h5 -o out.h5
}
