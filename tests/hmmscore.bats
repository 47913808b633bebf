#!/usr/bin/env bats
# hmmscore against HTK 3.4.1's HResults on HVite's recognition output of the HTK interchange
# corpus ($DATA/htk-written/recognition): every report the same bytes but its Date: line —
# plain, -e, -p, -t, -f, -d 4 on the N best, the lattice run's MLF, triphones, the grammar, and
# NIST's layout (-h) and per-speaker results (-k; tests/data/hresults) —
# then HResults' switches on small files of known counts, and bad input.

load test_helper
load hmm_helper

setup_file() {
  export REC="$DATA/htk-written/recognition"
  export W="$BATS_FILE_TMPDIR/scoring"
}

# the corpus's reference labels and list beside HVite's MLFs, under the names HResults saw
scoring_folder() {
  [ -d "$REC" ] || skip "no $REC"
  if ! [ -s "$W/mono.mlf" ]; then
    htk_full_corpus "$BATS_FILE_TMPDIR/corpus"
    mkdir -p "$W"
    cp "$BATS_FILE_TMPDIR/corpus/mono.mlf" "$BATS_FILE_TMPDIR/corpus/monolist" "$REC"/rec.*.mlf "$W"
    zcat "$REC/rec.bg.nbest.mlf.gz" > "$W/rec.bg.nbest.mlf"
  fi
  cd "$W"
}

same_as_hresults() {  # EXPECTED ARGS... : hmmscore's report is HResults' but for the date
  local want=$1
  shift
  run --separate-stderr hmmscore "$@"
  assert_success
  diff <(grep -v '^  Date: ' <<< "$output") <(grep -v '^  Date: ' "$REC/$want") || fail "hmmscore $* differs from $want"
  [ "$(grep -c '^  Date: ' <<< "$output")" = "$(grep -c '^  Date: ' "$REC/$want")" ]
}

@test "HResults' reports on the monophone bigram run, byte for byte: plain, -e ??? sil, -p, -t, -f" {
  scoring_folder
  same_as_hresults hresults.bg.txt -I mono.mlf monolist rec.bg.mlf
  same_as_hresults hresults.bg.nosil.txt -e '???' sil -I mono.mlf monolist rec.bg.mlf
  same_as_hresults hresults.bg.confusion.txt -p -I mono.mlf monolist rec.bg.mlf
  same_as_hresults hresults.bg.aligned.txt -t -I mono.mlf monolist rec.bg.mlf
  same_as_hresults hresults.bg.perfile.txt -f -I mono.mlf monolist rec.bg.mlf
}

@test "HResults' reports on the other runs: the tight beam, the 4 best (first and best of 4), the lattice run, grammar and triphones" {
  scoring_folder
  same_as_hresults hresults.bg.t80.txt -I mono.mlf monolist rec.bg.t80.mlf
  same_as_hresults hresults.bg.nbest.txt -I mono.mlf monolist rec.bg.nbest.mlf
  same_as_hresults hresults.bg.nbest.d4.txt -d 4 -I mono.mlf monolist rec.bg.nbest.mlf
  same_as_hresults hresults.bg.lat.txt -I mono.mlf monolist rec.bg.lat.mlf
  same_as_hresults hresults.gram.txt -I mono.mlf monolist rec.gram.mlf
  same_as_hresults hresults.tri.gram.txt -I mono.mlf monolist rec.tri.gram.mlf
  same_as_hresults hresults.tri.bg.txt -I mono.mlf monolist rec.tri.bg.mlf
}

# small cases whose counts are plain to check
small() {  # NAME REF... -- REC... : writes $T/ref.mlf (appending) and $T/rec.mlf entries
  local name=$1
  shift
  [ -s "$T/ref.mlf" ] || echo '#!MLF!#' > "$T/ref.mlf"
  [ -s "$T/rec.mlf" ] || echo '#!MLF!#' > "$T/rec.mlf"
  echo "\"*/$name.lab\"" >> "$T/ref.mlf"
  while [ "$1" != -- ]; do echo "$1" >> "$T/ref.mlf"; shift; done
  shift
  echo . >> "$T/ref.mlf"
  echo "\"*/$name.rec\"" >> "$T/rec.mlf"
  for l in "$@"; do echo "$l" >> "$T/rec.mlf"; done
  echo . >> "$T/rec.mlf"
}

