#!/usr/bin/env bats
# recipes/utils/run_jobs.sh, local backend: Kaldi's log header and footer, JOB replaced,
# failures named, --max-jobs-run honoured, no stale status from an earlier run.

load test_helper

RJ="$GLOSSA_SOURCE/recipes/utils/run_jobs.sh"

@test "each job's log: the command, host and start, its output, the exit status and end" {
  run "$RJ" JOB=1:3 "$T/log/a.JOB.log" bash -c 'echo "I am JOB"'
  assert_success
  for j in 1 2 3; do
    run cat "$T/log/a.$j.log"
    assert_line --index 0 "# bash -c echo\\ \\\"I\\ am\\ $j\\\""
    assert_line --index 1 --regexp '^# Running on .+'
    assert_line --index 2 --regexp '^# Started at '
    assert_line --index 4 "I am $j"
    assert_line --regexp '^# Ended \(code 0\) at .*, elapsed time [0-9]+ seconds$'
  done
  # one job: no JOB=1:N
  run "$RJ" "$T/log/one.log" echo alone
  assert_success
  grep -qx alone "$T/log/one.log"
}

@test "a failed job fails the whole, naming its log; the others still run" {
  run --separate-stderr "$RJ" JOB=1:4 "$T/log/f.JOB.log" bash -c '[ JOB != 3 ] && touch '"$T"'/ran.JOB'
  assert_failure 1
  [[ "$stderr" == *"1 of 4 jobs failed; see $T/log/f.3.log"* ]]
  grep -q '^# Ended (code 1)' "$T/log/f.3.log"
  [ -e "$T/ran.1" ] && [ -e "$T/ran.2" ] && [ -e "$T/ran.4" ]
}

@test "--max-jobs-run 2: never more than two at once, and two do run together" {
  run "$RJ" --max-jobs-run 2 JOB=1:6 "$T/log/m.JOB.log" bash -c 'date +%s.%N; sleep 0.5; date +%s.%N'
  assert_success
  # every job's start and end (the first and last times it printed), then the most running at once
  for j in $(seq 6); do grep -E '^[0-9]+\.[0-9]+$' "$T/log/m.$j.log" | sed -n '1s/$/ 1/p; 2s/$/ -1/p'; done | sort -g > "$T/events"
  run awk '{ n += $2; if (n > most) most = n } END { print most }' "$T/events"
  assert_output 2
}

@test "a rerun over the status files of a run that succeeded still sees the job that now fails" {
  "$RJ" JOB=1:3 "$T/log/r.JOB.log" true
  run --separate-stderr "$RJ" JOB=1:3 "$T/log/r.JOB.log" bash -c '[ JOB != 2 ]'
  assert_failure 1
  [[ "$stderr" == *"see $T/log/r.2.log"* ]]
}

@test "usage errors exit 2" {
  run "$RJ" JOB=1:x "$T/l" true
  assert_failure 2
  run "$RJ" --backend grid JOB=1:2 "$T/l" true
  assert_failure 2
  run "$RJ" --frobnicate JOB=1:2 "$T/l" true
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
