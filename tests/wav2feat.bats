#!/usr/bin/env bats
# wav2feat: HCopy's MFCCs from audio, checked against SPTK 3.9's mfcc and HTK's conventions.

load test_helper

LEX="$GLOSSA_SOURCE/recipes/mandarin/conf/lexicon"
CONF="$GLOSSA_SOURCE/recipes/mandarin/conf/mfcc.conf"

# make_wav RATE CHANNELS OUT < s16 native samples: a minimal PCM WAV
make_wav() {
  perl -e 'my ($r, $c, $o) = @ARGV; local $/; my $d = <STDIN>; open O, ">", $o; binmode O;
    print O "RIFF", pack("V", 36 + length $d), "WAVEfmt ", pack("VvvVVvv", 16, 1, $c, $r, $r * $c * 2, $c * 2, 16),
      "data", pack("V", length $d), $d' "$@"
}


setup_file() {
  export SPEECH="$BATS_FILE_TMPDIR/speech"
  pinyin2wav -l "$LEX" "chun1 mian2 bu4 jue2 xiao3 , chu4 chu4 wen2 ti2 niao3 ." "$SPEECH.wav" "$SPEECH.lab"
}

@test "MFCC_0_E equals SPTK 3.9's mfcc on the same frames (25 ms Hamming, 26 channels, lifter 22)" {
  printf 'TARGETKIND = MFCC_0_E\nTARGETRATE = 100000.0\nWINDOWSIZE = 250000.0\nNUMCHANS = 26\nNUMCEPS = 12\nENORMALISE = F\n' > "$T/m.conf"
  wav2feat -C "$T/m.conf" "$SPEECH.wav" "$T/a.mfc"
  read -r n period size kind < <(htk_header "$T/a.mfc")
  [ "$kind" -eq $((6 + 64 + 8192)) ] && [ "$size" -eq 56 ] && [ "$period" -eq 100000 ]
  samples=$(( $(wav_data "$SPEECH.wav" | wc -c) / 2 ))
  [ "$n" -eq $(( (samples - 400) / 160 + 1 )) ]          # HTK's whole frames
  htk_body "$T/a.mfc" > "$T/ours.f32"
  wav_data "$SPEECH.wav" | x2x +sf | frame -l 400 -p 160 -n | mfcc -l 400 -L 512 -m 12 -n 26 -c 22 -s 16 -a 0.97 -e 1 -w 0 -0 -E |
    head -c $((n * 56)) > "$T/ref.f32"
  aeq -a 1e-3 "$T/ours.f32" "$T/ref.f32"
}

@test "MFCC_0_D_A at 5 ms from the recipe's configuration: 39 values, frames from the window" {
  wav2feat -C "$CONF" "$SPEECH.wav" "$T/a.mfc"
  read -r n period size kind < <(htk_header "$T/a.mfc")
  [ "$size" -eq $((39 * 4)) ] && [ "$period" -eq 50000 ]
  [ "$kind" -eq $((6 + 256 + 512 + 8192 + 4096)) ]  # MFCC_D_A_0 with _K: HCopy saves with its checksum
  # the same run twice gives the same bytes (the dither is seeded)
  wav2feat -C "$CONF" "$SPEECH.wav" "$T/b.mfc"
  cmp "$T/a.mfc" "$T/b.mfc"
}

@test "real speech: the Haskins recording at its own rate, and resampled to the recipe's 16 kHz" {
  need_data
  printf 'TARGETKIND = MFCC_E_D_A\nTARGETRATE = 100000.0\nWINDOWSIZE = 250000.0\nNUMCHANS = 26\n' > "$T/m.conf"
  wav2feat -C "$T/m.conf" "$EMA/haskins/F01_B01_S01_R01_N.wav" "$T/h.mfc"
  [ "$(htk_header "$T/h.mfc" | cut -d' ' -f3)" -eq $((39 * 4)) ]
  run --separate-stderr wav2feat -C "$CONF" "$EMA/haskins/F01_B01_S01_R01_N.wav" "$T/h16.mfc"
  assert_bad_input "$T/h16.mfc" "but the configuration (SOURCERATE) expects 16000 Hz; convert it or add --resample"
  wav2feat -C "$CONF" --resample "$EMA/haskins/F01_B01_S01_R01_N.wav" "$T/h16.mfc"
  [ -s "$T/h16.mfc" ]
}

