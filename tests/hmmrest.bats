#!/usr/bin/env bats
# hmmrest: embedded (HERest) and isolated (HRest) Baum-Welch on data sampled from known models.

load test_helper
load hmm_helper

setup_file() {
  make_hmm_data
  # sampled phones are far apart: segments end where their labels do (not HTK's extra frame)
  hmminit --rounded-segments -S "$D/train.scp" -I "$D/train.mlf" -M "$BATS_FILE_TMPDIR/hmm0" "$D/list" 2>/dev/null
  hmminit --flat -S "$D/train.scp" -I "$D/train.mlf" -M "$BATS_FILE_TMPDIR/flat0" "$D/list" 2>/dev/null
}

H0="$BATS_FILE_TMPDIR/hmm0/hmmdefs"

@test "embedded re-estimation: the likelihood rises to that of the generating models; they are recovered" {
  make_hmm_data
  prev="$H0"
  for i in 1 2 3; do
    hmmrest -H "$prev" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/hmm$i" "$D/list" 2> "$T/log$i"
    prev="$T/hmm$i/hmmdefs"
  done
  hmmrest -H "$D/truth.mmf" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/truth" -p 1 "$D/list" 2> "$T/truth.log"
  truth=$(ll "$T/truth.log"); last=$(ll "$T/log3")
  # Trained on the data itself, the models may fit it a little better than the truth does.
  awk -v a="$last" -v t="$truth" 'BEGIN { d = (a - t) / -t; exit !(d > -0.005 && d < 0.005) }' ||
    fail "log likelihood per frame $last, generating models $truth"
  run mmfcmp --mean 0.25 --var 0.35 --trans 0.08 "$T/hmm3/hmmdefs" "$D/truth.mmf"
  assert_success
  grep -q '<NUMSTATES> 7' "$T/hmm3/hmmdefs"
}

@test "the log likelihood never decreases across iterations, from a flat start too" {
  make_hmm_data
  prev="$BATS_FILE_TMPDIR/flat0/hmmdefs"
  last=""
  for i in 1 2 3 4 5 6; do
    hmmrest -H "$prev" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/f$i" "$D/list" 2> "$T/log"
    now=$(ll "$T/log")
    if [ -n "$last" ]; then
      awk -v a="$now" -v b="$last" 'BEGIN { exit !(a >= b - 1e-6 * (b < 0 ? -b : b)) }' || fail "iteration $i: $now after $last"
    fi
    last=$now
    prev="$T/f$i/hmmdefs"
  done
}

@test "split and merge (-p) gives the model of one job; threads (-j) give its very bytes" {
  make_hmm_data
  hmmrest -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/one" -s "$T/one.stats" "$D/list" 2>/dev/null
  head -70 "$D/train.scp" > "$T/a.scp"; sed -n '71,140p' "$D/train.scp" > "$T/b.scp"; tail -60 "$D/train.scp" > "$T/c.scp"
  for p in 1 2 3; do
    s=$(echo abc | cut -c$p)
    hmmrest -H "$H0" -S "$T/$s.scp" -I "$D/train.mlf" -M "$T/par" -p $p "$D/list" 2>/dev/null
  done
  run hmmrest -H "$H0" -M "$T/par" -p 0 -s "$T/par.stats" "$D/list" "$T"/par/HER1.acc "$T"/par/HER2.acc "$T"/par/HER3.acc
  assert_success
  assert_output --partial "over 21054 frames, 200 utterances"
  run mmfcmp --relative --mean 1e-6 --var 1e-6 --trans 1e-6 "$T/par/hmmdefs" "$T/one/hmmdefs"
  assert_success
  cmp "$T/par.stats" "$T/one.stats"
  # threads: the same bytes as one thread, whatever their number
  for j in 2 3 8; do
    hmmrest -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/j$j" -j $j "$D/list" 2>/dev/null
    cmp "$T/j$j/hmmdefs" "$T/one/hmmdefs"
  done
}

