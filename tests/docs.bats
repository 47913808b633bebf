#!/usr/bin/env bats
# Every example in docs/tools/*.md runs as written (the indented lines under "## Examples"),
# in a folder holding the shared samples under their own names.

load test_helper

examples_of() {  # FILE -> the example command lines
  awk '/^## / { inside = ($0 == "## Examples") } inside && /^    [^ ]/ { sub(/^    /, ""); print }' "$1"
}

@test "docs/tools examples run" {
  need_data
  cp "$EMA"/mocha/fsew0_001.* "$EMA"/xrmb/jw11_tp005.* "$EMA"/haskins/F01_B01_S01_R01_N.* "$T/"
  n=0
  for page in "$GLOSSA_SOURCE"/docs/tools/*.md; do
    while IFS= read -r line; do
      n=$((n + 1))
      run bash -euo pipefail -c "cd '$T' && $line"
      [ "$status" -eq 0 ] || fail "$(basename "$page"): '$line' failed ($status): $output"
    done < <(examples_of "$page")
  done
  [ "$n" -ge 5 ] || fail "found only $n examples"
}
