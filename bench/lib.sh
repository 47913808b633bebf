# Helpers for bench/*.bench files.

# best_time N CMD... -> prints the smallest wall time in seconds over N runs
best_time() {
  local n=$1; shift
  local best=""
  for _ in $(seq "$n"); do
    local s e t
    s=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    e=$(date +%s.%N)
    t=$(echo "$e - $s" | bc -l)
    if [ -z "$best" ] || [ "$(echo "$t < $best" | bc -l)" -eq 1 ]; then best=$t; fi
  done
  printf '%.4f\n' "$best"
}

# report NAME OURS REF -> one line: both times and ours/ref
report() {
  printf '%-44s glossa %8.4f s   reference %8.4f s   ratio %.3g\n' "$1" "$2" "$3" "$(echo "$2 / $3" | bc -l)"
}

# instructions CMD... -> instructions executed (valgrind callgrind): repeatable where wall
# time is not. Prints nothing if valgrind is missing.
instructions() {
  command -v valgrind >/dev/null || return 0
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >/dev/null | awk '/Collected/ { print $NF }'
}

# report_instructions NAME OURS REF
report_instructions() {
  [ -n "$2" ] && [ -n "$3" ] || return 0
  printf '%-44s glossa %8.3g ins   reference %8.3g ins   ratio %.2f\n' "$1" "$2" "$3" "$(echo "$2 / $3" | bc -l)"
}

# record WORK REFERENCE RATIO MEASURED [NAME] -> the benchmark's row in docs/bench.tsv (NAME
# defaults to the benchmark's file name). RATIO: glossa / reference, or "-" where there is
# no reference tool; MEASURED: the numbers behind it, short.
record() {
  local name=${5:-$BENCH_NAME}
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$1" "$2" "$3" "$4" "make bench BENCH=$BENCH_NAME" >> "$BENCH_RESULTS"
}

# The HTK interchange corpus (../shared/tools/make_train_bench.py, seed 360: 360 utterances,
# 213,435 frames) with HERest's own 4,332-triphone MMF, for the benchmarks of the triphone pass.
# have_interchange_corpus: whether its maker, the MMF and numpy are here (else the benchmark
# says it is skipped); make_interchange_corpus DIR: the corpus in DIR, the MMF as DIR/tri2.hmmdefs.
shared_dir="$(dirname "${BASH_SOURCE[0]}")/../../shared"
have_interchange_corpus() {
  [ -f "$shared_dir/tools/make_train_bench.py" ] && [ -f "$shared_dir/data/htk-written/tri2.hmmdefs.gz" ] &&
    /usr/bin/python3 -c 'import numpy' 2>/dev/null
}
make_interchange_corpus() {
  /usr/bin/python3 "$shared_dir/tools/make_train_bench.py" "$1" --seed 360 > /dev/null
  zcat "$shared_dir/data/htk-written/tri2.hmmdefs.gz" > "$1/tri2.hmmdefs"
}

# ratio A B -> A / B to 3 significant digits
ratio() { printf '%.3g' "$(echo "$1 / $2" | bc -l)"; }
# SPDX-License-Identifier: GPL-3.0-or-later
