#!/usr/bin/env bats
# recipes/steps/make_ema_feats.sh: a corpus folder to features, an HTK script file and an MLF.

load test_helper

step="$GLOSSA_SOURCE/recipes/steps/make_ema_feats.sh"

haskins_data() {
  mkdir -p "$T/data"
  for f in "$EMA"/haskins/*.tsv; do u=$(basename "$f" .tsv); echo "$u $f"; done > "$T/data/ema.scp"
  for f in "$EMA"/haskins/*.lab; do u=$(basename "$f" .lab); echo "$u $f"; done > "$T/data/labels.scp"
}

@test "four Haskins utterances in two jobs: features, script file, MLF, logs" {
  need_data
  haskins_data
  run "$step" --corpus haskins --nj 2 "$T/data" "$T/feat"
  assert_success
  [ "$(wc -l < "$T/feat/feats.scp")" -eq 4 ]
  while read -r f; do [ -s "$f" ]; done < "$T/feat/feats.scp"
  [ "$(grep -c '^"\*/' "$T/feat/labels.mlf")" -eq 4 ]
  ls "$T/feat/log/ema2feat.1.log" "$T/feat/log/ema2feat.2.log" "$T/feat/log/lab2htk.log"
  # Same features as one ema2feat call.
  ema2feat --corpus haskins "$EMA/haskins/M04_B02_S44_R01_N.tsv" "$T/one.htk"
  cmp "$T/one.htk" "$T/feat/M04_B02_S44_R01_N.htk"
}

@test "training statistics are written once and applied to another set" {
  need_data
  haskins_data
  "$step" --corpus haskins --train --stats "$T/stats" "$T/data" "$T/train"
  [ -s "$T/stats" ]
  "$step" --corpus haskins --stats "$T/stats" --nj 3 "$T/data" "$T/test"
  cmp "$T/train/F01_B01_S01_R01_N.htk" "$T/test/F01_B01_S01_R01_N.htk"
}

@test "a failing utterance names the log to read" {
  need_data
  haskins_data
  printf 'time_s,TT_x\n0,1\n' > "$T/bad.csv"
  echo "bad $T/bad.csv" >> "$T/data/ema.scp"
  run "$step" --corpus haskins --nj 2 "$T/data" "$T/feat"
  assert_failure 1
  assert_output --partial "ema2feat failed (1 files with errors); see $T/feat/log/ema2feat.*.log"
}

@test "usage" {
  run "$step"
  assert_failure 2
  run "$step" --nj 0 a b
  assert_failure 2
  run "$step" a b
  assert_failure 1
  assert_output --partial "a/ema.scp: missing or empty"
}
# SPDX-License-Identifier: GPL-3.0-or-later
