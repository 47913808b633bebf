#!/usr/bin/env bats
# mono2tri: triphone labels and lists, HTS's convention for sil and sp.

load test_helper

@test "triphones with sil as context, sp looked through, times kept" {
  printf '#!MLF!#\n"*/a.lab"\n0 10 sil\n10 20 n\n20 30 i\n30 35 sp\n35 40 h\n40 50 ao\n50 60 sil\n.\n' > "$T/m.mlf"
  run mono2tri -i "$T/t.mlf" -l "$T/list" "$T/m.mlf"
  assert_success
  run cat "$T/t.mlf"
  assert_output $'#!MLF!#\n"*/a.lab"\n0 10 sil\n10 20 sil-n+i\n20 30 n-i+h\n30 35 sp\n35 40 i-h+ao\n40 50 h-ao+sil\n50 60 sil\n.'
  run cat "$T/list"
  assert_output $'h-ao+sil\ni-h+ao\nn-i+h\nsil\nsil-n+i\nsp'
}

@test "utterance edges give biphones; --ci and --skip change the convention" {
  printf '#!MLF!#\n"*/b.lab"\n0 10 a\n10 20 sp\n20 30 b\n.\n' > "$T/m.mlf"
  mono2tri -i "$T/t.mlf" "$T/m.mlf"
  run grep -v '^[#".]' "$T/t.mlf"
  assert_output $'0 10 a+b\n10 20 sp\n20 30 a-b'
  mono2tri --ci sil --skip "" -i "$T/u.mlf" "$T/m.mlf"
  run grep -v '^[#".]' "$T/u.mlf"
  assert_output $'0 10 a+sp\n10 20 a-sp+b\n20 30 sp-b'
}

@test "the full list covers every context of every phone, and the seen ones" {
  printf '#!MLF!#\n"*/a.lab"\n0 10 sil\n10 20 a\n20 30 b\n30 40 sil\n.\n' > "$T/m.mlf"
  printf 'sil\nsp\na\nb\n' > "$T/phones"
  mono2tri -i "$T/t.mlf" --phones "$T/phones" --full-list "$T/full" "$T/m.mlf"
  # sil, sp, and 3 x 3 contexts for each of a and b
  [ "$(wc -l < "$T/full")" -eq 20 ]
  grep -qx 'sil-a+b' "$T/full"
  grep -qx 'b-b+b' "$T/full"
}

@test "errors" {
  run mono2tri
  assert_failure 2
  printf 'not an mlf\n' > "$T/bad.mlf"
  run --separate-stderr mono2tri -i "$T/t.mlf" "$T/bad.mlf"
  assert_failure 1
  [[ "$stderr" == *"bad.mlf: line 1: expected '#!MLF!#'"* ]]
  [ ! -e "$T/t.mlf" ]
}

# hled SCRIPT LABELS... -> the names mono2tri --led gives one utterance, space-separated
hled() {
  printf '%s\n' "$1" > "$T/e.led"
  shift
  { echo '#!MLF!#'; echo '"*/u.lab"'; local t=0; for n in "$@"; do echo "$t $((t + 10)) $n"; t=$((t + 10)); done; echo .; } > "$T/in.mlf"
  mono2tri --led "$T/e.led" -i "$T/out.mlf" "$T/in.mlf" 2>/dev/null
  grep -v '^[#".]' "$T/out.mlf" | awk '{ print $3 }' | paste -sd' '
}

@test "--led: HLEd's TC edge rule, WB, NB and TC's arguments" {
  [ "$(hled TC sil m a sp b sil)" = "sil sil-m+a m-a+sp a-sp+b sp-b+sil sil" ]
  [ "$(hled $'WB sp\nTC' sil m a sp b sil)" = "sil sil-m+a m-a sp b+sil sil" ]
  [ "$(hled $'NB sp\nTC' sil m a sp b sil)" = "sil sil-m+a m-a+b a-sp+b a-b+sil sil" ]
  [ "$(hled $'WB sil\nTC' sil m a sil)" = "sil m+a m-a sil" ]
  [ "$(hled 'TC x' m a b)" = "x-m+a m-a+b a-b+x" ]
  [ "$(hled 'TC x y' m a b)" = "x-m+a m-a+b a-b+y" ]
  [ "$(hled LC m a b)" = "m m-a b" ]  # the edge rule holds for LC and RC too
  [ "$(hled RC m a b)" = "m a+b b" ]
  [ "$(hled 'LC x' m a b)" = "x-m m-a a-b" ]
}

