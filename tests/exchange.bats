#!/usr/bin/env bats
# Exchange with other programs, checked by those programs: meshio reads the
# trajectory's XDMF, ASE the extended XYZ, LAMMPS the data file (its forces
# against ours), and gr-pack --import what LAMMPS itself writes.
load helpers

PY=/usr/bin/python3

# A small loaded packing, and a sweep of two frequencies with frames.
setup_file() {
  cd "$BATS_FILE_TMPDIR" || return 1
  gr-pack -q -n 40 --seed 5 | gr-load -q -p 0.005 > loaded.h5
  gr-drive -q --omega 0.05,0.08 --transient 1 --cycles 3 --samples 16 --trajectory frames.h5 --every 8 \
    loaded.h5 -o sweep.h5
}

setup() {
  cd "$BATS_TEST_TMPDIR" || return 1
  cp "$BATS_FILE_TMPDIR"/{loaded,sweep,frames}.h5 "$BATS_FILE_TMPDIR"/frames.xdmf .
}

@test "gr-drive --trajectory: meshio reads the XDMF as a time series, a frame every K samples of the measured cycles" {
  only_files frames.h5 frames.xdmf loaded.h5 sweep.h5
  run "$PY" - <<'PY'
import math, meshio, numpy as np, h5py
with meshio.xdmf.TimeSeriesReader("frames.xdmf") as r:
    points, cells = r.read_points_cells()
    assert points.shape == (40, 2) and cells[0].type == "vertex", (points.shape, cells[0].type)
    frames = [r.read_data(k) for k in range(r.num_steps)]
# 3 cycles x 16 samples / 8 = 6 frames per frequency, K = 8 samples apart.
assert len(frames) == 12, len(frames)
for start, omega in ((0, 0.05), (6, 0.08)):
    times = [frames[start + k][0] for k in range(6)]
    step = 8 * 2 * math.pi / (omega * 16)
    assert all(abs(b - a - step) < 1e-9 * step for a, b in zip(times, times[1:])), (times, step)
h5 = h5py.File("frames.h5", "r")
state = h5py.File("sweep.h5", "r")["state"]
d = state["grains/diameter"][()]
t, fields, _ = frames[-1]
assert np.array_equal(fields["radius"], d / 2)
# The motion, as meshio sees it: its mesh is the first frame's points, and
# each step's positions are a point field, the trajectory's own, frame by
# frame; the last is the sweep's final state, the record's.
for k, (_, f, _) in enumerate(frames):
    assert np.array_equal(f["position"], h5["frames/%06d/position" % k][()]), k
assert np.array_equal(points, frames[0][1]["position"])
assert np.array_equal(fields["position"], state["grains/position"][()])
moved = np.abs(fields["position"] - points).max()
assert moved > 1e-3, moved
# The last frame ends the sweep: the record's final state, and its contacts
# counted again from the positions (an overlap is a contact).
last = h5["frames/%06d" % 11]
x = last["position"][()]
assert np.array_equal(x, state["grains/position"][()])
assert np.array_equal(fields["velocity"], state["grains/velocity"][()])
assert t == state.attrs["time"], (t, state.attrs["time"])
gap = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2) - (d[:, None] + d[None, :]) / 2
np.fill_diagonal(gap, 1)
z = (gap < 0).sum(axis=1)
assert np.array_equal(fields["contacts"], z), (fields["contacts"], z)
assert z.mean() > 2, z.mean()
# A grain with contacts carries force, one without none.
assert np.all((fields["force"] > 0) >= (z > 0))
print("ok", len(frames), z.mean(), moved)
PY
  assert_success
  assert_output --partial "ok 12"
}

