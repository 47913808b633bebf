#!/usr/bin/env bats
# hmmdecode against HTK 3.4.1's HVite on the HTK interchange corpus's first 40 utterances
# ($DATA/htk-written/recognition), byte for byte: the monophones on HBuild's bigram network at
# -t 150 and -t 80 and on HParse's grammar network, -o ST, the four best (-n 4 4) and the
# lattices (-z); the same with tied triphones expanded across words. Then each word's states
# and models (-f, -m) and -o's formats of them on words of several phones (tests/data/hvite-align,
# tests/data/hvite-triphones), the beam's relaxed form, and bad input.

load test_helper
load hmm_helper

setup_file() {
  export REC="$DATA/htk-written/recognition"
  export W="$BATS_FILE_TMPDIR/rec"
}

recognition_folder() {
  [ -d "$REC" ] || skip "no $REC"
  if ! [ -s "$W/test40.scp" ]; then
    htk_full_corpus "$W"
    zcat "$DATA/htk-written/mono/hmmdefs.HERest.gz" > "$W/hmmdefs"
    head -40 "$W/train.scp" > "$W/test40.scp"
  fi
  cd "$W"
}

# hmmdecode's MLF against HVite's: byte for byte (its arithmetic is HVite's, single precision
# where HTK keeps floats)
same_as_hvite() {  # OURS HVITE
  cmp "$1" "$2"
}

@test "the bigram network at -t 150: HVite's MLF" {
  recognition_folder
  run --separate-stderr hmmdecode -T 1 -l '*' -H hmmdefs -S test40.scp -i "$T/rec.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 150 "$REC/dict" monolist
  assert_success
  [[ "$stderr" == *"Done 40 files, 0 with errors"* ]]
  [[ "$stderr" == *"feat/utt001.htk: !ENTER sil p o l en x ie m uai l ua t ing d ang x ia l en sil !EXIT"* ]]
  same_as_hvite "$T/rec.mlf" "$REC/rec.bg.mlf"
  # threads recognise utterances of their own: the same bytes
  hmmdecode -j 2 -l '*' -H hmmdefs -S test40.scp -i "$T/rec2.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 150 "$REC/dict" monolist 2> /dev/null
  cmp "$T/rec.mlf" "$T/rec2.mlf"
}

@test "-t 80 prunes as HVite does; -o ST writes HVite's bytes" {
  recognition_folder
  hmmdecode -l '*' -H hmmdefs -S test40.scp -i "$T/t80.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 80 "$REC/dict" monolist 2> /dev/null
  same_as_hvite "$T/t80.mlf" "$REC/rec.bg.t80.mlf"
  hmmdecode -l '*' -o ST -H hmmdefs -S test40.scp -i "$T/st.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 150 "$REC/dict" monolist 2> /dev/null
  cmp "$T/st.mlf" "$REC/rec.bg.ST.mlf"
}

@test "HParse's grammar network (a phone loop between silences)" {
  recognition_folder
  hmmdecode -l '*' -H hmmdefs -S test40.scp -i "$T/gram.mlf" -w "$REC/wdnet" -p -10 -s 5 -t 150 "$REC/dict" monolist 2> /dev/null
  same_as_hvite "$T/gram.mlf" "$REC/rec.gram.mlf"
  # gram2net's network of the same grammar is HParse's, so it recognises the same
  gram2net "$REC/gram" "$T/wdnet"
  hmmdecode -l '*' -H hmmdefs -S test40.scp -i "$T/gram2.mlf" -w "$T/wdnet" -p -10 -s 5 -t 150 "$REC/dict" monolist 2> /dev/null
  cmp "$T/gram.mlf" "$T/gram2.mlf"
}

# the same against HVite's gzipped MLF
same_lines_as_hvite() {  # OURS HVITE.gz
  cmp "$1" <(zcat "$2")
}