@test "--led: DE, RE, ME, IS, CH with DC and SB, EX, IT, and SO first" {
  [ "$(hled 'DE sp' a sp b sp)" = "a b" ]
  [ "$(hled 'RE sil h#' h# a h#)" = "sil a sil" ]
  [ "$(hled 'ME ai a i' a i x a i)" = "ai x ai" ]
  grep -q '^0 20 ai$' "$T/out.mlf"
  [ "$(hled 'IS sil sil' a b)" = "sil a b sil" ]
  grep -q '^20 20 sil$' "$T/out.mlf"
  [ "$(hled $'DC V a e\nCH A V x *\nCH x * A *' a x x A)" = "a A x x" ]  # a run of CH sees the labels before it
  [ "$(hled $'SB !\nDC E !\nCH y E x *' x x)" = "y x" ]
  [ "$(hled EX a_b c)" = "a b c" ]
  grep -q '^5 10 b$' "$T/out.mlf"
  [ "$(hled $'TC\nIT\nDE a\nIT\nDE b' m a b)" = "m" ]  # with IT, m-a+b is an a
  printf '#!MLF!#\n"*/u.lab"\n10 20 b\n0 10 a\n.\n' > "$T/in.mlf"
  printf 'SO\nTC x\n' > "$T/e.led"
  mono2tri --led "$T/e.led" -i "$T/out.mlf" "$T/in.mlf" 2>/dev/null
  grep -q '^0 10 x-a+b$' "$T/out.mlf"
}

@test "--led TC on HERest's training corpus gives its triphone MLF, byte for byte; -n lists the names as HLEd does" {
  load hmm_helper
  C="$T/bench"
  bench_corpus "$C"
  echo TC > "$T/tc.led"
  mono2tri --led "$T/tc.led" -i "$T/tri.mlf" -n "$T/new" "$C/mono.mlf"
  cmp "$T/tri.mlf" "$C/tri.mlf"
  grep -v '^[#".]' "$C/tri.mlf" | awk '!seen[$3]++ { print $3 }' | cmp - "$T/new"
}

@test "--led: a bad script fails with its line" {
  printf 'TC\nXX a\n' > "$T/bad.led"
  printf '#!MLF!#\n"*/u.lab"\n0 10 a\n.\n' > "$T/in.mlf"
  run --separate-stderr mono2tri --led "$T/bad.led" -i "$T/o.mlf" "$T/in.mlf"
  assert_failure 1
  [[ "$stderr" == *"bad.led: line 2: unknown or unsupported HLEd command 'XX'"* ]] || fail "$stderr"
  printf 'CH x L a *\n' > "$T/bad2.led"
  run --separate-stderr mono2tri --led "$T/bad2.led" -i "$T/o.mlf" "$T/in.mlf"
  assert_failure 1
  [[ "$stderr" == *"bad2.led: line 1: context 'L' is not defined by a DC command"* ]] || fail "$stderr"
  [ ! -e "$T/o.mlf" ]
}

@test "--led: context expanded again and again stops at a name of 1,024 characters, naming the utterance" {
  printf 'TC\n%.0s' $(seq 10) > "$T/many.led"
  printf '#!MLF!#\n"*/u.lab"\n0 10 sil\n10 20 a\n20 30 b\n30 40 sil\n.\n' > "$T/in.mlf"
  run --separate-stderr mono2tri --led "$T/many.led" -i "$T/o.mlf" "$T/in.mlf"
  assert_bad_input "$T/o.mlf" "in.mlf: */u.lab: label 2: a name of"
}
# SPDX-License-Identifier: GPL-3.0-or-later
