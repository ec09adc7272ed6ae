#!/usr/bin/env bats
# The engine against analytic mechanics: Hertz impacts on a wall, rolling
# on a wall, and conservation of energy without damping.
load helpers

# hertz_wall D V G: one grain of diameter D falling at speed V onto the bottom
# wall, with Hertz constant G and no damping; writes hit.tsv.
hertz_wall() {
  printf 'x\ty\tdiameter\tvx\tvy\n5 %s %s 0 -%s\n' "$(awk -v d="$1" 'BEGIN{print d/2 + 0.05}')" "$1" "$2" > one.tsv
  gr-pack -q --import one.tsv --box 0,10,0,10 --gravity 0 --gamma-n 0 --gamma-s 0 --hertz-g "$3" -o one.h5
  gr-probe collide one.h5 "$4" 60 > hit.tsv
}

# The image pair of doc/design.md 5: m = m_i/2 = D^2/2, v = 2 V, k = G.
hertz_expect() {
  awk -v d="$1" -v v="$2" -v k="$3" 'BEGIN {
    m = d * d / 2; u = 2 * v
    printf "%.12g %.12g\n", 3.21807 * (m / k) ^ 0.4 * u ^ -0.2, k * ((5 * m * u * u / (4 * k)) ^ 0.4) ^ 1.5 }'
}

@test "a small grain hits the wall: Hertz contact time and peak force within 0.5%" {
  hertz_wall 1 0.01 10 0.002
  read -r tc fpeak <<< "$(hertz_expect 1 0.01 10)"
  close_to "$(col hit.tsv t_contact)" "$tc" 0.005
  close_to "$(col hit.tsv f_peak)" "$fpeak" 0.005
  close_to "$(col hit.tsv restitution)" 1 1e-6
}

@test "a large grain hits a stiffer wall faster: Hertz contact time and peak force within 0.5%" {
  hertz_wall 1.4 0.05 25 0.001
  read -r tc fpeak <<< "$(hertz_expect 1.4 0.05 25)"
  close_to "$(col hit.tsv t_contact)" "$tc" 0.005
  close_to "$(col hit.tsv f_peak)" "$fpeak" 0.005
}

@test "normal damping: restitution below 1 and falling as gamma_n grows" {
  printf 'x\ty\tdiameter\tvx\tvy\n5 0.55 1 0 -0.01\n' > one.tsv
  for g in 0.1 0.3; do
    gr-pack -q --import one.tsv --box 0,10,0,10 --gravity 0 --gamma-n "$g" -o "g$g.h5"
    gr-probe collide "g$g.h5" 0.002 60 > "hit$g.tsv"
  done
  e1=$(col hit0.1.tsv restitution)
  e3=$(col hit0.3.tsv restitution)
  less_than "$e1" 0.999
  less_than "$e3" "$e1"
  less_than 0 "$e3"
}

# A grain sliding on the wall without spin: the tangential damping acts at
# the contact point, so the angular momentum about it is conserved and the
# grain ends rolling at v0 / (1 + I/(m R^2)) = 2 v0 / 3.
@test "surface velocity: a sliding grain ends rolling at 2/3 of its speed" {
  # Resting depth under gravity 0.01: the image overlap (m g_g / g)^(2/3) = 0.01.
  printf 'x\ty\tdiameter\tvx\tvy\tspin\n5 0.495 1 0.01 0 0\n' > slide.tsv
  gr-pack -q --import slide.tsv --box 0,100,0,10 --gravity 0.01 -o slide.h5
  gr-probe run slide.h5 0.01 100 > end.tsv
  close_to "$(col end.tsv vx)" "$(awk 'BEGIN{print 0.01 * 2 / 3}')" 1e-3
  # Rolling without slip: v = -omega R.
  close_to "$(col end.tsv spin)" "$(awk 'BEGIN{print -0.01 * 2 / 3 / 0.5}')" 1e-3
}

# With the centre velocity the damping never sees the spin: the wall stops
# the grain, and the torque R F spins it to -R m v0 / I without feedback.
@test "centre velocity (the paper's literal reading): the wall stops the slide, the spin does not act back" {
  printf 'x\ty\tdiameter\tvx\tvy\tspin\n5 0.495 1 0.01 0 0\n' > slide.tsv
  gr-pack -q --import slide.tsv --box 0,100,0,10 --gravity 0.01 --tangential centre -o slide.h5
  gr-probe run slide.h5 0.01 200 > end.tsv
  less_than "$(col end.tsv vx)" 1e-6
  close_to "$(col end.tsv spin)" "$(awk 'BEGIN{print -0.5 * 1 * 0.01 / (1 / 8)}')" 1e-3
}

@test "no damping, fixed walls: energy of a small packing conserved to 1e-4 over 1e5 steps" {
  gr-pack -q -n 30 --seed 3 | gr-load -q -p 0.005 > loaded.h5
  # Random velocities of 0.001 (rms, per component); a fifth of the default
  # step (a 200th of the stiffest period); the next test checks the order.
  gr-probe energy loaded.h5 100000 7 0.001 0.2 > e.tsv
  less_than "$(col e.tsv kinetic0_fraction)" 0.99   # contacts store energy too
  less_than "$(col e.tsv max_rel_drift)" 1e-4
}

