#!/usr/bin/env bats
# hhed-cluster: triphones cloned from monophones, re-estimated, clustered by decision trees on
# data with a planted context effect (fixed seeds): when p4 or p5 is followed by p2 or p3,
# state 4's mean moves by 4 standard deviations.

load test_helper
load hmm_helper

setup_file() {
  local D="$BATS_FILE_TMPDIR/pc"
  hmmsample --truth 6 --dim 3 --states 5 --seed 3 -M "$D"
  hmmsample -H "$D/truth.mmf" --list "$D/list" --utts 400 --seed 5 \
    --plant-centres p4,p5 --plant-right p2,p3 --plant-state 4 --plant-shift 4 -M "$D"
  hmminit --rounded-segments -S "$D/train.scp" -I "$D/train.mlf" -M "$D/mono0" "$D/list" 2>/dev/null
  hmmrest -H "$D/mono0/hmmdefs" -S "$D/train.scp" -I "$D/train.mlf" -M "$D/mono1" "$D/list" 2>/dev/null
  hmmrest -H "$D/mono1/hmmdefs" -S "$D/train.scp" -I "$D/train.mlf" -M "$D/mono2" "$D/list" 2> "$D/mono2.log"
  mono2tri -i "$D/tri.mlf" -l "$D/tri.list" --phones "$D/list" --full-list "$D/full.list" "$D/train.mlf" 2>/dev/null
  { echo "CL $D/tri.list"; for p in p2 p3 p4 p5 p6; do echo "TI \"T_$p\" {(*-$p+*).transP}"; done; } > "$D/mktri.hed"
  hhed-cluster -H "$D/mono2/hmmdefs" -M "$D/tri0" "$D/mktri.hed" "$D/list" 2>/dev/null
  hmmrest -H "$D/tri0/hmmdefs" -S "$D/train.scp" -I "$D/tri.mlf" -M "$D/tri1" "$D/tri.list" 2>/dev/null
  hmmrest -H "$D/tri1/hmmdefs" -S "$D/train.scp" -I "$D/tri.mlf" -M "$D/tri2" -s "$D/tri2/stats" "$D/tri.list" 2>/dev/null
  # Questions: every left and right neighbour, and the planted class (with a decoy class).
  {
    echo 'QS "R-Class" { *+p2,*+p3 }'
    echo 'QS "R-Decoy" { *+p4,*+p6 }'
    for p in sil p2 p3 p4 p5 p6; do echo "QS \"R-$p\" { *+$p }"; echo "QS \"L-$p\" { $p-* }"; done
  } > "$D/questions.hed"
}

D="$BATS_FILE_TMPDIR/pc"

tree_script() {  # THRESHOLD OUTDIR -> a tree.hed on stdout
  echo "RO 5 $D/tri2/stats"
  cat "$D/questions.hed"
  for p in p2 p3 p4 p5 p6; do for s in 2 3 4 5 6; do echo "TB $1 \"${p}_s${s}_\" {(*-$p+*).state[$s]}"; done; done
  echo "ST $2/trees"
  echo "AU $D/full.list"
  echo "CO $2/tied.list"
  echo "SH"
}

root_question() {  # TREES PHONE STATE -> the root question, or "leaf"
  awk -v h="$2[$3]" '$0 == h { getline; if ($0 == "{") { getline; gsub("'"'"'", "", $2); print $2 } else print "leaf"; exit }' "$1"
}

@test "the trees ask the planted question first, for the states it was planted in" {
  mkdir "$T/c"
  tree_script 50 "$T/c" > "$T/tree.hed"
  run hhed-cluster -H "$D/tri2/hmmdefs" -M "$T/c" "$T/tree.hed" "$D/tri.list"
  assert_success
  assert_output --partial "TB p4_s4_: 35 states -> "
  [ "$(root_question "$T/c/trees" p4 4)" = R-Class ]
  [ "$(root_question "$T/c/trees" p5 4)" = R-Class ]
  for p in p2 p3 p6; do for s in 2 3 4 5 6; do
    [ "$(root_question "$T/c/trees" $p $s)" != R-Class ] || fail "R-Class chosen for $p state $s, where nothing was planted"
  done; done
}

