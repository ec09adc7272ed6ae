# Reading gr-tools tables by column name in awk (mawk, gawk, busybox): a
# table is '#' comment lines, one line of column names, then rows. This file
# is prepended to a program by pipelines/tsv-awk; in the program:
#   comment  a '#' line before the header (the history, the units)
#   header   the line of names, which sets col[NAME] = its field number
#   data     a row of values (blank lines between blocks are neither)
#   v(NAME)  the value of column NAME in this row; an unknown name stops awk
#            with a message and exit status 2
# Each input file is read afresh (its own header).
# A program writes a table as the tools write theirs (lib/table/tsv.cpp,
# gr-tools(7)): its comment lines, then
#   table_start(SPEC)  SPEC = "NAME [UNIT] NAME [UNIT] ...": the line
#                      "# units: SPEC" and the line of names; it sets OFS to
#                      a tab, so that print a, b, c then writes a row
# This is the one place the pipelines spell the layout.
function v(name) {
  if (!(name in col)) {
    printf "%s: no column '%s'\n", FILENAME, name > "/dev/stderr"
    exit 2
  }
  return $(col[name])
}
# For summaries of values that may be nan (a peak not fitted, the standard
# error of one packing), where printf's %d of nan would print -2147483647:
#   fmt(FORMAT, X)          X by FORMAT, or X as it is when it is not a number
#   packings(N)             "N packing" or "N packings"
# (a value with its error: pm, below)
function fmt(format, x) { return x ~ /nan|inf/ ? x : sprintf(format, x) }
function packings(n) { return fmt("%d", n) " packing" (n == 1 ? "" : "s") }
function table_start(spec,   n, w, i, names) {
  n = split(spec, w, " ")
  for (i = 1; i <= n; i += 2) {
    if (i == n || w[i + 1] !~ /^\[[^][]+\]$/) {
      printf "table_start: '%s' is not NAME [UNIT] NAME [UNIT] ...\n", spec > "/dev/stderr"
      exit 2
    }
    names = names (i > 1 ? "\t" : "") w[i]
  }
  print "# units: " spec
  print names
  OFS = "\t"
}
FNR == 1 { _tsv_header = 0; split("", col) }
{
  comment = !_tsv_header && /^#/
  header = !_tsv_header && !comment && NF > 0
  data = _tsv_header && NF > 0 && !/^#/
  if (header) { for (_tsv_i = 1; _tsv_i <= NF; _tsv_i++) col[$_tsv_i] = _tsv_i; _tsv_header = 1 }
}
# pm(X, E [, SEP]): a value and its error as the figures and summaries print
# them, "X ± E" (SEP between, default " ± "): the error to one significant
# digit, two where it starts with 1, and the value to the same decimal place,
# both in fixed point (0.0225 ± 0.0005, 0.0274510 ± 0.0000002, 1230 ± 20);
# "no fit" for a value nan, four significant digits where there is no error.
function pm(x, e, sep,   d, f) {
  if (sep == "") sep = " ± "
  if (x "" ~ /nan/) return "no fit"
  if (e "" ~ /nan|inf/ || !(e + 0 > 0)) return sprintf("%.4g", x)
  d = int(log(e) / log(10)); if (e < 10 ^ d) d--
  d = -d; if (e * 10 ^ d < 2) d++     # decimals: the error's leading digit (two from 1.0 to 1.9...)
  if (d > 0) return sprintf("%." d "f%s%." d "f", x, sep, e)
  f = 10 ^ (-d)
  return sprintf("%.0f%s%.0f", f * int(x / f + (x < 0 ? -0.5 : 0.5)), sep, f * int(e / f + 0.5))
}