@test "-f and -m: each word's states and models, and -o's formats of them, as HVite writes them" {
  recognition_folder
  A="$GLOSSA_SOURCE/tests/data/hvite-align"
  # the monophones with a skip for sp (README): a word's last model may take no frame
  awk '/^~h "/ { sp = ($0 == "~h \"sp\"") } sp && /^<TRANSP>/ { print; getline
         print " 0.000000e+00 8.000000e-01 0.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 2.000000e-01"; next } { print }' \
    hmmdefs > "$T/hmmdefs.tee"
  [ "$(cmp -l hmmdefs "$T/hmmdefs.tee" | wc -l)" -gt 0 ]
  gram2net "$A/gram" "$T/wdnet"
  head -8 test40.scp > "$T/test8.scp"
  for v in "f:-f" "m:-m" "fm:-f -m" "fm.NW:-f -m -o NW" "m.NC:-m -o NC" "f.XT:-f -o XT" "fm.SM:-f -m -o SM"; do
    name=${v%%:*} opts=${v#*:}
    hmmdecode -l '*' $opts -H "$T/hmmdefs.tee" -S "$T/test8.scp" -i "$T/rec.$name.mlf" -w "$T/wdnet" -p -10 -s 5 -t 150 "$A/dict" monolist 2> /dev/null
    same_lines_as_hvite "$T/rec.$name.mlf" "$A/rec.$name.mlf.gz" || fail "$opts: not HVite's lines"
  done
  # the words of more than one phone are there, and the skip taken
  zcat "$A/rec.fm.mlf.gz" | grep -q ' s2 .* [a-z]* -*[0-9.]* [a-z]*_[a-z]* -*[0-9.]*$'
  # a word without phones (HBuild's !ENTER and !EXIT) has no alignment: words only, as HVite
  hmmdecode -l '*' -f -m -H hmmdefs -S "$T/test8.scp" -i "$T/bg.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 150 "$REC/dict" monolist 2> /dev/null
  same_lines_as_hvite "$T/bg.mlf" "$A/rec.bg.fm.mlf.gz"
}

