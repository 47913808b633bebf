#!/usr/bin/env bats
# hmminit: HInit-style segmental k-means and HCompV-style flat start, on data sampled from a
# known model set.

load test_helper
load hmm_helper

setup_file() {
  export PATH
  make_hmm_data
}

@test "segmental k-means recovers the generating models" {
  make_hmm_data
  # The sampled phones differ by many standard deviations: the frame HTK's segments take from
  # the next phone would swamp the variances, so these segments end where their labels end.
  run hmminit --rounded-segments -S "$D/train.scp" -I "$D/train.mlf" -M "$T/hmm0" "$D/list"
  assert_success
  assert_output --partial "sil: 400 segments"
  # Means within 0.25 standard deviations, variances within 35%, transitions within 0.08.
  run mmfcmp --mean 0.25 --var 0.35 --trans 0.08 "$T/hmm0/hmmdefs" "$D/truth.mmf"
  assert_success
  assert_output --partial "6 models"
  grep -q '<NUMSTATES> 7' "$T/hmm0/hmmdefs"
  # HInit's floor: -v 0.01 and no macro; HCompV's -f makes one
  [ ! -e "$T/hmm0/vFloors" ] && ! grep -q varFloor1 "$T/hmm0/hmmdefs"
  hmminit --rounded-segments -f 0.01 -S "$D/train.scp" -I "$D/train.mlf" -M "$T/hmm0f" "$D/list" 2>/dev/null
  grep -q '~v "varFloor1"' "$T/hmm0f/vFloors"
  grep -q '~v "varFloor1"' "$T/hmm0f/hmmdefs"
}

@test "flat start: the global mean and variance everywhere, a floor at -f of it" {
  make_hmm_data
  hmminit --flat -f 0.02 -S "$D/train.scp" -I "$D/train.mlf" -M "$T/flat" "$D/list"
  [ "$(grep -c '^<MEAN>' "$T/flat/hmmdefs")" -eq 30 ]
  [ "$(grep -A1 '^<MEAN>' "$T/flat/hmmdefs" | grep -v '^<MEAN>\|^--' | sort -u | wc -l)" -eq 1 ]
  var=$(grep -A1 '^<VARIANCE>' "$T/flat/hmmdefs" | sed -n 5p | awk '{ print $1 }')
  floor=$(grep -A1 '^<VARIANCE>' "$T/flat/vFloors" | tail -1 | awk '{ print $1 }')
  awk -v v="$var" -v f="$floor" 'BEGIN { r = f / v; exit !(r > 0.0199999 && r < 0.0200001) }'
}

@test "-l and -o: one phone into its own file; a prototype file sets the topology" {
  make_hmm_data
  hmminit -l p3 -o p3_init -S "$D/train.scp" -I "$D/train.mlf" -M "$T/one"
  [ "$(grep -c '^~h' "$T/one/p3_init")" -eq 1 ]
  grep -q '~h "p3_init"' "$T/one/p3_init"
  cat > "$T/proto" <<'P'
~o <VECSIZE> 3 <USER>
~h "proto"
<BeginHMM> <NumStates> 5
<State> 2 <Mean> 3 0 0 0 <Variance> 3 1 1 1
<State> 3 <Mean> 3 0 0 0 <Variance> 3 1 1 1
<State> 4 <Mean> 3 0 0 0 <Variance> 3 1 1 1
<TransP> 5
0 1 0 0 0  0 .6 .4 0 0  0 0 .6 .4 0  0 0 0 .6 .4  0 0 0 0 0
<EndHMM>
P
  hmminit -H "$T/proto" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/p" "$D/list"
  [ "$(grep -c '<NUMSTATES> 5' "$T/p/hmmdefs")" -eq 6 ]
}

@test "too few examples: an error for -l, a warning and the flat start in a list" {
  make_hmm_data
  printf '#!MLF!#\n"*/u0000.lab"\n0 650000 sil\n650000 3800000 p4\n.\n' > "$T/few.mlf"
  head -1 "$D/train.scp" > "$T/one.scp"
  run --separate-stderr hmminit -l p4 -S "$T/one.scp" -I "$T/few.mlf" -M "$T/few"
  assert_failure 1
  [[ "$stderr" == *"phone p4: 1 usable examples, fewer than the 3 required (-m)"* ]]
  [ ! -e "$T/few/p4" ]
  printf 'sil\np4\n' > "$T/list2"
  run hmminit -S "$T/one.scp" -I "$T/few.mlf" -M "$T/few" "$T/list2"
  assert_success
  assert_output --partial "warning: phone p4: 1 usable examples"
  assert_output --partial "2 left at the flat start"
}

