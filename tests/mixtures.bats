#!/usr/bin/env bats
# Models beyond one Gaussian per state: HTK 3.4.1's mixtures ($DATA/htk-written/mixtures) and
# HTS-2.3's multi-stream MSD models ($DATA/htk-written/hts-msd) read and written bit for bit;
# HHEd's mixture splitting (MU); recognition and alignment with mixtures and with weighted
# streams as HVite's (tests/data/hvite-mixtures); embedded re-estimation as HERest's and HTS's;
# what takes one Gaussian per state refuses the others on one line.

load test_helper
load hmm_helper

setup_file() {
  export MIX="$DATA/htk-written/mixtures" MSD="$DATA/htk-written/hts-msd"
  export HV="$GLOSSA_SOURCE/tests/data/hvite-mixtures"
  export W="$BATS_FILE_TMPDIR/corpus"
}

corpus_folder() {
  [ -d "$MIX" ] || skip "no $MIX"
  if ! [ -s "$W/test40.scp" ]; then
    htk_full_corpus "$W"
    head -40 "$W/train.scp" > "$W/test40.scp"
    zcat "$MIX/mix4.2/hmmdefs.gz" > "$W/mix4.2"
    python3 "$HV/make_streams.py" "$W/mix4.2" "$W/streams.mmf" 1.0 0.8 0.5
    awk '{print $1" "$1}' "$DATA/htk-written/monolist" > "$W/dict.mono"
  fi
  cd "$W"
}

# round_trip MMF LIST: glossa reads the MMF and writes it (hhed-cluster with no commands, as
# HHEd copies a set); every value reads back as it was, and glossa's text written again is the
# same bytes, with as many macros of each kind
round_trip() {
  local name=$T/$(basename "$1")
  : > "$T/empty.hed"
  hhed-cluster -H "$1" -w "$name.1" "$T/empty.hed" "$2" 2> /dev/null || fail "$1: not read"
  hhed-cluster -H "$name.1" -w "$name.2" "$T/empty.hed" "$2" 2> /dev/null
  cmp "$name.1" "$name.2" || fail "$1: glossa's text not the same bytes twice"
  mmfcmp --mean 0 --var 0 --trans 0 --weight 0 --relative "$1" "$name.1" > /dev/null || fail "$1: $(mmfcmp --relative "$1" "$name.1")"
  for m in '~p' '~v' '~s' '~t' '<NUMMIXES>' '<STREAM>'; do
    [ "$(grep -c "^$m" "$1")" -eq "$(grep -c "^$m" "$name.1")" ] || fail "$1: not as many $m"
  done
}

@test "every MMF of HTK's mixture splitting and of HTS's MSD training reads back bit for bit" {
  [ -d "$MIX" ] && [ -d "$MSD" ] || skip "no $MIX or $MSD"
  for d in mix2.0 mix2.2 mix4.0 mix4.3 mix4.3w2000 mix2-s24; do
    zcat "$MIX/$d/hmmdefs.gz" > "$T/$d"
    round_trip "$T/$d" "$DATA/htk-written/monolist"
  done
  # streams of 75 mel-cepstra and three MSD log F0 streams of a 1- and a 0-dimensional space
  for f in mono mono1/mono mono2/mono; do
    zcat "$MSD/$f.mmf.gz" > "$T/${f//\//_}"
    round_trip "$T/${f//\//_}" "$MSD/monolist"
  done
  # full1 has voiced-space variances of 0 and below (HERest -w 0); clustered* tie by stream (~p)
  for f in full1/full clustered_mgc clustered clus1/clustered; do
    zcat "$MSD/$f.mmf.gz" > "$T/${f//\//_}"
    round_trip "$T/${f//\//_}" "$MSD/trilist"
  done
  grep -q '^-9.313226e-10$\| -9.313226e-10' "$T/full1_full" # the file's own negative variance is there
  for p in sil u j i; do
    echo "$p" > "$T/list.$p"
    cp "$MSD/hinit/$p" "$T/hinit.$p"
    cp "$MSD/hrest/$p" "$T/hrest.$p"
    round_trip "$T/hinit.$p" "$T/list.$p"
    round_trip "$T/hrest.$p" "$T/list.$p"
  done
  # written as HTS writes MSD sets: <MSDINFO>, each stream's <NUMMIXES> after its <STREAM>
  grep -q '^<MSDINFO> 4 0 1 1 1$' "$T/clustered.1"
  grep -A1 '^<STREAM> 2$' "$T/mono.1" | grep -q '^<NUMMIXES> 2$'
}

