#!/usr/bin/env bats
# Standard errors tested as what they claim to be: on synthetic data of known
# truth and known Gaussian noise, over many replicas, the truth lies within
# one stated error at the rate of a normal variable (68.3%) and within two at
# 95.4%, to within three binomial standard deviations of those rates; and
# errors scaled by 0.5 or 2 fail the same check. (gr-fit scales errors up
# only where chi^2 has probability below 0.001: one replica in a thousand
# when the stated errors are right.)
load helpers

# covers FILE COLUMN TRUTH ERROR_COLUMN P1 P2 [SCALE]: over the lines of FILE,
# the fractions with |$COLUMN - TRUTH| below SCALE (default 1) times one and
# two $ERROR_COLUMN lie within 3 binomial standard deviations of P1 and P2.
covers() {
  awk -v c="$2" -v t="$3" -v e="$4" -v p1="$5" -v p2="$6" -v k="${7:-1}" '
    { d = $c - t; if (d < 0) d = -d; one += d < k * $e; two += d < 2 * k * $e; n++ }
    END { f1 = one / n; f2 = two / n; b1 = 3 * sqrt(p1 * (1 - p1) / n); b2 = 3 * sqrt(p2 * (1 - p2) / n)
          ok = n >= 100 && f1 > p1 - b1 && f1 < p1 + b1 && f2 > p2 - b2 && f2 < p2 + b2
          printf "truth %s: within 1, 2 errors (x %s) in %.3f, %.3f of %d (expected %.3f +- %.3f, %.3f +- %.3f)\n",
                 t, k, f1, f2, n, p1, b1, p2, b2 > "/dev/stderr"
          exit !ok }' "$1"
}

@test "gr-fit --peak --readout lorentzian weighted by the errors of eta: omega0 and width cover the truth at their stated rate" {
  # 1000 replicas of a peak with noise sigma = 0.1 + 0.03 eta, fitted weighted by sigma.
  gr-probe fits peak 1 1000 1 table.tsv > fits.txt
  covers fits.txt 1 0.0937 2 0.683 0.954
  covers fits.txt 3 0.018 4 0.683 0.954
  # The check can fail: errors half or twice what they should be.
  run covers fits.txt 1 0.0937 2 0.683 0.954 0.5
  assert_failure
  run covers fits.txt 1 0.0937 2 0.683 0.954 2
  assert_failure
  # Stated errors twice the noise: the fits' errors twice too, the rates off.
  gr-probe fits peak 1 1000 2 > wide.txt
  run covers wide.txt 1 0.0937 2 0.683 0.954
  assert_failure
  awk 'function off(a, b) { return (a > b ? a - b : b - a) > 1e-6 * (b < 0 ? -b : b) }
       NR == FNR { w[FNR] = $1; e[FNR] = $2; next } off($1, w[FNR]) || off($2, 2 * e[FNR]) { bad++ } END { exit bad > 0 }' fits.txt wide.txt
  # gr-fit fits the first replica's table as lib/analysis/fit does, and says by what.
  run gr-fit --peak --readout lorentzian table.tsv -o peak.tsv
  assert_success
  assert_output --regexp '^gr-fit: table.tsv: weighted by 1 / eta_sem\^2; errors from eta_sem \(chi2_dof [0-9.]+, [0-9]+ degrees of freedom\)$'
  grep -q '^# errors of gr-fit --peak: weighted by 1 / eta_sem^2' peak.tsv
  close_to "$(col peak.tsv omega0)" "$(awk 'NR == 1 { print $1 }' fits.txt)" 1e-9
  close_to "$(col peak.tsv omega0_err)" "$(awk 'NR == 1 { print $2 }' fits.txt)" 1e-9
  less_than 0.3 "$(col peak.tsv chi2_dof)" && less_than "$(col peak.tsv chi2_dof)" 3
}

@test "gr-fit --power-law weighted by the omega0 errors: beta and c cover the truth at their stated rate" {
  gr-probe fits power-law 2 1000 1 table.tsv > fits.txt
  covers fits.txt 1 0.35 2 0.683 0.954
  covers fits.txt 3 2.5 4 0.683 0.954
  run covers fits.txt 1 0.35 2 0.683 0.954 0.5
  assert_failure
  gr-probe fits power-law 2 1000 0.5 > narrow.txt
  run covers narrow.txt 1 0.35 2 0.683 0.954
  assert_failure
  run gr-fit --power-law --x p --y omega0 table.tsv -o law.tsv
  assert_success
  assert_output --regexp '^gr-fit: table.tsv: weighted by 1 / omega0_err\^2; errors from omega0_err \(chi2_dof'
  grep -q '^# errors of gr-fit --power-law: weighted by 1 / omega0_err^2' law.tsv
  close_to "$(col law.tsv beta)" "$(awk 'NR == 1 { print $1 }' fits.txt)" 1e-9
  close_to "$(col law.tsv beta_err)" "$(awk 'NR == 1 { print $2 }' fits.txt)" 1e-9
  # The error column is not copied as a label, even where it is the same in all rows.
  "$ROOT/pipelines/tsv-awk" -v OFS='\t' 'header { print; next } data { $3 = 0.01; print }' table.tsv > same.tsv
  gr-fit -q --power-law --x p --y omega0 same.tsv -o same-law.tsv
  [ "$(header same-law.tsv)" = "$(header law.tsv)" ]
}