@test "bad audio: empty, not audio, stereo, too short; one line, exit 1, nothing written" {
  mkdir "$T/o"
  : > "$T/empty.wav"
  run --separate-stderr wav2feat -C "$CONF" "$T/empty.wav" "$T/o/a.mfc"
  assert_bad_input "$T/o/a.mfc" "empty.wav: cannot read as audio"
  echo "not a sound" > "$T/text.wav"
  run --separate-stderr wav2feat -C "$CONF" "$T/text.wav" "$T/o/a.mfc"
  assert_bad_input "$T/o/a.mfc" "text.wav: cannot read as audio"
  perl -e 'print pack("s*", map { int(1000 * sin($_ / 10)) } 1 .. 32000)' | make_wav 16000 2 "$T/stereo.wav"
  run --separate-stderr wav2feat -C "$CONF" "$T/stereo.wav" "$T/o/a.mfc"
  assert_bad_input "$T/o/a.mfc" "stereo.wav: 2 channels; give a mono file or choose one with --channel"
  wav2feat -C "$CONF" --channel 2 "$T/stereo.wav" "$T/o/ok.mfc"
  perl -e 'print pack("s*", 1 .. 100)' | make_wav 16000 1 "$T/short.wav"
  run --separate-stderr wav2feat -C "$CONF" "$T/short.wav" "$T/o/a.mfc"
  assert_bad_input "$T/o/a.mfc" "short.wav: audio is shorter than one analysis window (100 samples)"
  printf 'TARGETKIND = LPC\n' > "$T/lpc.conf"
  run --separate-stderr wav2feat -C "$T/lpc.conf" "$SPEECH.wav" "$T/o/a.mfc"
  assert_bad_input "$T/o/a.mfc" "TARGETKIND: only MFCC and FBANK analyses are supported"
  run wav2feat -C "$CONF" "$SPEECH.wav"
  assert_failure 2
}

@test "HCopy's own files: the same header (with _K, as SAVEWITHCRC's default asks), a valid checksum, values within 1e-4" {
  need_data
  H="$DATA/htk-written/mfcc"
  [ -d "$H" ] || skip "no HTK-written files at $H"
  for k in MFCC_0_E MFCC_E_D_A; do
    wav2feat -C "$H/$k.conf" "$EMA/mocha/fsew0_001.wav" "$T/$k.mfc"
    cmp -n 12 "$T/$k.mfc" "$H/htk_fsew0_001_$k.mfc"  # nSamples, period, size, kind with _K
    [ "$(stat -c %s "$T/$k.mfc")" -eq "$(stat -c %s "$H/htk_fsew0_001_$k.mfc")" ]
    # the checksum as the HTK book defines it: crc = (crc * 65536 + u16) mod 36897 over the data
    perl -0777 -ne 'my $d = substr($_, 12, -2); my $c = 0; $c = ($c * 65536 + $_) % 36897 for unpack("n*", $d);
      exit($c == unpack("n", substr($_, -2)) ? 0 : 1)' "$T/$k.mfc" || fail "$k: checksum does not match the data"
    perl -0777 -ne 'print pack("f*", unpack("f>*", substr($_, 12, length($_) - 14)))' "$T/$k.mfc" > "$T/$k.ours"
    perl -0777 -ne 'print pack("f*", unpack("f>*", substr($_, 12, length($_) - 14)))' "$H/htk_fsew0_001_$k.mfc" > "$T/$k.htk"
    aeq -a 1e-4 "$T/$k.ours" "$T/$k.htk"
  done
  printf 'SAVEWITHCRC = F\n' > "$T/nocrc.conf"
  wav2feat -C "$H/MFCC_0_E.conf" -C "$T/nocrc.conf" "$EMA/mocha/fsew0_001.wav" "$T/nocrc.mfc"
  [ "$(htk_header "$T/nocrc.mfc" | cut -d' ' -f4)" -eq $((06 | 020000 | 0100)) ]
  [ "$(stat -c %s "$T/nocrc.mfc")" -eq $(($(stat -c %s "$T/MFCC_0_E.mfc") - 2)) ]
}
# SPDX-License-Identifier: GPL-3.0-or-later
