#!/usr/bin/env bash
# One sentence's tongue animation: OBJ sequences with and without volume preservation (tdeform
# on the default tongue), profile pictures (the paper's Fig. 3), the with/without comparison
# (Fig. 4), predicted against reference tracks, and a video with the sentence's sound.
#
#   recipes/mandarin/local/animate.sh --tongue DIR --ref "T1x T1y T2x T2y T3x T3y" --wav WAV \
#       --prediction PRED.f32 [--reference REF.f32] [--subdivide N] [--model M] [--context OBJ]... --out DIR
#
# --model M: tdeform's deformation model, smooth (no triangle turns over) or paper [smooth].
# --context OBJ: a mesh in the tongue's frame drawn around it, cut at the midsagittal plane
# (repeatable; the recipe gives the default tongue's palate and jaw).
#
# --subdivide N: the frames subdivided N times (tdeform --subdivide: smooth, with normals, the
# deformed vertices kept) [0].
# PRED/REF: float32 frames of T1x..T3y in mm at 200 Hz. --ref: the sensor positions the rest
# tongue stands for (the training corpus' means), so tdeform can register EMA to the mesh.
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
tongue="" ref="" wav="" prediction="" reference="" out="" fps=25 subdivide=0 model=smooth context=()
. "$root/recipes/utils/parse_options.sh"
[ -n "$tongue" ] && [ -n "$ref" ] && [ -n "$prediction" ] && [ -n "$out" ] || { sed -n '5,6p' "$0" >&2; exit 2; }
for c in "${context[@]}"; do [ -s "$c" ] || { echo "$0: --context: no $c" >&2; exit 1; }; done
mkdir -p "$out"
mesh=$tongue/tongue.off keys=$tongue/tongue.keys
tdeform --model "$model" -m "$mesh" -k "$keys" --ref-positions "$ref" --save-registration "$out/registration" --fps "$fps" --subdivide "$subdivide" -o "$out/frames" "$prediction"
tdeform --model "$model" -m "$mesh" -k "$keys" --registration "$out/registration" --no-volume --fps "$fps" --subdivide "$subdivide" -o "$out/frames-novol" "$prediction"

