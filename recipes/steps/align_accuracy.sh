#!/usr/bin/env bash
# How close an alignment's phone boundaries are to the true ones.
#
#   recipes/steps/align_accuracy.sh [--tolerance MS] [--skip sp] REFERENCE.mlf ALIGNED.mlf
#
# For every utterance in both MLFs, the phones other than --skip (pauses that either side may
# have or not) are matched in order; each phone's start and end is a boundary. Prints the share
# within the tolerance (20 ms), the mean and the 95th percentile of |error| in ms, and counts.
# An utterance whose phone sequences differ is an error.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tolerance=20 skip=sp
. "$root/recipes/utils/parse_options.sh"
[ $# -eq 2 ] || { sed -n '4p' "$0" >&2; exit 2; }
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
# one |error| in ms per line; the utterance count on the last line
awk -v skip="$skip" '
  FNR == 1 { file++ }
  /^"/ { utt = $0; gsub(/"|.*\//, "", utt); sub(/\.[^.]*$/, "", utt); n[file, utt] = 0; seen[file, utt] = 1; next }
  /^#!MLF!#/ || /^\.$/ || NF < 3 { next }
  $3 != skip { k = ++n[file, utt]; name[file, utt, k] = $3; st[file, utt, k] = $1; en[file, utt, k] = $2 }
  END {
    for (key in seen) {
      split(key, p, SUBSEP); if (p[1] != 1) continue; u = p[2]
      if (!((2, u) in seen)) continue
      if (n[1, u] != n[2, u]) { print u ": " n[1, u] " phones in the reference, " n[2, u] " aligned" | "cat 1>&2"; bad = 1; continue }
      utts++
      for (k = 1; k <= n[1, u]; k++) {
        if (name[1, u, k] != name[2, u, k]) { print u ": phone " k " is " name[1, u, k] ", aligned " name[2, u, k] | "cat 1>&2"; bad = 1; break }
        d = (st[1, u, k] - st[2, u, k]) / 1e4; print (d < 0 ? -d : d)
        d = (en[1, u, k] - en[2, u, k]) / 1e4; print (d < 0 ? -d : d)
      }
    }
    if (bad) exit 1
    print "utterances", utts
  }' "$1" "$2" > "$tmp"
utts=$(awk '$1 == "utterances" { print $2 }' "$tmp")
[ -n "$utts" ] && [ "$utts" -gt 0 ] || { echo "$0: no utterances in common" >&2; exit 1; }
grep -v utterances "$tmp" | sort -g | awk -v tol="$tolerance" -v utts="$utts" '
  { a[NR] = $1; s += $1; if ($1 <= tol) ok++ }
  END { p = int(0.95 * NR); if (p < 1) p = 1
        printf "boundaries within %g ms: %.1f %% (%d of %d, %d utterances); mean |error| %.1f ms, 95th percentile %.1f ms\n",
               tol, 100 * ok / NR, ok, NR, utts, s / NR, a[p] }'
# SPDX-License-Identifier: GPL-3.0-or-later
