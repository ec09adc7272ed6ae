#!/usr/bin/env bats
# Coulomb friction, the Cundall-Strack law (lib/model/friction_law.hpp,
# doc/design.md 1), against analytic results (a block and a disc on a wall,
# a sliding contact's energy), against LAMMPS' granular pair style with its
# mindlin tangential history on the same grains, and its history through
# the tools: once a step, never by a look at the state, in states, records
# and checkpoints.
load helpers

# One grain of diameter 1 (mass 1) on the bottom wall of a wide box,
# pressed by gravity 1e-3 (N = 1e-3) under friction 0.4: mu N = 4e-4.
one_grain() {
  printf 'x\ty\tdiameter\n0\t0.6\t1\n' > one.tsv
  gr-pack -q --import one.tsv --box -40,40,0,5 --gravity 1e-3 --friction 0.4 "$@" -o one.h5
}

# The image pair's overlap under N = 1e-3 and g = 10, (N / g)^(2/3), and the
# stiffness of its tangential spring, 0.8 (3/2) g delta^(1/2).
kt() { awk 'BEGIN { d = (1e-3 / 10) ^ (2 / 3); printf "%.17g", 0.8 * 1.5 * 10 * sqrt(d) }'; }

@test "a block pushed along a wall: below mu N it sticks, shifted by F / (2 k_t); above it slides at (F - mu N) / m against mu N" {
  one_grain
  # F = mu N / 2: no step slides; at rest, the image pair's spring (twice the
  # block's shift) carries F
  gr-probe slide one.h5 2e-4 0 2000 block > stick.tsv
  [ "$(col stick.tsv slid)" -eq 0 ]
  less_than "$(awk -v v="$(col stick.tsv vx)" 'BEGIN { print v < 0 ? -v : v }')" 1e-12
  close_to "$(col stick.tsv shift)" "$(awk -v k="$(kt)" 'BEGIN { printf "%.17g", 2e-4 / (2 * k) }')" 1e-6
  close_to "$(col stick.tsv normal_over_load)" 1 1e-12
  # F = 0.975 mu N: the push's first swing slides a little, then it holds
  gr-probe slide one.h5 3.9e-4 0 2000 block > held.tsv
  less_than "$(awk -v v="$(col held.tsv vx)" 'BEGIN { print v < 0 ? -v : v }')" 1e-12
  less_than "$(col held.tsv shift)" 0.01
  # F = 1.025 mu N: it slides throughout, its friction force is mu N
  gr-probe slide one.h5 4.1e-4 0 150 block > slip.tsv
  less_than "$(col slip.tsv stuck)" 3
  close_to "$(col slip.tsv ft_over_mu_n)" 1 1e-12
  close_to "$(col slip.tsv accel)" 1e-5 1e-9
  # and the block never turned
  less_than "$(awk -v v="$(col slip.tsv spin)" 'BEGIN { print v < 0 ? -v : v }')" 1e-20
}

@test "a disc pushed at its centre rolls without slipping below 3 mu N (acceleration 2F / 3m), and slides above ((F - mu N) / m)" {
  one_grain
  gr-probe slide one.h5 6e-4 0 150 disc > roll.tsv
  [ "$(col roll.tsv slid)" -eq 0 ]
  close_to "$(col roll.tsv accel)" 4e-4 1e-6
  # rolling: its contact point at rest, v = -R w
  close_to "$(col roll.tsv vx)" "$(awk -v w="$(col roll.tsv spin)" 'BEGIN { printf "%.17g", -0.5 * w }')" 1e-4
  gr-probe slide one.h5 2e-3 0 150 disc > slide.tsv
  [ "$(col slide.tsv stuck)" -eq 0 ]
  close_to "$(col slide.tsv accel)" 1.6e-3 1e-9
  close_to "$(col slide.tsv ft_over_mu_n)" 1 1e-12
}