@test "velocity Verlet is second order: halving dt cuts the energy error about fourfold" {
  gr-pack -q -n 30 --seed 3 | gr-load -q -p 0.005 > loaded.h5
  gr-probe energy loaded.h5 40000 7 0.003 1 > e1.tsv
  gr-probe energy loaded.h5 80000 7 0.003 0.5 > e2.tsv
  ratio=$(awk -v a="$(col e1.tsv max_rel_drift)" -v b="$(col e2.tsv max_rel_drift)" 'BEGIN{print a / b}')
  less_than 3 "$ratio"
  less_than "$ratio" 5.5
}

@test "FIRE on threads changes nothing: relaxations on 2, 3 and 4 threads agree bit for bit with the serial path" {
  # frictionless with the piston free under a load, and frictional (the
  # grains turn and the contact history advances), each from its grains
  # moved by Gaussian steps; threads forced on from 0 grains. Packings whose
  # relaxations run past the 2000 iterations after which the rule below
  # first times the team against one thread (seed 6: about 6600 and 3600
  # iterations; seed 4's frictional one came to rest in 1500)
  gr-pack -q -n 60 --seed 6 | gr-load -q -p 0.005 > smooth.h5
  gr-pack -q -n 60 --seed 6 --friction 0.5 | gr-load -q -p 0.005 > rough.h5
  for state in smooth rough; do
    gr-probe relax $state.h5 0.05 0.005 -1 > $state-0.tsv
    OMP_NUM_THREADS=2 gr-probe relax $state.h5 0.05 0.005 0 > $state-2.tsv
    OMP_NUM_THREADS=3 gr-probe relax $state.h5 0.05 0.005 0 > $state-3.tsv
    # the tools' rule, which leaves the team while it is slower: four
    # threads on two cores, tried against one thread every 2000 iterations
    OMP_NUM_THREADS=4 gr-probe relax $state.h5 0.05 0.005 0 fallback > $state-4.tsv
    # a relaxation of thousands of iterations, come to rest
    run awk '/^# iterations/ { print $3, $5 }' $state-0.tsv
    set -- $output
    less_than 3000 "$1"
    [ "$2" -eq 1 ]
    cmp $state-0.tsv $state-2.tsv
    cmp $state-0.tsv $state-3.tsv
    cmp $state-0.tsv $state-4.tsv
  done
  # the frictional one kept its contacts' tangential springs
  grep -q '^# history' rough-0.tsv
}

@test "threads change nothing: runs on 2, 3 and 4 threads agree bit for bit with the serial path" {
  gr-pack -q -n 60 --seed 4 | gr-load -q -p 0.005 > loaded.h5
  # 2000 steps from random velocities, in which the neighbour list is rebuilt
  # (inside the team when threaded); threads forced on from 0 grains
  OMP_NUM_THREADS=2 gr-probe run loaded.h5 0.05 100 0 0.02 > run2.tsv
  # more threads than cores, so that the blocks (balanced by measured speed) move
  OMP_NUM_THREADS=3 gr-probe run loaded.h5 0.05 100 0 0.02 > run3.tsv
  # threads that the tools' rule leaves and takes again: four on two cores
  # at 60 grains, ten times slower than one thread
  OMP_NUM_THREADS=4 gr-probe run loaded.h5 0.05 100 0 0.02 fallback > run4.tsv
  gr-probe run loaded.h5 0.05 100 -1 0.02 > run0.tsv
  run awk '/^# neighbour list builds/ { print $5 }' run0.tsv
  less_than 3 "$output"
  cmp run0.tsv run2.tsv
  cmp run0.tsv run3.tsv
  cmp run0.tsv run4.tsv
  # a run that blows up leaves the team and stops with the simulation exit code
  for threads in 1 2; do
    OMP_NUM_THREADS=$threads run gr-probe run loaded.h5 8 4000 0
    [ "$status" -eq 3 ]
    [[ "$output" =~ unstable\ run:\ a\ grain\ position\ is\ not\ finite ]]
  done
}

@test "the neighbour lists' skin changes nothing: driven runs with skins 0.2, 0.05 and 0.01 agree bit for bit" {
  # With gravity kept, so that each grain's force starts from a number other
  # than 0 and the order of its pairs shows in the last bit (lists in the
  # cells' order, as before, fail this); frictionless, and frictional, whose
  # contact history is carried across the rebuilds
  gr-pack -q -n 60 --seed 4 | gr-load -q -p 0.005 --gravity on > smooth.h5
  gr-pack -q -n 60 --seed 4 --friction 0.5 | gr-load -q -p 0.005 --gravity on > rough.h5
  for state in smooth rough; do
    for skin in 0.2 0.05 0.01; do
      gr-probe skin $state.h5 2000 0.02 0.05 0.01 $skin > $state-$skin.tsv 2> $state-$skin.log
    done
    cmp $state-0.2.tsv $state-0.05.tsv
    cmp $state-0.2.tsv $state-0.01.tsv
    # the lists did differ: rebuilt at least four times as often at the smallest skin
    run awk '{ print $3 }' $state-0.2.log $state-0.01.log
    set -- $output
    less_than 1 "$1"
    less_than $(( 4 * $1 )) "$2"
  done
  # the frictional run kept tangential springs across its rebuilds
  [ "$(awk '/^# contact history/ { on = 1; next } on' rough-0.2.tsv | wc -l)" -gt 0 ]
}
