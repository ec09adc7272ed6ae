# What every figure shares, loaded by each pipelines/*.gp from beside itself:
#   load system("dirname '".ARG0."'")."/style.gp"
# One perceptual palette (viridis, sampled from matplotlib's table), the axis
# labels with their units (doc/design.md section 1: lengths in a0, the small
# grain's diameter; masses in m0, its mass; the time t0 fixed by the Hertz
# constant g = 10; forces in f0 = m0 a0 / t0^2; "[1]" a pure number), the
# values of a table by column name, and numbers with their errors.
set palette defined (0 '#440154', 1 '#472d7b', 2 '#3b528b', 3 '#2c728e', 4 '#21918c', \
                     5 '#28ae80', 6 '#5ec962', 7 '#addc30', 8 '#fde725')
# Lines take the palette up to 0.85: its last yellows are unreadable on white.
# hue(v, lo, hi): the palette fraction of v on a log scale from lo to hi, so
# that a value has one colour in every panel of a figure.
hue(v, lo, hi) = hi > lo ? 0.85 * log(v / lo) / log(hi / lo) : 0.0
# The smallest and the largest number of a list in a string ("0.005 0.010 ...").
list_min(l) = (m = real(word(l, 1)), sum [k = 1:words(l)] (m = real(word(l, k)) < m ? real(word(l, k)) : m, 0), m)
list_max(l) = (m = real(word(l, 1)), sum [k = 1:words(l)] (m = real(word(l, k)) > m ? real(word(l, k)) : m, 0), m)

L_omega = "{/Symbol w} [rad/t_0]"
L_eta = "{/Symbol h} = S_b / S_t at the drive frequency [1]"
L_omega0 = "{/Symbol w}_0 [rad/t_0]"
L_p = "p [f_0]"
L_A = "A [f_0]"
L_zc = "<Z_c> [1]"
L_x = "x [a_0]"
L_y = "y [a_0]"
# A second line for every figure's title.
L_units = "units: a_0 small-grain diameter, m_0 its mass, t_0 set by the Hertz constant g = 10, f_0 = m_0 a_0 / t_0^2"

# The value of column NAME in the first row of table F (a string, "nan" where
# no fit), by pipelines/tsv-awk; read once, not at every sample of a curve.
column_of(f, name) = system(sprintf("%s 'data { print v(\"%s\"); exit }' %s", tsv, name, f))
is_nan(x) = x != x
# The same as a number, NaN for "nan".
number_of(f, name) = (number_of_s = column_of(f, name), number_of_s eq "nan" ? NaN : real(number_of_s))

# Log axes over data within a factor of a few: tics at round values (1, 2, 5
# times a power of ten over more than a decade; finer steps over less), not
# at decades that the data do not reach. logtics(lo, hi) is the list for set
# xtics (...); set_log_axis(axis, lo, hi) sets the axis from lo/1.15 to hi*1.15.
# logtics_sparse = 1 takes 1 2 5 of each decade for a narrow panel.
logtics_sparse = 0
logtics(lo, hi) = system(sprintf("awk -v lo=%.10g -v hi=%.10g -v sparse=%d 'BEGIN { r = hi / lo; \
  m = r > 30 || sparse ? \"1 2 5\" : r > 4 ? \"1 2 3 4 5 7\" : \"1 1.2 1.4 1.6 1.8 2 2.5 3 3.5 4 4.5 5 6 7 8 9\"; nm = split(m, M, \" \"); \
  for (k = int(log(lo) / log(10)) - 1; k <= int(log(hi) / log(10)) + 1; k++) for (i = 1; i <= nm; i++) { \
    t = M[i] * 10 ^ k; if (t >= lo * (1 - 1e-9) && t <= hi * (1 + 1e-9)) { printf \"%%s\\\"%%g\\\" %%.10g\", s, t, t; s = \", \" } } }'", lo, hi, logtics_sparse))
set_log_axis(ax, lo, hi) = sprintf("set logscale %s; set %srange [%.10g:%.10g]; set %stics (%s)", \
  ax, ax, lo / 1.15, hi * 1.15, ax, logtics(lo / 1.15, hi * 1.15))
# "0.169 ± 0.007": a value and its error by the one rule of the figures and
# the summaries, pm of pipelines/tsv.awk (the error to one significant digit,
# two where it starts with 1, the value to the same decimal place, both in
# fixed point), or "no fit".
num_text(x) = is_nan(x) ? "nan" : sprintf("%.17g", x)
pm(v, e) = system(sprintf("%s -v x=%s -v e=%s 'BEGIN { print pm(x, e) }' < /dev/null", tsv, num_text(v), num_text(e)))

# "LO HI" of two such ranges together ("" where neither has one).
joined_range(r, q) = r eq "" ? q : q eq "" ? r : sprintf("%.10g %.10g", \
  real(word(r, 1)) < real(word(q, 1)) ? real(word(r, 1)) : real(word(q, 1)), \
  real(word(r, 2)) > real(word(q, 2)) ? real(word(r, 2)) : real(word(q, 2)))

# The figures' terminals: PNG and PDF (a test may draw in another, dumb, to
# read the text).
if (!exists("terminals")) terminals = "pngcairo pdfcairo"
# The point type of the i-th series of a panel, filled (open: one less), so
# that series of neighbouring colours differ in shape too.
marker(i) = int(word("7 5 9 11 13 15", (i - 1) % 6 + 1))

# "LO HI": the smallest value - error and the largest value + error of column
# NAME (error column ERR, "" for none) over the tables FILES; "" where none.
# For a log axis an error bar is taken to at most half and twice its value:
# one huge error does not squash the others (gnuplot clips it at the border).
range_of(files, name, err) = system(sprintf("%s -v n=%s -v e=%s 'data && v(n) == v(n) + 0 { x = v(n); d = e == \"\" ? 0 : v(e); \
  l = x - d; h = x + d; if (d > 0 && x > 0) { if (l < x / 2) l = x / 2; if (h > 2 * x) h = 2 * x } \
  if (!k++ || l < lo) lo = l; if (k == 1 || h > hi) hi = h } END { if (k) printf \"%%.17g %%.17g\\n\", lo, hi }' %s 2> /dev/null", tsv, name, err eq "" ? "''" : err, files))
