# Our forces against LAMMPS' on the same grains (tests/exchange.bats, bench/engine):
#   awk [-v torque=COLUMN] -f tests/lammps-forces.awk OURS DUMP
# OURS from gr-probe forces (or stepped), DUMP a LAMMPS dump of id fx fy tqz
# sorted by id; the torque is OURS' column 11 (12: gr-probe stepped's torque
# at LAMMPS' contact point).
# Prints: grains, mean |F|, largest |dF| / mean |F| (a grain's own |F| can be ~0
# by balance), largest |dF| / |F| over grains with |F| > mean / 10, and largest
# |d torque| / mean |torque|.
BEGIN { if (!torque) torque = 11 }
FNR == 1 { file++ }
file == 1 && !/^#/ { fx[$1 + 1] = $9; fy[$1 + 1] = $10; tq[$1 + 1] = $torque; n++ }
file == 2 && FNR > 9 { dx[$1] = $2 - fx[$1]; dy[$1] = $3 - fy[$1]; dt[$1] = $4 - tq[$1]; seen++ }
END {
  if (seen != n) { print "the dump holds " seen " grains, ours " n > "/dev/stderr"; exit 1 }
  for (i = 1; i <= n; i++) { f[i] = sqrt(fx[i] ^ 2 + fy[i] ^ 2); mean += f[i] / n; tmean += (tq[i] < 0 ? -tq[i] : tq[i]) / n }
  for (i = 1; i <= n; i++) {
    e = sqrt(dx[i] ^ 2 + dy[i] ^ 2); if (e / mean > worst) worst = e / mean
    if (f[i] > 0.1 * mean && e / f[i] > own) own = e / f[i]
    t = dt[i] < 0 ? -dt[i] : dt[i]; if (tmean > 0 && t / tmean > tworst) tworst = t / tmean
  }
  printf "%d\t%.3g\t%.3g\t%.3g\t%.3g\n", n, mean, worst, own, tworst
}