@test "threshold and MDL both cluster; re-estimated tied models beat the monophones" {
  for mode in threshold mdl; do
    mkdir -p "$T/$mode"
    if [ $mode = mdl ]; then tree_script 0 "$T/$mode" > "$T/$mode.hed"; opt=-m; else tree_script 50 "$T/$mode" > "$T/$mode.hed"; opt=; fi
    run hhed-cluster $opt -H "$D/tri2/hmmdefs" -M "$T/$mode" "$T/$mode.hed" "$D/tri.list"
    assert_success
    assert_output --partial "clustered state 2: "
    assert_output --partial ", state 6: "
    [ "$(root_question "$T/$mode/trees" p4 4)" = R-Class ]
    hmmrest -H "$T/$mode/hmmdefs" -S "$D/train.scp" -I "$D/tri.mlf" -M "$T/$mode/re" "$T/$mode/tied.list" 2> "$T/$mode.log"
    awk -v t="$(ll "$T/$mode.log")" -v m="$(ll "$D/mono2.log")" 'BEGIN { exit !(t > m) }' ||
      fail "$mode: tied $(ll "$T/$mode.log") is not above monophone $(ll "$D/mono2.log")"
  done
}

@test "every triphone of the full list has a model after AU; ST then LT gives the same tying" {
  mkdir "$T/a"
  tree_script 50 "$T/a" > "$T/a.hed"
  hhed-cluster -H "$D/tri2/hmmdefs" -M "$T/a" "$T/a.hed" "$D/tri.list" 2>/dev/null
  [ "$(wc -l < "$T/a/tied.list")" -eq "$(wc -l < "$D/full.list")" ]
  cut -d' ' -f1 "$T/a/tied.list" | sort > "$T/logical"
  sort "$D/full.list" | cmp - "$T/logical"
  # Start again from the physical models only, load the saved trees, synthesise the rest.
  awk 'NF == 1 { print $1 }' "$T/a/tied.list" > "$T/physical"
  printf 'LT %s\nAU %s\nCO %s\n' "$T/a/trees" "$D/full.list" "$T/b.tied" > "$T/b.hed"
  hhed-cluster -H "$T/a/hmmdefs" -w "$T/b.mmf" "$T/b.hed" "$T/physical" 2>/dev/null
  # The same partition of logical names into physical models.
  part() { awk '{ p = NF == 2 ? $2 : $1; g[p] = g[p] " " $1 } END { for (k in g) print g[k] }' "$1" | sort; }
  diff <(part "$T/a/tied.list") <(part "$T/b.tied")
}

@test "the tied models train with hmmrest through the tied list" {
  mkdir "$T/t"
  tree_script 50 "$T/t" > "$T/t.hed"
  hhed-cluster -H "$D/tri2/hmmdefs" -M "$T/t" "$T/t.hed" "$D/tri.list" 2>/dev/null
  run hmmrest -H "$T/t/hmmdefs" -S "$D/train.scp" -I "$D/tri.mlf" -M "$T/t2" "$T/t/tied.list"
  assert_success
  assert_output --partial "400 utterances (0 skipped)"
  grep -q '^~s "p4_s4_2"' "$T/t2/hmmdefs"
}

@test "bad scripts fail with the line: unknown command, malformed pattern, TB before LS" {
  printf 'SH\nXX foo\n' > "$T/bad1.hed"
  run --separate-stderr hhed-cluster -H "$D/tri2/hmmdefs" -w "$T/o.mmf" "$T/bad1.hed" "$D/tri.list"
  assert_failure 1
  [[ "$stderr" == *"bad1.hed: line 2: unknown or unsupported command 'XX'"* ]]
  printf 'QS "L-x" { (x-*,y-* }\n' > "$T/bad2.hed"
  run --separate-stderr hhed-cluster -H "$D/tri2/hmmdefs" -w "$T/o.mmf" "$T/bad2.hed" "$D/tri.list"
  assert_failure 1
  [[ "$stderr" == *"bad2.hed: line 1: unbalanced '(' or quote in the item list"* ]]
  printf 'QS "R-p2" { *+p2 }\nTB 50 "p4_s4_" {(*-p4+*).state[4]}\n' > "$T/bad3.hed"
  run --separate-stderr hhed-cluster -H "$D/tri2/hmmdefs" -w "$T/o.mmf" "$T/bad3.hed" "$D/tri.list"
  assert_failure 1
  [[ "$stderr" == *"bad3.hed: line 2: TB: no statistics loaded: TB needs LS"* ]]
  [ ! -e "$T/o.mmf" ]
  printf 'CL %s\n' "$D/full.list" > "$T/bad4.hed"
  run --separate-stderr hhed-cluster -H "$D/tri2/hmmdefs" -w "$T/o.mmf" "$T/bad4.hed" "$D/tri.list"
  assert_failure 1
  [[ "$stderr" == *"CL: "*"no model"*"to clone"* ]]
}

