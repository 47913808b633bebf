#!/usr/bin/env bash
# Build a virtual speaker's Mandarin corpus (SYNTHETIC): speech, phone labels, tongue tracks.
#
#   recipes/mandarin/local/make_corpus.sh [options] OUT
#
# Prompts (data/mandarin/prompts.tsv: 380 Tang-poem couplets in tone-numbered pinyin) are
# spoken by pinyin2wav (libespeak-ng), whose phone timings are the labels OUT/lab/<id>.lab.
# --speaker espeak: its speech is OUT/wav/<id>.wav, and emasynth moves the tongue sensors along
# the labels into OUT/ema/<id>.tsv (200 Hz, mm).
# --speaker vtl: VocalTractLab's JD3 vocal tract says the same phones with the same timings
# (local/vtl_speaker.py, its own process, GPL-3.0): OUT/wav/<id>.wav is its speech and
# OUT/ema/<id>.tsv the EMA of that tract; an utterance whose inputs are unchanged is kept
# (OUT/vtl/<id>.key).
# OUT/train.list and OUT/test.list split the prompts 360/20 (every 19th to test, evenly spread).
# The layout is the one a real corpus must have (docs/corpus.md). Logs go to OUT/log/.
#
# Options:
#   --speaker S     espeak (speech by espeak-ng, tongue by emasynth) or vtl   [espeak]
#   --nj N          parallel jobs                                    [2]
#   --cmd CMD       what runs the jobs (recipes/utils/run_jobs.sh [options])  [local]
#   --seed S        the virtual speaker's token-to-token variation   [1]
#   --limit N       only the first N prompts (tests, quick runs)     [all]
#   --prompts FILE  prompts file                                     [data/mandarin/prompts.tsv]
set -euo pipefail

root=$(cd "$(dirname "$0")/../../.." && pwd)
conf=$root/recipes/mandarin/conf
speaker=espeak nj=2 seed=1 limit=0 prompts=$root/data/mandarin/prompts.tsv cmd=$root/recipes/utils/run_jobs.sh
. "$root/recipes/utils/parse_options.sh"
[ $# -eq 1 ] || { sed -n '4p' "$0" >&2; exit 2; }
case "$speaker" in espeak|vtl) ;; *) echo "$0: --speaker must be espeak or vtl, not '$speaker'" >&2; exit 2 ;; esac
for v in nj seed limit; do
  [[ "${!v}" =~ ^[0-9]+$ ]] || { echo "$0: --$v must be a non-negative integer" >&2; exit 2; }
done
[ "$nj" -ge 1 ] || { echo "$0: --nj must be at least 1" >&2; exit 2; }
[ -s "$prompts" ] || { echo "$0: $prompts: missing or empty" >&2; exit 1; }
out=$1
PATH=${GLOSSA_BUILD:-$root/build}:$PATH
start=$(date +%s.%N)

mkdir -p "$out/wav" "$out/lab" "$out/ema" "$out/log"
awk -v n="$limit" '!/^#/ && NF && (n == 0 || ++k <= n)' "$prompts" > "$out/prompts.tsv"
n=$(wc -l < "$out/prompts.tsv")
[ "$n" -ge 1 ] || { echo "$0: no prompts" >&2; exit 1; }

if [ "$speaker" = espeak ]; then
  cat > "$out/README.md" <<README
# SYNTHETIC corpus: the glossa virtual speaker

Nothing here was recorded. The speech is libespeak-ng (voice cmn-latn-pinyin) reading the
prompts; the phone labels are espeak-ng's own phoneme timings mapped to initials and finals;
the tongue-sensor tracks (T1 tip, T2 body, T3 dorsum; x anterior, y up, mm, 200 Hz) come from
emasynth's articulatory model driven by those labels (recipes/mandarin/conf/articulation.conf,
seed $seed). It stands in for the paper's unpublished corpus so the recipe runs anywhere.

Made by recipes/mandarin/local/make_corpus.sh: $n prompts from $(basename "$prompts").
Layout: docs/corpus.md. Prompts: data/mandarin/SOURCES.md.
README
else
  cat > "$out/README.md" <<README
