#!/usr/bin/env bash
# The option table of a program's page, from its --help: one row per option — its switches and
# argument, then the help text with the allowed range, the default and "required"/"repeatable"
# that --help shows — in the order --help lists them.
#
#   scripts/options-table.sh build/hmminit        # Markdown on stdout
set -euo pipefail
[ $# -eq 1 ] || { sed -n '6p' "$0" >&2; exit 2; }
"$1" --help | perl -ne '
  BEGIN { @rows = () }
  if (/^Options:/) { $on = 1; next }
  if (/^[A-Z][a-z]*:/) { $on = 0; next }
  next unless $on;
  if (/^  (-\S.*?)(?:\s{2,}(.*))?$/) { push @rows, [$1, $2 // ""]; next }
  if (/^\s{10,}(\S.*)$/ && @rows) { $rows[-1][1] .= ($rows[-1][1] eq "" ? "" : " ") . $1 }
  END {
    print "| option | meaning |\n|---|---|\n";
    for (@rows) {
      my ($head, $text) = @$_;
      next if $head =~ /^(-h,)?--help\b/ || $head =~ /^--version\b/;
      ($head, $text) = ($1, "$2 $text") if $head =~ /^(.*?=\S+) (\S.*)$/;  # a long head leaves one blank
      $text =~ s/ +$//;
      my @notes;
      push @notes, "required" if $head =~ s/\s+REQUIRED\b//;
      push @notes, "repeatable" if $head =~ s/\s+\.\.\.// && $text !~ /repeatable/;
      push @notes, "default $1" if $head =~ s/=(\S+)$//;
      push @notes, "$2 to $3" if $head =~ s/\b(INT|FLOAT):(?:INT|FLOAT) in \[(\S+) - (\S+)\]/$1/;
      $head =~ s/:(\{[^}]*\})/ $1/;
      $text .= " (" . join("; ", @notes) . ")" if @notes;
      s/\|/\\|/g for $head, $text;
      print "| `$head` | $text |\n" }
  }'
# SPDX-License-Identifier: GPL-3.0-or-later
