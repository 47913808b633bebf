#!/usr/bin/env bash
# A trajectory generated with predicted durations, warped onto the true phone timing so it can
# be compared frame by frame with the recording: each phone's predicted frames (from mlpg's
# --state-labels) stretched linearly over the frames the true label gives it. Also writes
# "phone true_ms predicted_ms" per phone to DURATIONS (the duration error itself).
#
#   recipes/mandarin/local/warp_to_labels.sh DIM PRED.f32 PRED.states TRUE.lab DURATIONS > warped.f32
#
# The phone sequences must agree (a triphone a-b+c counts as b); a mismatch is an error naming
# both files and the place. Frames are 5 ms (label times in 100 ns / 50000, rounded).
set -euo pipefail
[ $# -eq 5 ] || { sed -n '7p' "$0" >&2; exit 2; }
perl -e '
  my ($dim, $pred, $states, $true, $durs) = @ARGV;
  sub phones { my ($f, $first_only) = @_; open my $h, "<", $f or die "$f: $!\n"; my @p;
    while (<$h>) { my @w = split; next unless @w >= 3;
      if ($first_only) { next unless @w >= 4; }       # a phone starts where its name stands beside a state
      my $n = $first_only ? $w[3] : $w[2]; $n =~ s/^.*-//; $n =~ s/\+.*$//;
      push @p, [$n, int($w[0] / 50000 + 0.5)] }
    close $h; return @p }
  my @ps = phones($states, 1); my @ts = phones($true, 0);
  # ends: the next phone'"'"'s start, the last one'"'"'s from the files'"'"' last lines
  open my $h, "<", $states or die; my $pe; while (<$h>) { my @w = split; $pe = int($w[1] / 50000 + 0.5) if @w >= 3 } close $h;
  open $h, "<", $true or die; my $te; while (<$h>) { my @w = split; $te = int($w[1] / 50000 + 0.5) if @w >= 3 } close $h;
  @ps == @ts or die "$states has ".@ps." phones, $true ".@ts."\n";
  for my $k (0 .. $#ps) { $ps[$k][0] eq $ts[$k][0] or die "$states: phone ".($k + 1)." is $ps[$k][0], $true has $ts[$k][0]\n" }
  open my $p, "<", $pred or die "$pred: $!\n"; binmode $p; local $/; my @c = unpack("f*", <$p>); close $p;
  my $T = @c / $dim; $T == $pe or die "$pred has $T frames, $states says $pe\n";
  open my $d, ">", $durs or die "$durs: $!\n";
  binmode STDOUT; my @out;
  for my $k (0 .. $#ps) {
    my ($a, $b) = ($ps[$k][1], $k < $#ps ? $ps[$k + 1][1] : $pe);
    my ($s, $e) = ($ts[$k][1], $k < $#ts ? $ts[$k + 1][1] : $te);
    printf $d "%s\t%d\t%d\n", $ts[$k][0], 5 * ($e - $s), 5 * ($b - $a);
    my $n = $e - $s; next if $n <= 0;
    for my $j (0 .. $n - 1) {
      my $x = $b > $a ? $a + ($j + 0.5) * ($b - $a) / $n - 0.5 : $a;   # where frame j of the truth falls in the prediction
      $x = $a if $x < $a; $x = $b - 1 if $b > $a && $x > $b - 1; $x = $T - 1 if $x > $T - 1;
      my $i = int($x); my $f = $x - $i; my $i2 = $i + 1 < $T ? $i + 1 : $i;
      push @out, map { (1 - $f) * $c[$i * $dim + $_] + $f * $c[$i2 * $dim + $_] } 0 .. $dim - 1 } }
  print pack("f*", @out)' "$@"
# SPDX-License-Identifier: GPL-3.0-or-later
