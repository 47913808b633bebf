#!/usr/bin/env bats
# pinyin2wav: tone-numbered pinyin through libespeak-ng to 16 kHz speech and initial/final labels.

load test_helper

LEX="$GLOSSA_SOURCE/recipes/mandarin/conf/lexicon"

wav_rate() { perl -e 'open F, $ARGV[0]; binmode F; read F, $h, 28; print unpack("V", substr($h, 24, 4)), "\n"' "$1"; }

@test "a couplet: 16 kHz mono, labels cover the audio exactly, initials and finals from the lexicon" {
  pinyin2wav -l "$LEX" "lan2 ye4 chun1 wei1 rui2 , gui4 hua2 qiu1 jiao3 jie2 ." "$T/a.wav" "$T/a.lab"
  [ "$(wav_rate "$T/a.wav")" -eq 16000 ]
  n=$(wav_samples "$T/a.wav")
  end=$(tail -1 "$T/a.lab" | cut -d' ' -f2)
  [ "$end" -eq $((n * 625)) ]     # 625 x 100 ns = one sample at 16 kHz: within 10 ms, exactly
  run awk '{ print $3 }' "$T/a.lab"
  assert_output "$(printf '%s\n' sil l an ie ch uen uei r uei sp g uei h ua q iou j iao j ie sil)"
  # contiguous, every label longer than 10 ms
  awk 'NR > 1 && $1 != e { exit 1 } { e = $2; if ($2 - $1 < 100000) exit 1 }' "$T/a.lab"
  grep -a -q "SYNTHETIC speech" "$T/a.wav"
}

@test "zero initials, apical vowels and u-umlaut follow the paper's phone set" {
  pinyin2wav -l "$LEX" "yi1 wu3 zhi1 zi4 lv4 yuan2 er4 ." "$T/a.wav" "$T/a.lab"
  run awk '{ print $3 }' "$T/a.lab"
  assert_output "$(printf '%s\n' sil i u zh ix z iy l v van er sil)"
}

@test "prompts file in, one WAV and label file per prompt; the same seed gives the same bytes" {
  printf 'u1\t你好。\tni3 hao3 .\n# comment\nu2\tzai4 jian4 .\n' > "$T/p.tsv"
  pinyin2wav -l "$LEX" --prompts "$T/p.tsv" --wav-dir "$T/w" --lab-dir "$T/l"
  [ -s "$T/w/u1.wav" ] && [ -s "$T/w/u2.wav" ] && [ -s "$T/l/u1.lab" ] && [ -s "$T/l/u2.lab" ]
  pinyin2wav -l "$LEX" --prompts "$T/p.tsv" --wav-dir "$T/w2" --lab-dir "$T/l2"
  cmp "$T/w/u1.wav" "$T/w2/u1.wav"
  cmp "$T/l/u2.lab" "$T/l2/u2.lab"
  pinyin2wav -l "$LEX" --seed 9 --prompts "$T/p.tsv" --wav-dir "$T/w3" --lab-dir "$T/l3"
  ! cmp -s "$T/l/u1.lab" "$T/l3/u1.lab"   # the speaking rate varies with the seed
}

@test "bad input: unknown syllable, missing tone, nothing to say, bad prompt line" {
  mkdir "$T/o"
  run --separate-stderr pinyin2wav -l "$LEX" "ni3 hoa3 ." "$T/o/a.wav" "$T/o/a.lab"
  assert_bad_input "$T/o/a.wav" "pinyin: syllable 'hoa3': not in the lexicon"
  [ ! -e "$T/o/a.lab" ]
  run --separate-stderr pinyin2wav -l "$LEX" "ni hao3" "$T/o/a.wav" "$T/o/a.lab"
  assert_bad_input "$T/o/a.wav" "syllable 'ni': expected pinyin with a tone digit 1-5"
  run --separate-stderr pinyin2wav -l "$LEX" ", ." "$T/o/a.wav" "$T/o/a.lab"
  assert_bad_input "$T/o/a.wav" "no syllables to speak"
  printf 'only-an-id\n' > "$T/p.tsv"
  run --separate-stderr pinyin2wav -l "$LEX" --prompts "$T/p.tsv" --wav-dir "$T/o" --lab-dir "$T/o"
  assert_bad_input "$T/o/only-an-id.wav" "p.tsv: line 1: expected 'id <TAB> [characters <TAB>] pinyin'"
  run pinyin2wav "ni3 hao3" "$T/o/a.wav" "$T/o/a.lab"
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
