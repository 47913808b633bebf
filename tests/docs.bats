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

# switches_of_help PROGRAM / switches_of_page PAGE -> the switches, one a line, sorted
switches_of_help() {
  "$1" --help | perl -ne '$on = 1, next if /^Options:/; $on = 0 if /^[A-Z][a-z]*:/;
    next unless $on && /^  (-\S+)/; next if $1 =~ /^(-h,)?--help$/; print "$_\n" for grep { $_ ne "--version" } split /,/, $1' | sort -u
}
switches_of_page() {
  perl -ne '$on = 1, next if /^\| option \| meaning \|/; $on = 0 unless /^\|/;
    next unless $on && /^\| ([^|]*(?:\\\|[^|]*)*) \|/; my $c = $1; next if $c =~ /^-+$/;
    while ($c =~ /`([^`]*)`/g) { my $code = $1; print "$1\n" while $code =~ /(?<![\w-])(--?[A-Za-z0-9][-A-Za-z0-9]*)/g }' "$1" | sort -u
}

@test "every program's page has an option table with exactly the options its --help lists" {
  for src in "$GLOSSA_SOURCE"/tools/*.cc; do
    p=$(basename "$src" .cc)
    page="$GLOSSA_SOURCE/docs/tools/$p.md"
    [ -f "$page" ] || fail "no page for $p"
    grep -q '^| option | meaning |$' "$page" || fail "$p.md has no '| option | meaning |' table"
    diff <(switches_of_help "$p") <(switches_of_page "$page") > "$T/$p.diff" ||
      fail "$p: --help (<) and docs/tools/$p.md's table (>) differ: $(cat "$T/$p.diff")"
  done
}

@test "every program's page has examples that tests/docs.bats runs" {
  for src in "$GLOSSA_SOURCE"/tools/*.cc; do
    p=$(basename "$src" .cc)
    [ -n "$(examples_of "$GLOSSA_SOURCE/docs/tools/$p.md")" ] || fail "docs/tools/$p.md has no '## Examples' lines"
  done
}

@test "nothing in the product speaks of how it was developed" {
  # the words, put together here so this file does not match itself
  local w1="sess""ion" w2="iss""ue" w3="by ""hand"
  cd "$GLOSSA_SOURCE"
  run grep -rniIE --exclude-dir=node_modules --exclude-dir=regressions --exclude-dir=corpora --exclude-dir=exp --exclude-dir=exp-vtl \
    "\\b${w1}s?\\b|\\b${w2}s? ?#?[0-9]+\\b|\\b${w3}\\b" docs src include tools tests scripts recipes bench viewer fuzz \
    README.md Makefile CMakeLists.txt
  [ "$status" -eq 1 ] || fail "process words in the product: $output"
}

@test "no paragraph, list item or table cell in docs/ is over 600 characters" {
  cd "$GLOSSA_SOURCE"
  run /usr/bin/python3 tests/support/long_paragraphs.py 600 $(git ls-files 'docs/*.md')
  assert_success
  assert_output ""
}

@test "docs/bench.md is the table make bench wrote into docs/bench.tsv: one row per benchmark, each with its rerun command" {
  cd "$GLOSSA_SOURCE"
  diff <(scripts/bench-doc.sh) docs/bench.md || fail "docs/bench.md differs from scripts/bench-doc.sh's table of docs/bench.tsv"
  for b in bench/*.bench; do
    grep -q "make bench BENCH=$(basename "$b" .bench)\$" docs/bench.tsv || fail "no row of $b in docs/bench.tsv"
  done
  awk -F'\t' '!/^#/ && (NF != 6 || $4 == "") { print "bad row: " $0; bad = 1 } END { exit bad }' docs/bench.tsv
}
# SPDX-License-Identifier: GPL-3.0-or-later

@test "every source file names its licence (SPDX), and the licences are in the repository" {
  cd "$GLOSSA_SOURCE"
  grep -q "GNU GENERAL PUBLIC LICENSE" LICENSE
  grep -q "Version 3, 29 June 2007" LICENSE
  grep -q "GPL-3.0-or-later" LICENSES.md
  [ -s data/tongue/ARTISYNTH_MODELS_LICENSE ]
  missing=$(git ls-files '*.cc' '*.h' '*.c' '*.sh' '*.bats' '*.bash' '*.bench' '*.py' '*.js' '*.mjs' '*.html' '*.css' \
              CMakeLists.txt '*/CMakeLists.txt' Makefile .ci/run | xargs grep -L "SPDX-License-Identifier: GPL-3.0-or-later" || true)
  [ -z "$missing" ] || fail "no SPDX line in: $missing"
}

@test "every program answers --version with the project's version and the revision it was built from" {
  want=$(sed -n 's/^project(glossa VERSION \([0-9.]*\).*/\1/p' "$GLOSSA_SOURCE/CMakeLists.txt")
  for src in "$GLOSSA_SOURCE"/tools/*.cc; do
    p=$(basename "$src" .cc)
    run "$p" --version
    [ "$status" -eq 0 ] || fail "$p --version exits $status"
    [[ "$output" =~ ^$p\ \(glossa\)\ $want,\ revision\ ([0-9a-f]{7,}(-dirty)?|unknown)$ ]] || fail "$p --version says '$output'"
    # in a git checkout, the revision is git's
    if git -C "$GLOSSA_SOURCE" rev-parse --short=12 HEAD >/dev/null 2>&1; then
      [[ "$output" == *"revision $(git -C "$GLOSSA_SOURCE" rev-parse --short=12 HEAD)"* ]] || fail "$p: not the checkout's revision: $output"
    fi
  done
}
