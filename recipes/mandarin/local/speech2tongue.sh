#!/usr/bin/env bash
# Speech to tongue in one command: speech (and its pinyin, if known) -> the phones and their times
# -> trajectory (mlpg, triphones) -> tongue animation (tdeform: OBJ sequence, pictures, video with
# the input sound). Needs a trained run of recipes/mandarin/run.sh (stages 0-4).
#
#   recipes/mandarin/local/speech2tongue.sh [--exp DIR] [--resample] [--loop syllables|phones] WAV ["PINYIN"] OUT
#
# With PINYIN, its syllables are aligned to the speech (hmmalign). Without, the speech alone: the
# syllables are recognised (hmmdecode, the acoustic models on a syllable loop weighted by a
# syllable bigram of the training prompts, made once in EXP/am/syllables), written to
# OUT/ID.syllables, and then aligned; or with --loop phones, no lexicon: the phones are
# recognised on the run's phone loop (EXP/am/phoneloop, a phone bigram of the training labels)
# and their times are the durations (OUT/ID.phones). WAV must be 16 kHz mono (the acoustic
# models' rate) unless --resample converts it.
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
conf=$root/recipes/mandarin/conf
exp=$root/recipes/mandarin/exp resample=false loop=syllables
. "$root/recipes/utils/parse_options.sh"
case $loop in syllables|phones) ;; *) echo "$0: --loop must be syllables or phones, not '$loop'" >&2; exit 2 ;; esac
case $# in
  2) wav=$1 pinyin="" out=$2 ;;
  3) wav=$1 pinyin=$2 out=$3 ;;
  *) sed -n '6p' "$0" >&2; exit 2 ;;
esac
build=${GLOSSA_BUILD:-$root/build}
export PATH=$build:$PATH
for f in "$exp/am/final/hmmdefs" "$exp/tri/final/hmmdefs" "$exp/feats/norm.stats" "$exp/phones"; do
  [ -s "$f" ] || { echo "$0: $f: missing; train first (recipes/mandarin/run.sh --exp $exp --stop-stage 4)" >&2; exit 1; }
done
mkdir -p "$out"
id=$(basename "$wav" .wav)
resample_opt=()
$resample && resample_opt=(--resample)
wav2feat -C "$conf/mfcc.conf" "${resample_opt[@]}" "$wav" "$out/$id.mfc"
if [ -z "$pinyin" ] && [ "$loop" = phones ]; then
  net=$exp/am/phoneloop
  [ -s "$net/bgnet" ] || { echo "$0: $net/bgnet: missing; train first (recipes/mandarin/run.sh --exp $exp --stop-stage 4)" >&2; exit 1; }
  hmmdecode -H "$exp/am/final/hmmdefs" -w "$net/bgnet" -s 5 -p -10 -t 200 -l "$out" -y lab "$net/dict" "$exp/phones" "$out/$id.mfc" 2> /dev/null
  phones=$(awk '$3 != "sil" { printf "%s%s", sep, $3; sep = " " }' "$out/$id.lab")
  [ -n "$phones" ] || { echo "$0: $wav: no phone recognised, only silence" >&2; exit 1; }
  echo "$phones" > "$out/$id.phones"
elif [ -z "$pinyin" ]; then
  net=$exp/am/syllables corpus=$exp/corpus
  [ -s "$net/bgnet" ] || "$root/recipes/mandarin/local/syllable_network.sh" --corpus "$corpus" "$exp/phones" "$net"
  hmmdecode -H "$exp/am/final/hmmdefs" -w "$net/bgnet" -s 5 -p -10 -t 200 -l '*' -i "$out/$id.rec.mlf" "$net/dict" "$exp/phones" "$out/$id.mfc" 2> /dev/null
  pinyin=$(awk '/^[0-9]/ && $3 != "sil" { printf "%s%s", sep, $3; sep = " " }' "$out/$id.rec.mlf")
  [ -n "$pinyin" ] || { echo "$0: $wav: no syllable recognised, only silence" >&2; exit 1; }
  echo "$pinyin" > "$out/$id.syllables"
fi
if [ -n "$pinyin" ]; then
  printf '%s\t%s\n' "$id" "$pinyin" > "$out/prompt.tsv"
  hmmalign -H "$exp/am/final/hmmdefs" --pinyin "$out/prompt.tsv" --lexicon "$conf/lexicon" --sp sp -l "$out" "$exp/phones" "$out/$id.mfc" 2>/dev/null
fi
mlpg -H "$exp/tri/final/hmmdefs" --triphones --tree "$exp/tri/trees" --list "$exp/tri/tiedlist" \
  -w "$conf/win/win1" -w "$conf/win/win2" -w "$conf/win/win3" -o "$out/$id.norm.f32" "$out/$id.lab"
"$root/recipes/mandarin/local/denormalise.sh" "$exp/feats/norm.stats" < "$out/$id.norm.f32" > "$out/$id.f32"
read -r -a mean < <(awk '!/^#/ && NF == 3 { printf "%s ", $2 } END { print "" }' "$exp/feats/norm.stats")
"$root/recipes/mandarin/local/animate.sh" --tongue "$build/share/glossa" --ref "${mean[*]:0:6}" \
  --wav "$wav" --prediction "$out/$id.f32" --out "$out/anim"
[ -s "$out/$id.syllables" ] && echo "$0: recognised: $(cat "$out/$id.syllables")" >&2
[ -s "$out/$id.phones" ] && echo "$0: recognised phones: $(cat "$out/$id.phones")" >&2
echo "$0: $out/$id.lab (alignment), $out/$id.f32 (T1x..T3y, mm, 200 Hz), $out/anim/ (frames, pictures, video)" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
