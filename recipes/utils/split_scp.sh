#!/usr/bin/env bash
# Splits a list into N contiguous parts of (nearly) equal line counts, for N jobs (Kaldi's
# split_scp.pl):
#
#   recipes/utils/split_scp.sh [--multiple B] N LIST PREFIX      -> PREFIX.1 ... PREFIX.N
#
# --multiple B cuts only at multiples of B lines (the chunks of hmmrest --chunk-size, so that
# the jobs' statistics add up to one job's bytes). N larger than the list's lines (or chunks)
# is an error: a job with nothing to do is a mistake.
set -euo pipefail
multiple=1
if [ "${1:-}" = --multiple ]; then multiple=$2; shift 2; fi
[ $# -eq 3 ] || { sed -n '5p' "$0" >&2; exit 2; }
n=$1 list=$2 prefix=$3
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "$0: N must be a positive integer, got $n" >&2; exit 2; }
[[ "$multiple" =~ ^[1-9][0-9]*$ ]] || { echo "$0: --multiple must be a positive integer, got $multiple" >&2; exit 2; }
lines=$(wc -l < "$list")
chunks=$(( (lines + multiple - 1) / multiple ))
[ "$n" -le "$chunks" ] || { echo "$0: $list has $lines lines ($chunks chunks of $multiple), fewer than $n parts" >&2; exit 1; }
awk -v n="$n" -v chunks="$chunks" -v b="$multiple" -v prefix="$prefix" '
  BEGIN { for (j = 1; j <= n; j++) printf "" > (prefix "." j) }
  { c = int((NR - 1) / b); j = int(c * n / chunks) + 1; print > (prefix "." j) }' "$list"
# SPDX-License-Identifier: GPL-3.0-or-later