@test "HResults' NIST layout (-h) and per-speaker results (-k), byte for byte but the date" {
  scoring_folder
  cp "$REC/rec.bg.lat.mlf" .
  D="$GLOSSA_SOURCE/tests/data/hresults"
  check() {  # EXPECTED ARGS...
    local want=$1
    shift
    hmmscore "$@" > "$T/report" || fail "hmmscore $* failed"
    diff <(grep -v '^  Date: \|Results Analysis at ' "$T/report") <(grep -v '^  Date: \|Results Analysis at ' "$D/$want") ||
      fail "hmmscore $* differs from $want"
    # the date's line, laid out as HResults lays it
    diff <(grep 'Date: \|Results Analysis at ' "$T/report" | sed 's/[A-Z][a-z][a-z] [A-Z][a-z][a-z] .* [0-9]*:[0-9]*:[0-9]* [0-9]*/D/') \
      <(grep 'Date: \|Results Analysis at ' "$D/$want" | sed 's/[A-Z][a-z][a-z] [A-Z][a-z][a-z] .* [0-9]*:[0-9]*:[0-9]* [0-9]*/D/')
  }
  check nist.txt -h -I mono.mlf monolist rec.bg.mlf
  check nist.f.p.txt -h -f -p -I mono.mlf monolist rec.bg.mlf
  check speakers.f.txt -f -k 'utt0%*' -I mono.mlf monolist rec.bg.mlf
  check nist.speakers.f.txt -h -f -k 'utt0%*' -I mono.mlf monolist rec.bg.mlf
  check speakers.unmatched.p.txt -k 'utt00%*' -p -I mono.mlf monolist rec.bg.mlf
  check nist.speakers.lat.txt -h -k 'lat/utt0%%*' -I mono.mlf monolist rec.bg.lat.mlf
  grep -q "Speaker Pattern 'utt00%\*' Failed 31 Times" "$D/speakers.unmatched.p.txt"
  # twenty stars against names of 80 characters: no exponential search (HResults' takes hours)
  long=$(printf 'a%.0s' $(seq 70))
  sed "s|^\"\\*/utt|\"*/$long/utt|" rec.bg.mlf > long.mlf
  grep -q "^\"\*/$long/utt001.rec\"$" long.mlf
  run timeout 20 hmmscore -k "$(printf '*%%%.0s' $(seq 20))x" -I mono.mlf monolist long.mlf
  assert_success
  [[ "$output" == *"Speaker Pattern '"*"' Failed 40 Times"* ]]
  # a mask without % names no speaker: a usage error
  run hmmscore -k 'utt*' -I mono.mlf monolist rec.bg.mlf
  assert_failure 2
}

