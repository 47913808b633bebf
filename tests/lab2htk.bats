#!/usr/bin/env bats
# lab2htk: the label files real corpora ship, to HTK labels and MLFs.

load test_helper

@test "MOCHA seconds become 100 ns units" {
  need_data
  lab2htk "$EMA/mocha/fsew0_001.lab" "$T/m.lab"
  run head -3 "$T/m.lab"
  assert_output $'0 2500000 sil\n2500000 2800000 breath\n2800000 3500000 sil'
  [ "$(wc -l < "$T/m.lab")" -eq "$(grep -c . "$EMA/mocha/fsew0_001.lab")" ]
}

@test "a label past the end of the features is an error; --clip cuts it to the end" {
  need_data
  ema2feat --corpus mocha "$EMA/mocha/fsew0_001.ema" "$T/m.htk"
  mkdir "$T/o"
  run --separate-stderr lab2htk --features "$T/m.htk" "$EMA/mocha/fsew0_001.lab" "$T/o/m.lab"
  assert_bad_input "$T/o/m.lab" "fsew0_001.lab: label 18: label 'sil' ends at 2.2000 s, past the end of the features"
  lab2htk --features "$T/m.htk" --clip "$EMA/mocha/fsew0_001.lab" "$T/m.lab"
  run tail -1 "$T/m.lab"
  assert_output "16700000 $((386 * 50000)) sil"
}

@test "HTK labels pass through unchanged, XRMB seconds convert, all into one MLF" {
  need_data
  lab2htk "$EMA/haskins/F01_B01_S01_R01_N.lab" "$T/h.lab"
  cmp "$T/h.lab" "$EMA/haskins/F01_B01_S01_R01_N.lab"
  run lab2htk -i "$T/all.mlf" "$EMA"/haskins/*.lab "$EMA/xrmb/jw11_tp005.lab"
  assert_success
  assert_output --partial "Done 5 files, 0 with errors"
  run head -3 "$T/all.mlf"
  assert_output $'#!MLF!#\n"*/F01_B01_S01_R01_F.lab"\n0 2000000 sp'
  grep -A1 '"\*/jw11_tp005.lab"' "$T/all.mlf" | tail -1 | grep -qx '0 7520000 sil'
  [ "$(grep -cx '\.' "$T/all.mlf")" -eq 5 ]
}

@test "every Haskins label file fits its features" {
  need_data
  for f in "$EMA"/haskins/*.tsv; do
    u=$(basename "$f" .tsv)
    ema2feat --corpus haskins "$f" "$T/$u.htk"
  done
  run lab2htk -i "$T/h.mlf" --feature-dir "$T" "$EMA"/haskins/*.lab
  assert_success
}

@test "TextGrid tiers, empty intervals and a phone map with merging" {
  cat > "$T/u.TextGrid" <<'TG'
File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0
xmax = 1.0
tiers? <exists>
size = 2
item []:
    item [1]:
        class = "IntervalTier"
        name = "words"
        xmin = 0
        xmax = 1.0
        intervals: size = 1
        intervals [1]:
            xmin = 0
            xmax = 1.0
            text = "nihao"
    item [2]:
        class = "IntervalTier"
        name = "phones"
        xmin = 0
        xmax = 1.0
        intervals: size = 4
        intervals [1]:
            xmin = 0
            xmax = 0.25
            text = ""
        intervals [2]:
            xmin = 0.25
            xmax = 0.5
            text = "br"
        intervals [3]:
            xmin = 0.5
            xmax = 0.75
            text = "n"
        intervals [4]:
            xmin = 0.75
            xmax = 1.0
            text = "i3"
TG
  lab2htk "$T/u.TextGrid" "$T/u.lab"
  run cat "$T/u.lab"
  assert_output $'0 2500000 sil\n2500000 5000000 br\n5000000 7500000 n\n7500000 10000000 i3'
  printf 'br sil\ni3 i\n' > "$T/map"
  lab2htk --map "$T/map" --merge "$T/u.TextGrid" "$T/v.lab"
  run cat "$T/v.lab"
  assert_output $'0 5000000 sil\n5000000 7500000 n\n7500000 10000000 i'
  lab2htk --tier words "$T/u.TextGrid" "$T/w.lab"
  run cat "$T/w.lab"
  assert_output "0 10000000 nihao"
  mkdir "$T/o"
  printf 'br sil\ni3 i\nsil sil\n' > "$T/map"
  run --separate-stderr lab2htk --map "$T/map" --strict-map "$T/u.TextGrid" "$T/o/x.lab"
  assert_bad_input "$T/o/x.lab" "label 3: phone 'n' is not in the map"
  run --separate-stderr lab2htk --tier tones "$T/u.TextGrid" "$T/o/x.lab"
  assert_bad_input "$T/o/x.lab" "no tier named 'tones' (tiers: words, phones)"
}

@test "bad label files: one line naming file and line, exit 1" {
  mkdir "$T/o"
  printf '0 0.1 a\n0.1 x b\n' > "$T/bad.lab"
  run --separate-stderr lab2htk "$T/bad.lab" "$T/o/x.lab"
  assert_bad_input "$T/o/x.lab" "bad.lab: line 2: expected start and end times in seconds"
  printf '0 0.2 a\n0.3 0.1 b\n' > "$T/rev.lab"
  run --separate-stderr lab2htk "$T/rev.lab" "$T/o/x.lab"
  assert_bad_input "$T/o/x.lab" "rev.lab: line 2: label ends before it starts"
  : > "$T/empty.lab"
  run --separate-stderr lab2htk "$T/empty.lab" "$T/o/x.lab"
  assert_bad_input "$T/o/x.lab" "empty.lab: no labels"
}

@test "usage errors exit 2" {
  run lab2htk
  assert_failure 2
  run lab2htk a.lab
  assert_failure 2
  run lab2htk --format nonsense a b
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