@test "--chunk-size: -p jobs over a list cut at multiples of it give one job's bytes, for any jobs and threads" {
  make_hmm_data
  hmmrest --chunk-size 10 -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/one" -s "$T/one.stats" "$D/list" 2>/dev/null
  # 200 utterances as 3 jobs (70 + 70 + 60) and as 5 (40 each), one and two threads
  head -70 "$D/train.scp" > "$T/3.1"; sed -n '71,140p' "$D/train.scp" > "$T/3.2"; tail -60 "$D/train.scp" > "$T/3.3"
  "$GLOSSA_SOURCE/recipes/utils/split_scp.sh" --multiple 10 5 "$D/train.scp" "$T/5"
  for n in 3 5; do
    accs=()
    for p in $(seq $n); do
      hmmrest --chunk-size 10 -j $((p % 2 + 1)) -H "$H0" -S "$T/$n.$p" -I "$D/train.mlf" -M "$T/par$n" -p $p "$D/list" 2>/dev/null
      accs+=("$T/par$n/HER$p.acc")
    done
    hmmrest -H "$H0" -M "$T/par$n" -p 0 -s "$T/par$n.stats" "$D/list" "${accs[@]}" 2>/dev/null
    cmp "$T/par$n/hmmdefs" "$T/one/hmmdefs"
    cmp "$T/par$n.stats" "$T/one.stats"
  done
  # the jobs' files hold their chunks: 7 + 7 + 6
  run hmmrest --chunk-size 10 -H "$H0" -S "$T/3.1" -I "$D/train.mlf" -M "$T/x" -p 1 "$D/list"
  assert_output --partial "(7 chunks)"
  # a file cut short is refused
  head -c 1000 "$T/par3/HER2.acc" > "$T/short.acc"
  run --separate-stderr hmmrest -H "$H0" -M "$T/y" -p 0 "$D/list" "$T/par3/HER1.acc" "$T/short.acc"
  assert_failure 1
  [[ "$stderr" == *"short.acc"* ]]
}

@test "-s writes HERest's statistics: index, name, examples, occupancy per state" {
  make_hmm_data
  hmmrest -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/s" -s "$T/stats" "$D/list" 2>/dev/null
  [ "$(wc -l < "$T/stats")" -eq 6 ]
  run awk 'NF != 8 || $2 !~ /^"/ { bad++ } { for (i = 4; i <= 8; i++) occ += $i } END { printf "%d %.0f", bad, occ }' "$T/stats"
  assert_output "0 21054"
  grep -q '^   1 "sil"  400' "$T/stats"
}

@test "isolated re-estimation (HRest) on each phone's segments" {
  make_hmm_data
  run hmmrest --isolated --rounded-segments -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/iso" "$D/list"
  assert_success
  assert_output --partial "p4: "
  run mmfcmp --mean 0.25 --var 0.35 --trans 0.08 "$T/iso/hmmdefs" "$D/truth.mmf"
  assert_success
  # HRest's own segments (with the frame each label ends in) and its -e: a huge -e stops after two passes
  run hmmrest --isolated -e 1e9 -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/iso2" "$D/list"
  assert_success
  assert_output --regexp "p4: 2 iterations"
}

@test "a beam too narrow skips utterances with a warning; -t f i l widens it until they fit" {
  make_hmm_data
  run hmmrest -t 1e-9 --forward-beam -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/b" "$D/list"
  assert_success
  assert_output --partial "within the beam; skipped"
  run hmmrest -t 1e-9 20 400 --forward-beam -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/b" "$D/list"
  assert_success
  assert_output --partial "200 utterances (0 skipped)"
  # HERest's beam: its band closes on every utterance, and none is left to train on
  run hmmrest -t 1e-9 -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/c" "$D/list"
  assert_failure 1
  assert_output --partial "within the beam; skipped"
  assert_output --partial "no utterance could be aligned"
  [ ! -e "$T/c/hmmdefs" ]
  run hmmrest -t 1e-9 20 400 -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/c" "$D/list"
  assert_success
  assert_output --partial "200 utterances (0 skipped)"
}

@test "models with too few examples keep their parameters and are reported" {
  make_hmm_data
  run hmmrest -m 1000 -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/m" "$D/list"
  assert_success
  assert_output --partial "warning: model p2 not updated"
  run mmfcmp --relative --mean 0 --var 0 --trans 0 "$T/m/hmmdefs" "$H0"
  assert_success
}

@test "-T 1 traces every utterance" {
  make_hmm_data
  run hmmrest -T 1 -j 2 -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/t" "$D/list"
  assert_success
  [ "$(grep -c 'u0[0-9]*.htk: [0-9]* frames, log likelihood per frame' <<< "$output")" -eq 200 ]
}

@test "a list with models the data never show (unseen triphones) trains the rest, no crash" {
  make_hmm_data
  hmmsample --truth 7 --dim 3 --states 5 --seed 3 -M "$T/seven"   # p7 never occurs in the data
  run hmmrest -H "$T/seven/truth.mmf" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/u" -s "$T/u.stats" "$T/seven/list"
  assert_success
  assert_output --partial "warning: model p7 not updated: no examples"
  grep -q '"p7"    0' "$T/u.stats"
  grep -q '~h "p7"' "$T/u/truth.mmf"
}

