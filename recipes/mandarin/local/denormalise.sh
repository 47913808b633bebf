#!/usr/bin/env bash
# Normalised statics back to mm: float32 frames of the channels in STATS (ema2feat --norm-out:
# "name mean stddev" lines) on stdin, x * stddev + mean on stdout.
#
#   recipes/mandarin/local/denormalise.sh STATS < normalised.f32 > mm.f32
set -euo pipefail
[ $# -eq 1 ] || { sed -n '5p' "$0" >&2; exit 2; }
perl -e 'open S, $ARGV[0] or die "$ARGV[0]: $!\n"; my (@m, @s);
  while (<S>) { next if /^#/; my @f = split; next unless @f == 3; push @m, $f[1]; push @s, $f[2] }
  die "$ARGV[0]: no statistics\n" unless @m; my $d = @m; binmode STDIN; binmode STDOUT; local $/;
  my @v = unpack("f*", <STDIN>); die "input is not a whole number of $d-value frames\n" if @v % $d;
  print pack("f*", map { $v[$_] * $s[$_ % $d] + $m[$_ % $d] } 0 .. $#v)' "$1"
# SPDX-License-Identifier: GPL-3.0-or-later
