#!/usr/bin/env bats
# hmmalign: forced alignment of the virtual speaker's test speech with acoustic monophones.

load test_helper

R="$GLOSSA_SOURCE/recipes/mandarin"

# A small virtual-speaker corpus, MFCCs, and monophones trained on it (once for the file).
setup_file() {
  export W="$BATS_FILE_TMPDIR"
  "$R/local/make_corpus.sh" --limit 60 "$W/c" 2>/dev/null
  mkdir -p "$W/mfc"
  for id in $(cut -f1 "$W/c/prompts.tsv"); do echo "$W/c/wav/$id.wav $W/mfc/$id.mfc"; done > "$W/wav2mfc.scp"
  wav2feat -C "$R/conf/mfcc.conf" -S "$W/wav2mfc.scp" 2>/dev/null
  sed "s|.*|$W/mfc/&.mfc|" "$W/c/train.list" > "$W/train.scp"
  sed "s|.*|$W/mfc/&.mfc|" "$W/c/test.list" > "$W/test.scp"
  lab2htk --feature-dir "$W/mfc" --feature-ext mfc --clip -i "$W/train.mlf" $(sed "s|.*|$W/c/lab/&.lab|" "$W/c/train.list") 2>/dev/null
  lab2htk --feature-dir "$W/mfc" --feature-ext mfc --clip -i "$W/test.mlf" $(sed "s|.*|$W/c/lab/&.lab|" "$W/c/test.list") 2>/dev/null
  cat "$W"/c/lab/*.lab | awk '{ print $3 }' | sort -u > "$W/phones"
  hmminit --kind MFCC_0_D_A -f 0.01 -m 1 -S "$W/train.scp" -I "$W/train.mlf" -M "$W/hmm0" "$W/phones" 2>/dev/null
  hmmrest -m 1 -H "$W/hmm0/hmmdefs" -H "$W/hmm0/vFloors" -S "$W/train.scp" -I "$W/train.mlf" -M "$W/hmm1" "$W/phones" 2>/dev/null
  hmmrest -m 1 -H "$W/hmm1/hmmdefs" -H "$W/hmm0/vFloors" -S "$W/train.scp" -I "$W/train.mlf" -M "$W/hmm2" "$W/phones" 2>/dev/null
}

@test "pinyin transcripts with optional sp: boundaries within 20 ms of the true ones (>= 90 % on 57 training utterances)" {
  hmmalign -H "$W/hmm2/hmmdefs" -S "$W/test.scp" --pinyin "$W/c/prompts.tsv" --lexicon "$R/conf/lexicon" --sp sp \
    -i "$W/pinyin.mlf" "$W/phones"
  run "$GLOSSA_SOURCE/recipes/steps/align_accuracy.sh" "$W/test.mlf" "$W/pinyin.mlf"
  assert_success
  echo "$output"
  awk '{ sub("%", "", $5); exit !($5 >= 90) }' <<< "$output"
}

@test "label transcripts give the same phones; -f writes HTS-style state alignments" {
  hmmalign -H "$W/hmm2/hmmdefs" -S "$W/test.scp" -I "$W/test.mlf" --sp sp -i "$W/lab.mlf" "$W/phones"
  "$GLOSSA_SOURCE/recipes/steps/align_accuracy.sh" "$W/test.mlf" "$W/lab.mlf"
  hmmalign -H "$W/hmm2/hmmdefs" -S "$W/test.scp" -I "$W/test.mlf" -f --scores -l "$T" "$W/phones"
  id=$(head -1 "$W/c/test.list")
  run head -2 "$T/$id.lab"
  [[ "${lines[0]}" =~ ^0\ [0-9]+\ sil\[2\]\ -?[0-9.e+-]+\ sil\ -?[0-9.e+-]+$ ]]
  [[ "${lines[1]}" =~ \ sil\[3\]\ -?[0-9.e+-]+$ ]]
  # five states per phone, contiguous, ending where the features end
  [ $(( $(wc -l < "$T/$id.lab") % 5 )) -eq 0 ]
  awk 'NR > 1 && $1 != e { exit 1 } { e = $2 }' "$T/$id.lab"
  frames=$(htk_header "$W/mfc/$id.mfc" | cut -d' ' -f1)
  [ "$(tail -1 "$T/$id.lab" | cut -d' ' -f2)" -eq $((frames * 50000)) ]
}

@test "bad input: unknown syllable, features of another size, too few frames; one line each" {
  id=$(head -1 "$W/c/test.list")
  printf '%s\tni3 hoa3 .\n' "$id" > "$T/bad.tsv"
  run --separate-stderr hmmalign -H "$W/hmm2/hmmdefs" --pinyin "$T/bad.tsv" --lexicon "$R/conf/lexicon" -i "$T/o.mlf" "$W/phones" "$W/mfc/$id.mfc"
  assert_bad_input "$T/o.mlf" "bad.tsv: utterance $id: syllable 'hoa3' is not in the lexicon"
  ema2feat --corpus glossa "$W/c/ema/$id.tsv" "$T/$id.htk"
  run --separate-stderr hmmalign -H "$W/hmm2/hmmdefs" -I "$W/test.mlf" -i "$T/o.mlf" "$W/phones" "$T/$id.htk"
  assert_bad_input "$T/o.mlf" "$id.htk: byte 8: features of kind USER_D_A with 18 values a frame, the models MFCC_D_A_0 with 39"
  printf '%s\t%s\n' "$id" "$(printf 'ma1 %.0s' $(seq 200)) ." > "$T/long.tsv"
  run --separate-stderr hmmalign -H "$W/hmm2/hmmdefs" --pinyin "$T/long.tsv" --lexicon "$R/conf/lexicon" -i "$T/o.mlf" "$W/phones" "$W/mfc/$id.mfc"
  assert_bad_input "$T/o.mlf" "cannot hold the 402 models of the transcript"
  run hmmalign -H "$W/hmm2/hmmdefs" "$W/phones"
  assert_failure 2
}

@test "a tee model in the set: sp may take no frames, and a skipped sp leaves no label" {
  load hmm_helper
  C="$BATS_FILE_TMPDIR/bench40"
  bench_corpus "$C"
  cd "$C"
  hmminit -S train.scp -I mono.mlf -M "$T/h0" monolist 2>/dev/null
  make_tee_sp "$T/h0/hmmdefs" "$T/tee.mmf"
  # a tee that is almost always taken: every sp is skipped, every other phone is aligned
  perl -0777 -pi -e 's{(~h "sp".*?<TRANSP> 3\n)\s*0 0.7 0.3\n}{$1 0 1e-6 0.999999\n}s' "$T/tee.mmf"
  run hmmalign -H "$T/tee.mmf" -I mono.mlf -i "$T/al.mlf" monolist $(head -3 train.scp)
  assert_success
  ! grep -q ' sp$' "$T/al.mlf"
  [ "$(grep -c '^[0-9]' "$T/al.mlf")" -eq "$(awk '/utt00[123]/ { on = 1; next } /^\.$/ { on = 0 } on && $3 != "sp"' mono.mlf | wc -l)" ]
}
# SPDX-License-Identifier: GPL-3.0-or-later
