#!/usr/bin/env bash
# The paper's Fig. 4 comparison extended: the paper's model against the smooth one at the frame
# where they differ most, faces turned inside out in red (docs/img/fold-paper-vs-smooth.png).
#
#   scripts/fold-figure.sh [RECORDING [EDGE]]
#
# RECORDING is a Haskins sample in ../shared/data (default M01_B01_S01_R01_N, the one whose
# motion folds the paper's model most often), EDGE the remesh's edge length in mm (default 2:
# finer meshes fold more, coarser ones draw more clearly). Both runs are registered on the
# recording's first frame; gnuplot draws each mesh from the side, the keys black.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rec=${1:-M01_B01_S01_R01_N} edge=${2:-2}
tsv=$root/../shared/data/ema/haskins/$rec.tsv
[ -f "$tsv" ] || { echo "$0: no $tsv" >&2; exit 1; }
PATH=$root/build:$root/build/tests:$PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mrcontour2mesh --remesh "$edge" "$root/data/tongue/badin_tongue.contours" "$tmp/m.off" "$tmp/m.keys" 2>/dev/null
echo "1 1.0" > "$tmp/w1"
ema2feat --corpus haskins -w "$tmp/w1" --raw "$tsv" "$tmp/t.f32" 2>/dev/null
tdeform -m "$tmp/m.off" -k "$tmp/m.keys" --save-registration "$tmp/reg" --raw "$tmp/paper.f32" "$tmp/t.f32" 2>/dev/null
tdeform --model smooth -m "$tmp/m.off" -k "$tmp/m.keys" --registration "$tmp/reg" --raw "$tmp/smooth.f32" "$tmp/t.f32" 2>/dev/null
paper=$(meshseq "$tmp/m.off" "$tmp/m.keys" "$tmp/reg" "$tmp/t.f32" "$tmp/paper.f32")
smooth=$(meshseq "$tmp/m.off" "$tmp/m.keys" "$tmp/reg" "$tmp/t.f32" "$tmp/smooth.f32")
# the frame of largest difference; each model's faces there that face the viewer (+z), far ones
# first, as polygons in x, y; the faces turned over and their centres; the keys
perl -e '
  my ($off, $keys, $pa, $sm, $dir) = @ARGV;
  open M, $off; my @l = grep { /\S/ && !/^#/ } <M>; my ($n, $m) = split " ", $l[1];
  my @rest = map { [split " "] } @l[2 .. $n + 1]; my @f = map { my @a = split " "; [@a[1 .. 3]] } @l[$n + 2 .. $n + $m + 1];
  my @k; open K, $keys; while (<K>) { next if /^#/; push @k, (split)[1] }
  sub frames { open F, $_[0]; binmode F; local $/; my @v = unpack "f*", <F>; return \@v }
  my ($A, $B) = (frames($pa), frames($sm)); my $T = @$A / (3 * $n);
  my ($best, $bt) = (-1, 0);
  for my $t (0 .. $T - 1) { my $d = 0; for my $i (0 .. 3 * $n - 1) { my $e = abs($A->[3 * $n * $t + $i] - $B->[3 * $n * $t + $i]); $d = $e if $e > $d }
    ($best, $bt) = ($d, $t) if $d > $best }
  sub normal { my ($p, $q, $r) = @_; my @u = map { $q->[$_] - $p->[$_] } 0 .. 2; my @w = map { $r->[$_] - $p->[$_] } 0 .. 2;
    return ($u[1] * $w[2] - $u[2] * $w[1], $u[2] * $w[0] - $u[0] * $w[2], $u[0] * $w[1] - $u[1] * $w[0]) }
  for my $s (["paper", $A], ["smooth", $B]) { my ($name, $V) = @$s;
    my @p = map { [@$V[3 * $n * $bt + 3 * $_ .. 3 * $n * $bt + 3 * $_ + 2]] } 0 .. $n - 1;
    my (@shown, @inv);
    for my $t (@f) { my @a = normal(map { $rest[$_] } @$t); my @b = normal(map { $p[$_] } @$t);
      my $zc = ($p[$t->[0]][2] + $p[$t->[1]][2] + $p[$t->[2]][2]) / 3;
      if (($a[0] * $b[0] + $a[1] * $b[1] + $a[2] * $b[2]) <= 0) { push @inv, $t }
      elsif ($b[2] > 0) { push @shown, [$zc, $t] } }   # seen from the +z side: its faces that look that way
    open O, ">", "$dir/$name.dat";
    for my $e (sort { $a->[0] <=> $b->[0] } @shown) { printf O "%.3f %.3f\n", @{$p[$_]}[0, 1] for @{$e->[1]}, $e->[1][0]; print O "\n" }
    close O;
    open O, ">", "$dir/$name.inv"; open C, ">", "$dir/$name.at"; print O "\n"; print C "\n";
    for my $t (@inv) { printf O "%.3f %.3f\n", @{$p[$_]}[0, 1] for @$t, $t->[0]; print O "\n";
      printf C "%.3f %.3f\n", map { my $c = $_; ($p[$t->[0]][$c] + $p[$t->[1]][$c] + $p[$t->[2]][$c]) / 3 } 0, 1 }
    close O; close C;
    open O, ">", "$dir/$name.keys"; printf O "%.3f %.3f\n", @{$p[$_]}[0, 1] for @k; close O;
    open O, ">", "$dir/$name.count"; print O scalar(@inv), "\n"; close O }
  open O, ">", "$dir/frame"; printf O "%d %.1f\n", $bt, $best; close O' "$tmp/m.off" "$tmp/m.keys" "$tmp/paper.f32" "$tmp/smooth.f32" "$tmp"
read -r frame diff < "$tmp/frame"
nv=$(awk 'NR == 2 { print $1 }' "$tmp/m.off")
out=$root/docs/img/fold-paper-vs-smooth.png
gnuplot -e "set terminal pngcairo size 1400,560 font 'sans,10' noenhanced; set output '$out'; set multiplot layout 1,2
  title \"Haskins $rec on a ${edge} mm remesh of the default tongue ($nv vertices), seen from the side:\nframe $frame (t = $(awk -v f="$frame" 'BEGIN { printf "%.2f", f / 200 }') s), where the two models differ most (by $diff mm). Red, circled: faces turned inside out.\";
  set size ratio -1; unset border; unset tics; unset key;
  do for [m in 'paper smooth'] {
    set title (m eq 'paper' ? \"(a) the paper's model: \" : '(b) --model smooth: ').system('cat $tmp/'.m.'.count').' faces turned over';
    plot '$tmp/'.m.'.dat' w filledcurves closed fs solid 1 noborder fc rgb '#dfe6e9', '' w l lw 0.3 lc rgb '#95a5a6',
      '$tmp/'.m.'.inv' w filledcurves closed fs solid 1 noborder fc rgb '#d62728', '$tmp/'.m.'.at' w p pt 6 ps 3 lw 2 lc rgb '#d62728',
      '$tmp/'.m.'.keys' w p pt 7 ps 1.3 lc rgb 'black' };
  unset multiplot"
echo "$0: $out; over the recording, paper: ${paper#*mm, }; smooth: ${smooth#*mm, }" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
