#!/usr/bin/env bats
# hmmdur: state-duration models from state-level alignments, on data sampled from known models
# whose state durations are geometric with mean 1/(1 - a_ii).

load test_helper

setup_file() {
  D="$BATS_FILE_TMPDIR/dur"
  hmmsample --truth 6 --dim 3 --states 5 --seed 3 -M "$D"
  hmmsample -H "$D/truth.mmf" --list "$D/list" --utts 1500 --seed 4 -M "$D"
  hmmalign -f -H "$D/truth.mmf" -I "$D/train.mlf" -i "$D/states.mlf" -S "$D/train.scp" "$D/list" 2>/dev/null
}

D="$BATS_FILE_TMPDIR/dur"

# durations_match_truth DURATIONS.mmf DURATIONS.stats: every state's mean duration within 5 % of
# the generating model's 1/(1 - a_ii), for models with at least 50 examples
durations_match_truth() {
  perl -0777 -e '
    open T, $ARGV[0]; my $t = <T>; open E, $ARGV[1]; my $e = <E>; open S, $ARGV[2]; my $s = <S>; my %n = $s =~ /"([^"]+)"\s+(\d+)/g;
    my $checked = 0;
    while ($t =~ /~h "([^"]+)".*?<TRANSP> 7\n(.*?)<ENDHMM>/gs) {
      my ($m, $rows) = ($1, $2); my @r = map { [split] } grep { /\S/ } split /\n/, $rows;
      $e =~ /~h "\Q$m\E"\n.*?<MEAN> 5\n\s*([^\n]*)/s or die "no duration model for $m\n"; my @mu = split " ", $1;
      next if $n{$m} < 50;
      for my $k (1 .. 5) { my $want = 1 / (1 - $r[$k][$k]); my $got = $mu[$k - 1]; $checked++;
        abs($got - $want) / $want < 0.05 or die "$m state ", $k + 1, ": mean $got, truth $want\n" } }
    $checked == 30 or die "checked $checked states\n"' "$D/truth.mmf" "$1" "$2"
}

@test "the duration means are the generating models' 1/(1 - a_ii) within 5 %, states with 50 examples or more" {
  run hmmdur -I "$D/states.mlf" -M "$T/d"
  assert_success
  assert_output --partial "6 models, 5 states each"
  durations_match_truth "$T/d/durations.mmf" "$T/d/durations.stats"
  [ "$(wc -l < "$T/d/durations.list")" -eq 6 ]
}

@test "-H: each phone aligned to its model inside its labelled frames, the same within 5 %" {
  run hmmdur -H "$D/truth.mmf" -S "$D/train.scp" -I "$D/train.mlf" -M "$T/h"
  assert_success
  durations_match_truth "$T/h/durations.mmf" "$T/h/durations.stats"
}

@test "the duration models cluster with hhed-cluster and give unseen contexts durations through their trees" {
  hmmdur -I "$D/states.mlf" -M "$T/d" 2>/dev/null
  { cat "$T/d/durations.list"; echo "p3-p2+p4"; } > "$T/full"
  printf 'RO 20 %s\nQS "C-p2" { p2 }\nQS "C-sil" { sil }\nTB 0 "dur_" {*.state[2]}\nST %s\nAU %s\nCO %s\n' \
    "$T/d/durations.stats" "$T/d/trees" "$T/full" "$T/tied" > "$T/c.hed"
  run hhed-cluster -m -H "$T/d/durations.mmf" -w "$T/c.mmf" "$T/c.hed" "$T/d/durations.list"
  assert_success
  assert_output --partial "AU: 1 models synthesised from the trees"
  grep -q '^~s "dur_1"' "$T/c.mmf"
  grep -q '^p3-p2+p4 ' "$T/tied"  # the unseen context takes the durations of a leaf
}

@test "bad input: a phone-level label, a label without times; one line, nothing written" {
  printf '#!MLF!#\n"*/a.lab"\n0 100000 p2\n.\n' > "$T/bad.mlf"
  run --separate-stderr hmmdur -I "$T/bad.mlf" -M "$T/o"
  assert_failure 1
  [[ "$stderr" == *"bad.mlf: */a.lab: label 1: expected a state-level label 'model[k]', found 'p2'"* ]] || fail "$stderr"
  [ ! -e "$T/o/durations.mmf" ]
  run hmmdur -M "$T/o"
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
