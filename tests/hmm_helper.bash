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
