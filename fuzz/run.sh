#!/usr/bin/env bash
# fuzz/run.sh [--seconds N | --cpu-seconds N] [--jobs J] [--ci] [TARGET...] — run the fuzz
# targets (make fuzz).
# fuzz/run.sh --totals — the ledger summed per target, as the Markdown table of docs/reliability.md.
#
# Each target runs N seconds (default 180; or until it has had N seconds of CPU) on its corpus
# in fuzz/corpus/<target> (kept between runs, grown by each), seeded from fuzz/make-seeds.sh and with fuzz/dicts/<target>.dict; J
# targets at a time (default: the cores). Findings go to fuzz/findings/<target>/; fix each and
# move it to fuzz/regressions/<target>/ so every build replays it. Every run is added to
# fuzz/ledger.tsv (date, target, seconds, CPU seconds, executions, corpus size, findings), which
# docs/reliability.md totals. --ci: the corpus and ledger go to a temporary place instead, and a
# finding fails the run.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
seconds=180 cpu_budget=0 jobs=$(nproc 2>/dev/null || echo 2) ci=0 targets=()
while [ $# -gt 0 ]; do
  case $1 in
    --seconds) seconds=$2; shift 2 ;;
    --cpu-seconds) cpu_budget=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --ci) ci=1; shift ;;
    --totals)
      awk -F'\t' 'NR > 1 { cpu[$2] += $4; runs[$2] += $5; n[$2]++; if ($6 > corp[$2]) corp[$2] = $6; found[$2] += $7 }
        END { print "| target | runs of make fuzz | CPU minutes | executions | corpus | findings |"; print "|---|---|---|---|---|---|"
              for (t in cpu) printf "| %s | %d | %.1f | %d | %d | %d |\n", t, n[t], cpu[t] / 60, runs[t], corp[t], found[t] }' \
        "$(dirname "$0")/ledger.tsv" | { read -r h; read -r r; echo "$h"; echo "$r"; sort; }
      exit 0 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz/run.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || mapfile -t targets < "$src/fuzz/targets.txt"
fuzz_build=${FUZZ_BUILD:-$src/build-fuzz}
release_build=${BUILD:-$src/build}
for t in "${targets[@]}"; do
  [ -x "$fuzz_build/fuzz/${t}_fuzz" ] || { echo "fuzz/run.sh: no $fuzz_build/fuzz/${t}_fuzz (make fuzz builds it)" >&2; exit 2; }
done

if [ "$ci" = 1 ]; then
  state=$(mktemp -d); trap 'rm -rf "$state"' EXIT
else
  state=$src/fuzz
fi
seeds=$fuzz_build/seeds
[ -d "$seeds" ] || "$src/fuzz/make-seeds.sh" "$release_build" "$seeds"
ledger=$state/ledger.tsv
[ -s "$ledger" ] || printf 'date\ttarget\tseconds\tcpu_seconds\texecutions\tcorpus\tfindings\n' > "$ledger"

run_one() {  # TARGET -> one ledger line on stdout
  local t=$1 corpus=$state/corpus/$1 found=$state/findings/$1 log
  mkdir -p "$corpus" "$found" "$seeds/$t"  # a target newer than the seeds starts from nothing
  log=$(mktemp)
  local dict=() before after
  [ -f "$src/fuzz/dicts/$t.dict" ] && dict=(-dict="$src/fuzz/dicts/$t.dict")
  before=$(ls "$found" | wc -l)
  # user+system CPU of the fuzzer, from bash's `times` in a subshell that only runs it. With
  # --cpu-seconds the target runs in rounds of at most a minute until it has had that much CPU
  # (on a busy machine wall time says little), or until it finds something.
  local cpu=0 wall=0 round execs=0 e
  while :; do
    round=$seconds
    [ "$cpu_budget" -gt 0 ] && round=$((cpu_budget < 60 ? cpu_budget : 60))
    local t0=$SECONDS
    (cd "$found" && "$fuzz_build/fuzz/${t}_fuzz" -max_total_time="$round" -timeout=30 -rss_limit_mb=2048 \
       -print_final_stats=1 "${dict[@]}" -artifact_prefix="$found/" "$corpus" "$seeds/$t" > "$log" 2>&1 || true
     times > "$log.times")  # `times` unpiped: its second line is the fuzzer's user and system time
    wall=$((wall + SECONDS - t0))
    cpu=$(tail -1 "$log.times" | awk -v c="$cpu" '{ split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%.1f", c + u[1] * 60 + u[2] + s[1] * 60 + s[2] }')
    e=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    execs=$((execs + ${e:-0}))
    [ "$cpu_budget" -gt 0 ] || break
    [ "$(ls "$found" | wc -l)" -eq "$before" ] || break
    awk -v c="$cpu" -v b="$cpu_budget" 'BEGIN { exit !(c >= b) }' && break
  done
  after=$(ls "$found" | wc -l)
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$t" "$wall" "$cpu" "$execs" \
    "$(ls "$corpus" | wc -l)" "$((after - before))"
  if [ "$after" -gt "$before" ]; then
    { echo "fuzz/run.sh: $t found $((after - before)) input(s) in $found:"; grep -E "ERROR|SUMMARY|fuzz property|terminate" "$log" | head -5
      # The CI's corpus is thrown away: print the (first) input so the finding can be replayed.
      local first; first=$(ls -t "$found" | tail -1)
      if [ "$ci" = 1 ] && [ "$(stat -c %s "$found/$first")" -le 4096 ]; then
        echo "input $first (base64 -d to replay): $(base64 -w0 "$found/$first")"
      fi; } >&2
  fi
  rm -f "$log" "$log.times"
}
export -f run_one
export state seeds seconds cpu_budget fuzz_build src ci

printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}' | tee -a "$ledger" |
  awk -F'\t' '{ printf "%-16s %6.0f s CPU %12s runs  corpus %5s  findings %s\n", $2, $4, $5, $6, $7; f += $7 }
              END { exit f > 0 }'
# SPDX-License-Identifier: GPL-3.0-or-later