@test "-n 4 4: HVite's four best of each utterance; -n 4 -z: its lattices, and its best in the MLF" {
  recognition_folder
  hmmdecode -n 4 4 -l '*' -H hmmdefs -S test40.scp -i "$T/nbest.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 150 "$REC/dict" monolist 2> /dev/null
  same_lines_as_hvite "$T/nbest.mlf" "$REC/rec.bg.nbest.mlf.gz"
  # HVite's lattices name the network and the dictionary as its command line did
  ln -sf "$REC/bgnet" bgnet
  ln -sf "$REC/dict" dict
  rm -rf lat && mkdir lat
  hmmdecode -n 4 -z lat -l lat -H hmmdefs -S test40.scp -i "$T/lat.mlf" -w bgnet -p -10 -s 5 -t 150 dict monolist 2> /dev/null
  same_as_hvite "$T/lat.mlf" "$REC/rec.bg.lat.mlf"
  # each lattice HVite's; a few differ in the sign of an acoustic score that prints as 0.00
  # (HVite merges the token sets entering !EXIT in another order, so its last bit differs)
  same=0
  for f in "$REC"/lat/*.lat.gz; do
    b=$(basename "$f" .gz)
    if cmp -s "lat/$b" <(zcat "$f"); then same=$((same + 1)); continue; fi
    paste -d'|' "lat/$b" <(zcat "$f") | awk -F'|' '$1 != $2 { n = split($1, a, " "); m = split($2, b, " ")
        if (n != m) { bad++; next } for (i = 1; i <= n; i++) if (a[i] != b[i] && !(a[i] ~ /^a=-?0.00$/ && b[i] ~ /^a=-?0.00$/)) bad++ }
        END { exit bad > 0 }' || fail "lat/$b: not HVite's lattice"
  done
  [ "$same" -ge 34 ] || fail "$same of 40 lattices byte for byte"
  # a lattice comes from several tokens, and several tokens keep no alignment (as in HVite)
  run hmmdecode -z lat -l lat -H hmmdefs -w bgnet dict monolist feat/utt001.htk
  assert_failure 2
  run hmmdecode -n 4 -f -l lat -H hmmdefs -w bgnet dict monolist feat/utt001.htk
  assert_failure 2
  run hmmdecode -n 1 -l lat -H hmmdefs -w bgnet dict monolist feat/utt001.htk
  assert_failure 2
}

@test "a ten-minute utterance: the records no token leads back to are dropped, so memory stays small" {
  recognition_folder
  # the 40 utterances five times over as one file (613 s), on a loop of the phones and silences
  /usr/bin/python3 -c '
import struct, sys
frames, body = 0, b""
for f in [l.strip() for l in open("test40.scp")] * 5:
    b = open(f, "rb").read(); n, p, size, kind = struct.unpack(">iihh", b[:12]); frames += n; body += b[12:]
open(sys.argv[1], "wb").write(struct.pack(">iihh", frames, p, size, kind) + body)' "$T/long.htk"
  { printf '$phone = '; grep -v '^sil$' monolist | paste -sd'|' | sed 's/|/ | /g'; printf ';\n( sil < $phone | sil > sil )\n'; } > "$T/loop.gram"
  gram2net "$T/loop.gram" "$T/loop.net"
  /usr/bin/time -f %M -o "$T/kb" hmmdecode -f -m -l '*' -H hmmdefs -i "$T/long.fm.mlf" -w "$T/loop.net" -p -10 -s 5 -t 150 "$REC/dict" monolist "$T/long.htk" 2> /dev/null
  hmmdecode -l '*' -H hmmdefs -i "$T/long.mlf" -w "$T/loop.net" -p -10 -s 5 -t 150 "$REC/dict" monolist "$T/long.htk" 2> /dev/null
  # every record kept would take over a gigabyte (22 MB without them; a sanitizer's build keeps
  # more of its own); the words with and without alignments agree
  [ "$(cat "$T/kb")" -lt 800000 ] || fail "peak $(cat "$T/kb") kB"
  [ "$(grep -c "^[0-9]" "$T/long.mlf")" -gt 4000 ]
  diff <(awk 'NF >= 3 && /^[0-9]/ { print $3 }' "$T/long.mlf") <(awk '/^[0-9]/ && NF >= 6 { print $(NF - 1) }' "$T/long.fm.mlf")
}

@test "-t f i l: a beam too narrow for any token to reach the end is widened; without i l it is an error" {
  recognition_folder
  head -1 test40.scp > one.scp
  run --separate-stderr hmmdecode -l '*' -H hmmdefs -S one.scp -i "$T/narrow.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 1 "$REC/dict" monolist
  assert_failure 1
  [[ "$stderr" == *"feat/utt001.htk: no token reached the end of the network within the beam"* ]]
  [ ! -e "$T/narrow.mlf" ]
  run --separate-stderr hmmdecode -l '*' -H hmmdefs -S one.scp -i "$T/wide.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 1 100 1000 "$REC/dict" monolist
  assert_success
  grep -q '^"\*/utt001.rec"$' "$T/wide.mlf"
  # as HVite, -t takes the numbers after it (1 or 3): a feature file after the lists is no beam
  hmmdecode -l '*' -H hmmdefs -i "$T/given.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 1 100 1000 "$REC/dict" monolist feat/utt001.htk 2> /dev/null
  cmp "$T/wide.mlf" "$T/given.mlf"
  hmmdecode -l '*' -H hmmdefs -i "$T/given.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 150 "$REC/dict" monolist feat/utt001.htk 2> /dev/null
  run hmmdecode -l '*' -H hmmdefs -i "$T/given.mlf" -w "$REC/bgnet" -t 1 2 "$REC/dict" monolist feat/utt001.htk
  assert_failure 2
}

@test "bad input: a loop of null nodes, a word the dictionary lacks, an empty network; one line, nothing written" {
  recognition_folder
  head -1 test40.scp > one.scp
  printf 'N=3 L=3\nI=0 W=!NULL\nI=1 W=!NULL\nI=2 W=sil\nJ=0 S=0 E=1\nJ=1 S=1 E=0\nJ=2 S=1 E=2\n' > "$T/loop"
  printf 'N=0 L=0\n' > "$T/empty"
  printf 'N=2 L=1\nI=0 W=sil\nI=1 W=nosuchword\nJ=0 S=0 E=1\n' > "$T/unknown"
  for net in loop empty unknown; do
    run --separate-stderr hmmdecode -l '*' -H hmmdefs -S one.scp -i "$T/out.mlf" -w "$T/$net" "$REC/dict" monolist
    assert_failure 1
    [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ] || fail "$net: $stderr"
    [[ "$stderr" == "hmmdecode: $T/$net: "* ]] || fail "$net: $stderr"
    [ ! -e "$T/out.mlf" ]
  done
  [[ "$stderr" == *"'nosuchword' is not in the dictionary"* ]]
}

