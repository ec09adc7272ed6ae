#!/usr/bin/env bats
# The drive's systematic step error: eta at the default step against its
# dt -> 0 limit, extrapolated from K, 2K and 4K steps per sample.
load helpers

# eta of a one-frequency drive of s.h5 at amplitude $1, omega $2, with the
# further gr-drive options $3..., its record kept in r.h5.
eta_of() {
  local a=$1 w=$2
  shift 2
  gr-drive -q --independent -A "$a" --omega "$w" "$@" s.h5 -o r.h5
  gr-spectrum r.h5 > eta.tsv
  col eta.tsv eta
}

# A = 1e-5 keeps the packing linear: eta is then a smooth function of the step
# (at the paper's amplitudes the packing without gravity is chaotic, and a
# change of omega by 1e-9 of itself moves eta by per cents; bench/accuracy
# averages over such replicas instead). The frequencies lie on both flanks and
# at the peak, where the old half-step damping (first order in dt) was off by
# 1 to 2% at the default step.
@test "time step: eta at the default step lies within 0.5% of its dt -> 0 limit from half to twice the peak" {
  plain_pass_only "long integrations of the engine, which engine.bats runs sanitized"
  gr-pack -q -n 60 --seed 11 | gr-load -q -p 0.005 > s.h5
  gr-drive -q --independent --cycles 10 -A 1e-5 --omega 0.06:0.30:25 s.h5 | gr-spectrum > coarse.tsv
  peak=$(for row in $(seq 25); do echo "$(col coarse.tsv omega "$row") $(col coarse.tsv eta "$row")"; done |
    awk '$2 > m { m = $2; w = $1 } END { print w }')
  for f in 0.5 0.85 0.95 1.05 1.15 2; do
    w=$(awk -v w="$peak" -v f="$f" 'BEGIN { printf "%.5f", f * w }')
    e1=$(eta_of 1e-5 "$w")
    k=$(h5dump -a /sweep/0000/steps_per_sample r.h5 | awk '/\(0\)/ { print $2 }')
    e2=$(eta_of 1e-5 "$w" --steps-per-sample $((2 * k)))
    e4=$(eta_of 1e-5 "$w" --steps-per-sample $((4 * k)))
    # Richardson for a second-order scheme; the differences must shrink
    # about fourfold (order 1.5 to 2.5) for that limit to hold.
    limit=$(awk -v b="$e2" -v c="$e4" 'BEGIN { printf "%.12g", c + (c - b) / 3 }')
    echo "omega $w K $k: eta $e1 $e2 $e4, limit $limit" >&2
    awk -v a="$e1" -v b="$e2" -v c="$e4" 'BEGIN { r = (a - b) / (b - c); d = a - b; if (d < 0) d = -d
      if (d < 1e-5 * b || (r > 2 ^ 1.5 && r < 2 ^ 2.5)) exit 0
      printf "differences shrink by %.3g, not about 4\n", r > "/dev/stderr"; exit 1 }'
    close_to "$e1" "$limit" 0.005
  done
}
