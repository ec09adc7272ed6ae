# The NRUS figure from pipelines/nrus.mk: (a) the softening -Delta omega_0 /
# omega_0 against the dynamic strain at the peak, log-log, from the sweeps
# (readout), each p's mean over the packings with its standard error and
# each packing's points as open circles, a line of the mean fitted slope
# through the means, and the experiments' reference slopes 1 (hysteretic)
# and 2 (classical); (b) the same from resonance tracking; (c) the shift of
# omega_0 after conditioning against the waiting time.
load system("dirname '".ARG0."'")."/style.gp"
set datafile columnheaders
K = words(seeds)
p_lo = list_min(plist); p_hi = list_max(plist)
L_eps = "dynamic strain {/Symbol e} at the peak [1]"
L_soft = "-{/Symbol Dw}_0 / {/Symbol w}_0 [1]"
# The mean slope over the packings (and its error) of method m at load p.
slope_of(m, p) = number_of(sprintf("%s/nrus-%s-%s.tsv", dir, m, p), "slope")
slope_err_of(m, p) = number_of(sprintf("%s/nrus-%s-%s.tsv", dir, m, p), "slope_err")
# The geometric centre of a points table: the line of the mean slope passes through it.
centre(f) = system(sprintf("%s 'data { n++; x += log(v(\"epsilon\")); y += log(v(\"softening\")) } END { if (n) printf \"%%.10g %%.10g\", exp(x / n), exp(y / n); else print \"nan nan\" }' %s", tsv, f))
# The plotted range of every points table and each packing's, for both panels.
files = ""
do for [p in plist] { files = files.sprintf(" %s/points-%s.tsv %s/track-points-%s.tsv", dir, p, dir, p) }
r_eps = range_of(files, "epsilon", ""); r_soft = range_of(files, "softening", "softening_err")
eps_lo = real(word(r_eps, 1)); eps_hi = real(word(r_eps, 2))
soft_lo = real(word(r_soft, 1)); soft_hi = real(word(r_soft, 2))
# Each panel's mean slope, its error and the centre of its points, per p,
# read once (not at every sample of a curve).
NP = words(plist)
array S[2 * NP]; array SE[2 * NP]; array CX[2 * NP]; array CY[2 * NP]
do for [panel = 1:2] {
  do for [i = 1:NP] {
    k = (panel - 1) * NP + i; p = word(plist, i)
    S[k] = slope_of(panel == 1 ? "sweep" : "track", p); SE[k] = slope_err_of(panel == 1 ? "sweep" : "track", p)
    c = centre(sprintf("%s/%s-%s.tsv", dir, panel == 1 ? "points" : "track-points", p))
    CX[k] = word(c, 1) eq "nan" ? NaN : real(word(c, 1)); CY[k] = word(c, 2) eq "nan" ? NaN : real(word(c, 2))
  }
}
recovery_p = column_of(dir."/recovery.tsv", "p")
unset colorbox
do for [term_name in "pngcairo pdfcairo"] {
  if (term_name eq "pngcairo") { set terminal pngcairo size 1500,560 font ",11"; set output out.".png" }
  else { set terminal pdfcairo size 15in,5.6in font ",11"; set output out.".pdf" }
  set multiplot layout 1,3 title sprintf("NRUS analysis of the compressional resonance (preset %s, N = %s, %d packing%s; {/Symbol w}_0 by readout %s)\n{/*0.8 %s}", \
    preset, n, K, K > 1 ? "s" : "", nrus_readout, L_units)
  set key top left font ",9" spacing 1.1
  do for [panel = 1:2] {
    o = (panel - 1) * NP
    pts = panel == 1 ? "points" : "track-points"
    shifts = panel == 1 ? "shift" : "track-shift"
    set title panel == 1 ? "(a) sweeps, {/Symbol w}_0 read off each" : "(b) fixed-phase resonance tracking (gr-track)"
    set xlabel L_eps; set ylabel L_soft
    logtics_sparse = 1  # three panels side by side: 1 2 5 of each decade
    eval set_log_axis("x", eps_lo, eps_hi)
    logtics_sparse = 0
    eval set_log_axis("y", soft_lo, soft_hi)
    # The reference slopes, through the lower left corner of the data.
    ref1(x) = soft_lo * (x / eps_lo); ref2(x) = soft_lo * (x / eps_lo) ** 2
    plot for [i = 1:NP] sprintf("%s/%s-%s.tsv", dir, pts, word(plist, i)) using "epsilon":"softening":"epsilon_err":"softening_err" \
           with xyerrorbars pt 7 ps 0.9 lc palette frac hue(real(word(plist, i)), p_lo, p_hi * 1.0001) \
           title sprintf("p = %s: slope %s", word(plist, i), pm(S[o + i], SE[o + i])), \
         for [i = 1:NP] CY[o + i] * (x / CX[o + i]) ** S[o + i] with lines lw 1.5 \
           lc palette frac hue(real(word(plist, i)), p_lo, p_hi * 1.0001) notitle, \
         for [j = 1:(K > 1 ? K : 0)] for [i = 1:NP] sprintf("%s/s%s/%s-%s.tsv", dir, word(seeds, j), shifts, word(plist, i)) \
           using "epsilon":(column("used") > 0 ? -column("shift") : NaN) with points pt 6 ps 0.5 \
           lc palette frac hue(real(word(plist, i)), p_lo, p_hi * 1.0001) title (j == 1 && i == 1 ? "each packing" : ""), \
         ref1(x) with lines dt 2 lc rgb "#777777" title "slope 1 (hysteretic)", \
         ref2(x) with lines dt 4 lc rgb "#777777" title "slope 2 (classical)"
  }
  unset logscale; set logscale x; set autoscale xy; set xtics autofreq; set ytics autofreq
  set xlabel "waiting time after the drive is removed [t_0]"
  set ylabel "({/Symbol w}_0 - {/Symbol w}_0 before) / {/Symbol w}_0 before [1]"
  set title sprintf("(c) after conditioning, p = %s", recovery_p)
  set xzeroaxis lt 0
  set format x "10^{%T}"
  plot dir."/recovery.tsv" using "wait":"shift_mean":err_shift with yerrorlines pt 7 lw 1.5 lc rgb "#3b528b" \
         title K > 1 ? "mean over the packings ± standard error" : "shift ± error", \
       for [j = 1:(K > 1 ? K : 0)] sprintf("%s/s%s/recovery.tsv", dir, word(seeds, j)) using "wait":"shift" with points pt 6 ps 0.6 \
         lc rgb "#21918c" title (j == 1 ? "each packing" : "")
  unset multiplot
  set output
}