@test "gr-drive --trajectory: ParaView's XDMF reader (pvpython) moves the grains frame by frame, to the trajectory's positions" {
  command -v pvpython > /dev/null || skip "ParaView is not installed (apt-get install paraview; bench/paraview does)"
  # (by a path with its directory: ParaView 5.11 looks for the HDF5 file of a bare "frames.xdmf" as "frames.xdmfframes.h5")
  run pvpython - "$PWD/frames.xdmf" <<'PY'
import sys, h5py, numpy as np
from paraview.simple import OpenDataFile
from paraview import servermanager
from vtk.numpy_interface import dataset_adapter as dsa
reader = OpenDataFile(sys.argv[1])
times = reader.TimestepValues
h5 = h5py.File("frames.h5", "r")
assert len(times) == 12 and np.array_equal(times, h5["time"][()]), times
for k in (0, 5, 11):
    reader.UpdatePipeline(times[k])
    grid = dsa.WrapDataObject(servermanager.Fetch(reader))
    xy = np.array(grid.Points)[:, :2]
    assert np.array_equal(xy, h5["frames/%06d/position" % k][()]), k
    assert np.array_equal(np.array(grid.PointData["position"])[:, :2], xy), k
moved = np.abs(xy - h5["frames/000000/position"][()]).max()
assert moved > 1e-3, moved
print("ok", moved)
PY
  [[ "$output" == *"ok "* ]] || { echo "$output" | grep -v '^ *[0-9]* *0x' | tail -20 >&2; false; }
}

@test "gr-drive --trajectory: the frames change nothing in the record; refusals" {
  gr-drive -q --omega 0.05,0.08 --transient 1 --cycles 3 --samples 16 loaded.h5 -o plain.h5
  # every dataset and attribute alike, the history (which names the command) aside
  diff <(h5dump plain.h5 | grep -v 'gr-drive .*--omega\|STRSIZE\|^HDF5') <(h5dump sweep.h5 | grep -v 'gr-drive .*--omega\|STRSIZE\|^HDF5')
  h5dump sweep.h5 | grep -q 'trajectory=frames.h5'
  fails 2 'does not combine with --resume' gr-drive --omega 0.05 --resume --trajectory t.h5 loaded.h5 -o r.h5
  fails 2 'needs a file name' gr-drive --omega 0.05 --trajectory - loaded.h5 -o r.h5
  fails 2 '^gr-drive: --every: needs --trajectory' gr-drive --omega 0.05 --every 4 loaded.h5 -o r.h5
  # The sidecar is an output like the others: not over an input.
  cp loaded.h5 t.xdmf
  fails 2 't.xdmf' gr-drive --omega 0.05 --trajectory t.h5 t.xdmf -o r.h5
  only_files frames.h5 frames.xdmf loaded.h5 sweep.h5 plain.h5 t.xdmf
}

@test "gr-export: a trajectory missing a frame, or holding one past its times, is refused, naming the group" {
  # the frames are read in the order of their names, each checked against the next expected
  cp frames.h5 gap.h5
  "$PY" -c 'import h5py; f = h5py.File("gap.h5", "r+"); del f["frames/000004"]'
  fails 1 '^gr-export: gap.h5: missing group /frames/000004$' gr-export -q gap.h5 -o gap.xyz
  cp frames.h5 short.h5
  "$PY" -c 'import h5py; f = h5py.File("short.h5", "r+"); del f["frames/000011"]'
  fails 1 '^gr-export: short.h5: missing group /frames/000011$' gr-export -q short.h5 -o short.xyz
  cp frames.h5 extra.h5
  "$PY" -c 'import h5py; f = h5py.File("extra.h5", "r+"); f.copy("frames/000011", "frames/000012")'
  fails 1 '^gr-export: extra.h5: group /frames/000012 is past the 12 frames that /time lists$' gr-export -q extra.h5 -o extra.xyz
  [ ! -e gap.xyz ] && [ ! -e short.xyz ] && [ ! -e extra.xyz ]
}

