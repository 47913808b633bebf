#!/usr/bin/env bats
# mlpg: exact MLPG, SPTK's interface, and generation from trained models.

load test_helper
load hmm_helper

setup_file() {
  make_hmm_data
  hmminit --rounded-segments -S "$D/train.scp" -I "$D/train.mlf" -M "$BATS_FILE_TMPDIR/hmm0" "$D/list" 2>/dev/null
  hmmrest -H "$BATS_FILE_TMPDIR/hmm0/hmmdefs" -S "$D/train.scp" -I "$D/train.mlf" -M "$BATS_FILE_TMPDIR/hmm1" "$D/list" 2>/dev/null
}

H1="$BATS_FILE_TMPDIR/hmm1/hmmdefs"

# random_pdfs T L W TYPE > file: smooth random means, variances in 0.05..1.05 (fixed seed)
random_pdfs() {
  perl -e 'my ($T, $L, $W, $type) = @ARGV; srand(5); for my $t (0 .. $T - 1) {
    my @m = map { sin($t / 9 + $_) * 2 + rand() - 0.5 } 1 .. $L * $W;
    my @v = map { 0.05 + rand() } 1 .. $L * $W;
    if ($type == 1) { @v = map { 1 / $_ } @v }
    if ($type == 2) { @v = map { 1 / $_ } @v; @m = map { $m[$_] * $v[$_] } 0 .. $#m }
    print pack("f*", @m, @v) }' "$@"
}

@test "pdf mode equals SPTK mlpg -s 60 (T > 60) for each input type and window form" {
  for type in 0 1 2; do
    random_pdfs 300 4 3 $type > "$T/p$type.f32"
    mlpg -l 4 -i $type -d -0.5 0 0.5 -d 1 -2 1 "$T/p$type.f32" > "$T/ours.f32"
    /usr/libexec/sptk/bin/mlpg -l 4 -i $type -d -0.5 0 0.5 -d 1 -2 1 -s 60 "$T/p$type.f32" > "$T/sptk.f32"
    run aeq -a 1e-5 "$T/ours.f32" "$T/sptk.f32"
    assert_success
  done
  # -m, -r, coefficient files and stdin give the same numbers
  printf '%s\n' -0.5 0 0.5 | x2x +af > "$T/d1"; printf '%s\n' 1 -2 1 | x2x +af > "$T/d2"
  mlpg -m 3 -r 2 1 1 < "$T/p0.f32" > "$T/r.f32"
  mlpg -l 4 -d "$T/d1" -d "$T/d2" -s 60 "$T/p0.f32" > "$T/f.f32"
  mlpg -l 4 -d -0.5 0 0.5 -d 1 -2 1 "$T/p0.f32" > "$T/o.f32"
  cmp "$T/r.f32" "$T/o.f32"
  cmp "$T/f.f32" "$T/o.f32"
  # Wider windows: SPTK mlpg's own -r disagrees with its -d for widths above 1, so the
  # reference is -d with the coefficients SPTK's delta -r uses (read off an impulse).
  random_pdfs 200 2 3 0 > "$T/w.f32"
  printf '0 0 0 1 0 0 0\n' | tr ' ' '\n' | x2x +af | delta -m 0 -r 2 2 3 | x2x +fa3 > "$T/impulse"
  d1=$(awk 'NR >= 2 && NR <= 6 { printf "%s ", -$2 }' "$T/impulse")
  d2=$(awk 'NR >= 1 && NR <= 7 { printf "%s ", $3 }' "$T/impulse")
  mlpg -l 2 -r 2 2 3 "$T/w.f32" > "$T/ours.f32"
  /usr/libexec/sptk/bin/mlpg -l 2 -d $d1 -d $d2 -s 60 "$T/w.f32" > "$T/sptk.f32"
  run aeq -a 1e-5 "$T/ours.f32" "$T/sptk.f32"
  assert_success
}

