#!/usr/bin/env bats
# recipes/mandarin/run.sh, reduced (40 prompts, one pass per step, one animation): every stage
# runs, Table 1 and an animation come out, a failing step stops the run and names its log, and
# --stage resumes.

load test_helper

RUN="$GLOSSA_SOURCE/recipes/mandarin/run.sh"

setup_file() {
  export E="$BATS_FILE_TMPDIR/exp"
  "$RUN" --exp "$E" --limit 40 --iters 1 --anim 1 > "$BATS_FILE_TMPDIR/out" 2> "$BATS_FILE_TMPDIR/err"
}

@test "every stage runs and logs: corpus, features, mono, tri, acoustic, alignment, generation, animation" {
  for l in corpus feats.train feats.test mono.init mono.rest1 tri.clone tri.cluster tri.tied1 am.mfcc am.align \
           am.syllables am.recognise.1 am.realign.1 am.syllable.accuracy am.phone.accuracy gen.tri.recognised.durations gen.tri.recognised.joint \
           am.phoneloop am.recognise.phones.1 am.phoneloop.accuracy gen.mono.phoneloop.durations gen.tri.phoneloop.joint \
           mono.durations tri.durations tri.durations.cluster mono.joint tri.joint gen.mono.aligned.durations \
           gen.tri.true.proportional gen.tri.aligned.joint evaluate; do
    [ -s "$E/log/$l.log" ] || [ -e "$E/log/$l.log" ] || fail "no log for step $l"
  done
  grep -q "done; results in" "$BATS_FILE_TMPDIR/err"
  [ -s "$E/tri/trees" ] && [ -s "$E/tri/tiedlist" ]
  grep -q "boundaries within 20 ms" "$E/log/am.accuracy.log"
}

@test "Table 1 is printed and saved: 7 rows per system, RMS in mm, the paper's numbers, the synthetic statement" {
  grep -q "^| T1x |" "$BATS_FILE_TMPDIR/out"
  [ "$(grep -c '^| [TA][0-9a-z]* |' "$E/results.md")" -eq 42 ]  # aligned, true, conditioned on the speech, speech alone (2), from text
  grep -q "SYNTHETIC" "$E/results.md"
  grep -q "| Average | .* | .* | 2.58 | 2.06 |" "$E/results.md"
  # 2 systems x (2 durations x 2 splits + aligned conditioned on the speech + speech alone by the
  # syllable loop and by the phone loop, each with and without conditioning + from text) x 7
  [ "$(awk -F'\t' 'NR > 1' "$E/results.tsv" | wc -l)" -eq 140 ]
  # the speech alone: the recognised syllables' and phones' accuracies, as hmmscore gives them
  grep -Eq 'Recognised$' "$E/results.md" && grep -Eq '^syllables: [0-9.]+% correct, -?[0-9.]+% accurate \(silences aside\); phones, aligned: [0-9.]+% correct' "$E/results.md"
  grep -q '^| channel | mono: aligned | mono: speech alone |' "$E/results.md"
  # and by the phone loop, its accuracy beside it
  grep -q '^| channel | mono: syllable loop | mono: phone loop |' "$E/results.md"
  grep -Eq 'Recognised phones: [0-9.]+% correct, -?[0-9.]+% accurate' "$E/results.md"
  grep -q '^WORD: %Corr=' "$E/log/am.phoneloop.accuracy.log"
  # every RMS finite and plausible (a tongue sensor predicted within 10 mm), correlations in [-1, 1]
  awk -F'\t' 'NR > 1 && !($4 > 0 && $4 < 10 && $5 >= -1 && $5 <= 1) { print; bad = 1 } END { exit bad }' "$E/results.tsv"
}

@test "Table 1 has both state splits; the duration models' split beats the proportional one on average" {
  grep -q '^| aligned | duration models |' "$E/results.md"
  grep -q '^| true | proportional |' "$E/results.md"
  for sys in mono tri; do for dur in aligned true; do
    awk -F'\t' -v s=$sys -v d=$dur '$1 == s && $2 == d && $3 == "Average" { r[$7] = $4 }
      END { if (!(r["durations"] < r["proportional"])) { print s, d, r["durations"], r["proportional"]; exit 1 } }' "$E/results.tsv" ||
      fail "$sys $dur: the duration models do not beat the proportional split"
  done; done
  [ -s "$E/tri/dur/trees" ] && [ -s "$E/tri/dur/tiedlist" ]
}

