#!/usr/bin/env bats
# make install into a staging directory: the tools, man pages, completions
# and the studies' Makefile work from there, outside the source tree; make
# uninstall leaves nothing.
load helpers

@test "make install DESTDIR=... PREFIX=...: tools, man pages, completions, a study outside the source tree; uninstall leaves nothing" {
  plain_pass_only "a study of the pipelines: the tools it runs are tested sanitized elsewhere"
  dest="$BATS_TEST_TMPDIR/stage"
  prefix="$dest/opt/gr"
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} install DESTDIR="$dest" PREFIX=/opt/gr > install.log 2>&1 || { cat install.log; false; }
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit gr-contacts gr-softspots; do
    [ -x "$prefix/bin/$tool" ]
    cmp "$prefix/share/man/man1/$tool.1" "$ROOT/man/$tool.1"
    cmp "$prefix/share/bash-completion/completions/$tool" "$ROOT/completions/$tool"
  done
  for page in gr-state gr-record; do [ -f "$prefix/share/man/man5/$page.5" ]; done
  # the pipelines' scripts, slurm-study among them, runnable from there
  for script in tsv-awk check-trends slurm-study; do
    cmp "$prefix/share/gr-tools/pipelines/$script" "$ROOT/pipelines/$script"
    [ -x "$prefix/share/gr-tools/pipelines/$script" ]
  done
  "$prefix/share/gr-tools/pipelines/slurm-study" --help | grep -q -- '--in-allocation'
  cmp "$prefix/share/man/man7/gr-tools.7" "$ROOT/man/gr-tools.7"
  [ "$(MANPATH="$prefix/share/man" man -w 7 gr-tools)" = "$prefix/share/man/man7/gr-tools.7" ]
  # man finds the installed pages, in both sections.
  [ "$(MANPATH="$prefix/share/man" man -w gr-drive)" = "$prefix/share/man/man1/gr-drive.1" ]
  [ "$(MANPATH="$prefix/share/man" man -w 5 gr-record)" = "$prefix/share/man/man5/gr-record.5" ]
  # A study from another directory, by the installed Makefile, with the installed tools only.
  mkdir work && cd work
  PATH=/usr/bin:/bin make -s -f "$prefix/share/gr-tools/Makefile" out/tiny/figure2/peak-0.005-0.025.tsv PRESET=tiny \
    FILTER_ETA="$prefix/share/gr-tools/examples/smooth-eta" > study.log 2>&1 || { cat study.log; false; }
  for tool in gr-pack gr-load gr-drive gr-spectrum gr-fit; do
    grep -q "^# $tool .*: $prefix/share/gr-tools/../../bin/$tool " out/tiny/figure2/peak-0.005-0.025.tsv
  done
  [ "$(rows out/tiny/figure2/peak-0.005-0.025.tsv)" -eq 1 ]
  # its help: the studies, not the source tree's build
  make -s -f "$prefix/share/gr-tools/Makefile" help > help.txt
  grep -q '^  make figure2 ' help.txt
  ! grep -q 'make check' help.txt || false
  cd ..
  make -s -C "$ROOT" ${GR_MAKEFLAGS:-} uninstall DESTDIR="$dest" PREFIX=/opt/gr
  left=$(find "$dest" -type f)
  [ -z "$left" ] || { echo "left behind: $left" >&2; false; }
  [ ! -e "$prefix/share/gr-tools" ]
}
