#!/usr/bin/env bats
# Every example in docs/tools/*.md runs as written (the indented lines under "## Examples"),
# in a folder holding the shared samples under their own names.

load test_helper

examples_of() {  # FILE -> the example command lines
  awk '/^## / { inside = ($0 == "## Examples") } inside && /^    [^ ]/ { sub(/^    /, ""); print }' "$1"
}

@test "docs/tools examples run" {
  need_data
  n=0
  for page in "$GLOSSA_SOURCE"/docs/tools/*.md; do
    dir="$T/$(basename "$page" .md)"   # each page starts from a fresh copy of the samples
    mkdir "$dir"
    cp "$EMA"/mocha/fsew0_001.* "$EMA"/xrmb/jw11_tp005.* "$EMA"/haskins/* "$dir/"
    while IFS= read -r line; do
      n=$((n + 1))
      run bash -euo pipefail -c "export GLOSSA_SOURCE='$GLOSSA_SOURCE' GLOSSA_TONGUE='$GLOSSA_TONGUE'; cd '$dir' && $line"
      [ "$status" -eq 0 ] || fail "$(basename "$page"): '$line' failed ($status): $output"
    done < <(examples_of "$page")
  done
  [ "$n" -ge 5 ] || fail "found only $n examples"
}