@test "from text alone: durations predicted, the duration error reported, and the text-only tongue further off than the aligned one" {
  [ -s "$E/durations.tsv" ]
  awk -F'\t' 'NR > 1 && !($2 > 10 && $3 > 0 && $3 < 200) { print; bad = 1 } END { exit bad }' "$E/durations.tsv"
  grep -q "^Duration error of the [0-9]* test phones" "$E/results.md"
  grep -q "The gap between text-only and aligned durations, triphones: +" "$E/results.md"
  # the prediction says the prompt's phones (sil, initials and finals, sp at the comma, sil)
  id=$(head -1 "$E/corpus/test.list")
  [ "$(awk 'NF == 4 { sub(/^.*-/, "", $4); sub(/\+.*$/, "", $4); print $4 }' "$E/gen/tri.text/$id.states" | tr '\n' ' ')" = \
    "$(awk '{ print $3 }' "$E/gen/labels/true/$id.lab" | tr '\n' ' ')" ]
}

@test "every final MMF says the kind of the features it was trained on, as HERest and HVite require" {
  kind_of() { sed -n 's/^<VECSIZE> [0-9]*<NULLD><\([A-Z0-9_]*\)><DIAGC>$/\1/p' "$1"; }
  for sys in mono tri; do [ "$(kind_of "$E/$sys/final/hmmdefs")" = USER_D_A ] || fail "$sys: $(kind_of "$E/$sys/final/hmmdefs")"; done
  [ "$(kind_of "$E/am/final/hmmdefs")" = MFCC_D_A_0 ] || fail "am: $(kind_of "$E/am/final/hmmdefs")"
  # and the features say the same: USER_D_A = 9 + 0400 + 01000; MFCC_D_A_0 with HCopy's _K
  f=$(ls "$E"/feats/train/*.htk | head -1)
  [ "$(htk_header "$f" | cut -d' ' -f4)" -eq $((9 + 0400 + 01000)) ]
  m=$(find "$E/am" -name '*.mfc' | head -1)
  [ "$(htk_header "$m" | cut -d' ' -f4)" -eq $((6 + 0400 + 01000 + 020000 + 010000)) ]
}

@test "an animation: OBJ sequences with and without volume, pictures, tracks, a video; the mouth around the tongue" {
  id=$(head -1 "$E/anim.list")
  a="$E/anim/$id"
  n=$(ls "$a/frames" | wc -l)
  [ "$n" -gt 20 ] && [ "$(ls "$a/frames-novol" | wc -l)" -eq "$n" ]
  for f in profile.png volume.png tracks.png; do [ "$(head -c 4 "$a/$f" | od -An -c | tr -d ' ')" = "211PNG" ]; done
  if command -v ffmpeg >/dev/null; then [ -s "$a/tongue.mp4" ]; fi
  # the default tongue's palate and jaw in the viewer, and cut at the midline for the pictures
  grep -q '"name":"palate"' "$E/viewer/$id/manifest.json"
  grep -q '"name":"jaw"' "$E/viewer/$id/manifest.json"
  run --separate-stderr "$GLOSSA_SOURCE/recipes/mandarin/local/animate.sh" --tongue "$GLOSSA_TONGUE" --ref "0 0 0 0 0 0" \
    --prediction "$E/gen/tri.aligned/$id.f32" --context "$T/nothing.obj" --out "$T/anim"
  assert_failure 1
  [[ "$stderr" == *"--context: no $T/nothing.obj"* ]]
}

@test "the trained triphone system as an HTS voice: hts_engine gives mlpg's state durations and trajectory" {
  command -v hts_engine_generate > /dev/null || fail "hts_engine_generate was not built: no hts_engine API (make deps)"
  w="$GLOSSA_SOURCE/recipes/mandarin/conf/win"
  sys=(-H "$E/tri/final/hmmdefs" --tree "$E/tri/trees" --dur-mmf "$E/tri/dur/tied/durations.mmf" --dur-tree "$E/tri/dur/trees"
       -w "$w/win1" -w "$w/win2" -w "$w/win3")
  htsvoice "${sys[@]}" -o "$T/tri.htsvoice" 2> /dev/null
  # a test sentence's phones as the triphones mlpg makes of them (names only, then with times)
  id=$(head -1 "$E/corpus/test.list")
  awk '{ print $3 }' "$E/gen/labels/true/$id.lab" > "$T/mono.lab"
  mlpg "${sys[@]}" --triphones --state-labels "$T/names.st" -o "$T/x.f32" "$T/mono.lab"
  awk '$3 ~ /\[2\]$/ { sub(/\[2\]$/, "", $3); print $3 }' "$T/names.st" > "$T/u.lab"
  paste -d' ' <(awk '{ print $1, $2 }' "$E/gen/labels/true/$id.lab") "$T/u.lab" > "$T/t.lab"
  grep -q -- '-.*+' "$T/u.lab"
  # within 1e-5 in the models' normalised units: below 1e-4 mm for any channel's spread under 10 mm
  for mode in "untimed::u" "timed:-a:t" "rate:-r 1.3:u"; do
    IFS=: read -r name opt lab <<< "$mode"
    rate=()
    [ "$name" = rate ] && rate=(--rate 1.3)
    # shellcheck disable=SC2086
    hts_engine_generate $opt "$T/tri.htsvoice" "$T/$lab.lab" "$T/hts.f32" "$T/hts.st"
    mlpg "${sys[@]}" "${rate[@]}" --state-labels "$T/glossa.st" -o "$T/glossa.f32" "$T/$lab.lab"
    diff <(awk '{ print $2 - $1, $3 }' "$T/hts.st") <(awk '{ print $2 - $1, $3 }' "$T/glossa.st") > /dev/null ||
      fail "$name: state durations differ"
    aeq -a 1e-5 "$T/hts.f32" "$T/glossa.f32" > /dev/null || fail "$name: $(aeq -a 1e-5 "$T/hts.f32" "$T/glossa.f32" 2>&1)"
  done
}

@test "a failing step stops the run, names its log; --stage resumes after the fix" {
  cp "$E/feats/train/labels.mlf" "$BATS_FILE_TMPDIR/good.mlf"
  echo "garbage" >> "$E/feats/train/labels.mlf"
  run --separate-stderr "$RUN" --exp "$E" --limit 40 --iters 1 --stage 2 --stop-stage 2
  assert_failure 1
  [[ "$stderr" == *"step 'mono.init' failed; see $E/log/mono.init.log (resume with --stage 2)"* ]]
  cp "$BATS_FILE_TMPDIR/good.mlf" "$E/feats/train/labels.mlf"
  "$RUN" --exp "$E" --limit 40 --iters 1 --stage 2 --stop-stage 2 2>/dev/null
  [ -s "$E/mono/final/hmmdefs" ]
  run "$RUN" --nj 0
  assert_failure 2
}

@test "speech to tongue in one command: new speech, with its pinyin or alone, to an animation; bad audio is refused" {
  pinyin2wav -l "$GLOSSA_SOURCE/recipes/mandarin/conf/lexicon" "ni3 hao3 , shi4 jie4 ." "$T/hello.wav" "$T/hello.true.lab"
  "$GLOSSA_SOURCE/recipes/mandarin/local/speech2tongue.sh" --exp "$E" "$T/hello.wav" "ni3 hao3 , shi4 jie4 ." "$T/out"
  run awk '{ print $3 }' "$T/out/hello.lab"
  assert_output --partial $'n\ni\nh\nao'
  [ "$(ls "$T/out/anim/frames" | wc -l)" -gt 10 ]
  # the speech alone: its syllables recognised (a syllable bigram of the training prompts), then
  # aligned; no label file goes in
  "$GLOSSA_SOURCE/recipes/mandarin/local/speech2tongue.sh" --exp "$E" "$T/hello.wav" "$T/alone" 2> "$T/alone.err"
  [ -s "$E/am/syllables/bgnet" ]
  grep -q "recognised: " "$T/alone.err"
  [ -s "$T/alone/hello.syllables" ] && [ -s "$T/alone/hello.f32" ]
  [ "$(ls "$T/alone/anim/frames" | wc -l)" -gt 10 ]
  # or with no lexicon: the phones of the run's phone loop, their times the durations
  "$GLOSSA_SOURCE/recipes/mandarin/local/speech2tongue.sh" --exp "$E" --loop phones "$T/hello.wav" "$T/phones" 2> "$T/phones.err"
  grep -q "recognised phones: " "$T/phones.err"
  [ -s "$T/phones/hello.phones" ] && [ -s "$T/phones/hello.f32" ] && [ -s "$T/phones/hello.lab" ]
  run "$GLOSSA_SOURCE/recipes/mandarin/local/speech2tongue.sh" --exp "$E" --loop words "$T/hello.wav" "$T/words"
  assert_failure 2
  # 22.05 kHz speech for 16 kHz models: refused without --resample
  perl -e 'print "RIFF", pack("V", 36 + 44100), "WAVEfmt ", pack("VvvVVvv", 16, 1, 1, 22050, 44100, 2, 16), "data", pack("V", 44100), pack("s*", map { int(3000 * sin($_ / 7)) } 1 .. 22050)' > "$T/fast.wav"
  run --separate-stderr "$GLOSSA_SOURCE/recipes/mandarin/local/speech2tongue.sh" --exp "$E" "$T/fast.wav" "ni3 hao3 ." "$T/out2"
  assert_failure 1
  [[ "$stderr" == *"sample rate 22050 Hz, but the configuration (SOURCERATE) expects 16000 Hz"* ]]
}
# SPDX-License-Identifier: GPL-3.0-or-later