@test "a zero-length segment is skipped with a warning" {
  make_hmm_data
  sed '0,/^650000 1450000 p4$/s//650000 650000 p4\n650000 1450000 p4/' "$D/train.mlf" > "$T/zero.mlf"
  run hmminit -S "$D/train.scp" -I "$T/zero.mlf" -M "$T/z" "$D/list"
  assert_success
  assert_output --partial "segment of 1 frames is shorter than the 5 model p4 needs: skipped"  # HTK's frame at the end
  run hmminit --rounded-segments -S "$D/train.scp" -I "$T/zero.mlf" -M "$T/z2" "$D/list"
  assert_output --partial "segment of 0 frames is shorter than the 5 model p4 needs: skipped"
}

@test "HInit's segments: frames floor(start/period) to floor(end/period), inclusive; -e, --rel-e, -w" {
  make_hmm_data
  period=$(htk_header "$(head -1 "$D/train.scp")" | cut -d' ' -f2)
  want=$(awk -v p="$period" '$3 == "p2" { s = int($1 / p); e = int($2 / p); n += e - s + 1 } END { print n }' "$D/train.mlf")
  run hmminit -S "$D/train.scp" -I "$D/train.mlf" -M "$T/h" "$D/list"
  assert_success
  assert_output --partial "p2: 241 segments, $want frames"
  # -e is HInit's absolute change of the average log likelihood per segment: a huge one stops
  # after the second pass, which changes nothing (HInit keeps the models of the pass before)
  run hmminit -e 1e9 -S "$D/train.scp" -I "$D/train.mlf" -M "$T/e" "$D/list"
  assert_output --partial "p2: 241 segments, $want frames, 2 iterations"
  run hmminit --rel-e 0.5 -w 2 -S "$D/train.scp" -I "$D/train.mlf" -M "$T/r" "$D/list"
  assert_output --partial "p2: 241 segments, $want frames, 2 iterations"
}

@test "bad data: missing phone, label past the end, wrong vector size, NaN" {
  make_hmm_data
  sed 's/ p4$/ p9/' "$D/train.mlf" > "$T/p9.mlf"
  run --separate-stderr hmminit -S "$D/train.scp" -I "$T/p9.mlf" -M "$T/o" "$D/list"
  assert_failure 1
  [[ "$stderr" == *"p9.mlf: label 2 of u0000: phone 'p9' is not in the HMM list"* ]]
  [ ! -e "$T/o/hmmdefs" ]

  awk '/^"\*\/u0000.lab"/ { f = 1 } f && /^\.$/ { print "99999990 99999999 sil"; f = 0 } { print }' "$D/train.mlf" > "$T/late.mlf"
  run --separate-stderr hmminit -S "$D/train.scp" -I "$T/late.mlf" -M "$T/o" "$D/list"
  assert_failure 1
  [[ "$stderr" == *"past the end of the features"* ]]

  hmmsample --truth 2 --dim 4 --states 5 --seed 1 -M "$T/d4"
  run --separate-stderr hmminit -H "$T/d4/truth.mmf" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/o" "$D/list"
  assert_failure 1
  [[ "$stderr" == *"frames have 3 values, the models 4"* ]] || [[ "$stderr" == *"exactly one model"* ]]

  cp "$D/u0001.htk" "$T/nan.htk"
  printf '\x7f\xc0\x00\x00' | dd of="$T/nan.htk" bs=1 seek=20 conv=notrunc status=none
  { echo "$T/nan.htk"; head -5 "$D/train.scp"; } > "$T/nan.scp"
  sed 's|"\*/u0001.lab"|"*/nan.lab"|' "$D/train.mlf" > "$T/nan.mlf"
  run --separate-stderr hmminit -S "$T/nan.scp" -I "$T/nan.mlf" -M "$T/o" "$D/list"
  assert_failure 1
  [[ "$stderr" == *"nan.htk: byte 20: value is not a finite number"* ]]
}

@test "usage errors exit 2" {
  run hmminit
  assert_failure 2
  run hmminit -S x -M y
  assert_failure 2
  run hmminit -S x -M y -o a list
  assert_failure 2
  run hmminit --states 0 -S x -M y list
  assert_failure 2
}

