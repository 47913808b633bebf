#!/usr/bin/env bats
# recipes/mandarin/local/make_corpus.sh: the virtual speaker's corpus, small.

load test_helper

MAKE="$GLOSSA_SOURCE/recipes/mandarin/local/make_corpus.sh"


@test "a small corpus builds: layout, split, labels match audio, EMA frames match labels" {
  "$MAKE" --limit 6 "$T/c"
  for d in wav lab ema; do [ "$(ls "$T/c/$d" | wc -l)" -eq 6 ]; done
  [ "$(cat "$T/c/train.list" "$T/c/test.list" | sort -u | wc -l)" -eq 6 ]
  [ "$(wc -l < "$T/c/test.list")" -eq 1 ]
  grep -q SYNTHETIC "$T/c/README.md"
  for id in $(cut -f1 "$T/c/prompts.tsv"); do
    end=$(tail -1 "$T/c/lab/$id.lab" | cut -d' ' -f2)
    audio=$(( $(wav_samples "$T/c/wav/$id.wav") * 625 ))
    [ $(( end - audio )) -le 100000 ] && [ $(( audio - end )) -le 100000 ]     # 10 ms
    frames=$(grep -vc -e '^#' -e '^time' "$T/c/ema/$id.tsv")
    [ "$frames" -eq $(( (end + 25000) / 50000 )) ]
    head -1 "$T/c/ema/$id.tsv" | grep -q SYNTHETIC
  done
}

@test "the same seed gives the same bytes; another seed other tracks" {
  "$MAKE" --limit 2 --nj 1 "$T/a"
  "$MAKE" --limit 2 --nj 2 "$T/b"
  diff -r "$T/a/wav" "$T/b/wav"
  diff -r "$T/a/lab" "$T/b/lab"
  diff -r "$T/a/ema" "$T/b/ema"
  "$MAKE" --limit 2 --seed 2 "$T/c"
  ! diff -q "$T/a/ema/cmn_0001.tsv" "$T/c/ema/cmn_0001.tsv" >/dev/null
}

@test "the full split is 360/20, evenly spread, every 19th" {
  "$MAKE" --limit 380 --nj 2 "$T/full" 2> "$T/log"
  [ "$(wc -l < "$T/full/train.list")" -eq 360 ]
  [ "$(wc -l < "$T/full/test.list")" -eq 20 ]
  run head -2 "$T/full/test.list"
  assert_output $'cmn_0010\ncmn_0029'
  grep -q "380 utterances (360 train, 20 test)" "$T/log"
}

@test "the virtual speaker moves like real tongues: speeds and ranges inside the real corpora's" {
  need_data
  "$MAKE" --limit 20 "$T/c"
  for f in "$T"/c/ema/*.tsv; do ema2feat --corpus glossa --raw "$f" "$T/$(basename "$f" .tsv).syn" 2>/dev/null; done
  trackstats -r 200 -d 18 "$T"/*.syn > "$T/syn.tsv"
  for c in haskins:mat xrmb:txy mocha:ema; do
    for f in "$EMA/${c%%:*}"/*."${c#*:}"; do ema2feat --corpus "${c%%:*}" -r 200 --raw "$f" "$T/$(basename "$f").real" 2>/dev/null; done
  done
  trackstats -r 200 -d 18 "$T"/*.real > "$T/real.tsv"
  # per channel sd within [0.4, 1.6] x the real; 95th percentile speed of each sensor within [0.5, 1.5] x
  paste "$T/syn.tsv" "$T/real.tsv" | awk -F'\t' 'NR > 1 {
      r = $4 / $13; if (r < 0.4 || r > 1.6) { print $2 " sd ratio " r; bad = 1 }
      if ($9 != "nan") { s = $9 / $18; if (s < 0.5 || s > 1.5) { print $2 " speed ratio " s; bad = 1 } } }
      END { exit bad }'
}
# SPDX-License-Identifier: GPL-3.0-or-later
