#!/usr/bin/env bats
# Determinism: the whole Mandarin pipeline, reduced (corpus, features, monophones, triphones,
# acoustic models and alignment, generation, evaluation, animation), run twice in the same place
# with different job counts, gives the same bytes in every file but the logs (and the same decoded
# frames and sound in the video).

load test_helper

RUN="$GLOSSA_SOURCE/recipes/mandarin/run.sh"

setup_file() {
  export E="$BATS_FILE_TMPDIR/exp"
  "$RUN" --exp "$E" --limit 20 --iters 1 --anim 1 --nj 1 > /dev/null 2>&1
  mv "$E" "$BATS_FILE_TMPDIR/first"
  "$RUN" --exp "$E" --limit 20 --iters 1 --anim 1 --nj 2 > /dev/null 2>&1
}

@test "two runs of the reduced recipe (--nj 1, then --nj 2) write the same files, byte for byte" {
  A="$BATS_FILE_TMPDIR/first"
  # logs hold times, and job lists (NAME.001.scp, parts) the job count; everything else must agree
  list() { (cd "$1" && find . -type f ! -path '*/log/*' ! -name '*.[0-9][0-9][0-9].scp' ! -name parts | LC_ALL=C sort); }
  diff <(list "$A") <(list "$E") || fail "the two runs wrote different sets of files"
  n=0 differ=()
  while read -r f; do
    n=$((n + 1))
    if [[ "$f" == *.mp4 ]]; then
      # ffmpeg's container may differ between runs; the decoded pictures and sound may not
      # -nostdin: ffmpeg would otherwise read (and eat) the file list this loop reads
      cmp -s <(ffmpeg -nostdin -loglevel error -i "$A/$f" -f framemd5 -) <(ffmpeg -nostdin -loglevel error -i "$E/$f" -f framemd5 -) || differ+=("$f")
    else
      cmp -s "$A/$f" "$E/$f" || differ+=("$f")
    fi
  done < <(list "$A")
  [ "$n" -gt 100 ] || fail "only $n files compared"
  [ ${#differ[@]} -eq 0 ] || fail "${#differ[@]} of $n files differ: ${differ[*]:0:10}"
  echo "# $n files identical" >&3
}
# SPDX-License-Identifier: GPL-3.0-or-later
