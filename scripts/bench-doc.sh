#!/usr/bin/env bash
# docs/bench.md from docs/bench.tsv (written by make bench): the page's text and one table
# row per benchmark. make bench runs this; tests/docs.bats checks the page is what it gives.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tsv="$root/docs/bench.tsv"
[ -f "$tsv" ] || { echo "bench-doc.sh: no $tsv (run make bench)" >&2; exit 1; }
cat <<'TEXT'
# Benchmarks

`make bench` runs `bench/*.bench` (`make bench BENCH=NAME` runs `bench/NAME.bench` alone). Each
compares a glossa program with the reference tool Debian ships on the same input where there is one,
first checking that both give the same numbers, and records one row in [bench.tsv](bench.tsv); this
page's table is written from that file.

Times are the best of several runs of whole commands. The machines are shared and noisy, so read the
ratio (glossa / reference: below 1 is faster), not the seconds; where valgrind is installed,
`ema2feat` also counts instructions with callgrind, which repeat exactly whatever else the machine
is doing.

TEXT
sed -n 's/^# last run \(.*\)$/Last run: \1./p' "$tsv"
echo
echo '| benchmark | work | reference | ratio | measured | rerun |'
echo '|---|---|---|---|---|---|'
grep -v '^#' "$tsv" | awk -F'\t' '{ printf "| `%s` | %s | %s | %s | %s | `%s` |\n", $1, $2, $3, $4, $5, $6 }'
# SPDX-License-Identifier: GPL-3.0-or-later
