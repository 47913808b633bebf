#!/usr/bin/env bash
# make bench: glossa against the reference tools Debian ships, on the same input, as ratios.
#
#   bench/run.sh BUILD [NAME ...]     every bench/*.bench, or the named ones (make bench BENCH=NAME)
#
# Each benchmark prints its measurements and records one row in docs/bench.tsv (a rerun of
# some benchmarks replaces their rows only); docs/bench.md's table is then written from that
# file (scripts/bench-doc.sh). Times are the best of N runs of whole commands: the machines
# are shared and noisy, so the rows give ratios.
set -euo pipefail
build=${1:-build}
shift || true
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
export PATH="$(cd "$build" && pwd):$(cd "$build" && pwd)/tests:/usr/libexec/sptk/bin:$PATH"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for b in "$here"/*.bench; do names+=("$(basename "$b" .bench)"); done
fi
for n in "${names[@]}"; do
  [ -f "$here/$n.bench" ] || { echo "bench/run.sh: no benchmark $n (bench/$n.bench)" >&2; exit 2; }
done

results="$work/rows.tsv"
: > "$results"
for n in "${names[@]}"; do
  echo "== $n"
  mkdir -p "$work/$n"
  # shellcheck source=/dev/null
  (WORK="$work/$n" BENCH_NAME="$n" BENCH_RESULTS="$results" source "$here/$n.bench")
done

# Merge: the rows just measured replace the earlier rows of the same benchmarks.
table="$root/docs/bench.tsv"
{
  printf '# benchmark\twork\treference\tratio\tmeasured\trerun\n'
  printf '# last run %s on %s\n' "$(date -u +%Y-%m-%d)" "$(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
  {
    if [ -f "$table" ]; then
      grep -v '^#' "$table" | awk -F'\t' 'NR == FNR { fresh[$6] = 1; next } !($6 in fresh)' "$results" - || true
    fi
    cat "$results"
  } | LC_ALL=C sort -t$'\t' -k1,1
} > "$work/bench.tsv"
mv "$work/bench.tsv" "$table"
"$root/scripts/bench-doc.sh" > "$work/bench.md"
mv "$work/bench.md" "$root/docs/bench.md"
echo "bench: rows in docs/bench.tsv, table in docs/bench.md"
# SPDX-License-Identifier: GPL-3.0-or-later