@test "a sliding block stops after v0^2 / (2 mu g) at v0 / (mu g): the energy it lost is the work of the sliding contact" {
  one_grain
  gr-probe slide one.h5 0 0.05 200 block > stop.tsv
  cat stop.tsv >&2
  # v0 = 0.05, mu g = 4e-4: 3.125 and 125 (found at the first step past it)
  close_to "$(col stop.tsv stop_shift)" 3.125 1e-4
  close_to "$(col stop.tsv stop_time)" 125 "$(awk -v dt="$(h5dump -a /dt one.h5 | awk '/\(0\)/ { print $2 }')" 'BEGIN { print dt / 125 }')"
  # all its kinetic energy, 1.25e-3, lost to the contact, whose work |F_t| |slip|
  # is it (but for the last steps, when the damping takes it below the limit)
  close_to "$(col stop.tsv stop_lost)" 1.25e-3 1e-4
  close_to "$(col stop.tsv stop_work)" "$(col stop.tsv stop_lost)" 1e-3
  close_to "$(col stop.tsv stop_work)" "$(awk -v d="$(col stop.tsv stop_shift)" 'BEGIN { printf "%.17g", 4e-4 * d }')" 1e-3
}

# A loaded packing of 40 grains as a state of the friction law whose springs
# are all unstretched (LAMMPS' data file holds no history): the grains of a
# frictionless loaded packing through LAMMPS' format and gr-pack --import.
friction_packing() {
  gr-pack -q -n 40 --seed 5 | gr-load -q -p 0.005 > loaded.h5
  gr-export -q --format lammps loaded.h5 -o grains.data
  gr-pack -q --import grains.data --gravity 0 --friction 0.3 "$@" -o f.h5
}

# lammps_after STATE STEPS [SED]: LAMMPS' forces on the grains after STEPS
# steps of the exported input (SED applied to it first), to forces.txt. The
# piston is held, as gr-probe stepped holds it: its particle not integrated,
# so the wall that follows it stays.
lammps_after() {
  gr-export -q --format lammps "$1" -o start.data --lammps-input in.lmp
  grep -q '^fix move piston nve$' in.lmp
  sed -i '/^fix move piston nve$/d' in.lmp
  [ -z "${3:-}" ] || sed -i "$3" in.lmp
  printf 'thermo 0\nrun %d\nwrite_dump grains custom forces.txt id fx fy tqz modify sort id format float %%.17g\n' "$2" >> in.lmp
  lmp -in in.lmp -log none -screen none
}

# What the probe said on standard error: builds, sliding and touching contacts.
probe_counts() { sed 's/.*steps, \([0-9]*\) neighbour list builds, \([0-9]*\) of \([0-9]*\) .*/\1 \2 \3/' "$1"; }

@test "LAMMPS' granular pair style with mindlin tangential history: its forces after 300 steps of sliding and sticking contacts, across neighbour rebuilds, are ours to 1e-9" {
  # Undamped, so that the two integrators are both velocity Verlet, and on
  # grains that do not turn (LAMMPS' fix nve): LAMMPS turns a grain by the
  # force at R - delta/2, ours at R (below), which after a few steps parts
  # the trajectories.
  friction_packing --gamma-n 0 --gamma-s 0
  gr-probe stepped f.h5 300 1 0.05 start.h5 blocks > ours.tsv 2> counts.txt
  read -r builds sliding touching <<< "$(probe_counts counts.txt)"
  cat counts.txt >&2
  less_than 3 "$builds"
  less_than 5 "$sliding"
  less_than 5 "$((touching - sliding))"
  lammps_after start.h5 300 's|^fix integrate grains nve/sphere disc|fix integrate grains nve|'
  read -r n mean worst own torque <<< "$(awk -v torque=12 -f "$ROOT/tests/lammps-forces.awk" ours.tsv forces.txt)"
  [ "$n" -eq 40 ]
  less_than 1e-4 "$mean"
  less_than "$worst" 1e-9
  less_than "$torque" 1e-9
  # the check can fail: LAMMPS with mu 10% off, or without the spring
  lammps_after start.h5 300 's|^fix integrate grains nve/sphere disc|fix integrate grains nve|;s| 0.29999999999999999$| 0.33|'
  read -r n mean worst own torque <<< "$(awk -v torque=12 -f "$ROOT/tests/lammps-forces.awk" ours.tsv forces.txt)"
  less_than 1e-3 "$worst"
  lammps_after start.h5 300 's|^fix integrate grains nve/sphere disc|fix integrate grains nve|;s|tangential mindlin [^ ]* |tangential linear_nohistory |;s| 0.29999999999999999$| 1e10|'
  read -r n mean worst own torque <<< "$(awk -v torque=12 -f "$ROOT/tests/lammps-forces.awk" ours.tsv forces.txt)"
  less_than 1e-2 "$worst"
}

