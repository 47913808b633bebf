#!/usr/bin/env bats
# ema2feat: real corpora in, HTK features out; SPTK's delta as the reference for eq. 1-2.

load test_helper

statics_window() { echo "1 1.0" > "$T/win1"; }

# Deltas of our own statics by SPTK, compared with our full output.
compare_with_sptk_delta() {  # args: ema2feat input options...
  statics_window
  ema2feat "$@" --raw "$T/full.f32"
  ema2feat "$@" -w "$T/win1" --raw "$T/static.f32"
  delta -m 5 -d -0.5 0 0.5 -d 1 -2 1 "$T/static.f32" > "$T/sptk.f32"
  run aeq -a 1e-5 "$T/full.f32" "$T/sptk.f32"
  assert_success
}

@test "deltas equal SPTK delta -d -0.5 0 0.5 -d 1 -2 1 on Haskins, MOCHA and XRMB data" {
  need_data
  compare_with_sptk_delta --corpus haskins "$EMA/haskins/F01_B01_S01_R01_N.tsv"
  compare_with_sptk_delta --corpus mocha "$EMA/mocha/fsew0_001.ema"
  compare_with_sptk_delta --corpus xrmb "$EMA/xrmb/jw11_tp005.txy"
}

@test "HTS window files give the same features as the built-in eq. 1-2" {
  need_data
  echo "1 1.0" > "$T/win1"; echo "3 -0.5 0.0 0.5" > "$T/win2"; echo "3 1.0 -2.0 1.0" > "$T/win3"
  ema2feat --corpus haskins "$EMA/haskins/M01_B01_S01_R01_N.tsv" "$T/a.htk"
  ema2feat --corpus haskins -w "$T/win1" -w "$T/win2" -w "$T/win3" "$EMA/haskins/M01_B01_S01_R01_N.tsv" "$T/b.htk"
  cmp "$T/a.htk" "$T/b.htk"
}

# check_real FILE RATE_IN FRAMES_IN OPTIONS...: header, frame count and plausible ranges.
check_real() {
  local in=$1 rate=$2 n=$3; shift 3
  ema2feat "$@" "$in" "$T/out.htk"
  local want
  want=$(awk -v n="$n" -v r="$rate" 'BEGIN { printf "%d", n * 200 / r + 0.5 }')
  run htk_header "$T/out.htk"
  assert_output "$want 50000 72 $((9 | 0400 | 01000))"
  htk_body "$T/out.htk" | rows 18 > "$T/rows"
  # Statics in mm within +-120, tip anterior of dorsum by 10-70 mm on average.
  run awk '{ for (i = 1; i <= 6; i++) if ($i < -120 || $i > 120) bad++; d += $1 - $5 }
           END { d /= NR; if (bad || d < 10 || d > 70) { print "bad=" bad " tip-dorsum=" d; exit 1 } }' "$T/rows"
  assert_success
}

