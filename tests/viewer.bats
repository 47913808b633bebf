#!/usr/bin/env bats
# The browser viewer in headless Chromium (tests/viewer/check.mjs via playwright-core): a small
# bundle (a virtual-speaker sentence moving the default tongue) loads without console errors,
# seeking shows the frame for the time, playing keeps the frame on the audio clock; the same
# sentence subdivided once (an OBJ rest mesh with normals and the frames of tdeform
# --subdivide 1) loads and seeks as well. The screenshots are kept in build/test-artifacts/.

load test_helper

setup_file() {
  export W="$BATS_FILE_TMPDIR"
  export BUILD_DIR=$(dirname "$(command -v tdeform)")
  pinyin2wav -l "$GLOSSA_SOURCE/recipes/mandarin/conf/lexicon" "chun1 feng1 you4 lv4 jiang1 nan2 an4 ." "$W/s.wav" "$W/s.lab"
  emasynth -C "$GLOSSA_SOURCE/recipes/mandarin/conf/articulation.conf" --raw "$W/s.lab" "$W/s.f32"
  "$GLOSSA_SOURCE/recipes/steps/make_viewer_bundle.sh" --mesh "$GLOSSA_TONGUE/tongue.off" --keys "$GLOSSA_TONGUE/tongue.keys" \
    --trajectory "$W/s.f32" --reference "$W/s.f32" --wav "$W/s.wav" --title "test sentence" --synthetic "$W/site/bundle" 2>/dev/null
  "$GLOSSA_SOURCE/recipes/steps/make_viewer_bundle.sh" --mesh "$GLOSSA_TONGUE/tongue.off" --keys "$GLOSSA_TONGUE/tongue.keys" \
    --trajectory "$W/s.f32" --wav "$W/s.wav" --title "test sentence, subdivided" --synthetic --subdivide 1 "$W/site/smooth" 2>/dev/null
  port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  python3 -m http.server -b 127.0.0.1 -d "$W/site" "$port" >/dev/null 2>&1 &
  echo $! > "$W/server.pid"
  export URL="http://127.0.0.1:$port/bundle/" SMOOTH_URL="http://127.0.0.1:$port/smooth/"
  for _ in $(seq 50); do curl -s -o /dev/null "$URL" 2>/dev/null && break; python3 -c 'import time; time.sleep(0.1)'; done
}

teardown_file() {
  kill "$(cat "$W/server.pid")" 2>/dev/null || true
}

@test "the bundle: manifest, one positions file of frames x vertices x 3 floats, tracks, audio, the viewer" {
  for f in manifest.json positions.f32 predicted.f32 reference.f32 audio.wav index.html viewer.js lib/three.module.js; do
    [ -s "$W/site/bundle/$f" ] || fail "missing $f"
  done
  read -r frames vertices < <(perl -MJSON::PP -e 'local $/; my $m = decode_json(<STDIN>); print "$m->{frames} $m->{vertices}\n"' < "$W/site/bundle/manifest.json")
  [ "$(stat -c %s "$W/site/bundle/positions.f32")" -eq $((frames * vertices * 12)) ]
  read -r nv nf < <(awk 'NR == 2 { print $1, $2 }' "$GLOSSA_TONGUE/tongue.off")
  [ "$vertices" -eq "$nv" ]  # the default tongue's
  # subdivided once: a vertex more on every edge, four faces for one
  read -r frames vertices faces < <(perl -MJSON::PP -e 'local $/; my $m = decode_json(<STDIN>); print "$m->{frames} $m->{vertices} ", @{$m->{faces}} / 3, "\n"' < "$W/site/smooth/manifest.json")
  [ "$vertices" -eq $((nv + nf * 3 / 2)) ]
  [ "$faces" -eq $((4 * nf)) ]
  [ "$(stat -c %s "$W/site/smooth/positions.f32")" -eq $((frames * vertices * 12)) ]
}

@test "headless Chromium: loads cleanly, seeks to the right frame, plays in step with the audio, screenshot kept" {
  command -v chromium >/dev/null || skip "no chromium"
  cp "$GLOSSA_SOURCE/tests/viewer/check.mjs" "$BUILD_DIR/viewer-npm/check.mjs"
  mkdir -p "$BUILD_DIR/test-artifacts"
  run node "$BUILD_DIR/viewer-npm/check.mjs" "$URL" "$BUILD_DIR/test-artifacts/viewer.png"
  echo "$output"
  assert_success
  assert_output --partial "ok loaded"
  assert_output --partial "ok playing"
  [ "$(head -c 4 "$BUILD_DIR/test-artifacts/viewer.png" | od -An -c | tr -d ' ')" = "211PNG" ]
  run node "$BUILD_DIR/viewer-npm/check.mjs" "$SMOOTH_URL" "$BUILD_DIR/test-artifacts/viewer-subdivided.png" --no-play
  echo "$output"
  assert_success
  assert_output --partial "ok loaded"
  assert_output --partial "ok seek"
}

@test "bad bundles: a missing mesh or trajectory is refused before anything is written" {
  run "$GLOSSA_SOURCE/recipes/steps/make_viewer_bundle.sh" --mesh "$W/none.off" --keys "$GLOSSA_TONGUE/tongue.keys" --trajectory "$W/s.f32" "$W/bad"
  assert_failure
  [ ! -e "$W/bad/manifest.json" ]
  run "$GLOSSA_SOURCE/recipes/steps/make_viewer_bundle.sh" --mesh "$GLOSSA_TONGUE/tongue.off" --keys "$GLOSSA_TONGUE/tongue.keys" "$W/bad"
  assert_failure 2
}

@test "any tdeform output: a vertex stream written by tdeform itself, with its OBJ rest mesh (normals), makes the same bundle" {
  tdeform --model smooth -m "$GLOSSA_TONGUE/tongue.off" -k "$GLOSSA_TONGUE/tongue.keys" --fps 25 --subdivide 1 --save-mesh "$W/rest.obj" \
    --raw "$W/own.f32" "$W/s.f32" 2>/dev/null
  grep -q '^vn ' "$W/rest.obj"
  "$GLOSSA_SOURCE/recipes/steps/make_viewer_bundle.sh" --mesh "$W/rest.obj" --keys "$GLOSSA_TONGUE/tongue.keys" \
    --trajectory "$W/s.f32" --positions "$W/own.f32" --no-app "$W/own" 2>/dev/null
  cmp "$W/own/positions.f32" "$W/site/smooth/positions.f32"
  [ ! -e "$W/own/index.html" ]
}
# SPDX-License-Identifier: GPL-3.0-or-later
