#!/usr/bin/env bash
# Text to speech and tongue, in sync: a pinyin sentence nobody has recorded -> untimed phones
# (the lexicon) -> every state's duration from the triphone duration models -> trajectory (mlpg)
# -> the VocalTractLab speaker saying the same phones at the same predicted times
# (local/vtl_speaker.py) -> tongue animation with that speech (tdeform, pictures, video).
# Needs a trained run of recipes/mandarin/run.sh (stages 0-3).
#
#   recipes/mandarin/local/text2tongue.sh [--exp DIR] [--rate R] [--speech vtl|none] "PINYIN" OUT
#
# --rate: speaking rate (hts_engine's -r; 1 = the duration models' means). --speech none makes
# no audio (no VocalTractLab needed). OUT gets utt.lab (the predicted phone timing, HTK),
# utt.states, utt.f32 (T1x..T3y, mm, 200 Hz), utt.wav (16 kHz, SYNTHETIC), anim/ and viewer/
# (the browser viewer's bundle, playing the speech with the tongue).
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
conf=$root/recipes/mandarin/conf
exp=$root/recipes/mandarin/exp rate=1 speech=vtl
. "$root/recipes/utils/parse_options.sh"
[ $# -eq 2 ] || { sed -n '8p' "$0" >&2; exit 2; }
case "$speech" in vtl|none) ;; *) echo "$0: --speech must be vtl or none, not '$speech'" >&2; exit 2 ;; esac
pinyin=$1 out=$2
build=${GLOSSA_BUILD:-$root/build}
export PATH=$build:$PATH
for f in "$exp/tri/final/hmmdefs" "$exp/tri/dur/tied/durations.mmf" "$exp/feats/norm.stats"; do
  [ -s "$f" ] || { echo "$0: $f: missing; train first (recipes/mandarin/run.sh --exp $exp --stop-stage 3)" >&2; exit 1; }
done
mkdir -p "$out/lab"
mlpg -H "$exp/tri/final/hmmdefs" --triphones --tree "$exp/tri/trees" --list "$exp/tri/tiedlist" \
  --dur-mmf "$exp/tri/dur/tied/durations.mmf" --dur-tree "$exp/tri/dur/trees" --dur-list "$exp/tri/dur/tiedlist" --rate "$rate" \
  -w "$conf/win/win1" -w "$conf/win/win2" -w "$conf/win/win3" --pinyin "$pinyin" --lexicon "$conf/lexicon" \
  --state-labels "$out/utt.states" -o "$out/utt.norm.f32"
"$root/recipes/mandarin/local/denormalise.sh" "$exp/feats/norm.stats" < "$out/utt.norm.f32" > "$out/utt.f32"
# the phones' predicted times: each phone from its first state to the next phone's first state
awk 'NF == 4 { if (n) print s, $1, p; s = $1; p = $4; sub(/^.*-/, "", p); sub(/\+.*$/, "", p); n++ } { e = $2 } END { print s, e, p }' \
  "$out/utt.states" > "$out/utt.lab"
cp "$out/utt.lab" "$out/lab/utt.lab"
wav_opt=()
if [ "$speech" = vtl ]; then
  printf 'utt\t%s\n' "$pinyin" > "$out/prompt.tsv"
  "$("$root/recipes/utils/vtl_python.sh")" "$root/recipes/mandarin/local/vtl_speaker.py" --map "$conf/vtl.map" --lexicon "$conf/lexicon" \
    --prompts "$out/prompt.tsv" --lab-dir "$out/lab" --wav-dir "$out" --ema-dir "$out/vtl" --cache-dir "$out/vtl"
  wav_opt=(--wav "$out/utt.wav")
fi
read -r -a mean < <(awk '!/^#/ && NF == 3 { printf "%s ", $2 } END { print "" }' "$exp/feats/norm.stats")
"$root/recipes/mandarin/local/animate.sh" --tongue "$build/share/glossa" --ref "${mean[*]:0:6}" "${wav_opt[@]}" \
  --prediction "$out/utt.f32" --out "$out/anim"
# the browser viewer's bundle: the tongue with the speech it was made for
"$root/recipes/steps/make_viewer_bundle.sh" --mesh "$build/share/glossa/tongue.off" --keys "$build/share/glossa/tongue.keys" \
  --trajectory "$out/utt.f32" --registration "$out/anim/registration" "${wav_opt[@]}" --title "$pinyin (from text)" --synthetic \
  "$out/viewer" 2> "$out/viewer.log" || { cat "$out/viewer.log" >&2; exit 1; }
echo "$0: $out/utt.lab (predicted timing), $out/utt.f32 (T1x..T3y, mm, 200 Hz)${wav_opt:+, $out/utt.wav (speech)}, $out/anim/," \
  "$out/viewer/ (python3 -m http.server -d $out/viewer 8000)" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