@test "gr-export: ASE reads the extended XYZ of a trajectory and of a state" {
  gr-export -q frames.h5 -o frames.xyz
  gr-export -q loaded.h5 -o state.xyz
  gr-export -q --frame 3 frames.h5 -o three.xyz
  run "$PY" - <<'PY'
import ase.io, numpy as np, h5py
h5 = h5py.File("frames.h5", "r")
frames = ase.io.read("frames.xyz", index=":")
assert len(frames) == 12, len(frames)
for k, a in enumerate(frames):
    g = h5["frames/%06d" % k]
    assert np.array_equal(a.positions[:, :2], g["position"][()])
    assert np.all(a.positions[:, 2] == 0)
    assert np.array_equal(a.arrays["velo"][:, :2], g["velocity"][()])
    assert np.array_equal(a.arrays["contacts"], g["contacts"][()])
    assert np.array_equal(a.arrays["force"], g["force"][()])
    assert a.info["Time"] == h5["time"][k]
assert np.array_equal(ase.io.read("three.xyz").positions, frames[3].positions)
s = h5py.File("loaded.h5", "r")
a = ase.io.read("state.xyz")
d = s["grains/diameter"][()]
assert np.array_equal(a.arrays["radius"], d / 2)
assert np.array_equal(a.positions[:, :2], s["grains/position"][()])
# The types number the sizes in ascending order.
assert np.array_equal(a.arrays["type"], np.where(d > 1, 2, 1))
# The box: walls to piston.
w = s["walls"].attrs
assert np.allclose(a.cell.lengths()[:2], [w["right"] - w["left"], w["piston_y"] - w["bottom"]], rtol=1e-15)
print("ok")
PY
  assert_success
  assert_output ok
}

# lammps_forces STATE: LAMMPS' forces on the grains of STATE after zero steps
# of the exported input, to forces.txt.
lammps_forces() {
  gr-export -q --format lammps "$1" -o grains.data --lammps-input in.lmp
  printf 'dump d grains custom 1 forces.txt id fx fy tqz\ndump_modify d sort id format float %%.17g\nthermo 0\nrun 0\n' >> in.lmp
  lmp -in in.lmp -log none -screen none
}

# At rest our forces and LAMMPS' differ by rounding alone (1e-15 here; 1e-9
# leaves room for the order of the sums, and a wrong coefficient shows at
# 1e-3 or more). Moving, the damping differs by delta / (R_i + R_j) < 1e-2.
@test "LAMMPS reads gr-export's data file and input: its forces are ours (at rest to 1e-9, moving to 2e-2)" {
  gr-probe forces loaded.h5 1 1e-3 0 rest.h5 > ours-rest.tsv
  lammps_forces rest.h5
  read -r n mean worst own torque <<< "$(awk -f "$ROOT/tests/lammps-forces.awk" ours-rest.tsv forces.txt)"
  [ "$n" -eq 40 ]
  less_than 0 "$mean"
  less_than "$worst" 1e-9
  less_than "$own" 1e-9
  gr-probe forces loaded.h5 1 1e-3 1e-3 moving.h5 > ours-moving.tsv
  lammps_forces moving.h5
  read -r n mean worst own torque <<< "$(awk -f "$ROOT/tests/lammps-forces.awk" ours-moving.tsv forces.txt)"
  less_than "$worst" 2e-2
  less_than "$torque" 2e-2
  # and it is the damping: not equal to rounding
  less_than 1e-9 "$worst"
}

@test "LAMMPS' forces differ from ours when a coefficient is wrong (the check above can fail)" {
  gr-probe forces loaded.h5 1 1e-3 0 rest.h5 > ours-rest.tsv
  gr-export -q --format lammps rest.h5 -o grains.data --lammps-input in.lmp
  # the Hertz constant of the small-small pairs off by 1%
  awk '$1 == "pair_coeff" && $2 == 1 && $3 == 1 { $5 *= 1.01 } { print }' in.lmp > wrong.lmp
  printf 'dump d grains custom 1 forces.txt id fx fy tqz\ndump_modify d sort id format float %%.17g\nrun 0\n' >> wrong.lmp
  lmp -in wrong.lmp -log none -screen none
  read -r n mean worst own torque <<< "$(awk -f "$ROOT/tests/lammps-forces.awk" ours-rest.tsv forces.txt)"
  less_than 1e-4 "$worst"
}

