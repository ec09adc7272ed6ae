# Shared by the benchmarks: build, the cached loaded packings, medians.
# Sourced, not run.
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# One core for single-thread timings: core 0 takes more of the machine's other
# work here (it ran 35% slower than core 1 side by side).
core=${BENCH_CORE:-1}
make -s all build/tests/gr-probe
mkdir -p out/bench

# The wall clock, read by the shell itself (no date to start; a decimal
# comma of the locale made a point for awk).
now() { local t=$EPOCHREALTIME; echo "${t/,/.}"; }

# out/bench/loaded-N.h5: N grains poured (seed 1) and loaded at p = 0.005,
# made once; the wall times of the two stages go to out/bench/walltime-N.txt.
ensure_loaded() {
  local n=$1
  [ -e "out/bench/loaded-$n.h5" ] && return 0
  local t0 t1 t2
  t0=$(now); bin/gr-pack -q -n "$n" -o "out/bench/packed-$n.h5"
  t1=$(now); bin/gr-load -q -p 0.005 "out/bench/packed-$n.h5" -o "out/bench/loaded-$n.h5"
  t2=$(now)
  awk -v n="$n" -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN{printf "%s %.2f %.2f\n", n, b - a, c - b}' \
    > "out/bench/walltime-$n.txt"
}

# out/bench/loaded-N.h5 for N >= 10^5: ten loaded packings of N/10 side by
# side (gr-pack --import, the piston unloaded, as gr-pack leaves it; those of
# 10^5 and more tiled in turn), made once: pouring and loading 10^5 grains
# takes hours (bench/preparation), and a cost per step needs only a packing
# of the right density.
ensure_tiled() {
  local n=$1 part=$(( $1 / 10 ))
  [ -e "out/bench/loaded-$n.h5" ] && return 0
  if [ "$part" -ge 100000 ]; then ensure_tiled "$part"; else ensure_loaded "$part"; fi
  local src=out/bench/loaded-$part.h5
  local width top
  read -r width top < <(build/tests/gr-probe forces "$src" 1 0 0 | awk 'NR == 2 { print $3, $5 }')
  bin/gr-contacts -q "$src" | pipelines/tsv-awk -v w="$width" 'BEGIN { print "x\ty\tdiameter" }
    data { for (t = 0; t < 10; t++) printf "%.17g\t%s\t%s\n", v("x") + t * w, v("y"), v("diameter") }' > "out/bench/tiled-$n.tsv"
  bin/gr-pack -q --import "out/bench/tiled-$n.tsv" --box "0,$(awk -v w="$width" 'BEGIN { printf "%.17g", 10 * w }'),0,$top" \
    -o "out/bench/loaded-$n.h5"
  echo "$n (10 x $part tiled)" > "out/bench/walltime-$n.txt"
}

# The median of the numbers on stdin (one per word).
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
