#!/usr/bin/env bats
# The recipe on a real Grid Engine: a one-node cell brought up for this file (sge_helper.bash)
# trains the same models, byte for byte, as a local run; and the job wrapper's Grid Engine
# backend fails, naming the failed job's log, when a job exits non-zero, is deleted with qdel
# (for which qsub -sync still reports success), was fine in an earlier run whose status files
# are still there, or is refused.

load test_helper
load sge_helper

R="$GLOSSA_SOURCE/recipes/mandarin"
RJ="$GLOSSA_SOURCE/recipes/utils/run_jobs.sh"

setup_file() {
  export W="$BATS_FILE_TMPDIR"
  sge_up "$W/sge"
  "$R/local/make_corpus.sh" --limit 36 "$W/corpus" 2>/dev/null
}

teardown_file() { sge_down "$BATS_FILE_TMPDIR/sge"; }

sge_cmd="$RJ --backend sge"

train() {  # train EXP NJ [CMD]: the recipe's features and monophones
  "$R/run.sh" --corpus "$W/corpus" --exp "$1" --nj "$2" ${3:+--cmd "$3"} --iters 2 --stage 1 --stop-stage 2 2> "$1.log" ||
    { tail -20 "$1.log"; return 1; }
}

@test "training through Grid Engine with 3 jobs gives the bytes of a local run" {
  train "$W/local3" 3
  train "$W/sge3" 3 "$sge_cmd"
  grep -q '^# Running on ' "$W/sge3/log/mono.rest2.acc.3.log"
  [ ! -e "$W/sge3/log/mono.rest2.acc.4.log" ]
  for f in mono/final/hmmdefs mono/dur/durations.mmf; do
    [ -e "$W/local3/$f" ] || continue
    cmp "$W/local3/$f" "$W/sge3/$f" || fail "$f: local and Grid Engine differ"
  done
  cmp "$W/local3/mono/final/hmmdefs" "$W/sge3/mono/final/hmmdefs"
}

@test "a job that exits non-zero fails, naming its log" {
  run --separate-stderr "$RJ" --backend sge JOB=1:3 "$T/log/f.JOB.log" bash -c 'echo job JOB; [ JOB != 3 ]'
  assert_failure 1
  [[ "$stderr" == *"1 of 3 jobs failed; see $T/log/f.3.log"* ]] || fail "$stderr"
  grep -q '^# Ended (code 1)' "$T/log/f.3.log"
  grep -q '^job 1$' "$T/log/f.1.log"
}

@test "a task deleted with qdel fails, though qsub -sync reports success for it" {
  "$RJ" --backend sge JOB=1:2 "$T/log/k.JOB.log" bash -c 'sleep JOB; [ JOB = 1 ] || sleep 60' 2> "$T/err" &
  waiter=$!
  for _ in $(seq 200); do [ -e "$T/log/q/k.x.status/1" ] && break; sleep 0.1; done
  [ -e "$T/log/q/k.x.status/1" ] || fail "the first job never finished"
  for _ in $(seq 100); do qstat -s r | grep -q ' k ' && break; sleep 0.1; done
  qdel "$(qstat | awk '$3 == "k" { print $1; exit }')" > /dev/null
  status=0
  wait "$waiter" || status=$?
  [ "$status" -eq 1 ] || fail "the wrapper exited $status"
  grep -q "1 of 2 jobs failed; see $T/log/k.2.log" "$T/err" || fail "$(cat "$T/err")"
  # what the scheduler said of the deleted task: success
  [ "$(cat "$T/log/q/k.x.status/qsub.rc")" = 0 ] || fail "qsub exited $(cat "$T/log/q/k.x.status/qsub.rc"): $(cat "$T/log/q/k.x.status/qsub.out")"
}

@test "a rerun over the status files of a run that succeeded still sees the job that now fails" {
  "$RJ" --backend sge JOB=1:3 "$T/log/r.JOB.log" true
  [ "$(cat "$T/log/q/r.x.status/2")" = 0 ]
  run --separate-stderr "$RJ" --backend sge JOB=1:3 "$T/log/r.JOB.log" bash -c '[ JOB != 2 ]'
  assert_failure 1
  [[ "$stderr" == *"1 of 3 jobs failed; see $T/log/r.2.log"* ]]
}

@test "qsub refusing the jobs (no such queue) is an error, never success" {
  run --separate-stderr "$RJ" --backend sge --partition nonesuch.q JOB=1:2 "$T/log/p.JOB.log" true
  assert_failure 1
  [[ "$stderr" == *"qsub refused the jobs of $T/log/p.JOB.log"*"nonesuch.q"* ]] || fail "$stderr"
  [ ! -e "$T/log/p.1.log" ]
}

@test "--max-jobs-run reaches qsub (-tc): two of four at once; a time limit is taken" {
  run "$RJ" --backend sge --max-jobs-run 2 --time 0:05:00 JOB=1:4 "$T/log/m.JOB.log" bash -c 'date +%s.%N; sleep 1; date +%s.%N'
  assert_success
  for j in 1 2 3 4; do grep -E '^[0-9]+\.[0-9]+$' "$T/log/m.$j.log" | sed -n '1s/$/ 1/p; 2s/$/ -1/p'; done | sort -g > "$T/events"
  run awk '{ n += $2; if (n > most) most = n } END { print most }' "$T/events"
  [ "$output" -le 2 ]
}
# SPDX-License-Identifier: GPL-3.0-or-later