# walls_of FILE [GROUP]: the walls' and the piston's attributes of the state at GROUP (default the root), one per line.
walls_of() {
  for a in left right bottom piston_y piston_x piston_vy piston_vx piston_mass; do
    echo "$a $(h5dump -m %.17g -a "${2:-}/walls/$a" "$1" | awk '/\(0\)/ { print $2 }')"
  done
}

@test "gr-pack --import reads LAMMPS' own write_data back, without --box: the same grains, velocities, spins, walls and piston bit for bit" {
  gr-probe forces loaded.h5 1 1e-3 1e-3 moving.h5 > /dev/null
  # a state, and the end of a sweep, whose piston moves
  for case in moving.h5: sweep.h5:/state; do
    file=${case%:*} group=${case#*:}
    gr-export -q --format lammps $file -o grains.data --lammps-input in.lmp
    echo 'write_data written.data' >> in.lmp
    lmp -in in.lmp -log none -screen none
    # LAMMPS' file has a title of its own: its box is the walls, its point particle the piston
    ! grep -q walls written.data || false
    gr-pack -q --import written.data --gravity 0 -o back.h5
    # and gr-export's own file, whose title line carries the walls
    gr-pack -q --import grains.data --gravity 0 -o ours.h5
    for f in back.h5 ours.h5; do
      for d in position velocity spin diameter mass; do
        diff <(h5dump -m %.17g -d $group/grains/$d $file | sed 1,2d) <(h5dump -m %.17g -d /grains/$d $f | sed 1,2d)
      done
      diff <(walls_of $file $group) <(walls_of $f)
    done
  done
  # the piston at the end of the sweep moves, and the imported state says so
  walls_of back.h5 | awk '$1 == "piston_vy" { exit !($2 != 0) }'
}

# piston_path RECORD X|Y: the piston's coordinate at the end of each sample of the record's first frequency.
piston_path() {
  h5dump -m %.17g -d /sweep/0000/piston "$1" | awk -v c=$([ "$2" = X ] && echo 0 || echo 1) '$0 ~ "\\([0-9]+," c "\\):" { sub(/.*: /, ""); sub(/,$/, ""); print }'
}

# lammps_piston STATE STEP STEPS VARS...: the exported input run STEPS steps of STEP under the variables VARS
# (-var NAME VALUE), printing the piston's x and y displacements every 40 steps.
lammps_piston() {
  local state=$1 step=$2 steps=$3
  shift 3
  gr-export -q --format lammps "$state" -o grains.data --lammps-input in.lmp
  printf 'timestep %s\nthermo_style custom step v_piston_dx v_piston_dy\nthermo_modify format float %%.17g\nthermo 40\nrun %d\n' \
    "$step" "$steps" >> in.lmp
  lmp -in in.lmp -log none -screen none "$@" > /dev/null
  lmp -in in.lmp -log none "$@" | awk '/^ *Step/ { d = 1; next } /^Loop/ { d = 0 } d && $1 > 0 { print $2, $3 }'
}

# worst_gap OURS THEIRS REF: the largest |ours - theirs| (line by line) over the largest |ours - REF|.
worst_gap() {
  paste "$1" "$2" | awk -v r="$3" '{ d = $1 - $2; d = d < 0 ? -d : d; a = $1 - r; a = a < 0 ? -a : a; if (d > e) e = d; if (a > m) m = a; n++ }
    END { if (n != 32 || m == 0) exit 1; printf "%.3g\n", e / m }'
}

# The truth is our engine: gr-drive's piston, sample by sample (steps of
# 2 pi / (omega 16 40)), against LAMMPS running the exported input at that
# step. The two integrators differ at order dt (the damping's velocity);
# measured 0.08% of the motion in compression, 0.07% and 0.7% (x, y) in shear.
@test "LAMMPS under the exported input's load and drive moves the piston as gr-drive does (compress, shear), within 1% of its motion" {
  dt=$(awk 'BEGIN { printf "%.17g", 2 * 3.141592653589793 / (0.05 * 16 * 40) }')
  y0=$(h5dump -m %.17g -a /walls/piston_y loaded.h5 | awk '/\(0\)/ { print $2 }')
  gr-drive -q -A 0.025 --omega 0.05 --transient 0 --cycles 2 --samples 16 --steps-per-sample 40 loaded.h5 -o c.h5
  piston_path c.h5 Y > ours-y.txt
  lammps_piston loaded.h5 "$dt" 1280 -var A 0.025 -var omega 0.05 > theirs.txt
  awk -v y0="$y0" '{ printf "%.17g\n", y0 + $2 }' theirs.txt > theirs-y.txt
  less_than "$(worst_gap ours-y.txt theirs-y.txt "$y0")" 1e-2
  # the check can fail: without the static load, or without the drive, LAMMPS' piston goes elsewhere
  for vars in "-var A 0.025 -var omega 0.05 -var p 0" "-var A 0 -var omega 0.05"; do
    lammps_piston loaded.h5 "$dt" 1280 $vars | awk -v y0="$y0" '{ printf "%.17g\n", y0 + $2 }' > wrong.txt
    less_than 0.3 "$(worst_gap ours-y.txt wrong.txt "$y0")"
  done
  # shear: the drive along x, the piston free in x and y
  gr-drive -q --mode shear -A 0.05 --omega 0.05 --transient 0 --cycles 2 --samples 16 --steps-per-sample 40 loaded.h5 -o s.h5
  piston_path s.h5 X > ours-x.txt
  piston_path s.h5 Y > ours-y.txt
  lammps_piston loaded.h5 "$dt" 1280 -var A 0.05 -var omega 0.05 -var shear 1 > theirs.txt
  awk '{ print $1 }' theirs.txt > theirs-x.txt
  awk -v y0="$y0" '{ printf "%.17g\n", y0 + $2 }' theirs.txt > theirs-y.txt
  less_than "$(worst_gap ours-x.txt theirs-x.txt 0)" 1e-2
  less_than "$(worst_gap ours-y.txt theirs-y.txt "$y0")" 2e-2
}

@test "gr-export and gr-pack --import refuse what they cannot carry" {
  fails 2 'needs --format lammps' gr-export --lammps-input in.lmp loaded.h5 -o x.xyz
  fails 2 'give -o FILE' gr-export --format lammps --lammps-input in.lmp loaded.h5
  fails 2 'must be xyz or lammps' gr-export --format vtk loaded.h5 -o x
  fails 2 'past the last frame, 11' gr-export --frame 12 frames.h5 -o x.xyz
  gr-pack -q -n 10 --tangential centre -o centre.h5
  fails 1 'centre velocity' gr-export --format lammps centre.h5 -o c.data
  printf 'title\n\n2 atoms\n1 atom types\n\n0 5 xlo xhi\n0 5 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # atomic\n\n1 1 2 2 0\n2 1 3 3 0\n' > atomic.data
  fails 1 'atom style atomic' gr-pack --import atomic.data
  printf 'title\n\n3 atoms\n\nAtoms # sphere\n\n1 1 1 1 2 2 0\n2 1 1 1 4 4 0\n' > short.data
  fails 1 'header says 3 atoms, the Atoms section holds 2' gr-pack --import short.data
  printf 'title\n\n1 atoms\n\nAtoms\n\n1 1 1 1 2 2 0\n\nBonds\n\n1 1 1 1\n' > bonds.data
  fails 1 'section Bonds is not read' gr-pack --import bonds.data
  printf 'title\n\n3 atoms\n\n0 5 xlo xhi\n0 5 ylo yhi\n\nAtoms # sphere\n\n1 1 1 1 2 2 0\n2 2 0 9 2 4 0\n3 2 0 9 3 4 0\n' > points.data
  fails 1 'line 12: a second point particle \(diameter 0\): gr-pack takes one, as the piston' gr-pack --import points.data
  only_files loaded.h5 sweep.h5 frames.h5 frames.xdmf centre.h5 atomic.data short.data bonds.data points.data
}
