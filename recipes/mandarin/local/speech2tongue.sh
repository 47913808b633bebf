#!/usr/bin/env bash
# Speech to tongue in one command: speech and its pinyin -> forced alignment (acoustic models)
# -> trajectory (mlpg, triphones) -> tongue animation (tdeform: OBJ sequence, pictures, video
# with the input sound). Needs a trained run of recipes/mandarin/run.sh (stages 0-4).
#
#   recipes/mandarin/local/speech2tongue.sh [--exp DIR] [--resample] WAV "PINYIN" OUT
#
# WAV must be 16 kHz mono (the acoustic models' rate) unless --resample converts it.
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
conf=$root/recipes/mandarin/conf
exp=$root/recipes/mandarin/exp resample=false
. "$root/recipes/utils/parse_options.sh"
[ $# -eq 3 ] || { sed -n '6p' "$0" >&2; exit 2; }
wav=$1 pinyin=$2 out=$3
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
printf '%s\t%s\n' "$id" "$pinyin" > "$out/prompt.tsv"
hmmalign -H "$exp/am/final/hmmdefs" --pinyin "$out/prompt.tsv" --lexicon "$conf/lexicon" --sp sp -l "$out" "$exp/phones" "$out/$id.mfc" 2>/dev/null
mlpg -H "$exp/tri/final/hmmdefs" --triphones --tree "$exp/tri/trees" --list "$exp/tri/tiedlist" \
  -w "$conf/win/win1" -w "$conf/win/win2" -w "$conf/win/win3" -o "$out/$id.norm.f32" "$out/$id.lab"
"$root/recipes/mandarin/local/denormalise.sh" "$exp/feats/norm.stats" < "$out/$id.norm.f32" > "$out/$id.f32"
read -r -a mean < <(awk '!/^#/ && NF == 3 { printf "%s ", $2 } END { print "" }' "$exp/feats/norm.stats")
"$root/recipes/mandarin/local/animate.sh" --tongue "$build/share/glossa" --ref "${mean[*]:0:6}" \
  --wav "$wav" --prediction "$out/$id.f32" --out "$out/anim"
echo "$0: $out/$id.lab (alignment), $out/$id.f32 (T1x..T3y, mm, 200 Hz), $out/anim/ (frames, pictures, video)" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
