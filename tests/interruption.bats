#!/usr/bin/env bats
# Interrupted writers: a training program killed while it writes its model over the previous
# one (HTS's `HERest -H hmm/hmmdefs -M hmm` loop) and tdeform killed while it writes frames
# leave every file complete or absent; SIGTERM and SIGINT also leave no temporary behind.

load test_helper

setup_file() {
  # A triphone set big enough (1,585 models, 18 dimensions, 7.8 MB) that its writing is seen.
  local D="$BATS_FILE_TMPDIR/d"
  hmmsample --truth 12 --dim 18 --states 5 --seed 3 -M "$D" >/dev/null 2>&1
  hmmsample -H "$D/truth.mmf" --list "$D/list" --utts 12 --seed 4 -M "$D" >/dev/null 2>&1
  mono2tri -i "$D/tri.mlf" -l "$D/tri.list" --phones "$D/list" --full-list "$D/full.list" "$D/train.mlf" 2>/dev/null
  echo "CL $D/full.list" > "$D/clone.hed"
  hhed-cluster -H "$D/truth.mmf" -M "$D/tri0" "$D/clone.hed" "$D/list" 2>/dev/null
  # The uninterrupted result of one in-place pass, to compare an interrupted one with.
  mkdir "$D/ref"
  cp "$D/tri0/truth.mmf" "$D/ref/hmmdefs"
  hmmrest -H "$D/ref/hmmdefs" -S "$D/train.scp" -I "$D/tri.mlf" -M "$D/ref" "$D/full.list" 2>/dev/null
}

D="$BATS_FILE_TMPDIR/d"

# wait_for GLOB [TIMEOUT_S] : spin until a file matching GLOB exists (1 if it never does)
wait_for() {
  local deadline=$((SECONDS + ${2:-60}))
  until compgen -G "$1" > /dev/null; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
  done
}

# interrupt_hmmrest SIGNAL : one in-place pass, killed once part of its new model is written.
# The shim tests/support/slow_writes.c spreads the writing of the model over about 0.6 s (a
# busy machine would otherwise be done before the test looks); sanitized programs accept it.
interrupt_hmmrest() {
  mkdir -p "$T/m"
  cp "$D/tri0/truth.mmf" "$T/m/hmmdefs"
  LD_PRELOAD="$GLOSSA_BUILD/tests/libslow_writes.so" GLOSSA_SLOW_WRITES=/.hmmdefs.tmp \
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" \
    hmmrest -H "$T/m/hmmdefs" -S "$D/train.scp" -I "$D/tri.mlf" -M "$T/m" "$D/full.list" 2>/dev/null &
  local pid=$! tmp
  wait_for "$T/m/.hmmdefs.tmp*" || fail "hmmrest never started writing its model"
  tmp=$(compgen -G "$T/m/.hmmdefs.tmp*")
  while [ -e "$tmp" ] && [ "$(stat -c %s "$tmp" 2>/dev/null || echo 0)" -eq 0 ]; do :; done  # some is on disk
  kill -"$1" "$pid"
  wait "$pid" || true
}

# the model in T/m is the one before the pass or the one after it, whole
assert_old_or_new() {
  cmp -s "$T/m/hmmdefs" "$D/tri0/truth.mmf" || cmp -s "$T/m/hmmdefs" "$D/ref/hmmdefs" ||
    fail "hmmdefs is neither the previous model nor the finished one"
}

@test "hmmrest killed (SIGKILL) while writing over its model: the previous model or the new one, whole" {
  interrupt_hmmrest KILL
  assert_old_or_new
  # the kill came mid-write: SIGKILL leaves the partial temporary behind, beside the intact model
  [ -n "$(ls -A "$T/m" | grep '\.tmp')" ] || fail "the kill did not land while the model was written"
}

@test "hmmrest stopped (SIGTERM, SIGINT) while writing: whole model and no temporary left" {
  for sig in TERM INT; do
    interrupt_hmmrest "$sig"
    assert_old_or_new
    [ -z "$(ls -A "$T/m" | grep '\.tmp')" ] || fail "SIG$sig left a temporary: $(ls -A "$T/m")"
    rm -rf "$T/m"
  done
}

# A long trajectory through a pipe: the default tongue's rest positions, moved a little.
frames() {
  awk '!/^#/ { printf "%s %s ", $3, $4 }' "$GLOSSA_TONGUE/tongue.keys" |
    perl -e 'my @v = split " ", <STDIN>; for my $i (0 .. $ARGV[0] - 1) { my $d = 2 * sin($i / 20);
      print pack("f*", map { $_ + $d } @v) }' "$1"
}

@test "tdeform killed while writing frames: every frame on disk is a whole mesh, numbered from 0" {
  printf '1 0 0 0\n' > "$T/identity.reg"
  for sig in KILL TERM; do
    rm -rf "$T/f"
    frames 200000 | tdeform -m "$GLOSSA_TONGUE/tongue.off" -k "$GLOSSA_TONGUE/tongue.keys" \
      --registration "$T/identity.reg" -o "$T/f" 2>/dev/null &
    local pid=$!
    wait_for "$T/f/frame_00050.obj" || fail "tdeform wrote no frames"
    kill -"$sig" "$pid"
    wait "$pid" || true
    local n; n=$(ls "$T/f" | grep -c '^frame_.*\.obj$')
    [ "$n" -ge 50 ]
    [ -f "$T/f/frame_$(printf %05d $((n - 1))).obj" ] || fail "frames are not numbered 0..$((n - 1))"
    local v f; v=$(awk 'NR == 2 { print $1 }' "$GLOSSA_TONGUE/tongue.off"); f=$(awk 'NR == 2 { print $2 }' "$GLOSSA_TONGUE/tongue.off")
    for obj in "$T"/f/frame_*.obj; do
      [ "$(grep -c '^v ' "$obj")" -eq "$v" ] && [ "$(grep -c '^f ' "$obj")" -eq "$f" ] || fail "$obj is not whole"
    done
    if [ "$sig" = TERM ]; then [ -z "$(ls -A "$T/f" | grep '\.tmp')" ] || fail "SIGTERM left a temporary"; fi
  done
}
# SPDX-License-Identifier: GPL-3.0-or-later