@test "gr-fit unweighted without an error column, with --y-err none, or with a sigma that is nan; said so" {
  gr-probe fits peak 3 1 1 table.tsv > fit.txt
  cut -f1,2 table.tsv > older.tsv   # a table of gr-spectrum before eta_sem
  run gr-fit --peak --readout lorentzian older.tsv -o older-peak.tsv
  assert_success
  assert_output "gr-fit: older.tsv: unweighted (no errors of Y); errors from the scatter about the fit"
  [ "$(col older-peak.tsv chi2_dof)" = nan ]
  gr-fit -q --peak --readout lorentzian --y-err none table.tsv -o none.tsv
  cmp <(data_of none.tsv) <(data_of older-peak.tsv)
  # A weighted fit differs from it.
  gr-fit -q --peak --readout lorentzian table.tsv -o weighted.tsv
  run cmp -s <(data_of weighted.tsv) <(data_of older-peak.tsv)
  assert_failure
  # One sigma nan (as gr-modes --response writes): unweighted, said why.
  "$ROOT/pipelines/tsv-awk" -v OFS='\t' 'header { print; next } data { if (++n == 20) $3 = "nan"; print }' table.tsv > holed.tsv
  run gr-fit --peak --readout lorentzian holed.tsv -o holed-peak.tsv
  assert_output "gr-fit: holed.tsv: unweighted (eta_sem is not a finite positive number at every point fitted); errors from the scatter about the fit"
  cmp <(data_of holed-peak.tsv | cut -f1-13) <(data_of older-peak.tsv | cut -f1-13)
  # --y-err names another column; an absent one is bad data.
  "$ROOT/pipelines/tsv-awk" 'header { print $0 "\tsigma"; next } data { print $0 "\t" v("eta_sem") }' table.tsv > named.tsv
  gr-fit -q --peak --readout lorentzian --y-err sigma named.tsv -o named-peak.tsv
  [ "$(col named-peak.tsv omega0_err)" = "$(col weighted.tsv omega0_err)" ]
  # Y_sem before Y_err: a column eta_err of other numbers is not taken.
  "$ROOT/pipelines/tsv-awk" 'header { print $0 "\teta_err"; next } data { print $0 "\t1" }' table.tsv > both.tsv
  gr-fit -q --peak --readout lorentzian both.tsv -o both-peak.tsv
  [ "$(col both-peak.tsv omega0_err)" = "$(col weighted.tsv omega0_err)" ]
  # --quiet: nothing said on standard error, the history still says it.
  run gr-fit -q --peak --readout lorentzian table.tsv -o quiet.tsv
  assert_output ""
  grep -q '^# errors of gr-fit --peak: weighted by 1 / eta_sem^2' quiet.tsv
  fails 1 "^gr-fit: table.tsv: no column 'spread'" gr-fit --peak --readout lorentzian --y-err spread table.tsv -o x.tsv
}

@test "gr-fit scales its errors up by sqrt(chi2_dof) where chi^2 rejects the stated errors, and says so" {
  gr-probe fits peak 4 1 1 right.tsv > /dev/null
  gr-probe fits peak 4 1 0.5 half.tsv > /dev/null   # the same points, errors stated half the noise
  run gr-fit --peak --readout lorentzian right.tsv -o right-peak.tsv
  refute_output --partial 'scaled up'
  run gr-fit --peak --readout lorentzian half.tsv -o half-peak.tsv
  assert_output --regexp "^gr-fit: half.tsv: weighted by 1 / eta_sem\^2; errors from the scatter about the fit, eta_sem's scaled up by sqrt\(chi2_dof\) = [0-9.]+ \(chi2_dof [0-9.]+, [0-9]+ degrees of freedom; chi\^2 this large has probability [0-9.e-]+: the points scatter more than eta_sem says, or the model does not describe them\)(; omega0_err holds, in quadrature, omega0_grid = [0-9.e-]+, how far omega0 moves without the outermost point of the window on each side)?$"
  grep -q "^# errors of gr-fit --peak: .*eta_sem's scaled up" half-peak.tsv
  # The same fit; chi2_dof four times as large, and the error of the scatter:
  # half the stated errors, times twice the root of chi2_dof (the fit's error, omega0_stat; omega0_err
  # adds what the grid leaves open where chi^2 rejects the model).
  close_to "$(col half-peak.tsv omega0)" "$(col right-peak.tsv omega0)" 1e-9
  close_to "$(col half-peak.tsv chi2_dof)" "$(awk -v c="$(col right-peak.tsv chi2_dof)" 'BEGIN { print 4 * c }')" 1e-6
  close_to "$(col half-peak.tsv omega0_stat)" \
    "$(awk -v e="$(col right-peak.tsv omega0_err)" -v c="$(col right-peak.tsv chi2_dof)" 'BEGIN { printf "%.12g", e * sqrt(c) }')" 1e-6
}