@test "LAMMPS with turning grains: one step's forces are ours to 1e-12, its torques at its contact-point arm R - delta/2 too, ours at R within 2e-2" {
  friction_packing --gamma-n 0 --gamma-s 0
  gr-probe stepped f.h5 1 1 0.01 start.h5 > ours.tsv 2> counts.txt
  read -r builds sliding touching <<< "$(probe_counts counts.txt)"
  less_than 5 "$sliding"
  lammps_after start.h5 1
  read -r n mean worst own torque <<< "$(awk -v torque=12 -f "$ROOT/tests/lammps-forces.awk" ours.tsv forces.txt)"
  less_than "$worst" 1e-12
  less_than "$torque" 1e-12
  read -r n mean worst own torque <<< "$(awk -f "$ROOT/tests/lammps-forces.awk" ours.tsv forces.txt)"
  less_than "$torque" 2e-2
  less_than 1e-4 "$torque"
}

@test "the contact history advances once a step: frames, energies, step sizes, the linearisation and summaries between the steps change nothing" {
  friction_packing
  gr-probe untouched f.h5 300 0.02 > u.tsv
  cat u.tsv >&2
  [ "$(cut -f1 u.tsv)" = identical ]
  # and some springs were stretched
  less_than 5 "$(cut -f3 u.tsv)"
}

@test "threads change nothing under friction: runs on 2 and 3 threads, across rebuilds, agree bit for bit with the serial path" {
  gr-pack -q -n 60 --seed 4 | gr-load -q -p 0.005 --friction 0.3 > l.h5
  dt=$(h5dump -m %.17g -a /dt l.h5 | awk '/\(0\)/ { print $2 }')
  OMP_NUM_THREADS=1 gr-probe run l.h5 "$dt" 200 -1 0.01 > serial.tsv
  less_than 3 "$(awk '/neighbour list builds/ { print $NF }' serial.tsv)"
  for threads in 2 3; do
    OMP_NUM_THREADS=$threads gr-probe run l.h5 "$dt" 200 0 0.01 > t$threads.tsv
    cmp serial.tsv t$threads.tsv
  done
}

@test "the linearisation of the friction law is the engine's: K, C and the wall forces against central differences of a step, about unstretched springs" {
  friction_packing
  for mode in compress shear; do
    gr-probe jacobian f.h5 "$mode" > j.tsv
    cat j.tsv >&2
    less_than "$(col j.tsv k_error)" 1e-4
    less_than "$(col j.tsv c_error)" 1e-9
    less_than "$(col j.tsv top_error)" 1e-4
    less_than "$(col j.tsv bottom_error)" 1e-4
  done
}

@test "the step follows the law: a spring at a disk's rim, 3 k_t = 2.4 k_n, shortens T/40 by sqrt(2.4) on the same grains" {
  friction_packing
  gr-pack -q --import grains.data --gravity 0 -o plain.h5
  dt() { h5dump -m %.17g -a /dt "$1" | awk '/\(0\)/ { print $2 }'; }
  close_to "$(awk -v a="$(dt plain.h5)" -v b="$(dt f.h5)" 'BEGIN { printf "%.17g", a / b }')" "$(awk 'BEGIN { printf "%.17g", sqrt(2.4) }')" 1e-12
  gr-pack -q --import grains.data --gravity 0 --friction 0.3 --stiffness-ratio 0.2 -o soft.h5
  [ "$(dt soft.h5)" = "$(dt plain.h5)" ]
}

