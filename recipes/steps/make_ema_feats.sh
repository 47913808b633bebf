#!/usr/bin/env bash
# Features and labels for a corpus: EMA tracks -> HTK USER_D_A files, labels -> one MLF.
#
#   recipes/steps/make_ema_feats.sh [options] DATA FEATDIR
#
# DATA holds "utt path" lists (Kaldi style): ema.scp (EMA tracks) and labels.scp (label
# files in seconds, TextGrid or HTK). Writes FEATDIR/<utt>.htk, FEATDIR/feats.scp (an HTK
# script file), FEATDIR/labels.mlf (checked against the features), and one log per job in
# FEATDIR/log/. The training recipes' first stage.
#
# Options:
#   --corpus NAME      ema2feat --corpus (mocha, xrmb, haskins, glossa) [none: give --ema2feat-opts]
#   --ema2feat-opts S  further ema2feat options, e.g. "--channels ... --scale 0.01"
#   --lab2htk-opts S   further lab2htk options, e.g. "--clip --map phones.map"
#   --nj N             parallel jobs                                   [2]
#   --cmd CMD          what runs the jobs (recipes/utils/run_jobs.sh [options])  [local]
#   --stats FILE       normalise: with --train, write statistics here; else read them
#   --train            this is the training set (compute --stats rather than apply them)
set -euo pipefail
echo "$0 $*" >&2

root=$(cd "$(dirname "$0")/../.." && pwd)
corpus="" ema2feat_opts="" lab2htk_opts="" nj=2 stats="" train=false cmd=$root/recipes/utils/run_jobs.sh
. "$root/recipes/utils/parse_options.sh"
[ $# -eq 2 ] || { sed -n '4,5p' "$0" >&2; exit 2; }
data=$1 feat=$2
[[ "$nj" =~ ^[1-9][0-9]*$ ]] || { echo "$0: --nj must be a positive integer" >&2; exit 2; }
for f in "$data/ema.scp" "$data/labels.scp"; do
  [ -s "$f" ] || { echo "$0: $f: missing or empty" >&2; exit 1; }
done
mkdir -p "$feat/log"
feat_abs=$(cd "$feat" && pwd)

opts=()
[ -n "$corpus" ] && opts+=(--corpus "$corpus")
# shellcheck disable=SC2206
opts+=($ema2feat_opts)

awk -v d="$feat_abs" 'NF != 2 { print FILENAME ": line " NR ": expected \"utt path\"" > "/dev/stderr"; exit 1 }
                      { print $2, d "/" $1 ".htk" }' "$data/ema.scp" > "$feat/ema2feat.scp"

# Statistics need every training file in one process; otherwise split into nj jobs.
if [ -n "$stats" ] && $train; then
  nj=1
  opts+=(--norm-out "$stats")
elif [ -n "$stats" ]; then
  opts+=(--norm-in "$stats")
fi
n=$(wc -l < "$feat/ema2feat.scp")
[ "$nj" -le "$n" ] || nj=$n
"$root/recipes/utils/split_scp.sh" "$nj" "$feat/ema2feat.scp" "$feat/ema2feat.scp"
failed=0
# shellcheck disable=SC2086  # $cmd is a command with its options
$cmd JOB=1:"$nj" "$feat/log/ema2feat.JOB.log" ema2feat -A "${opts[@]}" -S "$feat/ema2feat.scp.JOB" || failed=1
rm -f "$feat"/ema2feat.scp.[0-9]*
errors=$(grep -h "with errors" "$feat"/log/ema2feat.*.log | awk '{ s += $(NF - 2) } END { print s + 0 }')
if [ "$failed" -ne 0 ] || [ "$errors" -ne 0 ]; then
  echo "$0: ema2feat failed ($errors files with errors); see $feat/log/ema2feat.*.log" >&2
  exit 1
fi

awk '{ print $2 }' "$feat/ema2feat.scp" > "$feat/feats.scp"
awk '{ print $2 }' "$data/labels.scp" > "$feat/labels.list"
# lab2htk names each MLF entry by the label file's stem; the utterance ids must match it.
awk 'NR == FNR { want[$1] = 1; next } { n = $2; sub(/.*\//, "", n); sub(/\.[^.]*$/, "", n);
     if (!(n in want)) { print "labels.scp: line " FNR ": " $2 " is not named after an utterance of ema.scp" > "/dev/stderr"; bad = 1 } }
     END { exit bad }' "$data/ema.scp" "$data/labels.scp"
# shellcheck disable=SC2086
lab2htk -A $lab2htk_opts --feature-dir "$feat_abs" -i "$feat/labels.mlf" -S "$feat/labels.list" \
  > "$feat/log/lab2htk.log" 2>&1 || { echo "$0: labels failed; see $feat/log/lab2htk.log" >&2; exit 1; }
if grep -q "[1-9][0-9]* with errors" "$feat/log/lab2htk.log"; then
  echo "$0: some labels failed; see $feat/log/lab2htk.log" >&2
  exit 1
fi
echo "$0: $n utterances: $feat/feats.scp, $feat/labels.mlf" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
