#!/usr/bin/env bats
# hmmjoint and mlpg --joint: on data sampled from known models, with "acoustic" features made
# from the articulatory ones by a known linear map plus noise (y0 = 2 x0 + e, y1 = -x1 + e,
# y2 = e), the cross-covariances come out as the map says, and conditioning on y brings the
# generated trajectory close to the x that made it.

load test_helper

D="$BATS_FILE_TMPDIR/joint"

# acoustic IN OUT: y of the frames of HTK file IN (big-endian USER, 2 values a frame)
acoustic() {
  perl -e 'srand($ARGV[2]); open I, $ARGV[0] or die; binmode I; local $/; my $b = <I>;
    my ($n, $p, $s, $k) = unpack("N N n n", substr($b, 0, 12)); my @x = unpack("f>*", substr($b, 12));
    sub gauss { sqrt(-2 * log(1 - rand())) * cos(6.283185307179586 * rand()) }
    my @y; for my $t (0 .. $n - 1) { push @y, 2 * $x[2 * $t] + 0.3 * gauss(), -$x[2 * $t + 1] + 0.3 * gauss(), gauss() }
    open O, ">", $ARGV[1] or die; binmode O; print O pack("N N n n", $n, $p, 12, 9), pack("f>*", @y)' "$1" "$2" "$3"
}

setup_file() {
  hmmsample --truth 4 --dim 2 --states 3 --seed 5 -M "$D"
  hmmsample -H "$D/truth.mmf" --list "$D/list" --utts 300 --seed 6 -M "$D"
  local i=0
  while read -r f; do i=$((i + 1)); acoustic "$f" "${f%.htk}.ac" "$i"; echo "${f%.htk}.ac"; done < "$D/train.scp" > "$D/acoustic.scp"
  hmmjoint -H "$D/truth.mmf" -S "$D/train.scp" -I "$D/train.mlf" --acoustic-scp "$D/acoustic.scp" --min-occupancy 50 -M "$D/j" 2> "$D/j.log"
  echo "1 1.0" > "$D/win1"
  awk '/u0000.lab/ { on = 1; next } on && /^\.$/ { exit } on' "$D/train.mlf" > "$D/u0000.lab"
}

@test "hmmjoint: the cross-covariances are the known map's (2 var x0, -var x1, none elsewhere) within sampling error" {
  grep -q "hmmjoint: 300 utterances" "$D/j.log"
  perl -0777 -e 'open T, $ARGV[0]; my $t = <T>; open J, $ARGV[1]; my $j = <J>; my $checked = 0;
    while ($j =~ /<STATE> "([^"]+)\[(\d)\]" ([\d.]+)\n(.*?)(?=<STATE>|\z)/gs) {
      my ($m, $k, $occ, $body) = ($1, $2, $3, $4); next if $occ < 500;
      $t =~ /~h "\Q$m\E".*?<STATE> $k\n<MEAN> 2\n[^\n]*\n<VARIANCE> 2\n\s*(\S+) (\S+)/s or die "no $m\n";
      my @v = ($1, $2); my @c = map { [split] } $body =~ /^<CROSS> \d+ (.*)$/mg;
      my @want = ([2 * $v[0], 0, 0], [0, -$v[1], 0]);
      for my $d (0, 1) { for my $a (0 .. 2) { my $scale = sqrt($v[$d]) * ($a == 2 ? 1 : sqrt($v[$a]) * ($a == 0 ? 2 : 1));
        # four standard errors of a sample covariance of n frames, sqrt((1 + rho^2) / n) <= sqrt(2 / n)
        abs($c[$d][$a] - $want[$d][$a]) / $scale < 4 * sqrt(2 / $occ) or die "$m\[$k\] cross $d,$a: $c[$d][$a], want $want[$d][$a]\n" } }
      $checked++ }
    $checked >= 10 or die "only $checked states checked\n"' "$D/truth.mmf" "$D/j/joint"
}