@test "hhed-cluster MU 2, MU 4 and MU 2 of states 2-4: HHEd's split models within 1e-6" {
  [ -d "$MIX" ] || skip "no $MIX"
  L="$DATA/htk-written/monolist"
  zcat "$DATA/htk-written/mono/hmmdefs.HERest.gz" > "$T/hmmdefs"
  zcat "$MIX/mix2.2/hmmdefs.gz" > "$T/mix2.2"
  for c in "mu2.hed mix2.0 hmmdefs" "mu4.hed mix4.0 mix2.2" "mu2-s24.hed mix2-s24 hmmdefs"; do
    set -- $c
    run hhed-cluster -H "$T/$3" -w "$T/$2" "$MIX/$1" "$L"
    assert_success
    zcat "$MIX/$2/hmmdefs.gz" > "$T/$2.htk"
    mmfcmp --relative --mean 1e-6 --var 1e-6 --trans 1e-6 --weight 1e-6 "$T/$2" "$T/$2.htk" || fail "$1: $(mmfcmp --relative "$T/$2" "$T/$2.htk")"
  done
  [ "$(grep -c '^<MIXTURE>' "$T/mix4.0")" -eq 1220 ]
  [ "$(grep -c '^<NUMMIXES> 2$' "$T/mix2-s24")" -eq 183 ]  # states 5 and 6 keep their one Gaussian
  # +n adds, and MU of no mixtures, of too few or of a missing stream says so on one line
  printf 'MU +2 {*.state[2].mix}\n' > "$T/plus.hed"
  hhed-cluster -H "$T/mix2.2" -w "$T/plus" "$T/plus.hed" "$L" 2> /dev/null
  [ "$(awk '/^<STATE> 2$/ { getline; print }' "$T/plus" | sort -u)" = "<NUMMIXES> 4" ]
  for bad in 'MU 2 {*.state[2]}:MU takes the mixtures of states' 'MU x {*.state[2].mix}:expected a number of mixture components' \
             'MU 2 {*.state[2].stream[2].mix}:model "b" has no stream 2'; do
    printf '%s\n' "${bad%%:*}" > "$T/bad.hed"
    run --separate-stderr hhed-cluster -H "$T/hmmdefs" -w "$T/out" "$T/bad.hed" "$L"
    assert_bad_input "$T/out" "$T/bad.hed: line 1: MU: ${bad#*:}"
  done
}

@test "hmmdecode with 4 Gaussians a state, and with three weighted streams: HVite's MLF byte for byte" {
  corpus_folder
  R="$DATA/htk-written/recognition"
  hmmdecode -l '*' -H mix4.2 -S test40.scp -i "$T/mix4.mlf" -w "$R/bgnet" -p -10 -s 5 -t 150 "$R/dict" "$DATA/htk-written/monolist" 2> /dev/null
  cmp "$T/mix4.mlf" <(zcat "$HV/rec.mix4.bg.mlf.gz")
  hmmdecode -l '*' -H streams.mmf -S test40.scp -i "$T/streams.mlf" -w "$R/bgnet" -p -10 -s 5 -t 150 "$R/dict" "$DATA/htk-written/monolist" 2> /dev/null
  cmp "$T/streams.mlf" <(zcat "$HV/rec.streams.bg.mlf.gz")
  # the streams' weights count: other weights, other words
  sed 's/^ 1.000000e+00 8.000000e-01 5.000000e-01$/ 1.000000e+00 1.000000e+00 1.000000e+00/' streams.mmf > "$T/unweighted.mmf"
  head -8 test40.scp > "$T/test8.scp"
  hmmdecode -l '*' -H streams.mmf -S "$T/test8.scp" -i "$T/streams8.mlf" -w "$R/bgnet" -p -10 -s 5 -t 150 "$R/dict" "$DATA/htk-written/monolist" 2> /dev/null
  hmmdecode -l '*' -H "$T/unweighted.mmf" -S "$T/test8.scp" -i "$T/unweighted.mlf" -w "$R/bgnet" -p -10 -s 5 -t 150 "$R/dict" "$DATA/htk-written/monolist" 2> /dev/null
  ! cmp -s "$T/unweighted.mlf" "$T/streams8.mlf"
}

# the phone and state boundaries of an MLF, its labels' extension dropped
bounds() { zcat -f "$1" | awk 'NF >= 3 { print $1, $2, $3; next } { sub(/\.(lab|rec)"$/, "\""); print }'; }

