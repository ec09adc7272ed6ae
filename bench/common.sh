# Shared by the benchmarks: build, the cached loaded packings, medians.
# Sourced, not run.
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# One core for single-thread timings: core 0 takes more of the machine's other
# work here (it ran 35% slower than core 1 side by side).
core=${BENCH_CORE:-1}
make -s all build/tests/gr-probe
mkdir -p out/bench

now() { date +%s.%N; }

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

# The median of the numbers on stdin (one per word).
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
