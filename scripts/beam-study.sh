#!/usr/bin/env bash
# How much of the corpus' probability mass does each beam keep? The table in
# docs/tools/hmmrest.md ("The beam").
#
#   scripts/beam-study.sh [BUILD]
#
# On the HTK interchange corpus (../shared/tools/make_train_bench.py, seed 360: 360 utterances,
# 213,435 frames) and three model sets: glossa's HInit + HRest monophones (what HERest's first
# pass starts from), HERest's own monophones (../shared/data/htk-written/mono) and HERest's
# own 4,332 triphones (tri2.hmmdefs), the log likelihood per frame of one embedded pass
# without a beam (exact), with HERest's beam (-t 250 150 1000) and with the forward beam
# (--forward-beam), and utterance 88's. About a minute on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
shared=$root/../shared
export PATH=$build:$PATH
[ -f "$shared/tools/make_train_bench.py" ] || { echo "$0: needs $shared/tools/make_train_bench.py" >&2; exit 1; }
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
c=$w/corpus
/usr/bin/python3 "$shared/tools/make_train_bench.py" "$c" --seed 360 > /dev/null
cd "$c"
hmminit -H proto -S train.scp -I mono.mlf -M "$w/h0" monolist 2> /dev/null
hmmrest --isolated -H "$w/h0/hmmdefs" -S train.scp -I mono.mlf -M "$w/h1" monolist 2> /dev/null
zcat "$shared/data/htk-written/mono/hmmdefs.HERest.gz" > "$w/mono"
zcat "$shared/data/htk-written/tri2.hmmdefs.gz" > "$w/tri2"
per_frame() {  # MMF MLF LIST [options] -> "corpus utt088"
  local mmf=$1 mlf=$2 list=$3
  shift 3
  hmmrest -j 2 -T 1 "$@" -H "$mmf" -S train.scp -I "$mlf" -M "$w/out" "$list" 2>&1 |
    awk '/utt088.htk:/ { u = $NF } / over [0-9]+ frames/ { for (i = 1; i <= NF; i++) if ($i == "over") c = $(i - 1) } END { print c, u }'
}
echo "| models | no beam | -t 250 150 1000 (HERest's) | -t 250 150 1000 --forward-beam | utterance 88: no beam, HERest's, forward |"
echo "|---|---|---|---|---|"
for set in "HInit + HRest monophones:$w/h1/hmmdefs:mono.mlf:monolist" "HERest's monophones:$w/mono:mono.mlf:monolist" \
           "HERest's triphones:$w/tri2:tri.mlf:$shared/data/htk-written/trilist"; do
  IFS=: read -r name mmf mlf list <<< "$set"
  read -r e eu < <(per_frame "$mmf" "$mlf" "$list")
  read -r b bu < <(per_frame "$mmf" "$mlf" "$list" -t 250 150 1000)
  read -r f fu < <(per_frame "$mmf" "$mlf" "$list" -t 250 150 1000 --forward-beam)
  echo "| $name | $e | $b | $f | $eu, $bu, $fu |"
done
# SPDX-License-Identifier: GPL-3.0-or-later