@test "bad input: missing phone, wrong vector size, foreign accumulators; nothing written" {
  make_hmm_data
  sed 's/ p4$/ p9/' "$D/train.mlf" > "$T/p9.mlf"
  run --separate-stderr hmmrest -H "$H0" -S "$D/train.scp" -I "$T/p9.mlf" -M "$T/o" "$D/list"
  assert_failure 1
  [[ "$stderr" == *"phone 'p9' is not in the HMM list"* ]]
  [ ! -e "$T/o/hmmdefs" ]

  hmmsample --truth 6 --dim 4 --states 5 --seed 1 -M "$T/d4"
  run --separate-stderr hmmrest -H "$T/d4/truth.mmf" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/o" "$D/list"
  assert_failure 1
  [[ "$stderr" == *"byte 8: features of kind USER with 3 values a frame, the models USER with 4"* ]] || fail "$stderr"

  [ ! -e "$T/o/hmmdefs" ]
  hmmrest -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/acc" -p 1 "$D/list" 2>/dev/null
  hmmsample --truth 6 --dim 3 --states 3 --seed 1 -M "$T/s3"
  run --separate-stderr hmmrest -H "$T/s3/truth.mmf" -M "$T/o" -p 0 "$D/list" "$T/acc/HER1.acc"
  assert_failure 1
  [[ "$stderr" == *"HER1.acc: byte 8: accumulators are for another model set"* ]]

  printf 'sil\np2\nnope\n' > "$T/badlist"
  run --separate-stderr hmmrest -H "$H0" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/o" "$T/badlist"
  assert_failure 1
  [[ "$stderr" == *"model 'nope' of the HMM list is not in the loaded models"* ]]
}

@test "usage errors exit 2" {
  run hmmrest
  assert_failure 2
  run hmmrest -H x -M y
  assert_failure 2
  run hmmrest -H "$H0" -M "$T/u" -p 0 list
  assert_failure 2
  run hmmrest -H "$H0" -M "$T/u" -u xyz -S s list
  assert_failure 2
  # -t takes the numbers after it, as HERest does: the list and a file after it are no beam
  run --separate-stderr hmmrest -H "$H0" -M "$T/u" -S s -t 250 list acc
  assert_failure 2
  [[ "$stderr" == *"accumulator files go with -p 0"* ]]
}

# HERest's own MMFs (../shared/data/htk-written) on the corpus they were trained on (its first utterances).
htk_corpus() {
  HTKW="$DATA/htk-written"
  [ -d "$HTKW" ] || skip "no HTK-written files at $HTKW"
  C="$BATS_FILE_TMPDIR/bench40"
  bench_corpus "$C"
}

@test "HERest's monophone and triphone MMFs load, re-estimate and keep their kind; data of another kind is refused" {
  htk_corpus
  cd "$C"
  zcat "$HTKW/mono/hmmdefs.HERest.gz" > "$T/mono"
  zcat "$HTKW/tri2.hmmdefs.gz" > "$T/tri2"
  run hmmrest -H "$T/mono" -S train.scp -I mono.mlf -M "$T/m1" monolist
  assert_success
  assert_output --partial "40 utterances (0 skipped)"
  grep -q '<USER_D_A>' "$T/m1/mono"
  run hmmrest -H "$T/tri2" -S train.scp -I tri.mlf -M "$T/t1" "$HTKW/trilist"
  assert_success
  [ "$(grep -c '^~h' "$T/t1/tri2")" -eq 4332 ]
  # HERest's CheckData: a USER set does not take USER_D_A features
  sed 's/<USER_D_A>/<USER>/' "$T/mono" > "$T/mono.user"
  run --separate-stderr hmmrest -H "$T/mono.user" -S train.scp -I mono.mlf -M "$T/m2" monolist
  assert_failure 1
  [[ "$stderr" == *"utt001.htk: byte 10: features of kind USER_D_A with 18 values a frame, the models USER with 18"* ]] || fail "$stderr"
  [ ! -e "$T/m2/mono.user" ]
}

