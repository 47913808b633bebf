#!/usr/bin/env bats
# bigram2net against HTK 3.4.1's HBuild: the network of HLStats' bigram of the HTK interchange
# corpus is HBuild's lattice byte for byte ($DATA/htk-written/recognition/bgnet), and the one
# from lab2bigram's bigram too; the back-off network's shape on a small bigram; the word loop;
# bad input.

load test_helper
load hmm_helper

R="$DATA/htk-written/recognition"

@test "HBuild -n's lattice of HLStats' bigram, byte for byte; lab2bigram | bigram2net gives it too" {
  [ -f "$R/bgnet" ] || skip "no $R"
  run --separate-stderr bigram2net -n "$R/bigram" "$R/wordlist" "$T/bgnet"
  assert_success
  [[ "$stderr" == *"64 nodes, 1212 arcs"* ]]
  cmp "$T/bgnet" "$R/bgnet"
  htk_full_corpus "$BATS_FILE_TMPDIR/corpus"
  (cd "$BATS_FILE_TMPDIR/corpus" && lab2bigram -b "$T/bigram" monolist mono.mlf 2>/dev/null)
  bigram2net -n "$T/bigram" "$R/wordlist" "$T/bgnet2" 2>/dev/null
  cmp "$T/bgnet2" "$R/bgnet"
}

@test "the back-off network: a null node, unigrams into every word but the start, back-off weights out of every word but the end, the bigrams" {
  printf '\\data\\\nngram 1=4\nngram 2=2\n\n\\1-grams:\n-99.999\t!ENTER\t-0.5000\n-0.3010\ta\t-0.2000\n-0.6021\tb\n-0.6021\t!EXIT\n\n\\2-grams:\n-0.1000\t!ENTER a\n-0.3000\ta !EXIT\n\n\\end\\\n' > "$T/bg"
  printf '!ENTER\na\nb\n!EXIT\n' > "$T/words"
  run bigram2net -n "$T/bg" "$T/words" "$T/net"
  assert_success
  run cat "$T/net"
  assert_line 'N=5    L=8    '
  assert_line 'I=0    W=!NULL               '
  assert_line 'I=2    W=a                   '
  # !ENTER -> null: log(10^-0.5) = -1.15; null -> a: log(0.5) = -0.69; b has no back-off weight: 0
  assert_line -p 'J=0     S=1    E=0    l=-1.15'
  assert_line -p 'S=3    E=0    l=0.00'
  assert_line -p 'S=0    E=2    l=-0.69'
  assert_line -p 'S=1    E=2    l=-0.23'
  assert_line -p 'S=2    E=4    l=-0.69'
  # no arc into !ENTER
  run grep -c 'E=1 ' "$T/net"
  assert_output 0
}

@test "the word loop: null ends, every word entered with 1/N, -t words at the ends" {
  printf 'a\nb\nc\n' > "$T/words"
  run bigram2net "$T/words" "$T/loop"
  assert_success
  run cat "$T/loop"
  assert_line 'N=7    L=9    '
  assert_line 'I=6    W=!NULL               '
  assert_line -p 'S=1    E=2    l=-1.10'
  assert_line -p 'S=5    E=1    l=0.00'
  run bigram2net -t sil sil "$T/words" "$T/loop2"
  run cat "$T/loop2"
  assert_line 'I=0    W=sil                 '
  assert_line 'I=6    W=sil                 '
}

@test "bad input: one line, exit 1, nothing written; usage errors exit 2" {
  printf '!ENTER\na\n!EXIT\n' > "$T/words"
  printf '\\data\\\nngram 1=2\n\n\\1-grams:\n-1\ta\n-1\t!EXIT\n\n\\end\\\n' > "$T/noenter"
  run --separate-stderr bigram2net -n "$T/noenter" "$T/words" "$T/net"
  assert_bad_input "$T/net" "it has no start word !ENTER"
  printf '\\data\\\nngram 1=3\n\n\\1-grams:\n-1\t!ENTER\n-1\tz\n-1\t!EXIT\n\n\\end\\\n' > "$T/unknown"
  run --separate-stderr bigram2net -n "$T/unknown" "$T/words" "$T/net"
  assert_bad_input "$T/net" "the word 'z' is not in the word list"
  printf '\\data\\\nngram 1=3\n\n\\1-grams:\n-1\t!ENTER\n-1\ta\n' > "$T/short"
  run --separate-stderr bigram2net -n "$T/short" "$T/words" "$T/net"
  assert_bad_input "$T/net" "short: line 6: the file ends inside the 1-grams (3 expected)"
  printf '\\data\\\nngram 1=2\nngram 2=1\n\n\\1-grams:\n-1\t!ENTER\n-1\t!EXIT\n\n\\2-grams:\n-1\t!ENTER a\n\n\\end\\\n' > "$T/unseen"
  run --separate-stderr bigram2net -n "$T/unseen" "$T/words" "$T/net"
  assert_bad_input "$T/net" "'a' is not among the 1-grams"
  printf '\\data\\\nngram 1=1\nngram 2=0\nngram 3=0\n' > "$T/tri"
  run --separate-stderr bigram2net -n "$T/tri" "$T/words" "$T/net"
  assert_bad_input "$T/net" "only unigrams and bigrams are read"
  run --separate-stderr bigram2net -n "$T/tri" -t a b "$T/words" "$T/net"
  assert_failure 2
  run --separate-stderr bigram2net "$T/words"
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
