#!/usr/bin/env bats
# The recipe on a real Slurm: a one-node cluster brought up for this file (slurm_helper.bash)
# trains the same models, byte for byte, as local runs with one job and with three; and the
# job wrapper's Slurm backend fails, naming the failed job's log, when a job exits non-zero, is
# cancelled, was fine in an earlier run whose status files are still there, or is refused.

load test_helper
load slurm_helper

R="$GLOSSA_SOURCE/recipes/mandarin"
RJ="$GLOSSA_SOURCE/recipes/utils/run_jobs.sh"

setup_file() {
  export S="$BATS_FILE_TMPDIR/slurm" W="$BATS_FILE_TMPDIR"
  mkdir -p "$S"
  slurm_up "$S"
  # a small corpus of the virtual speaker, made once for every run below
  "$R/local/make_corpus.sh" --limit 36 "$W/corpus" 2>/dev/null
}

teardown_file() { slurm_down "$BATS_FILE_TMPDIR/slurm"; }

slurm_cmd="$RJ --backend slurm --poll 0.2"

train() {  # train EXP NJ [CMD]: the recipe's training stages (features, monophones, triphones)
  "$R/run.sh" --corpus "$W/corpus" --exp "$1" --nj "$2" ${3:+--cmd "$3"} --iters 2 --stage 1 --stop-stage 3 2> "$1.log" ||
    { tail -20 "$1.log"; return 1; }
}

@test "training through Slurm with 3 jobs gives the bytes of local runs with 1 and 3 jobs" {
  train "$W/local1" 1
  train "$W/local3" 3
  train "$W/slurm3" 3 "$slurm_cmd"
  # the accumulator jobs ran on Slurm, three to a pass
  grep -q '^# Running on ' "$W/slurm3/log/tri.tied2.acc.3.log"
  [ ! -e "$W/slurm3/log/tri.tied2.acc.4.log" ]
  for f in mono/final/hmmdefs tri/hmm2/stats tri/trees tri/tiedlist tri/final/hmmdefs tri/dur/tied/durations.mmf; do
    cmp "$W/local1/$f" "$W/local3/$f" || fail "$f: 1 and 3 local jobs differ"
    cmp "$W/local1/$f" "$W/slurm3/$f" || fail "$f: local and Slurm differ"
  done
}

@test "a job that exits non-zero fails the stage, naming its log; nothing after it runs" {
  "$R/run.sh" --corpus "$W/corpus" --exp "$W/broken" --nj 3 --cmd "$slurm_cmd" --iters 1 --stage 1 --stop-stage 2 2> /dev/null
  # one utterance of the third part cut short: the third accumulator job of the first triphone pass fails
  bad=$(tail -1 "$W/broken/feats/train/feats.scp")
  head -c 100 "$bad" > "$bad.short" && mv "$bad.short" "$bad"
  run "$R/run.sh" --corpus "$W/corpus" --exp "$W/broken" --nj 3 --cmd "$slurm_cmd" --iters 1 --stage 3 --stop-stage 3
  assert_failure 1
  assert_output --partial "step 'tri.rest1.acc' failed"
  assert_output --partial "1 of 3 jobs failed; see $W/broken/log/tri.rest1.acc.3.log"
  grep -q '^# Ended (code 1)' "$W/broken/log/tri.rest1.acc.3.log"
  grep -q 'truncated' "$W/broken/log/tri.rest1.acc.3.log"
  [ ! -e "$W/broken/log/tri.rest1.log" ]   # the merge did not run, nor anything after it
  [ ! -e "$W/broken/log/tri.rest2.acc.log" ]
}

@test "a job killed by scancel fails, naming its log" {
  "$RJ" --backend slurm --poll 0.2 JOB=1:2 "$T/log/k.JOB.log" bash -c 'sleep JOB; [ JOB = 1 ] || sleep 60' 2> "$T/err" &
  waiter=$!
  for _ in $(seq 100); do [ -e "$T/log/q/k.x.status/1" ] && break; sleep 0.2; done
  [ -e "$T/log/q/k.x.status/1" ] || fail "the first job never finished"
  scancel --name k   # the job's name: its log's, JOB taken out
  status=0
  wait "$waiter" || status=$?
  [ "$status" -eq 1 ] || fail "the wrapper exited $status"
  grep -q "1 of 2 jobs failed; see $T/log/k.2.log" "$T/err" || fail "$(cat "$T/err")"
}

@test "a rerun over the status files of a run that succeeded still sees the job that now fails" {
  "$RJ" --backend slurm --poll 0.2 JOB=1:3 "$T/log/r.JOB.log" true
  [ "$(cat "$T/log/q/r.x.status/2")" = 0 ]
  run --separate-stderr "$RJ" --backend slurm --poll 0.2 JOB=1:3 "$T/log/r.JOB.log" bash -c '[ JOB != 2 ]'
  assert_failure 1
  [[ "$stderr" == *"1 of 3 jobs failed; see $T/log/r.2.log"* ]]
}

@test "sbatch refusing the jobs (no such partition) is an error, never success" {
  run --separate-stderr "$RJ" --backend slurm --partition nonesuch JOB=1:2 "$T/log/p.JOB.log" true
  assert_failure 1
  [[ "$stderr" == *"sbatch refused the jobs of $T/log/p.JOB.log"*"nvalid partition"* ]]
  [ ! -e "$T/log/p.1.log" ]
}

@test "--max-jobs-run and resources reach sbatch: two of four at once, each with its CPUs and memory" {
  run "$RJ" --backend slurm --poll 0.2 --max-jobs-run 2 --num-threads 1 --mem 100M --time 5 JOB=1:4 "$T/log/m.JOB.log" \
    bash -c 'date +%s.%N; echo "cpus $SLURM_CPUS_PER_TASK mem $SLURM_MEM_PER_NODE"; sleep 1; date +%s.%N'
  assert_success
  grep -q '^cpus 1 mem 100$' "$T/log/m.1.log"
  for j in 1 2 3 4; do grep -E '^[0-9]+\.[0-9]+$' "$T/log/m.$j.log" | sed -n '1s/$/ 1/p; 2s/$/ -1/p'; done | sort -g > "$T/events"
  run awk '{ n += $2; if (n > most) most = n } END { print most }' "$T/events"
  [ "$output" -le 2 ]
}
# SPDX-License-Identifier: GPL-3.0-or-later
