#!/usr/bin/env bash
# Splits a list into N contiguous parts of (nearly) equal line counts, for N jobs (Kaldi's
# split_scp.pl):
#
#   recipes/utils/split_scp.sh N LIST PREFIX      -> PREFIX.1 ... PREFIX.N
#
# N larger than the list's lines is an error: a job with nothing to do is a mistake.
set -euo pipefail
[ $# -eq 3 ] || { sed -n '5p' "$0" >&2; exit 2; }
n=$1 list=$2 prefix=$3
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "$0: N must be a positive integer, got $n" >&2; exit 2; }
lines=$(wc -l < "$list")
[ "$n" -le "$lines" ] || { echo "$0: $list has $lines lines, fewer than $n parts" >&2; exit 1; }
awk -v n="$n" -v total="$lines" -v prefix="$prefix" '
  BEGIN { for (j = 1; j <= n; j++) printf "" > (prefix "." j) }
  { j = int((NR - 1) * n / total) + 1; print > (prefix "." j) }' "$list"
# SPDX-License-Identifier: GPL-3.0-or-later
