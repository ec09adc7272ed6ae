# Reading gr-tools tables by column name in awk (mawk, gawk, busybox): a
# table is '#' comment lines, one line of column names, then rows. This file
# is prepended to a program by pipelines/tsv-awk; in the program:
#   comment  a '#' line before the header (the history, the units)
#   header   the line of names, which sets col[NAME] = its field number
#   data     a row of values (blank lines between blocks are neither)
#   v(NAME)  the value of column NAME in this row; an unknown name stops awk
#            with a message and exit status 2
# Each input file is read afresh (its own header).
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
#   pm(FORMAT, X, EFORMAT, E)   "X +- E", or X alone when E is not a number
#   packings(N)             "N packing" or "N packings"
function fmt(format, x) { return x ~ /nan|inf/ ? x : sprintf(format, x) }
function pm(format, x, eformat, e) { return fmt(format, x) (e ~ /nan|inf/ ? "" : " +- " fmt(eformat, e)) }
function packings(n) { return fmt("%d", n) " packing" (n == 1 ? "" : "s") }
FNR == 1 { _tsv_header = 0; split("", col) }
{
  comment = !_tsv_header && /^#/
  header = !_tsv_header && !comment && NF > 0
  data = _tsv_header && NF > 0 && !/^#/
  if (header) { for (_tsv_i = 1; _tsv_i <= NF; _tsv_i++) col[$_tsv_i] = _tsv_i; _tsv_header = 1 }
}
