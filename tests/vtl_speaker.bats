#!/usr/bin/env bats
# The VocalTractLab speaker (recipes/mandarin/local/vtl_speaker.py through make_corpus.sh
# --speaker vtl): every unit maps to gestures VocalTractLab really makes, an unmapped unit is
# an error, a 10-utterance corpus is made from nothing (its venv included) with audio, labels
# and EMA of one duration, an unchanged utterance is kept, and the recipe runs on it end to end.

load test_helper

CONF="$GLOSSA_SOURCE/recipes/mandarin/conf"
SPEAKER="$GLOSSA_SOURCE/recipes/mandarin/local/vtl_speaker.py"

setup_file() {
  export GLOSSA_VTL_VENV="$BATS_FILE_TMPDIR/venv"  # made here, from PyPI, as on first use
  export E="$BATS_FILE_TMPDIR/exp"
  "$GLOSSA_SOURCE/recipes/mandarin/run.sh" --speaker vtl --exp "$E" --limit 10 --stop-stage 0 \
    > "$BATS_FILE_TMPDIR/corpus.out" 2> "$BATS_FILE_TMPDIR/corpus.err"
}

vtl_python() { "$GLOSSA_SOURCE/recipes/utils/vtl_python.sh"; }

@test "every one of the 61 units maps, and VocalTractLab makes a gesture for each that is not a pause" {
  run --separate-stderr "$(vtl_python)" "$SPEAKER" --map "$CONF/vtl.map" --check-units "$CONF/monophones"
  assert_success
  [ "$(echo "$output" | wc -l)" -eq 61 ] && [ "$(wc -l < "$CONF/monophones")" -eq 61 ]
  # sil and sp are pauses; the retroflex initials reach VocalTractLab's postalveolar place
  echo "$output" | grep -qP '^sp\t-\t-$'
  echo "$output" | grep -qP '^zh\td S\t.*tt-postalveolar-fricative'
  echo "$output" | grep -qP '^ang\ta N\t.*tb-velar-closure'
  # the apical vowels follow the lexicon's use: ix after zh ch sh r, iy after z c s
  [ "$(awk '$3 == "ix" { print $2 }' "$CONF/lexicon" | sort -u | tr '\n' ' ')" = "ch r sh zh " ]
  [ "$(awk '$3 == "iy" { print $2 }' "$CONF/lexicon" | sort -u | tr '\n' ' ')" = "c s z " ]
  echo "$output" | grep -qP '^ix\tZ\t.*tt-postalveolar-fricative'
  echo "$output" | grep -qP '^iy\tz\t.*tt-alveolar-fricative'
}

@test "docs/corpus.md's mapping table is recipes/mandarin/conf/vtl.map" {
  diff <(awk '!/^#/ && NF { s = ""; for (i = 2; i <= NF; i++) s = s (i > 2 ? " " : "") $i; printf "| %s | `%s` |\n", $1, s }' "$CONF/vtl.map") \
       <(sed -n '/^| unit | VocalTractLab segments/,/^$/p' "$GLOSSA_SOURCE/docs/corpus.md" | grep '^| [a-z]* | `')
}

@test "a unit with no mapping is an error naming the prompt and the unit, not a silent pause; so is a bad map" {
  mkdir -p "$T/lab"
  printf '0 2000000 sil\n2000000 4000000 xx\n4000000 6000000 sil\n' > "$T/lab/u1.lab"
  printf 'u1\txx1\n' > "$T/prompts"
  printf 'xx xx\n' | cat "$CONF/lexicon" - > "$T/lexicon"
  run --separate-stderr "$(vtl_python)" "$SPEAKER" --map "$CONF/vtl.map" --lexicon "$T/lexicon" --prompts "$T/prompts" \
    --lab-dir "$T/lab" --wav-dir "$T/wav" --ema-dir "$T/ema" --cache-dir "$T/key"
  assert_failure 1
  [[ "$stderr" == *"u1: unit 'xx' has no VocalTractLab mapping"* ]]
  [ -z "$(find "$T/wav" "$T/ema" -type f 2>/dev/null)" ]
  # the map itself: a symbol VocalTractLab does not know, shares that do not add up
  sed 's/^sh    S$/sh    Q/' "$CONF/vtl.map" > "$T/bad.map"
  run --separate-stderr "$(vtl_python)" "$SPEAKER" --map "$T/bad.map" --check-units "$CONF/monophones"
  assert_failure 1
  [[ "$stderr" == *"bad.map:"*": 'Q' is not a VocalTractLab SAMPA symbol"* ]]
  sed 's/^ia    i:0.3 a:0.7$/ia    i:0.3 a:0.6/' "$CONF/vtl.map" > "$T/sum.map"
  run --separate-stderr "$(vtl_python)" "$SPEAKER" --map "$T/sum.map" --check-units "$CONF/monophones"
  assert_failure 1
  [[ "$stderr" == *"the shares of 'ia' sum to 0.9, not 1"* ]]
}