@test "counts of known small cases: the null class and -e, -s, -c, -n, -a, -b, -m" {
  printf 'a\nb\nc\nd\nA\nB\nx-a+b\n' > "$T/list"
  small u1 a b c -- a c c     # a=a, b->c (S), c=c
  small u2 a b -- a           # a deletion
  small u3 a -- a d           # an insertion
  small u4 a b -- x-a+b b     # with -s a hit
  small u5 A b -- a B         # with -c two hits
  cd "$T"
  run hmmscore -I ref.mlf list rec.mlf
  assert_success
  assert_line 'WORD: %Corr=50.00, Acc=40.00 [H=5, D=1, S=4, I=1, N=10]'
  assert_line 'SENT: %Correct=0.00 [H=0, S=5, N=5]'
  run hmmscore -s -c -I ref.mlf list rec.mlf
  assert_line 'WORD: %Corr=80.00, Acc=70.00 [H=8, D=1, S=1, I=1, N=10]'
  assert_line 'SENT: %Correct=40.00 [H=2, S=3, N=5]'
  # d in the null class: u3 is right
  run hmmscore -s -c -e '???' d -I ref.mlf list rec.mlf
  assert_line 'SENT: %Correct=60.00 [H=3, S=2, N=5]'
  assert_line 'WORD: %Corr=80.00, Acc=80.00 [H=8, D=1, S=1, I=0, N=10]'
  # classes apply before -c: u5's B is ignored, the b beside it upper-cased after, and deleted
  run hmmscore -s -c -e '???' d -e '???' B -I ref.mlf list rec.mlf
  assert_line 'WORD: %Corr=70.00, Acc=70.00 [H=7, D=2, S=1, I=0, N=10]'
  # -e CLASS LABEL: c counted as b, so u1 is right
  run hmmscore -e b c -I ref.mlf list rec.mlf
  assert_line 'WORD: %Corr=60.00, Acc=50.00 [H=6, D=1, S=3, I=1, N=10]'
  assert_line 'SENT: %Correct=20.00 [H=1, S=4, N=5]'
  # NIST's costs (4, 3, 3) align these the same way
  run hmmscore -n -I ref.mlf list rec.mlf
  assert_line 'WORD: %Corr=50.00, Acc=40.00 [H=5, D=1, S=4, I=1, N=10]'
  # -a, -b rename the lines; -m stops early, as HResults says
  run hmmscore -a UTT -b PHONE -m 2 -I ref.mlf list rec.mlf
  assert_line '** HResults terminated after 2 files **'
  assert_line 'UTT: %Correct=0.00 [H=0, S=2, N=2]'
  assert_line 'PHONE: %Corr=60.00, Acc=60.00 [H=3, D=1, S=1, I=0, N=5]'
}

@test "a reference of equally cheap alignments: HResults' tie-breaking decides, -t shows it" {
  # a b against b a: two substitutions (20), or an insertion, a hit and a deletion (14) either
  # way round: HResults takes the insertion of b first
  printf 'a\nb\n' > "$T/list"
  small u1 a b -- b a
  cd "$T"
  run hmmscore -t -I ref.mlf list rec.mlf
  assert_success
  assert_line 'WORD: %Corr=50.00, Acc=0.00 [H=1, D=1, S=0, I=1, N=2]'
  assert_line ' LAB:   a b '
  assert_line ' REC: b a   '
}

@test "recognised label files on disk, references beside them or in -L, alternatives (///) in either" {
  printf 'a\nb\n' > "$T/list"
  mkdir -p "$T/ref"
  printf '0 1 a\n1 2 b\n' > "$T/ref/one.lab"
  printf '0 1 a\n1 2 a\n///\n0 1 a\n1 2 b\n' > "$T/one.rec"
  cd "$T"
  run hmmscore -L ref list one.rec
  assert_success
  assert_line 'WORD: %Corr=50.00, Acc=50.00 [H=1, D=0, S=1, I=0, N=2]'
  run hmmscore -d 2 -L ref list one.rec
  assert_line 'WORD: %Corr=100.00, Acc=100.00 [H=2, D=0, S=0, I=0, N=2]'
  assert_line '  Rec : one.rec'
}

@test "bad input: a one-line error, exit 1 (or 2 for usage), no report" {
  printf 'a\n' > "$T/list"
  small u1 a -- a
  cd "$T"
  run --separate-stderr hmmscore list rec.mlf
  assert_failure 1
  [[ "$stderr" == *"u1.rec: no reference transcription u1.lab"* ]]
  [ -z "$output" ]
  small u2 b -- b
  run --separate-stderr hmmscore -p -I ref.mlf list rec.mlf
  assert_failure 1
  [[ "$stderr" == *"label 'b' is not in the label list list"* ]]
  [ -z "$output" ]
  printf '#!MLF!#\n"*/u1.rec"\na\n' > bad.mlf
  run --separate-stderr hmmscore -I ref.mlf list bad.mlf
  assert_failure 1
  [[ "$stderr" == *"bad.mlf: line 3: transcription for \"*/u1.rec\" is not ended by a '.' line"* ]]
  run --separate-stderr hmmscore -I ref.mlf list missing.mlf
  assert_failure 1
  [[ "$stderr" == *"missing.mlf: cannot open"* ]]
  run --separate-stderr hmmscore -w list rec.mlf
  assert_failure 2
  run --separate-stderr hmmscore -d 0 -I ref.mlf list rec.mlf
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
