#!/usr/bin/env bash
# hmmrest against HERest 3.4.1 with mixtures and against HTS-2.3's HERest with MSD streams: the
# tables in docs/tools/hmmrest.md ("Mixtures, streams and MSD").
#
#   scripts/herest-mixtures.sh [BUILD]
#
# On the HTK interchange corpus (../shared/tools/make_train_bench.py, seed 360), one embedded
# pass from each MMF HERest started from in ../shared/data/htk-written/mixtures (its README),
# every path as HERest without -t: the log likelihood per frame beside HERest's, and the largest
# differences from HERest's models (mmfcmp: means in standard deviations, variances and weights
# relative, transitions absolute). Then the same for the two monophone passes of HTS's MSD
# fixture (../shared/data/htk-written/hts-msd, its README's switches). About a minute on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
shared=$root/../shared
mix=$shared/data/htk-written/mixtures
export PATH=$build:$build/tests:$PATH
[ -f "$shared/tools/make_train_bench.py" ] && [ -d "$mix" ] || { echo "$0: needs $shared/tools/make_train_bench.py and $mix" >&2; exit 1; }
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
/usr/bin/python3 "$shared/tools/make_train_bench.py" "$w/c" --seed 360 > /dev/null
cd "$w/c"
# row PASS OURS THEIRS MMF REFERENCE: a table row, the differences as mmfcmp finds them
row() {
  { mmfcmp "$4" "$5" || true; } | awk -v p="$1" -v o="$2" -v h="$(printf '%.6f' "$3")" '{
    gsub(",", ""); for (i = 1; i <= NF; i++) { if ($i == "mean") m = $(i + 2); if ($i == "var") v = $(i + 2)
      if ($i == "trans") t = $(i + 2); if ($i == "weight") g = $(i + 2) }
    printf "| %s | %s | %s | %s | %s | %s | %s |\n", p, o, h, m, v, g, t }'
}
echo "| pass | log likelihood per frame | HERest's | means | variances | weights | transitions |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for c in "mix2.0 mix2.1" "mix2.1 mix2.2" "mix4.0 mix4.1" "mix4.1 mix4.2" "mix4.2 mix4.3" "mix4.2 mix4.3w2000 -w 2000"; do
  set -- $c
  zcat "$mix/$1/hmmdefs.gz" > "$w/$1"
  zcat "$mix/$2/hmmdefs.gz" > "$w/$2.herest"
  mkdir -p "$w/out.$2"
  ours=$(hmmrest -j 2 "${@:3}" -H "$w/$1" -S train.scp -I mono.mlf -M "$w/out.$2" "$shared/data/htk-written/monolist" 2>&1 |
         sed -n 's/.*log likelihood per frame \([-0-9.]*\) over.*/\1/p')
  theirs=$(sed -n 's/^Reestimation complete - average log prob per frame = //p' "$mix/$2/log")
  row "$1 -> $2${3:+ $3 $4}" "$ours" "$theirs" "$w/out.$2/$1" "$w/$2.herest"
done
msd=$shared/data/htk-written/hts-msd
[ -d "$msd/cmp" ] || exit 0
mkdir -p "$w/cmp"
for f in "$msd"/cmp/*.gz; do zcat "$f" > "$w/cmp/$(basename "$f" .gz)"; done
sed "s#^cmp/#$w/cmp/#" "$msd/train.scp" > "$w/msd.scp"
echo
echo "| HTS pass | log likelihood per frame | HTS's | means | variances | weights | transitions |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for c in "mono.mmf.gz mono1" "mono1/mono.mmf.gz mono2"; do
  set -- $c
  zcat "$msd/$1" > "$w/in.mmf"
  zcat "$msd/$2/mono.mmf.gz" > "$w/$2.hts"
  mkdir -p "$w/msd.$2"
  ours=$(hmmrest -j 2 -C "$msd/trn.cnf" -m 1 -u tmvw -w 5000 -H "$w/in.mmf" -S "$w/msd.scp" -I "$msd/mono.mlf" -M "$w/msd.$2" "$msd/monolist" 2>&1 |
         sed -n 's/.*log likelihood per frame \([-0-9.]*\) over.*/\1/p')
  theirs=$(sed -n 's/^Reestimation complete - average log prob per frame = //p' "$msd/$2/log")
  row "${1%.mmf.gz} -> $2" "$ours" "$theirs" "$w/msd.$2/in.mmf" "$w/$2.hts"
done
# SPDX-License-Identifier: GPL-3.0-or-later
