#!/usr/bin/env bats
# gram2net against HTK 3.4.1's HParse: the phone-loop grammar of the HTK interchange corpus gives
# HParse's lattice byte for byte ($DATA/htk-written/recognition/wdnet), and so do twelve random
# grammars with variables (tests/data/hparse, HParse -l's files); the notation's forms; bad input.

load test_helper

R="$DATA/htk-written/recognition"
H="$GLOSSA_SOURCE/tests/data/hparse"

@test "HParse's lattice of the phone-loop grammar, byte for byte" {
  [ -f "$R/wdnet" ] || skip "no $R"
  run --separate-stderr gram2net -T 1 "$R/gram" "$T/wdnet"
  assert_success
  [[ "$stderr" == *"65 nodes and 183 links"* ]]
  cmp "$T/wdnet" "$R/wdnet"
}

@test "HParse -l's lattices of twelve random grammars with variables, byte for byte" {
  n=0
  for g in "$H"/g*.gram; do
    gram2net -l "$g" "$T/net"
    cmp "$T/net" "${g%.gram}.slf" || fail "$(basename "$g"): not HParse's network"
    n=$((n + 1))
  done
  [ "$n" -eq 12 ]
}

@test "the forms: a sequence, alternatives sharing a null node, [ ] a way past, { } and < > loops" {
  printf '( a b )\n' > "$T/g"
  gram2net "$T/g" "$T/net"
  run cat "$T/net"
  assert_line 'N=4    L=3    '
  # null start, a, b, null end: start -> a -> b -> end
  [ "$(grep -c '^J=' "$T/net")" -eq 3 ]
  printf '$w = a | b | c;\n( s < $w > e )\n' > "$T/g"
  gram2net -l "$T/g" "$T/net"
  run cat "$T/net"
  assert_line 'N=8    L=12   '
  # s leads to each word (log 1/3); the words share their successors, one null node that leads
  # back to each word and on to e (log 1/4 each)
  [ "$(grep -c 'W=!NULL' "$T/net")" -eq 3 ]
  [ "$(grep -c 'l=-1.39' "$T/net")" -eq 4 ]
  printf '( [ a ] b )\n' > "$T/g"
  gram2net "$T/g" "$T/net"
  [ "$(grep -c '^J=' "$T/net")" -eq 4 ]
  printf '/* a comment */ ( { a } b%%B c%%%% x\\|y )\n' > "$T/g"
  gram2net "$T/g" "$T/net"
  grep -q 'W=x|y ' "$T/net"
  grep -q 'W=b ' "$T/net"
  ! grep -q 'W=B' "$T/net"
}

@test "bad input: one line naming the place, nothing written" {
  for g in '( a | )' '( a ' '$v = a;' '( $u )' '( a ) b' '$v = a ( b );' '( a << b >> )' '( a /* b )' '( [ a )' '({[[z]{e}]})'; do
    printf '%s\n' "$g" > "$T/g"
    run --separate-stderr gram2net "$T/g" "$T/net"
    assert_failure 1
    [ "${#lines[@]}" -eq 0 ]
    [[ "$stderr" == "gram2net: $T/g: line "*", column "* ]] || fail "$g: $stderr"
    [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
    [ ! -e "$T/net" ]
  done
  run gram2net "$T/missing" "$T/net"
  assert_failure 1
  [ ! -e "$T/net" ]
}

@test "usage errors exit 2" {
  run gram2net
  assert_failure 2
  run gram2net --bogus a b
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