@test "every real Haskins sample converts (TSV and MVIEW .mat agree)" {
  need_data
  for f in "$EMA"/haskins/*.tsv; do
    n=$(grep -vc '^#\|^time' "$f")
    check_real "$f" 100 "$n" --corpus haskins
  done
  for f in "$EMA"/haskins/*.mat; do
    n=$(grep -vc '^#\|^time' "${f%.mat}.tsv")
    check_real "$f" 100 "$n" --corpus haskins
    ema2feat --corpus haskins "${f%.mat}.tsv" "$T/tsv.htk"
    htk_body "$T/tsv.htk" > "$T/tsv.f32"; htk_body "$T/out.htk" > "$T/mat.f32"
    run aeq -a 1e-3 "$T/mat.f32" "$T/tsv.f32"   # the TSV export keeps 4 decimals
    assert_success
  done
}

@test "the real MOCHA sample converts: 966 frames at 500 Hz become 386 at 200 Hz" {
  need_data
  check_real "$EMA/mocha/fsew0_001.ema" 500 966 --corpus mocha
}

@test "the real XRMB sample converts: 730 frames at 145.645 Hz become 1002, leading gap bridged" {
  need_data
  check_real "$EMA/xrmb/jw11_tp005.txy" "$(echo 'scale=9; 1000000/6866' | bc)" 730 --corpus xrmb
  run htk_header "$T/out.htk"
  assert_output --partial "1002 50000"
}

@test "MOCHA channel order: the tongue coils are the channels that move most" {
  need_data
  # Standard deviation of each of the 20 channels; the preset's six must rank in the top seven
  # (the lower lip's vertical coil moves about as much as the tongue tip's).
  run awk '{ for (c = 3; c <= NF; c++) { s[c-3] += $c; q[c-3] += $c * $c } }
           END { for (c = 0; c < 20; c++) printf "%d %f\n", c, sqrt(q[c]/NR - (s[c]/NR)^2) }' "$EMA/mocha/fsew0_001.ema"
  top=$(printf '%s\n' "$output" | sort -k2 -gr | head -7 | cut -d' ' -f1 | sort -n | tr '\n' ' ')
  for c in 4 9 10 15 11 16; do [[ " $top" == *" $c "* ]] || fail "channel $c not among the 7 most moving: $top"; done
  # The upper incisor (channels 0 and 5) is the origin: it stays within 2 mm (200 units).
  run awk '{ if ($3 > 200 || $3 < -200 || $8 > 200 || $8 < -200) bad++ } END { exit bad > 0 }' "$EMA/mocha/fsew0_001.ema"
  assert_success
}

@test "--rate, --natural, --crc and HTK input round trip" {
  need_data
  in="$EMA/haskins/F01_B01_S01_R01_N.tsv"
  ema2feat --corpus haskins --rate 100 "$in" "$T/r100.htk"
  run htk_header "$T/r100.htk"
  assert_output "262 100000 72 777"
  ema2feat --corpus haskins --crc "$in" "$T/crc.htk"
  run htk_header "$T/crc.htk"
  assert_output "524 50000 72 $((777 | 010000))"
  [ "$(stat -c %s "$T/crc.htk")" -eq $((12 + 524 * 72 + 2)) ]
  ema2feat --corpus haskins --natural "$in" "$T/nat.htk"
  [ "$(od -An -tu1 -N1 "$T/nat.htk" | tr -d ' ')" -eq $((524 % 256)) ]
  # Our own output read back as HTK input (statics are channels 0-5) reproduces itself.
  ema2feat --corpus haskins "$in" "$T/a.htk"
  ema2feat -c 0,1,2,3,4,5 "$T/crc.htk" "$T/b.htk"
  ema2feat -c 0,1,2,3,4,5 --natural-in "$T/nat.htk" "$T/c.htk"
  cmp "$T/a.htk" "$T/b.htk"
  cmp "$T/a.htk" "$T/c.htk"
}

@test "raw float32 to stdout pipes into SPTK" {
  need_data
  run bash -c "ema2feat --corpus haskins --raw '$EMA/haskins/F01_B01_S01_R01_N.tsv' - 2>/dev/null | x2x +fa | wc -l"
  assert_output "$((524 * 18))"
}

@test "normalisation: statistics from a training list, applied to test data" {
  need_data
  for u in F01_B01_S01_R01_N M01_B01_S01_R01_N; do echo "$EMA/haskins/$u.tsv $T/$u.htk"; done > "$T/train.scp"
  run ema2feat --corpus haskins -S "$T/train.scp" --norm-out "$T/stats"
  assert_success
  assert_output --partial "Done 2 files, 0 with errors"
  [ "$(grep -vc '^#' "$T/stats")" -eq 6 ]
  ema2feat --corpus haskins --norm-in "$T/stats" "$EMA/haskins/M01_B01_S01_R01_N.tsv" "$T/again.htk"
  cmp "$T/M01_B01_S01_R01_N.htk" "$T/again.htk"
  # Over the training set each static has mean 0 and standard deviation 1.
  cat "$T"/F01*.htk > /dev/null
  { htk_body "$T/F01_B01_S01_R01_N.htk"; htk_body "$T/M01_B01_S01_R01_N.htk"; } | rows 18 > "$T/rows"
  run awk '{ s += $3; q += $3 * $3 } END { m = s/NR; v = q/NR - m*m; exit !(m < 1e-4 && m > -1e-4 && v > 0.999 && v < 1.001) }' "$T/rows"
  assert_success
}

@test "a batch counts a bad file and carries on" {
  need_data
  printf 'time_s,TT_x\n0,1\n' > "$T/bad.csv"
  printf '%s %s\n' "$EMA/haskins/F01_B01_S01_R01_N.tsv" "$T/good.htk" "$T/bad.csv" "$T/bad.htk" > "$T/list"
  run --separate-stderr ema2feat --corpus haskins -S "$T/list"
  assert_success
  [[ "$stderr" == *"Done 1 files, 1 with errors"* ]]
  [ -s "$T/good.htk" ] && [ ! -e "$T/bad.htk" ]
}

@test "bad input: one line naming the file and place, exit 1, nothing written" {
  need_data
  mkdir "$T/o"
  tsv="$EMA/haskins/F01_B01_S01_R01_N.tsv"
  ema2feat --corpus haskins "$tsv" "$T/good.htk"

  head -c 500 "$T/good.htk" > "$T/trunc.htk"
  run --separate-stderr ema2feat -c 0,1,2,3,4,5 "$T/trunc.htk" "$T/o/x.htk"
  assert_bad_input "$T/o/x.htk" "trunc.htk: byte 500: header promises 524 frames"

  { head -c 3 "$T/good.htk"; printf '\x00'; tail -c +5 "$T/good.htk"; } > "$T/count.htk"  # nSamples 512
  run --separate-stderr ema2feat -c 0,1,2,3,4,5 "$T/count.htk" "$T/o/x.htk"
  assert_bad_input "$T/o/x.htk" "count.htk: byte"

  { head -c 9 "$T/good.htk"; printf '\x46'; tail -c +11 "$T/good.htk"; } > "$T/size.htk"  # sampSize 70
  run --separate-stderr ema2feat -c 0,1,2,3,4,5 "$T/size.htk" "$T/o/x.htk"
  assert_bad_input "$T/o/x.htk" "size.htk: byte"

  run --separate-stderr ema2feat -c TT_x,TT_z,TB_x,TB_z,TR_x,TONGUE "$tsv" "$T/o/x.htk"
  assert_bad_input "$T/o/x.htk" "no channel 'TONGUE'"

  : > "$T/empty.tsv"
  run --separate-stderr ema2feat --corpus haskins "$T/empty.tsv" "$T/o/x.htk"
  assert_bad_input "$T/o/x.htk" "empty.tsv: line 1: empty file"

  sed '10s/\t[^\t]*/\tabc/3' "$tsv" > "$T/cell.tsv"
  run --separate-stderr ema2feat --corpus haskins "$T/cell.tsv" "$T/o/x.htk"
  assert_bad_input "$T/o/x.htk" "cell.tsv: line 10, column 4: expected a number in column 'TT_z', found 'abc'"

  awk -F'\t' -v OFS='\t' 'NR >= 50 && NR < 70 { $2 = "nan" } { print }' "$tsv" > "$T/gap.tsv"
  run --separate-stderr ema2feat --corpus haskins "$T/gap.tsv" "$T/o/x.htk"
  assert_bad_input "$T/o/x.htk" "gap.tsv: channel T1x, 0.460-0.660 s: 20 missing samples"

  awk -F'\t' -v OFS='\t' 'NR == 50 || NR == 51 { $2 = "nan" } { print }' "$tsv" > "$T/short.tsv"
  run ema2feat --corpus haskins "$T/short.tsv" "$T/o/short.htk"
  assert_success
}

@test "usage errors exit 2" {
  run ema2feat
  assert_failure 2
  run ema2feat --no-such-option a b
  assert_failure 2
  run ema2feat --corpus haskins --rate -5 a b
  assert_failure 2
  run ema2feat a.tsv b.htk
  assert_failure 2
  assert_output --partial "--channels or --corpus"
  run ema2feat --help
  assert_success
  assert_output --partial "--max-gap"
}
# SPDX-License-Identifier: GPL-3.0-or-later