@test "tied triphones across words (FORCECXTEXP, ALLOWXWRDEXP): HVite's words, times and scores on both networks" {
  recognition_folder
  [ -s tiedlist ] || { zcat "$REC/tiedlist.gz" > tiedlist; zcat "$REC/tied/tri.hmmdefs.gz" > tied.hmmdefs; }
  for net in gram bg; do
    run --separate-stderr hmmdecode -T 1 -C "$REC/xwrd.conf" -l '*' -H tied.hmmdefs -S test40.scp -i "$T/tri.$net.mlf" \
      -w "$REC/$([ $net = gram ] && echo wdnet || echo bgnet)" -p -10 -s 5 -t 150 "$REC/dict" tiedlist
    assert_success
    same_as_hvite "$T/tri.$net.mlf" "$REC/rec.tri.$net.mlf"
  done
  # without the switches the dictionary's phones are the list's monophones: no expansion
  head -3 test40.scp > three.scp
  hmmdecode -l '*' -H tied.hmmdefs -S three.scp -i "$T/flat.mlf" -w "$REC/bgnet" -p -10 -s 5 -t 150 "$REC/dict" tiedlist 2> /dev/null
  ! cmp -s <(sed -n 3,60p "$T/flat.mlf") <(sed -n 3,60p "$T/tri.bg.mlf")
  # words of several phones (tests/data/hvite-triphones): across words and within them, and
  # the models of each word (-m) and their states (-f -m)
  X="$GLOSSA_SOURCE/tests/data/hvite-triphones"
  A="$GLOSSA_SOURCE/tests/data/hvite-align"
  printf 'FORCECXTEXP = T\n' > "$T/within.conf"
  gram2net "$A/gram" "$T/wdnet.align"
  gram2net "$X/gram" "$T/wdnet.words"
  head -8 test40.scp > "$T/test8.scp"
  for v in "align.x:$REC/xwrd.conf:align:$A/dict:" "align.wi:$T/within.conf:align:$A/dict:" "words.x:$REC/xwrd.conf:words:$X/dict:" \
    "words.wi:$T/within.conf:words:$X/dict:" "words.x.m:$REC/xwrd.conf:words:$X/dict:-m" "words.x.fm:$REC/xwrd.conf:words:$X/dict:-f -m"; do
    IFS=: read -r name conf net dict opts <<< "$v"
    hmmdecode -C "$conf" $opts -l '*' -H tied.hmmdefs -S "$T/test8.scp" -i "$T/$name.mlf" -w "$T/wdnet.$net" -p -10 -s 5 -t 150 "$dict" tiedlist 2> /dev/null
    same_lines_as_hvite "$T/$name.mlf" "$X/rec.$name.mlf.gz" || fail "$name: not HVite's lines"
  done
  # HVite's GetHCIModel: a phone straight after !ENTER has no left context, and a list of
  # triphones alone has no model for it
  grep -v '^[a-z]*$' tiedlist > "$T/triphones-only"
  echo sil >> "$T/triphones-only"
  run --separate-stderr hmmdecode -C "$REC/xwrd.conf" -l '*' -H tied.hmmdefs -S three.scp -i "$T/none.mlf" -w "$REC/bgnet" "$REC/dict" "$T/triphones-only"
  assert_failure 1
  [[ "$stderr" == "hmmdecode: $REC/bgnet: "*"(as ???-"*"), which the HMM list does not have" ]] || fail "$stderr"
  [ ! -e "$T/none.mlf" ]
}

@test "usage errors exit 2" {
  run hmmdecode
  assert_failure 2
  run hmmdecode -H x -w y -o Q d l
  assert_failure 2
  run hmmdecode -H x -w y -t 1 2 d l
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