# SYNTHETIC corpus: the VocalTractLab speaker

Nothing here was recorded. VocalTractLab's JD3 speaker (a 3-D vocal tract fitted to MRI of a
German speaker; vocaltractlab-cython 0.0.17, GPL-3.0) says the prompts: the phone labels are
espeak-ng's timings (pinyin2wav, seed $seed), each initial and final made VocalTractLab segments
by recipes/mandarin/conf/vtl.map, tones as f0 targets. The speech (44.1 kHz, resampled to 16 kHz)
and the tongue-sensor tracks (T1 = tongue tip TT, T2 = middle TM, T3 = back TB; UL, LL, JAW
besides; mm, origin at the upper incisor edge, x anterior, y up, 200 Hz) come from the same
simulated tract, so the sound carries the tongue.

Made by recipes/mandarin/local/make_corpus.sh --speaker vtl: $n prompts from $(basename "$prompts").
Layout and the mapping: docs/corpus.md.
README
fi

# The split: ntest = n/19 (20 of 380), spread evenly; everything else trains.
awk -F'\t' -v n="$n" 'BEGIN { t = int(n / 19 + 0.5); if (t < 1 && n > 1) t = 1
                              for (j = 0; j < t; j++) test[int((j + 0.5) * n / t) + 1] = 1 }
                      { print $1 > (NR in test ? "'"$out"'/test.list" : "'"$out"'/train.list") }' "$out/prompts.tsv"
touch "$out/train.list" "$out/test.list"

if [ "$speaker" = espeak ]; then
  [ "$nj" -le "$n" ] || nj=$n
  jobs=$nj
else
  # a few utterances a job (VocalTractLab takes seconds per second of speech), at most --nj
  # at once; a part's unchanged utterances are skipped inside the job
  vtl_python=$("$root/recipes/utils/vtl_python.sh")
  jobs=$(( (n + 4) / 5 ))
  cmd="$cmd --max-jobs-run $nj"
  mkdir -p "$out/vtl"
fi
"$root/recipes/utils/split_scp.sh" "$jobs" "$out/prompts.tsv" "$out/log/prompts"
# A job: its prompts spoken by espeak-ng (the labels), then the speaker's speech and tongue.
job() {
  local part=$1
  if [ "$speaker" = espeak ]; then
    pinyin2wav -l "$conf/lexicon" --seed "$seed" --prompts "$part" --wav-dir "$out/wav" --lab-dir "$out/lab"
    awk -F'\t' -v d="$out" '{ print d "/lab/" $1 ".lab", d "/ema/" $1 ".tsv" }' "$part" > "$part.scp"
    emasynth -C "$conf/articulation.conf" --seed "$seed" -S "$part.scp"
  else
    mkdir -p "$part.espeak"
    pinyin2wav -l "$conf/lexicon" --seed "$seed" --prompts "$part" --wav-dir "$part.espeak" --lab-dir "$out/lab"
    rm -rf "$part.espeak"
    "$vtl_python" "$root/recipes/mandarin/local/vtl_speaker.py" --map "$conf/vtl.map" --lexicon "$conf/lexicon" \
      --prompts "$part" --lab-dir "$out/lab" --wav-dir "$out/wav" --ema-dir "$out/ema" --cache-dir "$out/vtl"
  fi
}
export -f job
export conf seed out PATH speaker root vtl_python
status=0
# shellcheck disable=SC2086  # $cmd is a command with its options
$cmd JOB=1:"$jobs" "$out/log/corpus.JOB.log" bash -euo pipefail -c 'job "$0"' "$out/log/prompts.JOB" || status=1
rm -rf "$out"/log/prompts.[0-9]* "$out"/log/prompts.*.scp
[ "$status" -eq 0 ] || exit 1

end=$(date +%s.%N)
printf '%s: %d utterances (%d train, %d test) in %.1f s with %d jobs -> %s\n' "$(basename "$0")" "$n" \
  "$(wc -l < "$out/train.list")" "$(wc -l < "$out/test.list")" "$(echo "$end - $start" | bc)" "$nj" "$out" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
