#!/usr/bin/env bats
# The layers of lib/ (README.md, Layout): the tree is what the README lists,
# and no include runs from a lower layer up to a higher one or in a circle
# (tests/check-layers). Each fault is also planted in a copy of the tree, so
# that the check is seen to fail.
load helpers

# copy: the sources and the README in ./tree.
copy() {
  mkdir tree
  cp -r "$ROOT/lib" "$ROOT/tools" "$ROOT/README.md" tree/
  mkdir tree/tests && cp "$ROOT"/tests/*.cpp tree/tests/
}

@test "every include of lib/, tools/ and tests/ follows the layers README.md lists, and the list is the tree" {
  run "$ROOT/tests/check-layers" "$ROOT"
  [ "$status" -eq 0 ] || { echo "$output"; return 1; }
  [ -z "$output" ]
  # The list names every folder of lib/, bottom first, and lib/ holds no loose file.
  [ -z "$(find "$ROOT/lib" -maxdepth 1 -type f)" ]
  listed=$(awk '/^## /{ on = ($0 == "## Layout") } on && match($0, /^  - `lib\/[a-z0-9_]+\//) { print substr($0, RSTART + 9, RLENGTH - 10) }' "$ROOT/README.md" | sort)
  [ "$listed" = "$(ls "$ROOT/lib" | sort)" ]
}

@test "the layer check fails on an include that runs up, a circle, a bare name, an unlisted or a missing file" {
  copy
  # up: the table layer including the model layer
  sed -i '0,/^#include "/s||#include "model/state.hpp"\n#include "|' tree/lib/table/tsv.cpp
  run "$ROOT/tests/check-layers" tree
  [ "$status" -eq 1 ]
  [ "$output" = 'lib/table/tsv.cpp: #include "model/state.hpp" runs up from table to model' ]
  rm -r tree && copy
  # a circle inside one layer: state.hpp includes state_check.hpp, which includes state.hpp
  sed -i '0,/^#include "/s||#include "model/state_check.hpp"\n#include "|' tree/lib/model/state.cpp
  sed -i 's|^#pragma once|#pragma once\n#include "model/state_check.hpp"|' tree/lib/model/state.hpp
  run "$ROOT/tests/check-layers" tree
  [ "$status" -eq 1 ]
  [[ "$output" =~ ^"an include circle: " ]]
  [[ "$output" =~ model/state_check ]]
  rm -r tree && copy
  # a bare name
  sed -i '0,/^#include "/s||#include "state.hpp"\n#include "|' tree/tools/gr-load.cpp
  run "$ROOT/tests/check-layers" tree
  [ "$status" -eq 1 ]
  [ "$output" = 'tools/gr-load.cpp: #include "state.hpp" does not name a layer of lib/' ]
  rm -r tree && copy
  # a file the README does not list, and a folder it does not know
  touch tree/lib/engine/stray.hpp
  mkdir tree/lib/extra && touch tree/lib/extra/loose.hpp
  run "$ROOT/tests/check-layers" tree
  [ "$status" -eq 1 ]
  [[ "$output" =~ "lib/engine/stray.hpp: not in README.md's list of lib/engine/" ]]
  [[ "$output" =~ "lib/extra/loose.hpp: in lib/extra/, which README.md does not list as a layer" ]]
  rm -r tree && copy
  # the README lists a file that is gone
  rm tree/lib/analysis/response_table.*
  sed -i 's|#include "analysis/response_table.hpp"||' tree/tools/*.cpp tree/lib/*/*.cpp
  run "$ROOT/tests/check-layers" tree
  [ "$status" -eq 1 ]
  [ "$output" = "README.md lists lib/analysis/response_table, which has no file" ]
}
