#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# scripts/hparse-compare.sh HPARSE [FIRST LAST] — gram2net against HTK's HParse on random
# grammars (scripts/random_grammar.py, seeds FIRST..LAST, default 601..2600): counts the
# grammars HParse fails on, and those whose networks (-l) are not HParse's byte for byte.
# gram2net is taken from PATH (or build/).
set -euo pipefail
[ $# -eq 1 ] || [ $# -eq 3 ] || { echo "usage: $0 HPARSE [FIRST LAST]" >&2; exit 2; }
hparse=$1 first=${2:-601} last=${3:-2600}
here=$(cd "$(dirname "$0")" && pwd)
PATH="$here/../build:$PATH"
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
compared=0 failed=0 differ=""
for i in $(seq "$first" "$last"); do
  python3 "$here/random_grammar.py" "$i" > "$w/g"
  if ! "$hparse" -l "$w/g" "$w/h" > /dev/null 2>&1; then failed=$((failed + 1)); continue; fi
  compared=$((compared + 1))
  if ! gram2net -l "$w/g" "$w/m" 2> /dev/null || ! cmp -s "$w/h" "$w/m"; then differ="$differ $i"; fi
done
echo "seeds $first..$last: HParse failed on $failed; compared $compared; not HParse's:${differ:- none}"