@test "gr-load --friction: the state names its law and parameters and keeps its springs; the loaded packing at rest, looser than without" {
  gr-pack -q -n 60 --seed 4 -o p.h5
  gr-load -q -p 0.005 --friction 0.5 --stiffness-ratio 0.7 --report r.tsv p.h5 -o l.h5
  gr-load -q -p 0.005 --report r0.tsv p.h5 -o l0.h5
  attr() { h5dump -a "$2" "$1" | awk '/\(0\)/ { sub(/^ *\(0\): */, ""); print }'; }
  [ "$(attr l.h5 /contact_law)" = '"cundall-strack"' ]
  [ "$(attr l.h5 /friction)" = 0.5 ]
  [ "$(attr l.h5 /stiffness_ratio)" = 0.7 ]
  [ "$(attr l0.h5 /contact_law)" = '"hertz"' ]
  ! h5dump -H l0.h5 | grep -q '"contacts"'
  # stretched springs: pairs and wall contacts, their stretch in a0
  less_than 10 "$(h5dump -H l.h5 | awk '/DATASET "pairs"/ { getline; getline; gsub(/[(),]/, " "); print $4; exit }')"
  h5dump -a /contacts/pair_history/units l.h5 | grep -q '"a0"'
  # at rest under the load
  close_to "$(col r.tsv piston_force)" 0.005 1e-3
  less_than "$(col r.tsv max_residual)" "$(awk -v f="$(col r.tsv mean_contact_force)" 'BEGIN { print 1.01e-4 * f }')"
  less_than "$(col r.tsv mean_z)" "$(col r0.tsv mean_z)"
  # gr-state(5) names all of it
  for name in $(h5dump -H l.h5 | sed -n 's/.*\(DATASET\|ATTRIBUTE\|GROUP\) "\([^"]*\)".*/\2/p' | sort -u); do
    name=${name%_units}
    [ "$name" = / ] && continue
    grep -q "$name" "$ROOT/man/gr-state.5" || { echo "'$name' is not in gr-state.5" >&2; false; }
  done
  run /usr/bin/python3 "$ROOT/tests/h5layout.py" l.h5 "$ROOT/man/gr-state.5"
  assert_success
  # --friction 0 is the paper's law, bit for bit
  gr-load -q -p 0.005 --friction 0 p.h5 -o zero.h5
  for d in /grains/position /grains/velocity; do
    diff <(h5dump -d $d l0.h5 | tail -n +2) <(h5dump -d $d zero.h5 | tail -n +2)
  done
}

@test "gr-pack --friction pours a frictional packing; the options' refusals" {
  gr-pack -q -n 40 --seed 2 --friction 0.5 -o p.h5
  h5dump -a /contact_law p.h5 | grep -q cundall-strack
  fails 2 '^gr-pack: --friction: must not be negative' gr-pack -n 10 --friction -1
  fails 2 '^gr-pack: --stiffness-ratio: needs --friction MU$' gr-pack -n 10 --stiffness-ratio 0.5
  fails 2 '^gr-load: --stiffness-ratio: has no meaning without friction' gr-load --friction 0 --stiffness-ratio 0.5 p.h5
  fails 2 '^gr-pack: --friction: acts on the slip of the contact point: it needs --tangential surface$' gr-pack -n 10 --friction 0.5 --tangential centre
  only_files p.h5
}

@test "a frictional state read back: its law and springs checked, a law not known or a contact not of the state refused; version 3 reads as the paper's law" {
  gr-pack -q -n 30 --seed 3 | gr-load -q -p 0.005 --friction 0.3 > l.h5
  gr-probe damage l.h5 neg.h5 attr /friction -1
  gr-probe damage l.h5 law.h5 text /contact_law coulomb
  gr-probe damage l.h5 far.h5 element /contacts/pairs 1=30
  gr-probe damage l.h5 nan.h5 element /contacts/pair_history 0=nan
  gr-probe damage l.h5 gone.h5 drop /contacts
  fails 1 '^gr-load: neg.h5: friction is -1: it must be positive' gr-load neg.h5 -o out.h5
  fails 1 "^gr-load: law.h5: contact law 'coulomb' is none of the laws the tools know \('hertz', 'cundall-strack'\)$" gr-load law.h5 -o out.h5
  fails 1 '^gr-load: far.h5: /contacts/pairs holds \([0-9]*, 30\): not two grains i < j of 30$' gr-load far.h5 -o out.h5
  fails 1 '^gr-load: nan.h5: /contacts/pair_history holds a number not finite$' gr-load nan.h5 -o out.h5
  fails 1 '^gr-load: gone.h5: missing group /contacts$' gr-load gone.h5 -o out.h5
  # an older layout has neither the law's name nor its springs
  gr-probe damage l.h5 old.h5 legacy 3
  ! h5dump -H old.h5 | grep -q '"contacts"\|"contact_law"'
  gr-drive -q --omega 0.2 --cycles 2 --transient 1 --samples 16 old.h5 -o r.h5
  h5dump -a /state/contact_law r.h5 | grep -q '"hertz"'
  # LAMMPS cannot start from stretched springs
  fails 1 "^gr-export: l.h5: LAMMPS' data file holds no contact history, and this state's law remembers [0-9]+ contacts" gr-export --format lammps l.h5 -o l.data
}