@test "usage errors exit 2" {
  run hhed-cluster
  assert_failure 2
  run hhed-cluster -H x a.hed list
  assert_failure 2
  run hhed-cluster -H x -w y -M z a.hed list
  assert_failure 2
}

@test "the Mandarin question set parses: 3 x (40 classes + 60 phones) questions" {
  { cat "$GLOSSA_SOURCE/recipes/mandarin/conf/questions.hed"; echo "SH"; } > "$T/q.hed"
  run hhed-cluster -H "$D/mono2/hmmdefs" -w "$T/q.mmf" "$T/q.hed" "$D/list"
  assert_success
  assert_output --partial "300 questions"
  [ "$(wc -l < "$GLOSSA_SOURCE/recipes/mandarin/conf/monophones")" -eq 61 ]
}

# Against files the real HTK 3.4.1 and HTS-2.3alpha HHEd wrote (../shared/data/htk-written).
HTKW="$DATA/htk-written"

need_htk_written() {
  [ -d "$HTKW" ] || skip "no HTK-written files at $HTKW"
  mkdir -p "$T/htk"
  cd "$T/htk"
  [ -e tri2.stats ] || zcat "$HTKW/tri2.stats.gz" > tri2.stats
  [ -e tri2.hmmdefs ] || zcat "$HTKW/tri2.hmmdefs.gz" > tri2.hmmdefs
}

# trees_like WRITTEN REFERENCE: the reference's questions (as pattern sets) and, line for line, the same
# trees — headers, node numbers, questions, children and leaf names; blanks and quotes aside.
trees_like() {
  qs() { grep '^QS' "$1" | tr -d "'" | perl -ne '/^QS (\S+) \{ (.*) \}$/ or die "bad QS line: $_"; print "$1 ", join(",", sort split /,/, $2), "\n"' | sort; }
  body() { grep -v '^QS' "$1" | tr -d "'" | sed 's/  */ /g; s/^ //; s/ $//' | grep -v '^$'; }
  [ -z "$(comm -13 <(qs "$1") <(qs "$2"))" ] || fail "questions of $2 missing from $1"  # HTS writes only those it used
  diff <(body "$1") <(body "$2") || fail "$1 and $2 have different trees"
}

# A trees file as the HTK Book's HHEd writes and reads it (docs/formats/trees.md):
#   file     = {question} blank {tree}
#   question = "QS" name "{" pattern {"," pattern} "}"          (one line)
#   tree     = header (leaf | "{" node {node} "}") blank         (header: phone[N] or {(patterns)}[N])
#   node     = id question child child                         (ids 0, -1, ... in order; child: -id or leaf)
follows_trees_grammar() {
  perl -e '
    my $q = q{(?:\x27(?:[^\x27\\\\]|\\\\.)*\x27)}; my $s = q{(?:"(?:[^"\\\\]|\\\\.)*")};
    my @l = <>; chomp @l; my $i = 0; my %qs;
    while ($i < @l && $l[$i] =~ /^QS ($q) \{ $s(?:,$s)* \}$/) { $qs{$1} = 1; $i++ }
    die "line ", $i + 1, ": expected a blank line after the questions\n" unless $l[$i++] eq "";
    while ($i < @l) {
      $l[$i] =~ /^(?:[^\s\{\}"\x27,\\\\]+|\{\([^\s"\x27]+\)\})\[\d+\]$/ or die "line ", $i + 1, ": bad tree header: $l[$i]\n"; $i++;
      if ($l[$i] =~ /^   $s$/) { $i++ }
      elsif ($l[$i++] eq "{") {
        my $id = 0;
        while ($l[$i] ne "}") {
          $l[$i] =~ /^ +(-?\d+) +($q) +(-\d+|$s) +(-\d+|$s) *$/ or die "line ", $i + 1, ": bad node: $l[$i]\n";
          die "line ", $i + 1, ": node $1 out of order\n" unless $1 == -$id++;
          die "line ", $i + 1, ": question $2 not defined\n" unless $qs{$2};
          $i++;
        }
        $i++;
      } else { die "line $i: expected a leaf or {\n" }
      die "line ", $i + 1, ": expected a blank line after a tree\n" unless $l[$i++] eq "";
    }' "$1"
}