@test "hmmalign with 4 Gaussians a state and with weighted streams: every phone and state where HVite puts it" {
  corpus_folder
  L="$DATA/htk-written/monolist"
  head -20 train.scp > "$T/align20.scp"
  hmmalign -H mix4.2 -S "$T/align20.scp" -I mono.mlf -i "$T/a.mlf" "$L" 2> /dev/null
  hmmalign -f -H mix4.2 -S "$T/align20.scp" -I mono.mlf -i "$T/af.mlf" "$L" 2> /dev/null
  diff <(bounds "$T/a.mlf") <(bounds "$MIX/align.mix4.mlf")
  diff <(bounds "$T/af.mlf") <(bounds "$MIX/align.mix4.states.mlf")
  hmmalign -H streams.mmf -S "$T/align20.scp" -I mono.mlf -i "$T/s.mlf" "$L" 2> /dev/null
  hmmalign -f -H streams.mmf -S "$T/align20.scp" -I mono.mlf -i "$T/sf.mlf" "$L" 2> /dev/null
  diff <(bounds "$T/s.mlf") <(bounds "$HV/align.streams.mlf.gz")
  diff <(bounds "$T/sf.mlf") <(bounds "$HV/align.streams.states.mlf.gz")
  [ "$(bounds "$T/sf.mlf" | grep -c '\[')" -eq 2560 ]  # 512 phones of 5 states in 20 utterances
}

# herest_ll LOG: the average log likelihood per frame of HERest's -T 1 log
herest_ll() { sed -n 's/^Reestimation complete - average log prob per frame = //p' "$1"; }

@test "hmmrest from HERest's mixture MMFs: HERest's log likelihood per frame and its models within 1e-4" {
  corpus_folder
  L="$DATA/htk-written/monolist"
  # 2 Gaussians just split, 4 after two passes, and the weight floor (all six passes: within 1e-4 too)
  for c in "mix2.0 mix2.1" "mix4.2 mix4.3" "mix4.2 mix4.3w2000 -w 2000"; do
    set -- $c
    zcat "$MIX/$1/hmmdefs.gz" > "$T/$1"
    zcat "$MIX/$2/hmmdefs.gz" > "$T/$2.herest"
    mkdir -p "$T/out.$2"
    hmmrest "${@:3}" -H "$T/$1" -S train.scp -I mono.mlf -M "$T/out.$2" "$L" 2> "$T/$2.log"
    ours=$(sed -n 's/.*log likelihood per frame \([-0-9.]*\) over.*/\1/p' "$T/$2.log")
    [ "$(printf '%.6f' "$ours")" = "$(printf '%.6f' "$(herest_ll "$MIX/$2/log")")" ] || fail "$2: $ours, HERest $(herest_ll "$MIX/$2/log")"
    mmfcmp --mean 1e-4 --var 1e-4 --trans 1e-4 --weight 1e-4 "$T/out.$2/$1" "$T/$2.herest" > /dev/null ||
      fail "$2: $(mmfcmp "$T/out.$2/$1" "$T/$2.herest")"
  done
  # -w 2000 floors a weight at 0.02 exactly, as HERest's -w 2000 does ('ing' state 4), and scales the state's others
  awk '/^~h "ing"/ { m = 1 } m && /^<STATE> 4$/ { s = 1 } s && /^<MIXTURE> 1 / { print $3; exit }' "$T/out.mix4.3w2000/mix4.2" | grep -qx '2e-02'
  ! cmp -s "$T/out.mix4.3/mix4.2" "$T/out.mix4.3w2000/mix4.2"
  # -p jobs over a list cut at multiples of --chunk-size, and -j threads: the bytes of one job
  head -60 train.scp > "$T/a.scp"
  tail -n +61 train.scp | head -60 > "$T/b.scp"
  mkdir -p "$T/one" "$T/jobs"
  head -120 train.scp > "$T/ab.scp"
  hmmrest -j 2 --chunk-size 60 -H "$T/mix4.2" -S "$T/ab.scp" -I mono.mlf -M "$T/one" "$L" 2> /dev/null
  hmmrest -p 1 --chunk-size 60 -H "$T/mix4.2" -S "$T/a.scp" -I mono.mlf -M "$T/jobs" "$L" 2> /dev/null
  hmmrest -p 2 --chunk-size 60 -H "$T/mix4.2" -S "$T/b.scp" -I mono.mlf -M "$T/jobs" "$L" 2> /dev/null
  hmmrest -p 0 -H "$T/mix4.2" -M "$T/jobs" "$L" "$T/jobs/HER1.acc" "$T/jobs/HER2.acc" 2> /dev/null
  cmp "$T/one/mix4.2" "$T/jobs/mix4.2"
  # accumulators of a set of mixtures do not merge into one of single Gaussians
  zcat "$DATA/htk-written/mono/hmmdefs.HERest.gz" > "$T/single"
  mkdir -p "$T/bad"
  run --separate-stderr hmmrest -p 0 -H "$T/single" -M "$T/bad" "$L" "$T/jobs/HER1.acc"
  assert_failure 1
  [[ "$(printf '%s\n' "$stderr" | tail -1)" == *"HER1.acc: byte 0: accumulators of another kind of model set (mixtures or not)" ]]
  [ ! -e "$T/bad/single" ]
}