@test "a frictional sweep: SIGINT, then --resume, gives the record of an uninterrupted run bit for bit; frames change nothing" {
  gr-pack -q -n 60 --seed 4 | gr-load -q -p 0.005 --friction 0.3 > s.h5
  args=(-q --omega 0.4,0.0003,0.0002 --cycles 3 --transient 1 s.h5 -o sweep.h5)
  gr-drive "${args[@]}" &
  pid=$!
  for _ in $(seq 1 600); do [ -e sweep.h5.partial ] && break; sleep 0.02; done
  [ -e sweep.h5.partial ]
  kill -INT "$pid"
  status=0
  wait "$pid" || status=$?
  [ "$status" -eq 130 ]
  # the checkpoint keeps the springs the sweep has stretched
  h5dump -H sweep.h5.partial | grep -q 'GROUP "contacts"'
  gr-drive --resume "${args[@]}"
  mv sweep.h5 resumed.h5
  gr-drive "${args[@]}"
  same_record sweep.h5 resumed.h5
  # the state after the sweep is not the one before: the springs moved
  ! diff <(h5dump -d /contacts/pair_history s.h5 | tail -n +2) <(h5dump -d /state/contacts/pair_history sweep.h5 | tail -n +2) > /dev/null
  gr-drive -q --omega 0.05,0.08 --cycles 3 --transient 1 --samples 16 --trajectory frames.h5 --every 8 s.h5 -o framed.h5
  gr-drive -q --omega 0.05,0.08 --cycles 3 --transient 1 --samples 16 s.h5 -o plain.h5
  diff <(h5dump plain.h5 | grep -v 'gr-drive .*--omega\|STRSIZE\|^HDF5') <(h5dump framed.h5 | grep -v 'gr-drive .*--omega\|STRSIZE\|^HDF5')
}

@test "the resonance a frictional state predicts: a linear peak narrower than the refined scan (stuck springs) is scanned again until resolved, at the top of a dense scan to a quarter of its half width" {
  plain_pass_only "a numerical check on a 700-grain state, 24 s sanitized (the scan itself runs sanitized in the --omega auto tests)"
  # N = 700, seed 4, mu = 0.5, p = 0.005: a linear peak near 0.0312 of half
  # widths 3.3e-4 and 2.0e-4 (Q 59), below the first refined scan's spacing
  gr-pack -q -n 700 --seed 4 -o p.h5
  gr-load -q --friction 0.5 -p 0.005 p.h5 -o l.h5
  gr-drive --omega auto:1 --cycles 1 --transient 0 l.h5 -o /dev/null 2> auto.txt
  predicted=$(sed -n 's/.*predicts omega_0 = \([0-9.e-]*\) .*/\1/p' auto.txt)
  [ -n "$predicted" ]
  # The truth: the highest eta of gr-modes --response on a grid of 2.5e-6
  # over 3% either side, and the peak's half widths there
  read -r lo hi count < <(awk -v w="$predicted" 'BEGIN { printf "%.6g %.6g %d\n", 0.97 * w, 1.03 * w, 0.06 * w / 2.5e-6 + 1 }')
  gr-modes -q --response --mode compress --omega "$lo:$hi:$count" l.h5 -o dense.tsv
  gr-fit --peak --readout max --y-err none dense.tsv > top.tsv
  top=$(col top.tsv omega0)
  half=$(awk -v a="$(col top.tsv half_left)" -v b="$(col top.tsv half_right)" 'BEGIN { print (a < b) ? a : b }')
  # within a quarter of the smaller half width of the top: the split
  # Lorentzian fitted to a peak that is not one sits off its top by a
  # fraction of its width (here 0.18 of it: 0.0312761 against 0.03124; an
  # earlier packing's peak, 0.02 of it); fitted on the first refined scan
  # alone (refine_zooms 0), it sat 1.05 of it off (0.0314524)
  less_than "$(awk -v a="$predicted" -v b="$top" 'BEGIN { d = a - b; print d < 0 ? -d : d }')" \
    "$(awk -v h="$half" 'BEGIN { print 0.25 * h }')"
}
