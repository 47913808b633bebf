#!/usr/bin/env bash
# The virtual speakers beside real EMA: docs/emasynth-calibration.md and docs/img/emasynth-vs-real.svg.
#
#   scripts/emasynth-calibration.sh [CORPUS [VTL-CORPUS]]
#
# CORPUS is a built virtual-speaker corpus (recipes/mandarin/local/make_corpus.sh; built into a
# temporary folder when not given or given as ""); VTL-CORPUS one of the VocalTractLab speaker
# (make_corpus.sh --speaker vtl; about 40 minutes to build, so only used when given). The real tracks are the samples in ../shared/data/ema
# (Haskins TT/TB/TR, XRMB T1-T3, MOCHA tt/tb/td), all through ema2feat at 200 Hz into glossa's
# frame. Statistics by trackstats (tests/support); plots by gnuplot.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
shared=$root/../shared/data/ema
[ -d "$shared" ] || { echo "$0: needs the real samples in $shared" >&2; exit 1; }
PATH=$root/build:$root/build/tests:$PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
corpus=${1:-} vtl=${2:-}
if [ -z "$corpus" ]; then
  corpus=$tmp/corpus
  "$root/recipes/mandarin/local/make_corpus.sh" "$corpus" 2>/dev/null
fi

for f in "$corpus"/ema/*.tsv; do ema2feat --corpus glossa --raw -r 200 "$f" "$tmp/syn.$(basename "$f" .tsv).f32" 2>/dev/null; done
if [ -n "$vtl" ]; then
  for f in "$vtl"/ema/*.tsv; do ema2feat --corpus glossa --raw -r 200 "$f" "$tmp/vtl.$(basename "$f" .tsv).f32" 2>/dev/null; done
fi
for c in haskins xrmb mocha; do
  for f in "$shared/$c"/*; do
    case "$f" in *.mat|*.txy|*.ema) ema2feat --corpus "$c" --raw -r 200 "$f" "$tmp/$c.$(basename "$f").f32" 2>/dev/null ;; esac
  done
done
{
  trackstats -l "virtual speaker ($(ls "$corpus"/ema | wc -l) utt.)" -r 200 -d 18 "$tmp"/syn.*.f32
  [ -z "$vtl" ] || trackstats -l "VocalTractLab speaker ($(ls "$vtl"/ema | wc -l) utt.)" -r 200 -d 18 "$tmp"/vtl.*.f32 | tail -n +2
  for c in haskins xrmb mocha; do trackstats -l "$c ($(ls "$tmp/$c".*.f32 | wc -l) utt.)" -r 200 -d 18 "$tmp/$c".*.f32 | tail -n +2; done
} > "$tmp/stats.tsv"

out=$root/docs/emasynth-calibration.md
{
  echo "# The virtual speakers beside real EMA"
  echo
  echo "Made by \`scripts/emasynth-calibration.sh${vtl:+ CORPUS VTL-CORPUS}\` ($(date -u +%Y-%m-%d)). The virtual speaker is SYNTHETIC"
  echo "(emasynth, recipes/mandarin/conf/articulation.conf)${vtl:+, and so is the VocalTractLab speaker (the virtual EMA of its simulated tract, docs/corpus.md)}; the others are the real samples in"
  echo "../shared/data/ema, one to three utterances each, in glossa's frame (mm, x anterior, y up)."
  echo
  echo "Positions: mean, sd, 5th/95th percentile. band90: the frequency below which 90 % of a"
  echo "channel's mean-removed power lies. Speed: median and 95th percentile of the sensor's 2-D"
  echo "speed (mm/s). Origins differ between corpora (each has its own reference), so compare"
  echo "spreads, ranges, speeds and spectra more than means."
  echo
  echo "| corpus | channel | mean | sd | p5 | p95 | band90 Hz | speed p50 | speed p95 |"
  echo "|---|---|---|---|---|---|---|---|---|"
  tail -n +2 "$tmp/stats.tsv" | awk -F'\t' '{ printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, ($8 == "nan" ? "" : $8), ($9 == "nan" ? "" : $9) }'
  echo
  echo "![tongue-sensor heights: virtual speakers and Haskins F01](img/emasynth-vs-real.svg)"
  echo
  echo "Top: the virtual speaker's first prompt (cmn_0001)${vtl:+; then the same prompt said by the VocalTractLab speaker (the same phones at the same times)}. Bottom: the Haskins F01 sample. Sensor"
  echo "heights (y) of tip, body and dorsum over the first 3 s."
} > "$out"

first=$(ls "$tmp"/syn.*.f32 | head -1)
x2x=/usr/libexec/sptk/bin/x2x
pairs=("syn:$first" "real:$tmp/haskins.F01_B01_S01_R01_N.mat.f32")
[ -z "$vtl" ] || pairs+=("vtl:$(ls "$tmp"/vtl.*.f32 | head -1)")
for pair in "${pairs[@]}"; do
  name=${pair%%:*} file=${pair#*:}
  od -An -v -f -w72 "$file" | awk '{ print NR / 200, $2, $4, $6 }' > "$tmp/$name.dat"
done
vtl_plot="" panels=2 height=520
if [ -n "$vtl" ]; then
  panels=3 height=760
  vtl_plot="set title \"VocalTractLab speaker (synthetic), cmn_0001\"
plot \"$tmp/vtl.dat\" u 1:2 w l lw 1.5 t \"T1 = TT tip\", \"\" u 1:3 w l lw 1.5 t \"T2 = TM middle\", \"\" u 1:4 w l lw 1.5 t \"T3 = TB back\""
fi
gnuplot <<GP
set terminal svg size 900,$height font "sans,11"
set output "$root/docs/img/emasynth-vs-real.svg"
set multiplot layout $panels,1
set xrange [0:3]
set ylabel "height y (mm)"
set key outside right
set title "virtual speaker (synthetic), cmn_0001"
plot "$tmp/syn.dat" u 1:2 w l lw 1.5 t "T1 tip", "" u 1:3 w l lw 1.5 t "T2 body", "" u 1:4 w l lw 1.5 t "T3 dorsum"
$vtl_plot
set title "Haskins F01 (real)"
set xlabel "time (s)"
plot "$tmp/real.dat" u 1:2 w l lw 1.5 t "TT tip", "" u 1:3 w l lw 1.5 t "TB body", "" u 1:4 w l lw 1.5 t "TR rear"
unset multiplot
GP
echo "$0: wrote $out and docs/img/emasynth-vs-real.svg" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
