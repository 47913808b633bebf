#!/usr/bin/env bash
# Which deformation keeps every triangle the right way out, and behaves alike on coarse and fine
# meshes? The table in docs/tools/tdeform.md ("Choosing the model").
#
#   scripts/fold-study.sh [--exaggerate S] [MODEL-OPTIONS ...]
#
# --exaggerate S scales every frame's sensor displacement from the recording's first frame by S
# (1.5: half as far again as the speaker moved), to see the margin beyond real motion.
# Each argument is one set of tdeform options (quoted), default: the paper's model, its rigid
# patches, and the smooth model over bending lengths and patch radii. Every set drives the
# default tongue and its remeshes at 2 mm and 1 mm edge length (mrcontour2mesh --remesh, the same
# key positions) with the real EMA in ../shared/data: the four Haskins recordings and the MOCHA one
# (each registered on its first frame). Per set: the frames with a face turned inside out and the largest angle a face turned,
# on each mesh (meshseq); how far the default tongue and the 2 mm remesh are from the 1 mm
# remesh at the same surface points, mean and largest over all frames (meshseqcmp); and each
# key's patch area on the three meshes (mm^2). Takes about 4 minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
shared=$root/../shared/data/ema
[ -d "$shared/haskins" ] || { echo "$0: needs the EMA samples in $shared" >&2; exit 1; }
PATH=$root/build:$root/build/tests:$PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scale=1
if [ "${1:-}" = --exaggerate ]; then scale=$2; shift 2; fi
if [ $# -eq 0 ]; then
  set -- "--model paper" "--model paper --handle-radius 3" "--model paper --handle-radius 4" \
    "--model smooth --bending-length 2" "--model smooth --bending-length 5" "--model smooth" \
    "--model smooth --bending-length 20" "--model smooth --handle-radius 0" "--model smooth --handle-radius 2" \
    "--model smooth --handle-radius 3"
fi

cp "$root/build/share/glossa/tongue.off" "$tmp/m0.off"
cp "$root/build/share/glossa/tongue.keys" "$tmp/m0.keys"
for e in 2 1; do
  mrcontour2mesh --remesh "$e" "$root/data/tongue/badin_tongue.contours" "$tmp/m$e.off" "$tmp/m$e.keys" 2>/dev/null
done
echo "1 1.0" > "$tmp/w1"
recs=()
for f in "$shared"/haskins/*.tsv "$shared"/mocha/*.ema; do
  r=$(basename "${f%.*}") corpus=$(basename "$(dirname "$f")")
  ema2feat --corpus "$corpus" -w "$tmp/w1" --raw "$f" "$tmp/$r.f32" 2>/dev/null
  if [ "$scale" != 1 ]; then
    perl -e 'open F, $ARGV[0]; binmode F; local $/; my @v = unpack "f*", <F>; my @r = @v[0 .. 5];
      $v[$_] = $r[$_ % 6] + $ARGV[1] * ($v[$_] - $r[$_ % 6]) for 0 .. $#v; open O, ">", $ARGV[0]; binmode O; print O pack "f*", @v' \
      "$tmp/$r.f32" "$scale"
  fi
  recs+=("$r")
done

# study N OPTIONS: one row of the table, into $tmp/row.N
study() {
  local n=$1 opts=$2 d=$tmp/run.$1 m r
  mkdir -p "$d"
  local folds="" turns="" areas=""
  for m in m0 m2 m1; do
    local frames=0 faces=0 turn=0
    for r in "${recs[@]}"; do
      # shellcheck disable=SC2086  # the options are words
      tdeform -m "$tmp/$m.off" -k "$tmp/$m.keys" $opts --save-registration "$d/$r.reg" --raw "$d/$m.$r.f32" "$tmp/$r.f32" 2> "$d/log"
      local out
      out=$(meshseq "$tmp/$m.off" "$tmp/$m.keys" "$d/$r.reg" "$tmp/$r.f32" "$d/$m.$r.f32")
      frames=$((frames + $(sed -E 's/.* in ([0-9]+) frames.*/\1/' <<< "$out")))
      faces=$((faces + $(sed -E 's/.*mm, ([0-9]+) inverted.*/\1/' <<< "$out")))
      turn=$(awk -v a="$turn" -v b="$(sed -E 's/.*largest turn ([0-9.]+) deg.*/\1/' <<< "$out")" 'BEGIN { print (b > a ? b : a) }')
    done
    folds+="${folds:+ / }$frames ($faces)"
    turns+="${turns:+ / }$turn°"
    areas+="${areas:+ / }$(grep -o 'T1 .*' "$d/log" | sed -E 's/T[123] [0-9]+ vertices ([0-9.]+) mm\^2,?/\1/g; s/ +$//; s/ /-/g' || echo -)"
  done
  local cmp0="" cmp2=""
  for r in "${recs[@]}"; do
    cmp0+=$(meshseqcmp "$tmp/m0.off" "$tmp/m1.off" "$d/m0.$r.f32" "$d/m1.$r.f32")$'\n'
    cmp2+=$(meshseqcmp "$tmp/m2.off" "$tmp/m1.off" "$d/m2.$r.f32" "$d/m1.$r.f32")$'\n'
  done
  # the mean over recordings (each a mean over its frames) and the largest
  summary() { awk '/frames/ { s += $4; if ($7 > m) m = $7; n++ } END { printf "%.2f / %.2f", s / n, m }'; }
  printf '| `%s` | %s | %s | %s | %s | %s |\n' "$opts" "$folds" "$turns" "$(summary <<< "$cmp0")" "$(summary <<< "$cmp2")" "$areas" > "$tmp/row.$n"
  rm -rf "$d"
}
export -f study
export tmp
n=0
for opts in "$@"; do
  echo "$n"$'\t'"$opts"
  n=$((n + 1))
done > "$tmp/sets"
export RECS="${recs[*]}"
# two sets at a time (each is one thread)
while IFS=$'\t' read -r i opts; do
  ( recs=($RECS); study "$i" "$opts" ) &
  if (( i % 2 == 1 )); then wait; fi
done < "$tmp/sets"
wait
echo "| tdeform options | frames with a face turned over (faces): default / 2 mm / 1 mm | largest turn of a face | default vs 1 mm, mean / max (mm) | 2 mm vs 1 mm, mean / max (mm) | patch areas T1-T2-T3 (mm²): default / 2 mm / 1 mm |"
echo "|---|---|---|---|---|---|"
for ((i = 0; i < n; ++i)); do cat "$tmp/row.$i"; done
# SPDX-License-Identifier: GPL-3.0-or-later
