#!/usr/bin/env bats
# htsvoice: a system exported as an HTS voice, read back by Debian's hts_engine API 1.10
# (tests/support/hts_engine_generate.c), gives mlpg's state durations frame for frame and its
# trajectory within 1e-4 — untimed, with its phoneme alignment, and at another speaking rate.
# The recipe's triphone voice (with trees) is checked in recipe_mandarin.bats.

load test_helper
load hmm_helper

setup_file() {
  command -v hts_engine_generate > /dev/null || return 0  # the test below says so
  make_hmm_data
  W="$BATS_FILE_TMPDIR/win"
  mkdir -p "$W"
  printf '1 1.0\n' > "$W/1"
  printf '3 -0.5 0.0 0.5\n' > "$W/2"
  printf '3 1.0 -2.0 1.0\n' > "$W/3"
  hmmalign -f -H "$D/truth.mmf" -I "$D/train.mlf" -i "$BATS_FILE_TMPDIR/states.mlf" -S "$D/train.scp" "$D/list" 2> /dev/null
  hmmdur -I "$BATS_FILE_TMPDIR/states.mlf" -M "$BATS_FILE_TMPDIR/dur" 2> /dev/null
}

setup() {
  T="$BATS_TEST_TMPDIR"
  D="$BATS_FILE_TMPDIR/data" W="$BATS_FILE_TMPDIR/win" DUR="$BATS_FILE_TMPDIR/dur/durations.mmf"
  command -v hts_engine_generate > /dev/null || fail "hts_engine_generate was not built: no hts_engine API (make deps installs libhtsengine-dev)"
}

# same_as_mlpg HTS-OPTIONS -- MLPG-OPTIONS -- LABEL: hts_engine and mlpg on one label
same_as_mlpg() {
  local hts=() mlpg=()
  while [ "$1" != "--" ]; do hts+=("$1"); shift; done
  shift
  while [ "$1" != "--" ]; do mlpg+=("$1"); shift; done
  shift
  hts_engine_generate "${hts[@]}" "$T/voice.htsvoice" "$1" "$T/hts.f32" "$T/hts.st"
  mlpg -H "$D/truth.mmf" --dur-mmf "$DUR" -w "$W/1" -w "$W/2" -w "$W/3" "${mlpg[@]}" --state-labels "$T/glossa.st" -o "$T/glossa.f32" "$1"
  diff <(awk '{ print $2 - $1, $3 }' "$T/hts.st") <(awk '{ print $2 - $1, $3 }' "$T/glossa.st") || fail "state durations differ"
  aeq -a 1e-4 "$T/hts.f32" "$T/glossa.f32" > /dev/null || fail "$(aeq -a 1e-4 "$T/hts.f32" "$T/glossa.f32" 2>&1)"
}

@test "a monophone voice: hts_engine chooses mlpg's state durations and generates its trajectory" {
  htsvoice -H "$D/truth.mmf" --dur-mmf "$DUR" -w "$W/1" -w "$W/2" -w "$W/3" -o "$T/voice.htsvoice" 2> "$T/err"
  grep -q "wrote $T/voice.htsvoice" "$T/err"
  head -c 10 "$T/voice.htsvoice" | grep -q '^\[GLOBAL\]'
  grep -aq '^VECTOR_LENGTH\[EMA\]:1$' "$T/voice.htsvoice"  # 3 dimensions = 1 static x 3 windows
  printf 'sil\np2\np3\np2\np4\nsil\n' > "$T/u.lab"
  same_as_mlpg -- -- "$T/u.lab"
  same_as_mlpg -r 1.7 -- --rate 1.7 -- "$T/u.lab"
  # timed: the phoneme alignment; a phone shorter than its states (2 frames: one a state, and
  # the next phone starts later) and one with no time (ends where the next starts: no frames)
  printf '0 1500000 sil\n1500000 1600000 p2\n1600000 5200000 p3\n5200000 7000000 p2\np4\n7000000 9050000 sil\n' > "$T/t.lab"
  same_as_mlpg -a -- -- "$T/t.lab"
  [ "$(awk '$3 ~ /^p2\[/ { n++ } $3 ~ /^p2\[/ && n <= 5 { s += $2 - $1 } END { print s }' "$T/hts.st")" -eq 250000 ]
  [ "$(awk '$3 ~ /^p4\[/ { s += $2 - $1 } END { print s }' "$T/hts.st")" -eq 250000 ]
}

@test "bad input: one-line errors naming the file, nothing written; usage errors exit 2" {
  run --separate-stderr htsvoice -H "$D/truth.mmf" --dur-mmf "$D/truth.mmf" -w "$W/1" -w "$W/2" -w "$W/3" -o "$T/v.htsvoice"
  assert_failure 1
  [[ "$stderr" == *"$D/truth.mmf"*"duration models of 3 states for models of 5"* ]] || fail "$stderr"
  [ ! -e "$T/v.htsvoice" ]
  run --separate-stderr htsvoice -H "$D/truth.mmf" --dur-mmf "$DUR" -w "$W/1" -w "$W/2" -o "$T/v.htsvoice"
  assert_failure 1
  [[ "$stderr" == *"vector size 3 does not split into 2 windows"* ]] || fail "$stderr"
  printf 'QS "L-p2" { "p2-*" }\n\np3[3]\n{\n 0 "L-p2" "no_such_state" "p3_s3_1"\n}\n' > "$T/trees"
  run --separate-stderr htsvoice -H "$D/truth.mmf" --tree "$T/trees" --dur-mmf "$DUR" -w "$W/1" -w "$W/2" -w "$W/3" -o "$T/v.htsvoice"
  assert_failure 1
  [[ "$stderr" == *"tree leaf 'no_such_state' is not a state (~s) of the models"* ]] || fail "$stderr"
  printf 'p2-p3+p4 p3\n' > "$T/list"
  run --separate-stderr htsvoice -H "$D/truth.mmf" --list "$T/list" --dur-mmf "$DUR" -w "$W/1" -w "$W/2" -w "$W/3" -o "$T/v.htsvoice"
  assert_failure 1
  [[ "$stderr" == *"'p2-p3+p4' state 2: no tree covers it; give the trees (--tree) that do"* ]] || fail "$stderr"
  [ ! -e "$T/v.htsvoice" ]
  run htsvoice -H "$D/truth.mmf" --dur-mmf "$DUR" -w "$W/1"
  assert_failure 2
  run htsvoice -H "$D/truth.mmf" --tree "$T/trees" --list "$T/list" --dur-mmf "$DUR" -w "$W/1" -o "$T/v.htsvoice"
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
