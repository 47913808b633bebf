#!/usr/bin/env bats
# lab2bigram against HTK 3.4.1's HLStats -b -o: the bigram of the HTK interchange corpus's
# monophone labels is HLStats' file byte for byte ($DATA/htk-written/recognition/bigram); the
# estimate's rules on small transcriptions; bad input.

load test_helper
load hmm_helper

@test "the interchange corpus's bigram is HLStats' file, byte for byte" {
  htk_full_corpus "$BATS_FILE_TMPDIR/corpus"
  R="$DATA/htk-written/recognition"
  [ -f "$R/bigram" ] || skip "no $R"
  cd "$BATS_FILE_TMPDIR/corpus"
  run --separate-stderr lab2bigram -b "$T/bigram" monolist mono.mlf
  assert_success
  [[ "$stderr" == *"360 transcriptions, 63 words, 1088 bigrams"* ]]
  cmp "$T/bigram" "$R/bigram"
}

@test "small counts: discount, back-off weights, floors, the threshold, the start and end labels" {
  printf 'a\nb\n' > "$T/list"
  printf '#!MLF!#\n"*/1.lab"\na\nb\na\n.\n"*/2.lab"\n!ENTER\na\n!EXIT\n.\n' > "$T/in.mlf"
  run lab2bigram -b "$T/bg" "$T/list" "$T/in.mlf"
  assert_success
  # counts: !ENTER 2, a 3, b 1, !EXIT 2 (unigram total 6, !ENTER's 0): log10(3/6) = -0.3010
  run cat "$T/bg"
  assert_line 'ngram 1=4'
  assert_line 'ngram 2=4'
  assert_line -p $'-0.3010\ta\t'
  assert_line -p $'-99.999\t!ENTER\t'
  # !ENTER a twice: (2 - 0.5) / 2 = 0.75, log10 -0.1249
  assert_line $'-0.1249\t!ENTER a'
  # after a: b once, !EXIT twice (3 in all): b (1 - 0.5) / 3, !EXIT (2 - 0.5) / 3
  assert_line $'-0.7782\ta b'
  assert_line $'-0.3010\ta !EXIT'
  # -t 1: a bigram seen once is left to the back-off
  run lab2bigram -t 1 -b "$T/bg1" "$T/list" "$T/in.mlf"
  run grep -c $'\ta b$' "$T/bg1"
  assert_output 0
  # -s: other start and end labels; one label for both is refused
  printf 'sil\na\nb\n' > "$T/list2"
  printf '#!MLF!#\n"*/1.lab"\nsil\na\nb\nsil\n.\n' > "$T/s.mlf"
  run lab2bigram -s sil sil -b "$T/bg2" "$T/list2" "$T/s.mlf"
  assert_failure 1
  printf 'S\na\nb\nE\n' > "$T/list3"
  printf '#!MLF!#\n"*/1.lab"\nS\na\nb\nE\n.\n' > "$T/s3.mlf"
  run lab2bigram -s S E -b "$T/bg3" "$T/list3" "$T/s3.mlf"
  assert_success
  run cat "$T/bg3"
  # S a once of once: (1 - 0.5) / 1
  assert_line $'-0.3010\tS a'
  assert_line $'-0.4771\tb\t-0.1249'
}

@test "bad input: one line, exit 1, nothing written; usage errors exit 2" {
  printf 'a\n' > "$T/list"
  printf '#!MLF!#\n"*/1.lab"\na\n' > "$T/bad.mlf"
  run --separate-stderr lab2bigram -b "$T/bg" "$T/list" "$T/bad.mlf"
  assert_bad_input "$T/bg" "bad.mlf: line 3: transcription for \"*/1.lab\" is not ended by a '.' line"
  run --separate-stderr lab2bigram -b "$T/bg" "$T/nolist" "$T/bad.mlf"
  assert_failure 1
  [ ! -e "$T/bg" ]
  run --separate-stderr lab2bigram "$T/list" "$T/bad.mlf"
  assert_failure 2
  run --separate-stderr lab2bigram -t 101 -b "$T/bg" "$T/list" "$T/bad.mlf"
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
