#!/usr/bin/env bash
# fuzz/make-seeds.sh BUILD OUT — seed corpora for the fuzz targets: real files of each format.
#
# From the project (the recipe's configuration files, the default tongue's contours), from files
# the built programs write in a small pipeline (models, labels, trees, parameter files, meshes,
# sound), and from ../shared/data when it is there (real EMA recordings, labels, WAVs, meshes).
# Targets that cover several readers take a selector byte in front (fuzz/fuzz_input.h).
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BUILD OUT" >&2; exit 2; }
build=$(cd "$1" && pwd)
out=$2
src=$(cd "$(dirname "$0")/.." && pwd)
shared="$src/../shared/data"
export PATH="$build:$build/tests:$PATH"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

seed() {  # TARGET FILE... : copy files in as seeds (the first SEED_BYTES, default 64 KiB, of each)
  local target=$1; shift
  mkdir -p "$out/$target"
  for f in "$@"; do
    [ -f "$f" ] || continue
    head -c "${SEED_BYTES:-65536}" "$f" > "$out/$target/$(basename "$(dirname "$f")")-$(basename "$f")"
  done
}
seed_selected() {  # TARGET SELECTOR FILE... : the same with the selector byte in front
  local target=$1 sel=$2; shift 2
  mkdir -p "$out/$target"
  for f in "$@"; do
    [ -f "$f" ] || continue
    { printf "\\$(printf '%03o' "$sel")"; head -c 65536 "$f"; } > "$out/$target/$sel-$(basename "$f")"
  done
}

# A small training pipeline, as tests/hhed-cluster.bats runs it (fixed seeds).
D=$work/hmm
hmmsample --truth 4 --dim 3 --states 5 --seed 3 -M "$D" >/dev/null 2>&1
hmmsample -H "$D/truth.mmf" --list "$D/list" --utts 40 --seed 5 -M "$D" >/dev/null 2>&1
hmminit -S "$D/train.scp" -I "$D/train.mlf" -M "$D/mono0" "$D/list" 2>/dev/null
hmmrest -H "$D/mono0/hmmdefs" -S "$D/train.scp" -I "$D/train.mlf" -M "$D/mono1" -s "$D/mono.stats" "$D/list" 2>/dev/null
mono2tri -i "$D/tri.mlf" -l "$D/tri.list" --phones "$D/list" --full-list "$D/full.list" "$D/train.mlf" 2>/dev/null
echo "CL $D/tri.list" > "$D/mktri.hed"
hhed-cluster -H "$D/mono1/hmmdefs" -M "$D/tri0" "$D/mktri.hed" "$D/list" 2>/dev/null
hmmrest -H "$D/tri0/hmmdefs" -S "$D/train.scp" -I "$D/tri.mlf" -M "$D/tri1" -s "$D/tri.stats" "$D/tri.list" 2>/dev/null
{
  echo "RO 2 $D/tri.stats"
  for p in $(cat "$D/list"); do echo "QS \"R-$p\" { *+$p }"; echo "QS \"L-$p\" { $p-* }"; done
  for p in $(grep -vx sil "$D/list"); do for s in 2 3 4 5 6; do echo "TB 10 \"${p}_s${s}_\" {(*-$p+*).state[$s]}"; done; done
  echo "ST $D/trees"
  echo "AU $D/full.list"
  echo "CO $D/tied.list"
} > "$D/tree.hed"
hhed-cluster -H "$D/tri1/hmmdefs" -M "$D/tied" "$D/tree.hed" "$D/tri.list" 2>/dev/null
hmmrest -H "$D/mono1/hmmdefs" -S "$D/train.scp" -I "$D/train.mlf" -M "$D/acc" -p 1 "$D/list" 2>/dev/null || true
head -3 "$D/train.scp" > "$D/short.scp"

