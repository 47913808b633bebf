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
