#!/usr/bin/env bats
# gr-pack and gr-load: force balance of a loaded packing, overlaps, area
# fraction, reproducibility, pipes.
load helpers

@test "loaded packing of 100 grains: the piston carries p, the bottom carries p, residuals below ftol" {
  gr-pack -q -n 100 --seed 5 | gr-load -q -p 0.005 --report s.tsv > loaded.h5
  close_to "$(col s.tsv piston_force)" 0.005 0.01
  close_to "$(col s.tsv bottom_force)" 0.005 0.01
  [ "$(col s.tsv weight)" = 0 ]
  # The side walls push back on the packing and the piston, not on the bottom.
  less_than 0 "$(col s.tsv left_force)"
  close_to "$(col s.tsv left_force)" "$(col s.tsv right_force)" 0.01
  # The settle criterion (--ftol 1e-4), checked on the forces recomputed from the written positions.
  less_than "$(col s.tsv max_residual)" "$(awk -v f="$(col s.tsv mean_contact_force)" 'BEGIN{print 1e-4 * f}')"
  [ "$(col s.tsv kinetic_energy)" = 0 ]
}

@test "gravity kept on during loading: the bottom carries p plus the weight" {
  gr-pack -q -n 100 --seed 5 | gr-load -q -p 0.005 --gravity on --report s.tsv > loaded.h5
  weight=$(col s.tsv weight)
  # 100 grains, half of mass 1 and half of 1.96, under g_g = 1e-4.
  close_to "$weight" "$(awk 'BEGIN{print 1e-4 * (50 * 1 + 50 * 1.96)}')" 1e-9
  close_to "$(col s.tsv piston_force)" 0.005 0.01
  close_to "$(col s.tsv bottom_force)" "$(awk -v w="$weight" 'BEGIN{print 0.005 + w}')" 0.01
}

@test "overlaps stay small: below 0.02 poured (gravity 1e-4), below 0.01 loaded at p = 0.005" {
  gr-pack -q -n 100 --seed 5 --report packed.tsv -o packed.h5
  gr-load -q -p 0.005 packed.h5 --report loaded.tsv > loaded.h5
  less_than "$(col packed.tsv max_overlap)" 0.02
  less_than "$(col loaded.tsv max_overlap)" 0.01
  less_than 0 "$(col loaded.tsv max_overlap)"
}

# Random close packing of 50:50 bidisperse 1:1.4 disks: phi_J = 0.84
# (O'Hern, Silbert, Liu and Nagel, PRE 68, 011306, 2003); we allow 0.82-0.86
# for a few hundred grains, away from the walls.
@test "area fraction of the bulk inside the range of random bidisperse 2D packings" {
  for seed in 1 2; do
    gr-pack -q -n 300 --seed "$seed" | gr-load -q -p 0.005 --report "s$seed.tsv" > /dev/null
    phi=$(col "s$seed.tsv" bulk_area_fraction)
    less_than 0.82 "$phi"
    less_than "$phi" 0.86
  done
}

@test "about 26 grains touch the piston at N = 700 with the defaults, as in the paper" {
  gr-pack -q --report packed.tsv | gr-load -q -p 0.005 --report s.tsv > /dev/null
  [ "$(col s.tsv n)" = 700 ]
  top=$(col s.tsv top_grains)
  less_than 21 "$top"
  less_than "$top" 31
}

@test "same options and seed give identical files; another seed another packing" {
  # Through stdout, so that the histories (which name -o) agree too.
  gr-pack -q -n 40 --seed 9 > a.h5
  gr-pack -q -n 40 --seed 9 > b.h5
  gr-pack -q -n 40 --seed 10 > c.h5
  cmp a.h5 b.h5
  gr-load -q < a.h5 > la.h5
  gr-load -q < b.h5 > lb.h5
  cmp la.h5 lb.h5
  h5dump -d /grains/position a.h5 > a.txt
  h5dump -d /grains/position c.h5 > c.txt
  ! cmp -s a.txt c.txt
}

@test "gr-pack -n 60 | gr-load -p 0.005 > s.h5 works and h5dump reads it, history included" {
  gr-pack -n 60 | gr-load -p 0.005 > s.h5
  run h5dump -d /grains/position s.h5
  assert_success
  assert_output --partial 'DATASPACE  SIMPLE { ( 60, 2 ) / ( 60, 2 ) }'
  h5dump -a /history s.h5 > history.txt
  grep -q 'gr-pack 0.1.0 (commit .*): gr-pack -n 60' history.txt
  grep -q 'gr-load 0.1.0 (commit .*): gr-load -p 0.005 .*pressure=0.005 increments=10' history.txt
  run h5dump -a /walls/static_load s.h5
  assert_output --partial '0.005'
}

@test "a state read from standard input by name '-' and written to a file" {
  gr-pack -q -n 30 -o p.h5
  gr-load -q -p 0.002 - -o l.h5 < p.h5
  gr-load -q -p 0.002 p.h5 -o m.h5
  h5dump -d /grains/position l.h5 | tail -n +2 > l.txt
  h5dump -d /grains/position m.h5 | tail -n +2 > m.txt
  cmp l.txt m.txt
}

@test "imported grains keep their positions, diameters, masses and velocities" {
  printf 'x\ty\tdiameter\tvx\tvy\n1 1 1 0.5 0\n3 1 1.4 0 -0.25\n' > g.tsv
  gr-pack -q --import g.tsv --box 0,5,0,3 --gravity 0 -o s.h5
  h5dump -d /grains/mass -d /grains/inertia -d /grains/velocity s.h5 > dump.txt
  grep -q '1, 1.96' dump.txt                       # m = D^2
  grep -q '0.125, 0.4802' dump.txt                 # I = m D^2 / 8
  grep -q '0.5, 0,' dump.txt
}