# The eta of a drive record of known sinusoids and white noise (gr-probe
# noisy): to first order its standard deviation is
# eta sqrt(8 / n) sqrt(sigma^2 / a_t^2 + sigma^2 / a_b^2) for n samples.
@test "gr-spectrum eta_sem: the standard error of eta, against the known noise and the scatter over replicas" {
  gr-pack -q -n 10 -o s.h5
  # 200 replicas, each 50 cycles x 16 samples, a_t = 0.002, a_b = 0.005, sigma = 0.0005: eta = 6.25.
  gr-probe noisy s.h5 noisy.h5 0.1 0.002 0.005 0.0005 1 200 50
  truth=$(awk 'BEGIN { printf "%.6g", 6.25 * sqrt(8 / 800) * sqrt(0.0005^2 / 0.002^2 + 0.0005^2 / 0.005^2) }')
  # eta within one eta_sem: P(|t| < 1) for Student's t with B - 1 degrees of freedom.
  for b in 10 5; do
    if [ "$b" = 10 ]; then p1=0.6567; else p1=0.6261; fi
    gr-spectrum -q --blocks "$b" noisy.h5 > eta.tsv
    [ "$(rows eta.tsv)" -eq 200 ]
    # The rms of eta_sem is the truth to within 3 of its standard deviations
    # (each eta_sem^2 is truth^2 chi^2_{B-1} / (B - 1)), as is the scatter of eta over the replicas.
    "$ROOT/pipelines/tsv-awk" -v t="$truth" -v b="$b" -v p1="$p1" 'data { s2 += v("eta_sem")^2; e = v("eta"); m += e; m2 += e * e; n++
        d = e - 6.25; if (d < 0) d = -d; one += d < v("eta_sem") }
      END { rms = sqrt(s2 / n); sd = sqrt((m2 - m * m / n) / (n - 1))
            tol = 3 * sqrt(1 / (2 * (b - 1) * n)); tol_sd = 3 * sqrt(1 / (2 * (n - 1)))
            printf "B %d: rms eta_sem %.4g, sd of eta %.4g, truth %.4g; eta within one eta_sem in %.3f\n", b, rms, sd, t, one / n > "/dev/stderr"
            f1 = one / n; b1 = 3 * sqrt(p1 * (1 - p1) / n)
            exit !(rms > t * (1 - tol) && rms < t * (1 + tol) && sd > t * (1 - tol_sd) && sd < t * (1 + tol_sd) &&
                   f1 > p1 - b1 && f1 < p1 + b1) }' eta.tsv
  done
  # Every eta_sem of the record is > 0 and the units line names it.
  grep -q '^# units: .* eta_sem \[1\]' eta.tsv
  [ "$(header eta.tsv)" = "omega nu eta S_t S_b phase amplitude p eta_sem branch epsilon stress" ]
}

@test "gr-spectrum: fewer than 2 cycles a block gives eta_sem nan and a warning; --blocks below 2 is refused" {
  gr-pack -q -n 10 -o s.h5
  gr-probe noisy s.h5 short.h5 0.1 0.002 0.005 0.0005 1 3 15
  run gr-spectrum short.h5 -o eta.tsv
  assert_success
  assert_output "gr-spectrum: warning: short.h5: 15 cycles make fewer than 10 blocks of 2: eta_sem is nan (record at least 20 cycles, or lower --blocks)"
  [ "$(column eta.tsv eta_sem | sort -u)" = nan ]
  gr-spectrum -q --blocks 7 short.h5 -o seven.tsv
  for row in 1 2 3; do less_than 0 "$(col seven.tsv eta_sem "$row")"; done
  [ "$(column seven.tsv eta)" = "$(column eta.tsv eta)" ]
  fails 2 '^gr-spectrum: --blocks: must be at least 2, got 1$' gr-spectrum --blocks 1 short.h5 -o x.tsv
}