# OBJ -> gnuplot line segments of the profile view (x anterior, y up; z, lateral, dropped)
profile() {
  awk '$1 == "v" { n++; x[n] = $2; y[n] = $3; next }
       $1 == "f" { for (i = 2; i <= 4; i++) { split($i, a, "/"); v[i] = a[1] }
                   printf "%s %s\n%s %s\n%s %s\n%s %s\n\n", x[v[2]], y[v[2]], x[v[3]], y[v[3]], x[v[4]], y[v[4]], x[v[2]], y[v[2]] }' "$1"
}
# OBJ -> gnuplot line segments where its triangles cross the midsagittal plane z = 0
midsagittal() {
  awk '$1 == "v" { n++; x[n] = $2; y[n] = $3; z[n] = $4; next }
       $1 == "f" { for (i = 2; i <= 4; i++) { split($i, a, "/"); v[i - 1] = a[1] + 0 }
                   k = 0
                   for (e = 1; e <= 3; e++) {
                     p = v[e]; q = v[e % 3 + 1]
                     if ((z[p] <= 0) != (z[q] <= 0)) { t = z[p] / (z[p] - z[q]); px[++k] = x[p] + t * (x[q] - x[p]); py[k] = y[p] + t * (y[q] - y[p]) }
                   }
                   if (k == 2) printf "%s %s\n%s %s\n\n", px[1], py[1], px[2], py[2] }' "$1"
}
keys_xy() {  # the key vertices of an OBJ frame
  awk 'NR == FNR { if ($0 !~ /^#/ && NF >= 2) k[$2 + 1] = 1; next } $1 == "v" { n++; if (n in k) print $2, $3 }' "$keys" "$1"
}
frames=("$out"/frames/frame_*.obj)
count=${#frames[@]}
[ "$count" -ge 4 ] || { echo "$0: only $count frames" >&2; exit 1; }
# the mouth around the tongue: its midsagittal outline, grey, behind every picture
: > "$out/mouth.dat"
for c in "${context[@]}"; do midsagittal "$c" >> "$out/mouth.dat"; done
mouth="'$out/mouth.dat' w l lc rgb '#95a5a6' lw 1.2 notitle,"
[ -s "$out/mouth.dat" ] || mouth=""
range=$( (cat "$out"/frames/frame_*.obj; awk 'NF == 2 { print "v", $1, $2, 0 }' "$out/mouth.dat") |
  awk '$1 == "v" { if (!n++ || $2 < a) a = $2; if ($2 > b || n == 1) b = $2; if (n == 1 || $3 < c) c = $3; if ($3 > d || n == 1) d = $3 }
  END { printf "[%d:%d] [%d:%d]", a - 5, b + 5, c - 5, d + 5 }')
xr=${range% *} yr=${range#* }

# Fig. 3: four moments of the sentence
plots=""
for q in 1 2 3 4; do
  i=$(( count * q / 5 ))
  f=${frames[$i]}
  profile "$f" > "$out/p$q.dat"; keys_xy "$f" > "$out/k$q.dat"
  plots+="set title sprintf('t = %.2f s', $i / $fps.0); plot $mouth '$out/p$q.dat' w l lc rgb '#c0392b' lw 0.5 notitle, '$out/k$q.dat' w p pt 7 ps 1.2 lc rgb 'black' notitle;"
done
gnuplot -e "set terminal pngcairo size 1200,330 font 'sans,10'; set output '$out/profile.png'; set multiplot layout 1,4;
  set size ratio -1; set xrange $xr; set yrange $yr; unset xtics; unset ytics; $plots unset multiplot"

# Fig. 4: the frame where the two differ most, without and with volume preservation
worst=$(for i in $(seq 0 $((count - 1))); do
  f=$(printf 'frame_%05d.obj' "$i")
  paste <(awk '$1 == "v"' "$out/frames/$f") <(awk '$1 == "v"' "$out/frames-novol/$f") |
    awk -v i="$i" '{ d = ($2 - $6)^2 + ($3 - $7)^2 + ($4 - $8)^2; if (d > m) m = d } END { print m, i }'
done | sort -g | tail -1 | cut -d' ' -f2)
f=$(printf 'frame_%05d.obj' "$worst")
profile "$out/frames-novol/$f" > "$out/novol.dat"; profile "$out/frames/$f" > "$out/vol.dat"
gnuplot -e "set terminal pngcairo size 800,360 font 'sans,10'; set output '$out/volume.png'; set multiplot layout 1,2;
  set size ratio -1; set xrange $xr; set yrange $yr; unset xtics; unset ytics;
  set title '(a) without volume preservation'; plot $mouth '$out/novol.dat' w l lc rgb '#2c3e50' lw 0.5 notitle;
  set title '(b) with volume preservation'; plot $mouth '$out/vol.dat' w l lc rgb '#c0392b' lw 0.5 notitle; unset multiplot"

# predicted against reference tracks
od -An -v -f -w24 "$prediction" | awk '{ print NR / 200, $0 }' > "$out/pred.dat"
cols="plot '$out/pred.dat' u 1:(column(c + 1)) w l lw 1.5 lc rgb '#c0392b' t 'predicted'"
if [ -n "$reference" ]; then
  od -An -v -f -w24 "$reference" | awk '{ print NR / 200, $0 }' > "$out/ref.dat"
  cols+=", '$out/ref.dat' u 1:(column(c + 1)) w l lw 1 lc rgb 'black' t 'reference'"
fi
gnuplot -e "set terminal pngcairo size 1000,900 font 'sans,9'; set output '$out/tracks.png'; set multiplot layout 6,1;
  names = 'T1x T1y T2x T2y T3x T3y'; set key right top; set lmargin 10;
  do for [c = 1:6] { set ylabel word(names, c).' (mm)'; if (c == 6) { set xlabel 'time (s)' }; $cols }; unset multiplot"

# the video: one profile picture per frame, with the sound
if command -v ffmpeg >/dev/null && [ -n "$wav" ]; then
  mkdir -p "$out/video"
  for i in $(seq 0 $((count - 1))); do
    f=$(printf 'frame_%05d.obj' "$i")
    profile "$out/frames/$f" > "$out/video/$i.dat"; keys_xy "$out/frames/$f" > "$out/video/$i.k"
  done
  gnuplot -e "set terminal pngcairo size 640,480 font 'sans,10'; set size ratio -1; set xrange $xr; set yrange $yr;
    unset xtics; unset ytics; do for [i = 0:$((count - 1))] { set output sprintf('$out/video/%05d.png', i);
    set title sprintf('%.2f s', i / $fps.0); plot $mouth sprintf('$out/video/%d.dat', i) w l lc rgb '#c0392b' lw 0.5 notitle,
    sprintf('$out/video/%d.k', i) w p pt 7 ps 1.2 lc rgb 'black' notitle }"
  ffmpeg -nostdin -loglevel error -y -framerate "$fps" -i "$out/video/%05d.png" -i "$wav" -c:v libx264 -pix_fmt yuv420p \
    -c:a aac -shortest "$out/tongue.mp4"
  rm -rf "$out/video"
fi
rm -f "$out"/*.dat
echo "$0: $count frames at $fps fps in $out (profile.png, volume.png, tracks.png${wav:+, tongue.mp4})" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
