#!/usr/bin/env bash
# How closely 18 points a contour can follow the Badin tongue's sections, plane by plane:
# docs/img/section-fit.svg (docs/tools/mrcontour2mesh.md, "Why 1.5 mm is out of reach").
#
#   scripts/section-fit.sh
#
# mesh2contours --fit at 400 coronal planes (0.18 mm apart), 18 closest-fitting and 18 evenly
# spaced points, against an aim of 1.5 mm; the planes of the default 40-slice stack are marked.
# Needs the Badin mesh in ../shared/data/meshes and a built tree. Plot by gnuplot.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
badin=$root/../shared/data/meshes/badin_tongue.obj
[ -f "$badin" ] || { echo "$0: needs $badin" >&2; exit 1; }
PATH=$root/build:$PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
slice() { mesh2contours --fit --scale 1000 --axes=-x,z,y "$@" "$badin" "$tmp/c" 2>/dev/null | grep -v '^#'; }
slice --slices 400 -n 18 | awk '{ print $3, $2 }' > "$tmp/fit"
slice --slices 400 -n 18 --even | awk '{ print $3, $2 }' > "$tmp/even"
slice --slices 40 -n 18 | awk '{ print $3, $2 }' > "$tmp/forty"
awk '$2 >= 1.5 { n++; if (lo == "" || $1 < lo) lo = $1; if (hi == "" || $1 > hi) hi = $1 } END {
  printf "%d of 400 planes at 1.5 mm or more (x from %.2f to %.2f mm)\n", n, lo, hi }' "$tmp/fit" >&2
gnuplot <<PLOT
set terminal svg size 900,420 font "sans,11"
set output "$root/docs/img/section-fit.svg"
set xlabel "plane position x (mm, glossa frame; the tip is to the right)"
set ylabel "contour to its section, in plane (mm)"
set yrange [0:4]
set key below
set grid ytics
plot "$tmp/even" with lines lc rgb "#bbbbbb" title "18 evenly spaced points", \
     "$tmp/fit" with lines lw 2 lc rgb "#1f77b4" title "18 closest-fitting points (mesh2contours)", \
     "$tmp/forty" with points pt 7 ps 0.6 lc rgb "#d62728" title "the default stack's 40 planes", \
     1.5 with lines dt 2 lc rgb "black" title "aim: 1.5 mm"
PLOT
echo "$0: wrote docs/img/section-fit.svg" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