@test "a tee model (sp with an entry-to-exit transition) trains: its skip is re-estimated with its state" {
  C="$BATS_FILE_TMPDIR/bench40"
  bench_corpus "$C"
  cd "$C"
  hmminit -S train.scp -I mono.mlf -M "$T/h0" monolist 2>/dev/null
  make_tee_sp "$T/h0/hmmdefs" "$T/tee.mmf"
  run hmmrest -H "$T/tee.mmf" -S train.scp -I mono.mlf -M "$T/h1" monolist
  assert_success
  assert_output --partial "40 utterances (0 skipped)"
  # sp keeps 3 states; its rows sum to 1 and the skip moved from 0.3
  perl -0777 -ne '/~h "sp"\n<BEGINHMM>\n<NUMSTATES> 3\n.*?<TRANSP> 3\n\s*(\S+) (\S+) (\S+)\n\s*(\S+) (\S+) (\S+)\n/s or die "no tee sp";
    abs($1 + $2 + $3 - 1) < 1e-9 && abs($4 + $5 + $6 - 1) < 1e-9 && abs($3 - 0.3) > 1e-3 or die "tee row: $1 $2 $3 / $4 $5 $6"' "$T/h1/tee.mmf"
}
# SPDX-License-Identifier: GPL-3.0-or-later

@test "HRest's call on HRest's corpus: its iterations and its models (HTK 3.4.1's files)" {
  C="$BATS_FILE_TMPDIR/htk"
  htk_full_corpus "$C"
  cd "$C"
  F="$DATA/htk-written/hinit-hrest"
  iterations() { sed -n "s/^hmmrest: $1: \([0-9]*\) iterations.*/$1 \1/p"; }
  runs=("hrest hinit" "hrest-vf hinit-vf" "hrest-i5 hinit" "hrest-i5-vf hinit-vf" "hrest-i5-after-i5 hinit-i5" "hrest-i5-after-i5-vf hinit-i5-vf")
  # from HInit's own files (the model file last, -H the macros): every run stops where HRest
  # stops, and the models agree within the 7 digits HTK writes (1e-5)
  for run in "${runs[@]}"; do
    set -- $run
    opts=""; [[ $1 == *i5* ]] && opts="-i 5 -e 0.001"
    macros=""; [[ $1 == *-vf ]] && macros="-H macros"
    for P in l iii sil en f x ii; do
      hmmrest --isolated $macros $opts -S train.scp -I mono.mlf -l $P -M "$T/$1" "$F/$2/$P" 2>&1 | iterations $P >> "$T/$1.n"
    done
    diff <(htk_iterations "${1}_iterations" | grep -E '^(l|iii|sil|en|f|x|ii) ') <(sort "$T/$1.n")
    for P in l iii sil en f x ii; do
      mmfcmp --mean 1e-5 --var 1e-5 --trans 1e-5 "$T/$1/$P" "$F/$1/$P" > /dev/null || fail "$1/$P: $(mmfcmp "$T/$1/$P" "$F/$1/$P" 2>&1 | tail -1)"
    done
    # HRest's file: the model alone, without the -H macros
    ! grep -q varFloor1 "$T/$1/l"
  done
  # all 61 phones after hmminit's models: tests/hmminit.bats, which makes them
}

@test "HERest's beam: pruned on the backward pass, utterance 88 loses no more than HERest does" {
  C="$BATS_FILE_TMPDIR/htk"
  htk_full_corpus "$C"
  cd "$C"
  # the monophones HERest's first pass starts from: HInit, then HRest, per phone
  hmminit -H proto -S train.scp -I mono.mlf -M "$T/h0" monolist 2>/dev/null
  hmmrest --isolated -H "$T/h0/hmmdefs" -S train.scp -I mono.mlf -M "$T/h1" monolist 2>/dev/null
  grep -x 'feat/utt088.htk' train.scp > "$T/u88.scp"
  per_frame() { hmmrest -T 1 "$@" -H "$T/h1/hmmdefs" -S "$T/u88.scp" -I mono.mlf -M "$T/o" monolist 2>&1 | sed -n 's/.*utt088.htk: 672 frames, log likelihood per frame //p'; }
  exact=$(per_frame)
  backward=$(per_frame -t 250 150 1000)
  forward=$(per_frame -t 250 150 1000 --forward-beam)
  wide=$(per_frame -t 500)
  echo "utterance 88: exact $exact, HERest's beam $backward, the forward beam $forward (HTK's files: HERest loses 0.037812 a frame)" >&3
  # HERest on HTK's own HRest models: -7.788182 against -7.750370
  awk -v e="$exact" -v b="$backward" -v f="$forward" -v w="$wide" 'BEGIN { exit !(e - b <= 0.037812 + 1e-4 && e - b < e - f && w == e) }'
}