@test "mlpg --joint: zero cross-covariance gives the plain generation bit for bit; the real one tracks x" {
  mlpg -H "$D/truth.mmf" -w "$D/win1" -o "$T/plain.f32" "$D/u0000.lab"
  awk '/^<CROSS>/ { printf "%s %s", $1, $2; for (i = 3; i <= NF; i++) printf " 0"; print ""; next } { print }' "$D/j/joint" > "$T/zero"
  mlpg -H "$D/truth.mmf" -w "$D/win1" --joint "$T/zero" --acoustic "$D/u0000.ac" -o "$T/zero.f32" "$D/u0000.lab"
  cmp "$T/plain.f32" "$T/zero.f32"
  mlpg -H "$D/truth.mmf" -w "$D/win1" --joint "$D/j/joint" --acoustic "$D/u0000.ac" -o "$T/joint.f32" "$D/u0000.lab"
  ! cmp -s "$T/plain.f32" "$T/joint.f32"
  # RMS against the x that made the speech: conditioning must at least halve it
  perl -e 'sub f { open F, $_[0] or die; binmode F; local $/; unpack("f*", <F>) }
    sub h { open F, $_[0] or die; binmode F; local $/; my $b = <F>; unpack("f>*", substr($b, 12)) }
    my @x = h($ARGV[0]); my @p = f($ARGV[1]); my @j = f($ARGV[2]); my $n = @x < @p ? @x : @p; my ($ep, $ej) = (0, 0);
    for my $i (0 .. $n - 1) { $ep += ($p[$i] - $x[$i]) ** 2; $ej += ($j[$i] - $x[$i]) ** 2 }
    printf "alignment only %.3f, with the acoustics %.3f\n", sqrt($ep / $n), sqrt($ej / $n);
    $ej < 0.25 * $ep or exit 1' "$D/u0000.htk" "$T/plain.f32" "$T/joint.f32"
}

@test "hmmjoint and mlpg --joint refuse what does not fit, naming the file" {
  head -5 "$D/acoustic.scp" > "$T/short.scp"
  run --separate-stderr hmmjoint -H "$D/truth.mmf" -S "$D/train.scp" -I "$D/train.mlf" --acoustic-scp "$T/short.scp" -M "$T/o"
  assert_failure 1
  [[ "$stderr" == *"short.scp"*"5 acoustic files for 300 feature files"* ]]
  [ ! -e "$T/o/joint" ]
  run --separate-stderr mlpg -H "$D/truth.mmf" -w "$D/win1" --joint "$D/j/joint" "$D/u0000.lab"
  assert_failure 2
  # a joint file naming a state the models lack, and one cut short
  sed '0,/<STATE> "[^"]*"/s//<STATE> "nosuch[2]"/' "$D/j/joint" > "$T/bad"
  run --separate-stderr mlpg -H "$D/truth.mmf" -w "$D/win1" --joint "$T/bad" --acoustic "$D/u0000.ac" "$D/u0000.lab"
  assert_failure 1
  [[ "$stderr" == *"$T/bad: line 2"*'no state "nosuch[2]"'* ]]
  head -n 7 "$D/j/joint" > "$T/cut"
  run --separate-stderr mlpg -H "$D/truth.mmf" -w "$D/win1" --joint "$T/cut" --acoustic "$D/u0000.ac" "$D/u0000.lab"
  assert_failure 1
  [[ "$stderr" == *"$T/cut"*"<CROSS> 2"* ]]
  # acoustic features of another size
  run --separate-stderr mlpg -H "$D/truth.mmf" -w "$D/win1" --joint "$D/j/joint" --acoustic "$D/u0000.htk" "$D/u0000.lab"
  assert_failure 1
  [[ "$stderr" == *"2 values a frame; the joint model wants USER with 3"* ]]
}
# SPDX-License-Identifier: GPL-3.0-or-later