@test "hmmrest on HTS's MSD streams: HTS's log likelihood per frame at each HERest step of its README" {
  [ -d "$MSD" ] || skip "no $MSD"
  mkdir -p "$T/cmp" "$T/m1" "$T/m2"
  for f in "$MSD"/cmp/*.gz; do zcat "$f" > "$T/cmp/$(basename "$f" .gz)"; done
  sed "s#^cmp/#$T/cmp/#" "$MSD/train.scp" > "$T/train.scp"
  zcat "$MSD/mono.mmf.gz" > "$T/mono.mmf"
  zcat "$MSD/mono1/mono.mmf.gz" > "$T/mono1.mmf"
  zcat "$MSD/mono2/mono.mmf.gz" > "$T/mono2.mmf"
  # HERest -A -C trn.cnf -D -T 1 -S train.scp -I mono.mlf -m 1 -u tmvw -w 5000 -H ... -M ... monolist
  for c in "mono.mmf m1 mono1" "mono1.mmf m2 mono2"; do
    set -- $c
    hmmrest -C "$MSD/trn.cnf" -S "$T/train.scp" -I "$MSD/mono.mlf" -m 1 -u tmvw -w 5000 -H "$T/$1" -M "$T/$2" "$MSD/monolist" 2> "$T/$2.log"
    ours=$(sed -n 's/.*log likelihood per frame \([-0-9.]*\) over.*/\1/p' "$T/$2.log")
    [ "$(printf '%.4f' "$ours")" = "$(printf '%.4f' "$(herest_ll "$MSD/$3/log")")" ] || fail "$3: $ours, HERest $(herest_ll "$MSD/$3/log")"
  done
  # from HTS's own first pass, its second within 1e-3 (HTS accumulates in single precision)
  mmfcmp --mean 1e-3 --var 1e-3 --trans 1e-3 --weight 1e-3 "$T/m2/mono1.mmf" "$T/mono2.mmf" > /dev/null || fail "$(mmfcmp "$T/m2/mono1.mmf" "$T/mono2.mmf")"
  grep -q '^<MSDINFO> 4 0 1 1 1$' "$T/m2/mono1.mmf"
}

@test "what takes one Gaussian per state refuses mixtures on one line naming the model and state" {
  corpus_folder
  L="$DATA/htk-written/monolist"
  head -3 train.scp > "$T/three.scp"
  mkdir -p "$T/out"
  run --separate-stderr hmmrest --isolated -l a -H mix4.2 -S "$T/three.scp" -I mono.mlf -M "$T/out" "$L"
  assert_bad_input "$T/out/mix4.2" 'model "a" state 2 has 1 stream of 4 mixture components: isolated re-estimation takes one Gaussian per state'
  printf 'TB 100 "s2_" {*.state[2]}\n' > "$T/tb.hed"
  run --separate-stderr hhed-cluster -H mix4.2 -w "$T/out/tied" "$T/tb.hed" "$L"
  assert_bad_input "$T/out/tied" "$T/tb.hed: line 1: TB: model \"b\" state 2 has 1 stream of 4 mixture components"
  # variances of 0 and below are read (HTS's HERest -w 0 writes them); what computes with them refuses
  [ -d "$MSD" ] || skip "no $MSD"
  zcat "$MSD/full1/full.mmf.gz" > "$T/full1"
  run --separate-stderr hmmalign -H "$T/full1" -S "$T/three.scp" -I mono.mlf -i "$T/out/a.mlf" "$MSD/trilist"
  assert_bad_input "$T/out/a.mlf" 'has a variance of -0.000000: alignment needs positive variances'
}
# SPDX-License-Identifier: GPL-3.0-or-later
