# Data sampled from a known model set (fixed seeds), shared by hmminit.bats and hmmrest.bats.
# K phones, D dimensions, 5 emitting states (NUMSTATES 7, the paper's), 200 utterances.
make_hmm_data() {
  D="$BATS_FILE_TMPDIR/data"
  [ -s "$D/train.scp" ] && return 0
  hmmsample --truth 6 --dim 3 --states 5 --seed 3 -M "$D"
  hmmsample -H "$D/truth.mmf" --list "$D/list" --utts 200 --seed 4 -M "$D"
}

# ll LOGFILE -> the log likelihood per frame an hmmrest pass reported
ll() { sed -n 's/.*log likelihood per frame \([-0-9.e]*\) over.*/\1/p' "$1" | tail -1; }

# make_tee_sp IN.mmf OUT.mmf: sp as HTS and the HTK book make it, a tee model — one emitting
# state (a copy of sil's middle one) and an entry-to-exit transition of 0.3.
make_tee_sp() {
  perl -0777 -pe '
    my ($mid) = /~h "sil"\n<BEGINHMM>.*?<STATE> 4\n(.*?)<STATE> 5/s or die "no sil state 4";
    s{~h "sp"\n<BEGINHMM>.*?<ENDHMM>\n}{~h "sp"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n$mid<TRANSP> 3\n 0 0.7 0.3\n 0 0.6 0.4\n 0 0 0\n<ENDHMM>\n}s or die "no sp";
  ' "$1" > "$2"
}

# bench_corpus DIR: the first 40 utterances of the HTK interchange corpus (make_train_bench.py)
bench_corpus() {
  local maker="$DATA/../tools/make_train_bench.py"
  [ -f "$maker" ] || skip "no $maker"
  /usr/bin/python3 -c 'import numpy' 2>/dev/null || skip "no numpy for make_train_bench.py (make deps)"
  [ -s "$1/train.scp" ] || /usr/bin/python3 "$maker" "$1" --seed 360 --utts 40 > /dev/null
}
# SPDX-License-Identifier: GPL-3.0-or-later

# htk_full_corpus DIR: the whole HTK interchange corpus (360 utterances), which HInit, HRest and
# HERest were run on in $DATA/htk-written; `macros` beside it as the HTK book makes it (the
# prototype's ~o line, then HCompV's vFloors).
htk_full_corpus() {
  local maker="$DATA/../tools/make_train_bench.py"
  [ -f "$maker" ] && [ -d "$DATA/htk-written/hinit-hrest" ] || skip "no $maker or $DATA/htk-written/hinit-hrest"
  /usr/bin/python3 -c 'import numpy' 2>/dev/null || skip "no numpy for make_train_bench.py (make deps)"
  if ! [ -s "$1/train.scp" ]; then
    /usr/bin/python3 "$maker" "$1" --seed 360 > /dev/null
    { head -1 "$1/proto"; cat "$DATA/htk-written/hinit-hrest/vFloors"; } > "$1/macros"
  fi
}

# htk_iterations COLUMN -> "phone count" lines of iterations.tsv's column, sorted
htk_iterations() {
  awk -F'\t' -v c="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; next } { print $1, $k }' \
    "$DATA/htk-written/hinit-hrest/iterations.tsv" | sort
}
