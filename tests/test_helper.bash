# Shared set-up for the bats tests: assertions, a private temporary folder per test file
# (so `bats --jobs` is safe), the real data in ../shared/data, and small helpers.
bats_require_minimum_version 1.5.0
load '/usr/lib/bats/bats-support/load'
load '/usr/lib/bats/bats-assert/load'

GLOSSA_SOURCE="${GLOSSA_SOURCE:-$(cd "$BATS_TEST_DIRNAME/.." && pwd)}"
DATA="${GLOSSA_SHARED_DATA:-$GLOSSA_SOURCE/../shared/data}"
EMA="$DATA/ema"

setup() {
  T="$BATS_TEST_TMPDIR"
}

need_data() {
  [ -d "$EMA" ] || skip "no shared data at $DATA"
}

# htk_header FILE -> "nSamples sampPeriod sampSize parmKind" (big-endian file)
htk_header() {
  od -An -tu1 -N12 -v "$1" | tr -s ' \n' ' ' | awk '{
    printf "%d %d %d %d\n", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8, $9*256+$10, $11*256+$12 }'
}

# htk_body FILE -> the float data of a big-endian HTK file as native float32 on stdout
htk_body() {
  perl -0777 -ne 'print pack("f*", unpack("f>*", substr($_, 12)))' "$1"
}

# rows DIM < float32 -> one frame per line, values separated by blanks
rows() {
  perl -0777 -ne 'my @v = unpack("f*", $_); while (my @r = splice(@v, 0, '"$1"')) { print "@r\n" }'
}

# One line on stderr, exit 1, no output file: the contract for bad input.
assert_bad_input() {  # usage: assert_bad_input OUTFILE FRAGMENT  (after run --separate-stderr)
  assert_failure 1
  [ "$(printf '%s\n' "$stderr" | grep -c .)" -eq 1 ] || fail "expected one line on stderr, got: $stderr"
  [[ "$stderr" == *"$2"* ]] || fail "stderr lacks '$2': $stderr"
  [ ! -e "$1" ] || fail "$1 was left behind"
  [ -z "$(ls -A "$(dirname "$1")" | grep '\.tmp')" ] || fail "temporary file left behind"
}

# wav_samples FILE -> the sample count of a 16-bit mono WAV; wav_data FILE -> its PCM bytes
wav_samples() { perl -e 'open F, $ARGV[0]; binmode F; local $/; $_ = <F>; /data(....)/s or die; print unpack("V", $1) / 2, "\n"' "$1"; }
wav_data() { perl -e 'open F, $ARGV[0]; binmode F; local $/; $_ = <F>; /data(....)/s or die; print substr($_, $+[0], unpack("V", $1))' "$1"; }
# SPDX-License-Identifier: GPL-3.0-or-later
