#!/usr/bin/env bash
# The syllable network speech is recognised with when its pinyin is not known: a loop over the
# lexicon's syllables whose phones the acoustic models have, between silences, weighted by a
# syllable bigram of the training prompts (lab2bigram, HLStats -b; bigram2net, HBuild -n).
#
#   recipes/mandarin/local/syllable_network.sh --corpus DIR PHONES OUT
#
# Writes OUT/lexicon (the usable syllables), OUT/dict (them, sil, and !ENTER/!EXIT writing
# nothing: hmmdecode's dictionary), OUT/words, OUT/bigram, OUT/bgnet (the network), and the
# prompts as syllable transcriptions between silences, tones and pauses dropped: OUT/train.mlf
# and OUT/test.mlf (the references hmmscore compares recognised syllables with).
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
conf=$root/recipes/mandarin/conf
corpus=""
. "$root/recipes/utils/parse_options.sh"
[ $# -eq 2 ] && [ -n "$corpus" ] || { sed -n '6p' "$0" >&2; exit 2; }
phones=$1 out=$2
for f in "$corpus/prompts.tsv" "$corpus/train.list" "$corpus/test.list" "$phones"; do
  [ -s "$f" ] || { echo "$0: $f: missing" >&2; exit 1; }
done
mkdir -p "$out"
awk 'NR == FNR { have[$1] = 1; next } /^#/ || !NF { next } { for (i = 2; i <= NF; i++) if (!($i in have)) next; print }' \
  "$phones" "$conf/lexicon" > "$out/lexicon"
awk '{ print $1 }' "$out/lexicon" > "$out/words"
echo sil >> "$out/words"
{ cat "$out/lexicon"; echo "sil sil"; echo "!ENTER []"; echo "!EXIT []"; } > "$out/dict"
for set in train test; do
  awk -F'\t' 'FILENAME == ARGV[1] { want[$1] = 1; next }
    FILENAME == ARGV[2] { known[$1] = 1; next }
    ($1 in want) { n = split($NF, s, " "); printf "\"*/%s.lab\"\nsil\n", $1
      for (i = 1; i <= n; i++) { x = s[i]; gsub(/[0-9,.?!;]/, "", x); if (x in known) print x }
      print "sil"; print "." }' "$corpus/$set.list" "$out/words" "$corpus/prompts.tsv" | { echo '#!MLF!#'; cat; } > "$out/$set.mlf"
done
lab2bigram -b "$out/bigram" "$out/words" "$out/train.mlf" 2> /dev/null
{ cat "$out/words"; echo '!ENTER'; echo '!EXIT'; } > "$out/wordlist"
bigram2net -n "$out/bigram" "$out/wordlist" "$out/bgnet" 2> /dev/null
# SPDX-License-Identifier: GPL-3.0-or-later