@test "a 10-utterance corpus from nothing: per utterance audio, labels and EMA of one duration, SYNTHETIC said" {
  C="$E/corpus"
  [ -e "$GLOSSA_VTL_VENV/.complete" ]
  [ "$(wc -l < "$C/prompts.tsv")" -eq 10 ]
  grep -q "SYNTHETIC corpus: the VocalTractLab speaker" "$C/README.md"
  for id in $(cut -f1 "$C/prompts.tsv"); do
    lab=$(tail -1 "$C/lab/$id.lab" | awk '{ print $2 / 1e7 }')
    wav=$(wav_samples "$C/wav/$id.wav" | awk '{ print $1 / 16000 }')
    ema=$(grep -vc '^#' "$C/ema/$id.tsv" | awk '{ print ($1 - 1) / 200 }')  # rows less the header
    awk -v l="$lab" -v w="$wav" -v e="$ema" -v id="$id" 'BEGIN {
      if ((l - w) ^ 2 > 0.005 ^ 2 || (l - e) ^ 2 > 0.005 ^ 2) { print id ": labels " l " s, audio " w " s, EMA " e " s"; exit 1 } }'
  done
  head -2 "$C/ema/cmn_0001.tsv" | tail -1 | grep -qP '^time\tT1x\tT1y\tT2x\tT2y\tT3x\tT3y\tUL_x\tUL_y\tLL_x\tLL_y\tJAW_x\tJAW_y$'
  # the tongue tip is in front of the body, the body in front of the back, behind the incisors
  awk -F'\t' 'NR > 2 { if (!($2 < 0 && $2 > $4 && $4 > $6)) bad++ } END { exit bad > 0 }' "$C/ema/cmn_0001.tsv"
  # 16 kHz mono speech that is not silence
  [ "$(perl -e 'open F, $ARGV[0]; binmode F; read F, $h, 28; print unpack("V", substr($h, 24, 4))' "$C/wav/cmn_0001.wav")" -eq 16000 ]
  wav_data "$C/wav/cmn_0001.wav" | perl -e 'local $/; my @s = unpack("s<*", <STDIN>); my $e = 0; $e += $_ * $_ for @s;
    sqrt($e / @s) > 500 or die "rms ", sqrt($e / @s), "\n"'
}

@test "an unchanged utterance is kept; one whose inputs changed is made again, alone" {
  C="$E/corpus"
  cp "$C/wav/cmn_0002.wav" "$T/before.wav"
  "$GLOSSA_SOURCE/recipes/mandarin/local/make_corpus.sh" --speaker vtl --limit 10 "$C" 2> "$T/err"
  made() { cat "$C"/log/corpus.*.log | grep -o '[0-9]* utterances made' | awk '{ s += $1 } END { print s }'; }
  [ "$(made)" -eq 0 ]
  cmp "$T/before.wav" "$C/wav/cmn_0002.wav"
  # the keys are what the outputs were made from: a changed key alone makes that one again
  echo stale > "$C/vtl/cmn_0003.key"
  "$GLOSSA_SOURCE/recipes/mandarin/local/make_corpus.sh" --speaker vtl --limit 10 "$C" 2> "$T/err"
  [ "$(made)" -eq 1 ]
  cmp "$T/before.wav" "$C/wav/cmn_0002.wav"
}