# max_diff A B: the largest absolute difference of two float32 streams of one length
max_diff() {
  perl -e 'local $/; open(A, "<", $ARGV[0]) or die; open(B, "<", $ARGV[1]) or die; my @a = unpack("f*", <A>); my @b = unpack("f*", <B>);
    die "lengths differ\n" unless @a == @b; my $m = 0; for (0 .. $#a) { my $d = abs($a[$_] - $b[$_]); $m = $d if $d > $m } printf "%.3g\n", $m' "$1" "$2"
}

@test "--lookahead: the frames as the stream comes, converging to the exact solution; exact at the end and past it" {
  random_pdfs 400 4 3 0 > "$T/p.f32"
  win=(-d -0.5 0 0.5 -d 1 -2 1)
  mlpg -l 4 "${win[@]}" "$T/p.f32" > "$T/exact.f32"
  # a look-ahead past the stream's end: the exact solution, byte for byte
  mlpg -l 4 "${win[@]}" --lookahead 400 "$T/p.f32" | cmp - "$T/exact.f32"
  # shorter: each doubling of the look-ahead at least halves the largest error; the last N
  # frames are the exact ones
  [ "$(stat -c %s "$T/exact.f32")" -eq $((400 * 16)) ]
  last=""
  for N in 4 8 16 32 64; do
    mlpg -l 4 "${win[@]}" --lookahead $N "$T/p.f32" > "$T/la$N.f32"
    e=$(max_diff "$T/la$N.f32" "$T/exact.f32")
    echo "# look-ahead $N: $e" >&3
    [ -z "$last" ] || perl -e 'exit !($ARGV[0] <= $ARGV[1] / 2 || $ARGV[0] < 1e-6)' "$e" "$last" || fail "look-ahead $N: $e, not under half of $last"
    last=$e
    cmp <(tail -c $((N * 16)) "$T/la$N.f32") <(tail -c $((N * 16)) "$T/exact.f32")
  done
  perl -e 'exit !($ARGV[0] < 1e-4)' "$last"
  # a live stream: half the input in, the output already holds its frames but the look-ahead's
  mkfifo "$T/in"
  mlpg -l 4 "${win[@]}" --lookahead 16 < "$T/in" > "$T/live.f32" &
  pid=$!
  exec 5> "$T/in"
  head -c $((200 * 96)) "$T/p.f32" >&5
  for _ in $(seq 100); do [ "$(stat -c %s "$T/live.f32")" -ge $(((200 - 16) * 16)) ] && break; sleep 0.1; done
  half=$(stat -c %s "$T/live.f32")
  tail -c +$((200 * 96 + 1)) "$T/p.f32" >&5
  exec 5>&-
  wait $pid
  [ "$half" -eq $(((200 - 16) * 16)) ] || fail "with 200 frames in, $((half / 16)) out (expected 184)"
  cmp "$T/live.f32" "$T/la16.f32"
  # no look-ahead at all: each frame as the batch solution of the frames so far ends
  mlpg -l 4 "${win[@]}" --lookahead 0 "$T/p.f32" > "$T/la0.f32"
  for n in 1 2 50 399; do
    head -c $((n * 96)) "$T/p.f32" | mlpg -l 4 "${win[@]}" | tail -c 16 | cmp - <(head -c $((n * 16)) "$T/la0.f32" | tail -c 16) ||
      fail "frame $((n - 1)) with no look-ahead is not the batch solution's last frame of $n"
  done
  # a negative look-ahead, a stream ending inside a frame, text output
  run mlpg -l 4 "${win[@]}" --lookahead -1 "$T/p.f32"
  assert_failure 2
  head -c $((10 * 96 + 8)) "$T/p.f32" > "$T/cut.f32"
  run --separate-stderr mlpg -l 4 "${win[@]}" --lookahead 4 "$T/cut.f32"
  assert_failure 1
  [[ "$stderr" == *"stream ends inside frame 10"* ]]
  run mlpg -l 4 "${win[@]}" --lookahead 4 --text "$T/p.f32"
  assert_failure 2
}

@test "model mode: durations keep each phone's frames, in proportion to expected durations" {
  printf '0 1000000 sil\n1000000 1850000 p2\n1850000 2300000 p4\n2300000 3000000 sil\n' > "$T/u.lab"
  mlpg -H "$H1" --state-labels "$T/states.lab" "$T/u.lab" > "$T/u.f32"
  [ "$(stat -c %s "$T/u.f32")" -eq $((60 * 4)) ]   # 60 frames of 1 static (3 = 1 x 3 windows)
  # per phone, the state frames add up to the phone's frames (20, 17, 9, 14)
  run awk '{ n = $3; sub(/\[.*/, "", n); f[n NR] = 0 } { d = ($2 - $1) / 50000; split($3, a, "["); if ($3 ~ /\[2\]/) k++; sum[k] += d }
           END { for (i = 1; i <= k; i++) printf "%d ", sum[i] }' "$T/states.lab"
  assert_output "20 17 9 14 "
  [ "$(wc -l < "$T/states.lab")" -eq 20 ]
}

@test "model mode: a static-only window reproduces the state means exactly" {
  echo "1 1.0" > "$T/win1"
  printf '0 1000000 p3\n' > "$T/one.lab"
  mlpg -H "$H1" -w "$T/win1" --text --state-labels "$T/st.lab" "$T/one.lab" > "$T/out.txt"
  # the means of p3's five states, in order, as %.7g
  awk '/^~h "p3"/ { on = 1 } on && /^<MEAN>/ { getline; printf "%.7g %.7g %.7g\n", $1, $2, $3; n++ } n == 5 { exit }' "$H1" > "$T/means"
  awk '{ d = ($2 - $1) / 50000; for (i = 0; i < d; i++) print NR }' "$T/st.lab" > "$T/state_of_frame"
  paste -d' ' "$T/state_of_frame" "$T/out.txt" | while read -r s a b c; do
    [ "$a $b $c" = "$(sed -n "${s}p" "$T/means")" ] || fail "frame of state $s: $a $b $c"
  done
  [ "$(wc -l < "$T/out.txt")" -eq 20 ]
}

@test "model mode: labels without times use the expected durations; HTK output" {
  printf 'sil\np2\nsil\n' > "$T/nt.lab"
  mlpg -H "$H1" --htk -o "$T/nt.htk" "$T/nt.lab"
  run htk_header "$T/nt.htk"
  assert_output --regexp '^[0-9]+ 50000 4 9$'
}

@test "triphones through the trees, unseen ones included" {
  make_hmm_data
  local P="$BATS_FILE_TMPDIR/tri"
  mkdir -p "$P"
  mono2tri -i "$P/tri.mlf" -l "$P/tri.list" --phones "$D/list" --full-list "$P/full.list" "$D/train.mlf" 2>/dev/null
  { echo "CL $P/tri.list"; for p in p2 p3 p4 p5 p6; do echo "TI \"T_$p\" {(*-$p+*).transP}"; done; } > "$P/mk.hed"
  hhed-cluster -H "$H1" -M "$P/t0" "$P/mk.hed" "$D/list" 2>/dev/null
  hmmrest -H "$P/t0/hmmdefs" -S "$D/train.scp" -I "$P/tri.mlf" -M "$P/t1" -s "$P/stats" "$P/tri.list" 2>/dev/null
  { echo "RO 2 $P/stats"; for p in sil p2 p3 p4 p5 p6; do echo "QS \"R-$p\" { *+$p }"; echo "QS \"L-$p\" { $p-* }"; done
    for p in p2 p3 p4 p5 p6; do for s in 2 3 4 5 6; do echo "TB 20 \"${p}_s${s}_\" {(*-$p+*).state[$s]}"; done; done
    echo "ST $P/trees"; } > "$P/tree.hed"
  hhed-cluster -H "$P/t1/hmmdefs" -M "$P/c" "$P/tree.hed" "$P/tri.list" 2>/dev/null
  # a phone sequence whose triphones the data may never have shown
  printf '0 500000 sil\n500000 1000000 p6\n1000000 1500000 p6\n1500000 2000000 p6\n2000000 2500000 sil\n' > "$T/u.lab"
  run mlpg -H "$P/c/hmmdefs" --tree "$P/trees" --triphones -o "$T/u.f32" "$T/u.lab"
  assert_success
  [ "$(stat -c %s "$T/u.f32")" -eq $((50 * 4)) ]
  printf '0 500000 sil\n500000 1000000 zz\n' > "$T/bad.lab"
  run --separate-stderr mlpg -H "$P/c/hmmdefs" --tree "$P/trees" --triphones -o "$T/bad.f32" "$T/bad.lab"
  assert_failure 1
  [[ "$stderr" == *"bad.lab: label 2: no model 'sil-zz'"* ]]
  [ ! -e "$T/bad.f32" ]
}

@test "bad input: zero variance, non-finite values, a window with the wrong count, a missing model" {
  random_pdfs 80 2 3 0 > "$T/p.f32"
  perl -e 'open F, "+<", $ARGV[0]; binmode F; seek F, 4 * (12 + 6 + 1), 0; print F pack("f", 0)' "$T/p.f32"
  run --separate-stderr mlpg -l 2 -d -0.5 0 0.5 -d 1 -2 1 -o "$T/o.f32" "$T/p.f32"
  assert_failure 1
  [[ "$stderr" == *"p.f32: frame 1, element 1: variance must be positive"* ]]
  [ ! -e "$T/o.f32" ]
  random_pdfs 80 2 3 0 > "$T/n.f32"
  perl -e 'open F, "+<", $ARGV[0]; binmode F; seek F, 40, 0; print F pack("f", 9**9**9)' "$T/n.f32"
  run --separate-stderr mlpg -l 2 -d -0.5 0 0.5 -d 1 -2 1 "$T/n.f32"
  assert_failure 1
  [[ "$stderr" == *"n.f32: byte 40: value is not a finite number"* ]]
  echo "3 -0.5 0.5" > "$T/win"
  run --separate-stderr mlpg -H "$H1" -w "$T/win" "$T/p.f32"
  assert_failure 1
  [[ "$stderr" == *"win: line 1: window declares 3 coefficients but has 2"* ]]
  printf '0 500000 sil\n500000 900000 p9\n' > "$T/m.lab"
  run --separate-stderr mlpg -H "$H1" "$T/m.lab"
  assert_failure 1
  [[ "$stderr" == *"m.lab: label 2: no model 'p9'"* ]]
  run mlpg -l 2 -d 0.5 0.5 "$T/p.f32"
  assert_failure 2
}

@test "SIGPIPE ends it quietly" {
  random_pdfs 5000 4 3 0 > "$T/big.f32"
  run bash -c "mlpg -l 4 -d -0.5 0 0.5 -d 1 -2 1 '$T/big.f32' 2> '$T/err' | head -c 8 > /dev/null; echo \${PIPESTATUS[0]}"
  [ ! -s "$T/err" ]
}

@test "the trees HHEd and HTS wrote drive generation; through HHEd's trees as through HHEd's own tied list" {
  H="$DATA/htk-written"
  [ -d "$H" ] || skip "no HTK-written files at $H"
  W="$GLOSSA_SOURCE/recipes/mandarin/conf/win"
  # seen and unseen triphones (sil-m+ing, a-ang+t, ... are not in the trained list)
  printf '%s\n' sil sil-m+ing a-ang+t a-ii+c a-ou+ei a-r+iang en-t+en sil > "$T/u.lab"
  for d in trees-htk trees-htk-nomerge trees-hts-mdl; do
    zcat "$H/$d/hmmdefs.gz" > "$T/$d.mmf"
    run mlpg -H "$T/$d.mmf" --tree "$H/$d/trees" -w "$W/win1" -w "$W/win2" -w "$W/win3" -o "$T/$d.f32" "$T/u.lab"
    assert_success
    [ "$(stat -c %s "$T/$d.f32")" -gt 0 ]
  done
  # HHEd's LT, AU and CO of the same trees: its tied list names the same states for every model
  printf 'LT %s\nAU %s\nCO %s\n' "$H/trees-htk-nomerge/trees" "$H/fulllist" "$T/tied" > "$T/lt.hed"
  hhed-cluster -H "$T/trees-htk-nomerge.mmf" -w "$T/tied.mmf" "$T/lt.hed" "$H/trilist" 2>/dev/null
  mlpg -H "$T/tied.mmf" --list "$H/trees-htk-nomerge/tiedlist.after-LT-AU" -w "$W/win1" -w "$W/win2" -w "$W/win3" \
    -o "$T/tied.f32" "$T/u.lab"
  cmp "$T/tied.f32" "$T/trees-htk-nomerge.f32"
}

@test "a tee model generates: a zero-length sp takes no frames; untimed, a tee above one half is skipped" {
  load hmm_helper
  C="$BATS_FILE_TMPDIR/bench40"
  bench_corpus "$C"
  W="$GLOSSA_SOURCE/recipes/mandarin/conf/win"
  (cd "$C" && hmminit -S train.scp -I mono.mlf -M "$T/h0" monolist 2>/dev/null)
  make_tee_sp "$T/h0/hmmdefs" "$T/tee.mmf"
  printf '0 500000 sil\n500000 1000000 a\n1000000 1000000 sp\n1000000 1500000 b\n1500000 2000000 sil\n' > "$T/t.lab"
  mlpg -H "$T/tee.mmf" -w "$W/win1" -w "$W/win2" -w "$W/win3" -o "$T/t.f32" --state-labels "$T/t.st" "$T/t.lab"
  [ "$(stat -c %s "$T/t.f32")" -eq $((40 * 6 * 4)) ]  # 0.2 s at 5 ms
  grep -q '^1000000 1000000 sp\[2\] sp$' "$T/t.st"
  printf 'sil\na\nsp\nb\nsil\n' > "$T/u.lab"
  mlpg -H "$T/tee.mmf" -w "$W/win1" -w "$W/win2" -w "$W/win3" -o "$T/u.f32" --state-labels "$T/u.st" "$T/u.lab"
  awk '$3 == "sp[2]" { exit !($2 > $1) }' "$T/u.st"  # a tee of 0.3: visited
  perl -0777 -pi -e 's{(~h "sp".*?<TRANSP> 3\n)\s*0 0.7 0.3\n}{$1 0 0.4 0.6\n}s' "$T/tee.mmf"
  mlpg -H "$T/tee.mmf" -w "$W/win1" -w "$W/win2" -w "$W/win3" -o "$T/v.f32" --state-labels "$T/v.st" "$T/u.lab"
  awk '$3 == "sp[2]" { exit !($2 == $1) }' "$T/v.st"  # a tee of 0.6: skipped
}

@test "state-duration models share a timed phone as HTS does: the sum kept, every state a frame, the means when they fit" {
  load hmm_helper
  make_hmm_data
  W="$GLOSSA_SOURCE/recipes/mandarin/conf/win"
  hmmalign -f -H "$D/truth.mmf" -I "$D/train.mlf" -i "$T/states.mlf" -S "$D/train.scp" "$D/list" 2>/dev/null
  hmmdur -I "$T/states.mlf" -M "$T/dur" 2>/dev/null
  # p2's duration means, rounded, and a label that lasts exactly their sum
  read -r -a mu < <(awk '/~h "p2"/ { p = 1 } p && /<MEAN>/ { getline; for (i = 1; i <= NF; i++) printf "%d ", $i + 0.5; print ""; exit }' "$T/dur/durations.mmf")
  n=$(( ${mu[0]} + ${mu[1]} + ${mu[2]} + ${mu[3]} + ${mu[4]} ))
  printf '0 500000 sil\n500000 %d p2\n%d %d sil\n' $((500000 + n * 50000)) $((500000 + n * 50000)) $((1000000 + n * 50000)) > "$T/a.lab"
  run mlpg -H "$D/truth.mmf" --dur-mmf "$T/dur/durations.mmf" --state-labels "$T/a.st" -o "$T/a.f32" "$T/a.lab"
  assert_success
  got=$(awk '$3 ~ /^p2\[/ { printf "%d ", ($2 - $1) / 50000 }' "$T/a.st")
  [ "$got" = "${mu[*]} " ] || fail "split $got, means ${mu[*]}"
  # a short p2 (7 frames) and a long one (60): the frames are kept and every state has one
  printf '0 500000 sil\n500000 850000 p2\n850000 3850000 p2\n3850000 4350000 sil\n' > "$T/b.lab"
  mlpg -H "$D/truth.mmf" --dur-mmf "$T/dur/durations.mmf" --state-labels "$T/b.st" -o "$T/b.f32" "$T/b.lab"
  awk '$3 ~ /^p2\[/ { f = ($2 - $1) / 50000; if (f < 1) bad = 1; s[int(NR / 6)] += f } END { exit bad }' "$T/b.st"
  [ "$(awk '$3 ~ /^p2\[/ && $1 >= 850000 { s += ($2 - $1) / 50000 } END { print s }' "$T/b.st")" -eq 60 ]
  [ "$(awk '$3 ~ /^p2\[/ && $1 < 850000 { s += ($2 - $1) / 50000 } END { print s }' "$T/b.st")" -eq 7 ]
  # --split proportional ignores the duration models; --dur-tree alone is a usage error
  mlpg -H "$D/truth.mmf" --dur-mmf "$T/dur/durations.mmf" --split proportional --state-labels "$T/p.st" -o "$T/p.f32" "$T/b.lab"
  mlpg -H "$D/truth.mmf" --state-labels "$T/q.st" -o "$T/q.f32" "$T/b.lab"
  cmp "$T/p.st" "$T/q.st"
  run mlpg -H "$D/truth.mmf" --dur-tree x -o "$T/x.f32" "$T/b.lab"
  assert_failure 2
}
@test "from text: untimed phones (or pinyin through a lexicon) take the duration means as hts_engine rounds them; --rate scales the sentence" {
  load hmm_helper
  make_hmm_data
  hmmalign -f -H "$D/truth.mmf" -I "$D/train.mlf" -i "$T/states.mlf" -S "$D/train.scp" "$D/list" 2>/dev/null
  hmmdur -I "$T/states.mlf" -M "$T/dur" 2>/dev/null
  printf 'sil\np2\np3\np2\nsil\n' > "$T/u.lab"
  mlpg -H "$D/truth.mmf" --dur-mmf "$T/dur/durations.mmf" --state-labels "$T/u.st" -o "$T/u.f32" "$T/u.lab"
  # each state its duration mean rounded (at least a frame), as hts_engine without -r
  means() {  # the duration means of the sentence's states, one per line
    perl -0777 -e 'open F, $ARGV[0]; my $m = <F>; my %mu; while ($m =~ /~h "([^"]+)".*?<MEAN> 5\n\s*([^\n]*)/gs) { $mu{$1} = $2 }
      print join("\n", split " ", $mu{$_}), "\n" for qw(sil p2 p3 p2 sil)' "$T/dur/durations.mmf"
  }
  want=$(means | awk '{ d = int($1 + 0.5); print d < 1 ? 1 : d }' | paste -sd' ')
  got=$(awk '{ print ($2 - $1) / 50000 }' "$T/u.st" | paste -sd' ')
  [ "$got" = "$want" ] || fail "state frames $got, the rounded means $want"
  frames=$(awk '{ s += ($2 - $1) / 50000 } END { print s }' "$T/u.st")
  [ "$(stat -c %s "$T/u.f32")" -eq $((frames * 4)) ]
  # twice the rate: the sentence lasts half the sum of its means, rounded; every state at least one
  mlpg -H "$D/truth.mmf" --dur-mmf "$T/dur/durations.mmf" --rate 2 --state-labels "$T/f.st" -o "$T/f.f32" "$T/u.lab"
  fast=$(awk '{ s += ($2 - $1) / 50000; if ($2 <= $1) bad = 1 } END { print bad ? -1 : s }' "$T/f.st")
  half=$(means | awk '{ s += $1 } END { print int(s / 2 + 0.5) }')
  [ "$fast" -eq "$half" ] || fail "at rate 2: $fast frames, half the means' sum is $half"
  # pinyin through a lexicon gives the same labels as written out: sil, the phones, sil
  printf 'ma p2 p3\nni p2\n' > "$T/lexicon"
  mlpg -H "$D/truth.mmf" --dur-mmf "$T/dur/durations.mmf" --pinyin "ma1 ni3" --lexicon "$T/lexicon" -o "$T/p.f32"
  cmp "$T/p.f32" "$T/u.f32"
  run --separate-stderr mlpg -H "$D/truth.mmf" --dur-mmf "$T/dur/durations.mmf" --pinyin "ma1 xyz2" --lexicon "$T/lexicon" -o "$T/x.f32"
  assert_failure 1
  [[ "$stderr" == *"--pinyin: syllable 2: 'xyz2' is not in the lexicon"* ]]
  run mlpg -H "$D/truth.mmf" --pinyin "ma1" -o "$T/x.f32" "$T/u.lab"
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