@test "without a prototype the models take the data's kind (USER_D_A here); --kind writes another" {
  C="$T/bench"
  bench_corpus "$C"
  cd "$C"
  hmminit -f 0.01 -S train.scp -I mono.mlf -M "$T/a" monolist 2>/dev/null
  grep -q '^<VECSIZE> 18<NULLD><USER_D_A><DIAGC>$' "$T/a/hmmdefs"
  grep -q '<USER_D_A>' "$T/a/vFloors"
  hmminit --kind USER -S train.scp -I mono.mlf -M "$T/b" monolist 2>/dev/null
  grep -q '<USER><DIAGC>' "$T/b/hmmdefs"
  # a prototype of another kind than the data is refused, as HInit's CheckData does
  sed 's/<USER_D_A>/<USER>/' proto > "$T/proto.user"
  run --separate-stderr hmminit -H "$T/proto.user" -S train.scp -I mono.mlf -M "$T/c" monolist
  assert_failure 1
  [[ "$stderr" == *"features of kind USER_D_A"*"the models USER"* ]] || fail "$stderr"
  run hmminit --kind NOPE -S train.scp -I mono.mlf -M "$T/d" monolist
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later

@test "HInit's call on HInit's corpus: its re-estimations and its models, and HRest's iterations after them (HTK 3.4.1's files)" {
  C="$BATS_FILE_TMPDIR/htk"
  htk_full_corpus "$C"
  cd "$C"
  F="$DATA/htk-written/hinit-hrest"
  phones=$(htk_iterations hinit_updates | cut -d' ' -f1)
  for P in $phones; do
    for v in "" -vf; do
      hmminit ${v:+-H macros} -i 5 -e 0.001 -S train.scp -I mono.mlf -l $P -o $P -M "$T/i5$v" proto 2>&1 |
        sed -n "s/^hmminit: $P: .*(\([0-9]*\) re-estimations.*/$P \1/p" >> "$T/i5$v.n"
      hmminit ${v:+-H macros} -S train.scp -I mono.mlf -l $P -o $P -M "$T/d$v" proto 2>&1 |
        sed -n "s/^hmminit: $P: .*(\([0-9]*\) re-estimations.*/$P \1/p" >> "$T/d$v.n"
    done
  done
  # every phone stops where HInit stops: -i 5 -e 0.001, and the default -e 1e-4, where the float
  # sums decide the pass
  diff <(htk_iterations hinit-i5_updates) <(sort "$T/i5.n")
  diff <(htk_iterations hinit-i5-vf_updates) <(sort "$T/i5-vf.n")
  diff <(htk_iterations hinit_updates) <(sort "$T/d.n")
  diff <(htk_iterations hinit-vf_updates) <(sort "$T/d-vf.n")
  # the models within 1e-5, HInit's near-tie of x (README) included: its single-precision path
  for d in hinit hinit-vf hinit-i5 hinit-i5-vf; do
    case $d in hinit) o=d ;; hinit-vf) o=d-vf ;; hinit-i5) o=i5 ;; hinit-i5-vf) o=i5-vf ;; esac
    for P in l iii sil en f x ii; do
      mmfcmp --mean 1e-5 --var 1e-5 --trans 1e-5 "$T/$o/$P" "$F/$d/$P" > /dev/null || fail "$d/$P: $(mmfcmp "$T/$o/$P" "$F/$d/$P" 2>&1 | tail -1)"
    done
  done
  # glossa's double precision stops elsewhere on some phones
  for P in en uai ie; do
    hmminit --exact-convergence -S train.scp -I mono.mlf -l $P -o $P -M "$T/x" proto 2>&1 |
      sed -n "s/^hmminit: $P: .*(\([0-9]*\) re-estimations.*/$P \1/p" >> "$T/x.n"
  done
  join <(htk_iterations hinit_updates) <(sort "$T/x.n") | awk '$2 != $3 { n++ } END { exit !(n > 0) }'
  # HInit's file: the model alone, the floor not in it
  ! grep -q varFloor1 "$T/d-vf/l"
  grep -q '^~h "l"$' "$T/d-vf/l"
  # and HRest after these models, as the fixture calls it (README): every one of the 61 phones
  # stops where HRest stops. One hmmrest a call, each phone's model file given with -H (HRest
  # re-estimates each phone on its own)
  for run in "hrest d" "hrest-vf d-vf" "hrest-i5 d" "hrest-i5-vf d-vf" "hrest-i5-after-i5 i5" "hrest-i5-after-i5-vf i5-vf"; do
    set -- $run
    opts=""; [[ $1 == *i5* ]] && opts="-i 5 -e 0.001"
    macros=""; [[ $1 == *-vf ]] && macros="-H macros"
    models=()
    for P in $phones; do models+=(-H "$T/$2/$P"); done
    hmmrest --isolated $macros $opts "${models[@]}" -S train.scp -I mono.mlf -M "$T/r.$1" monolist 2>&1 |
      sed -n 's/^hmmrest: \([^:]*\): \([0-9]*\) iterations.*/\1 \2/p' | sort > "$T/$1.n"
    diff <(htk_iterations "${1}_iterations") "$T/$1.n" || fail "$1: iterations differ from HRest's"
  done
  # glossa's double-precision test stays as its own switch, and stops elsewhere for some phones
  models=()
  for P in $phones; do models+=(-H "$T/d/$P"); done
  hmmrest --isolated --exact-convergence "${models[@]}" -S train.scp -I mono.mlf -M "$T/r.x" monolist 2>&1 |
    sed -n 's/^hmmrest: \([^:]*\): \([0-9]*\) iterations.*/\1 \2/p' | sort > "$T/rx.n"
  join <(htk_iterations hrest_iterations) "$T/rx.n" | awk '$2 != $3 { n++ } END { exit !(n > 0) }'
}