@test "the recipe runs end to end on it with --speaker vtl (8 to train, 2 to test), Table 1 with the acoustic route" {
  C="$E/corpus"
  # two test sentences whose phones the other eight all have
  printf 'cmn_0008\ncmn_0010\n' > "$C/test.list"
  cut -f1 "$C/prompts.tsv" | grep -vxF -f "$C/test.list" > "$C/train.list"
  missing=$(comm -23 <(cat "$C/lab/cmn_0008.lab" "$C/lab/cmn_0010.lab" | awk '{ print $3 }' | sort -u) \
                     <(sed "s|.*|$C/lab/&.lab|" "$C/train.list" | xargs cat | awk '{ print $3 }' | sort -u))
  [ -z "$missing" ] || fail "the test sentences have phones no training sentence has: $missing"
  "$GLOSSA_SOURCE/recipes/mandarin/run.sh" --speaker vtl --exp "$E" --stage 1 --iters 1 --anim 1 > "$T/out" 2> "$T/err" ||
    { tail -5 "$T/err"; false; }
  grep -q "the VocalTractLab speaker (SYNTHETIC" "$E/results.md"
  grep -q "^| Average | .* | .* | 2.58 | 2.06 |" "$E/results.md"
  # conditioned on the speech: with aligned durations and from the speech alone, 2 systems x 7
  [ "$(awk -F'\t' '$7 == "joint" && $2 == "aligned"' "$E/results.tsv" | wc -l)" -eq 14 ]
  [ "$(awk -F'\t' '$7 == "joint" && $2 == "recognised"' "$E/results.tsv" | wc -l)" -eq 14 ]
  awk -F'\t' 'NR > 1 && !($4 > 0 && $4 < 20) { print; bad = 1 } END { exit bad }' "$E/results.tsv"
  [ -s "$E/mono/joint/joint" ] && [ -s "$E/tri/joint/joint" ]
  # the wiring: the monophones' joint states with the cross-covariance zeroed generate the
  # alignment-only trajectory exactly; with it, another one
  grep -q '^<STATE>' "$E/mono/joint/joint"
  awk '/^<CROSS>/ { printf "%s %s", $1, $2; for (i = 3; i <= NF; i++) printf " 0"; print ""; next } { print }' "$E/mono/joint/joint" > "$T/zero"
  sys=(-H "$E/mono/final/hmmdefs" --dur-mmf "$E/mono/dur/durations.mmf" -w "$CONF/win/win1" -w "$CONF/win/win2" -w "$CONF/win/win3")
  mlpg "${sys[@]}" --joint "$T/zero" --acoustic "$E/am/mfc/cmn_0008.mfc" -o "$T/zero.f32" "$E/gen/labels/aligned/cmn_0008.lab"
  cmp "$T/zero.f32" "$E/gen/mono.aligned/cmn_0008.norm.f32"
  ! cmp -s "$E/gen/mono.aligned.joint/cmn_0008.norm.f32" "$E/gen/mono.aligned/cmn_0008.norm.f32"
  id=$(head -1 "$E/anim.list")
  [ "$(ls "$E/anim/$id/frames" | wc -l)" -gt 20 ]
}
@test "text to speech and tongue in sync: predicted timing, a trajectory and VocalTractLab speech of one length" {
  [ -s "$E/tri/dur/tied/durations.mmf" ] || skip "needs the trained run of the test before"
  pinyin=$(awk -F'\t' '$1 == "cmn_0008" { print $NF }' "$E/corpus/prompts.tsv")
  "$GLOSSA_SOURCE/recipes/mandarin/local/text2tongue.sh" --exp "$E" --rate 1.2 "$pinyin" "$T/t2t" 2> "$T/err" || { cat "$T/err"; false; }
  frames=$(( $(stat -c %s "$T/t2t/utt.f32") / 24 ))
  lab=$(tail -1 "$T/t2t/utt.lab" | awk '{ print $2 / 50000 }')
  wav=$(wav_samples "$T/t2t/utt.wav" | awk '{ print $1 / 80 }')   # 5 ms frames of 16 kHz audio
  awk -v f="$frames" -v l="$lab" -v w="$wav" 'BEGIN { exit !((f - l) ^ 2 < 1 && (f - w) ^ 2 <= 1) }' ||
    fail "trajectory $frames frames, labels $lab, speech $wav"
  # the predicted timing says the prompt's phones
  [ "$(awk '{ print $3 }' "$T/t2t/utt.lab" | tr '\n' ' ')" = "$(awk '{ print $3 }' "$E/corpus/lab/cmn_0008.lab" | tr '\n' ' ')" ]
  [ "$(ls "$T/t2t/anim/frames" | wc -l)" -gt 10 ]
  grep -q '"audio": *"audio.wav"' "$T/t2t/viewer/manifest.json"
}
# SPDX-License-Identifier: GPL-3.0-or-later