@test "TB on HERest's triphones and statistics grows HHEd's trees: with the leaf merge, without it, and HTS's MDL" {
  need_htk_written
  run hhed-cluster -H tri2.hmmdefs -w merge.mmf "$HTKW/htk.hed" "$HTKW/trilist"
  assert_success
  assert_output --partial "wrote merge.mmf: 4332 models, 364 states"
  trees_like trees.htk "$HTKW/trees-htk/trees"
  run hhed-cluster -C "$HTKW/nomerge.conf" -H tri2.hmmdefs -w nomerge.mmf "$HTKW/htk_nomerge.hed" "$HTKW/trilist"
  assert_success
  assert_output --partial "wrote nomerge.mmf: 4332 models, 372 states"
  trees_like trees.htk_nomerge "$HTKW/trees-htk-nomerge/trees"
  run hhed-cluster -m -a 1 -H tri2.hmmdefs -w mdl.mmf "$HTKW/hts_mdl.hed" "$HTKW/trilist"
  assert_success
  assert_output --partial "wrote mdl.mmf: 4332 models, 468 states"
  trees_like trees.hts_mdl "$HTKW/trees-hts-mdl/trees"
  for t in trees.htk trees.htk_nomerge trees.hts_mdl; do follows_trees_grammar "$t"; done
}

@test "LT of HHEd's trees, AU and CO give HHEd's tied list, line for line" {
  need_htk_written
  zcat "$HTKW/trees-htk-nomerge/hmmdefs.gz" > tied.hmmdefs
  printf 'LT %s\nAU %s\nCO tied.out\n' "$HTKW/trees-htk-nomerge/trees" "$HTKW/fulllist" > lt.hed
  run hhed-cluster -H tied.hmmdefs -w lt.mmf lt.hed "$HTKW/trilist"
  assert_success
  assert_output --partial "AU: 300 models synthesised from the trees, 4632 in all"
  cmp tied.out "$HTKW/trees-htk-nomerge/tiedlist.after-LT-AU"
}

@test "a trees file hhed-cluster writes follows HHEd's grammar and reads back with the same tying" {
  need_htk_written
  hhed-cluster -H tri2.hmmdefs -w merge.mmf "$HTKW/htk.hed" "$HTKW/trilist" 2>/dev/null
  follows_trees_grammar trees.htk
  # the tying through the written trees, and through HHEd's own: every model of the full list
  printf 'LT %s\nAU %s\nCO %s\n' trees.htk "$HTKW/fulllist" ours.tied > ours.hed
  printf 'LT %s\nAU %s\nCO %s\n' "$HTKW/trees-htk/trees" "$HTKW/fulllist" theirs.tied > theirs.hed
  hhed-cluster -H merge.mmf -w ours.mmf ours.hed "$HTKW/trilist" 2>/dev/null
  zcat "$HTKW/trees-htk/hmmdefs.gz" > htk.hmmdefs
  hhed-cluster -H htk.hmmdefs -w theirs.mmf theirs.hed "$HTKW/trilist" 2>/dev/null
  cmp ours.tied theirs.tied
  # a broken copy is refused with its line
  sed '0,/^   0 /s//  -3 /' trees.htk > broken
  printf 'LT broken\n' > broken.hed
  run --separate-stderr hhed-cluster -H merge.mmf -w x.mmf broken.hed "$HTKW/trilist"
  assert_failure 1
  [[ "$stderr" == *"broken: line "*"node ids of a tree must be"* ]] || fail "$stderr"
}
# SPDX-License-Identifier: GPL-3.0-or-later