seed htk_param $(head -3 "$D/train.scp")
awk '/^"/ { f = 1; next } /^\.$/ { exit } f' "$D/train.mlf" > "$D/one.lab"
seed htk_label "$D/one.lab" "$shared"/ema/haskins/*.lab
seed mlf "$D/train.mlf" "$D/tri.mlf"
lab2bigram -b "$D/bigram" "$D/list" "$D/train.mlf" 2>/dev/null
seed arpa_bigram "$D/bigram" "$shared/htk-written/recognition/bigram"
seed grammar "$src"/tests/data/hparse/*.gram "$shared/htk-written/recognition/gram"
seed slf "$src"/tests/data/hparse/*.slf "$shared/htk-written/recognition/bgnet" "$shared/htk-written/recognition/wdnet"
seed dictionary "$shared/htk-written/recognition/dict"
seed script "$D/short.scp"
seed window "$src"/recipes/mandarin/conf/win/*
seed mmf "$D/truth.mmf" "$D/mono1/hmmdefs" "$D/tied/hmmdefs"
# mixtures, weighted streams in HTK's syntax, and an HTS set of MSD streams tied by ~p
printf '~o <STREAMINFO> 2 2 1 <VECSIZE> 3<NULLD><USER><DIAGC>\n~m "g"\n<MEAN> 1\n 0.5\n<VARIANCE> 1\n 2.0\n~h "a"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<NUMMIXES> 2 1\n<SWEIGHTS> 2\n 1.0 0.5\n<STREAM> 1\n<MIXTURE> 1 0.25\n<MEAN> 2\n 0 1\n<VARIANCE> 2\n 1 1\n<MIXTURE> 2 0.75\n~u "u"\n~v "v"\n<STREAM> 2\n~m "g"\n<TRANSP> 3\n 0 1 0\n 0 0.5 0.5\n 0 0 0\n<ENDHMM>\n' |
  sed 's/~u "u"/<MEAN> 2\n 1 2/; s/~v "v"/<VARIANCE> 2\n 0.5 0.5/' > "$work/mix.mmf"
printf '~o\n<STREAMINFO> 2 1 1\n<MSDINFO> 2 0 1\n<VECSIZE> 2<NULLD><USER><DIAGC>\n~p "lf0"\n<STREAM> 2\n<NUMMIXES> 2\n<MIXTURE> 1 0.6\n<MEAN> 1\n 4.5\n<VARIANCE> 1\n 0.01\n<MIXTURE> 2 0.4\n<MEAN> 0\n<VARIANCE> 0\n~h "a"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<STREAM> 1\n<MEAN> 1\n 0\n<VARIANCE> 1\n 1\n<STREAM> 2\n~p "lf0"\n<TRANSP> 3\n 0 1 0\n 0 0.5 0.5\n 0 0 0\n<ENDHMM>\n' > "$work/msd.mmf"
seed mmf "$work/mix.mmf" "$work/msd.mmf" "$shared/htk-written/hts-msd/hinit/sil"
seed hhed_script "$D/tree.hed" "$D/mktri.hed" "$src/recipes/mandarin/conf/questions.hed"
seed tree "$D/trees"
printf 'WB sp\nNB sp\nTC\n' > "$D/tc.led"
printf 'SO\nDC V a e\nSB !\nCH A V x *\nME ai a i\nDE sp\nRE sil h#\nIS sil sil\nEX\nIT\nTC x y\n' > "$D/all.led"
seed hled_script "$D/tc.led" "$D/all.led"
seed contours "$src/data/tongue/badin_tongue.contours"

# Meshes and their side files from the default tongue.
mrcontour2mesh "$src/data/tongue/badin_tongue.contours" "$work/tongue.off" "$work/tongue.keys" 2>/dev/null
mrcontour2mesh "$src/data/tongue/badin_tongue.contours" "$work/tongue.obj" "$work/k2" 2>/dev/null
mrcontour2mesh "$src/data/tongue/badin_tongue.contours" "$work/tongue.ply" "$work/k3" 2>/dev/null
# and a small closed mesh (an octahedron), whose inputs the fuzzer can run thousands of times a second
printf 'OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n' > "$work/octahedron.off"
awk 'NR > 2 && NF == 3 { print "v", $0 } NR > 2 && NF == 4 { print "f", $2 + 1, $3 + 1, $4 + 1 }' "$work/octahedron.off" > "$work/octahedron.obj"
{ printf 'ply\nformat ascii 1.0\nelement vertex 6\nproperty double x\nproperty double y\nproperty double z\n'
  printf 'element face 8\nproperty list uchar int vertex_indices\nend_header\n'; tail -n +3 "$work/octahedron.off"; } > "$work/octahedron.ply"
seed_selected mesh 0 "$work/octahedron.off"
seed_selected mesh 1 "$work/octahedron.obj"
seed_selected mesh 2 "$work/octahedron.ply"
seed_selected mesh 0 "$work/tongue.off"
seed_selected mesh 1 "$work/tongue.obj" "$shared/meshes/badin_palate.obj"
seed_selected mesh 2 "$work/tongue.ply"
printf '1.05 -12.5 3.25 -40.0\n' > "$work/reg"
seed_selected side_files 0 "$D/list" "$D/tri.list" "$D/tied.list"
printf 'aa a\nsil sil\n# comment\nzh zh\n' > "$work/phone.map"
seed_selected side_files 1 "$work/phone.map"
seed_selected side_files 2 "$work/tongue.keys"
seed_selected side_files 3 "$work/reg"
printf '0.0125 0.5\n-3.5 2.25\n1.0 0.125\n' > "$work/gv.txt"
seed_selected side_files 6 "$work/gv.txt"
seed_selected side_files 5 "$D/mono.stats" "$D/tri.stats"
head -c 240 "$(head -1 "$D/train.scp")" | tail -c 228 > "$work/stream.f32"
seed_selected side_files 8 "$work/stream.f32"
for f in "$D"/acc/*.acc; do seed_selected side_files 7 "$f"; done

# Audio and the configuration files.
seed_selected config 0 "$src/recipes/mandarin/conf/mfcc.conf"
seed_selected config 1 "$src/recipes/mandarin/conf/lexicon"
seed_selected config 2 "$src/recipes/mandarin/conf/articulation.conf"
printf 'chuang2 qian2 ming2 yue4 guang1 , yi2 shi4 di4 shang4 shuang1 .\n' > "$work/prompt.txt"
seed_selected config 1 "$work/prompt.txt"
pinyin2wav -l "$src/recipes/mandarin/conf/lexicon" "chuang2 qian2 ming2 yue4 guang1" "$work/prompt.wav" "$work/prompt.lab" 2>/dev/null
seed sound "$work"/prompt*.wav "$shared"/ema/mocha/fsew0_001.wav
seed htk_label "$work"/prompt*.lab

# EMA tracks and interval labels: the real recordings.
seed est_track "$shared"/ema/mocha/*.ema
seed txy_track "$shared"/ema/xrmb/*.txy
seed csv_track "$shared"/ema/haskins/F01_B01_S01_R01_N.tsv
SEED_BYTES=1048576 seed mat_track "$shared"/ema/haskins/*.mat
cat > "$work/short.TextGrid" <<'GRID'
File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0
xmax = 1.5
tiers? <exists>
size = 1
item []:
    item [1]:
        class = "IntervalTier"
        name = "phones"
        xmin = 0
        xmax = 1.5
        intervals: size = 2
        intervals [1]:
            xmin = 0
            xmax = 0.7
            text = "sil"
        intervals [2]:
            xmin = 0.7
            xmax = 1.5
            text = "a"
GRID
seed_selected interval_labels 0 "$work/short.TextGrid"
seed_selected interval_labels 1 "$shared"/ema/mocha/*.lab "$shared"/ema/xrmb/*.lab

if [ -d "$shared/ema/haskins" ]; then
  ls "$shared"/ema/haskins/*.tsv | awk '{ print $1, "'"$work"'/" NR ".htk" }' > "$work/ema.scp"
  ema2feat --corpus haskins -S "$work/ema.scp" --norm-out "$work/feat.stats" 2>/dev/null
  seed_selected side_files 4 "$work/feat.stats"
  seed htk_param "$work/1.htk"
fi

# Every target gets at least an empty seed.
for t in $(cat "$(dirname "$0")/targets.txt"); do mkdir -p "$out/$t"; [ -n "$(ls -A "$out/$t")" ] || : > "$out/$t/empty"; done
echo "seeds: $(find "$out" -type f | wc -l) files in $out" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
