#!/usr/bin/env bash
# The paper's experiment (Luo et al., section 5): train HMMs on 360 Mandarin sentences, predict
# the tongue sensors of 20 test sentences from their speech, print Table 1 (RMS error per
# channel, monophone against triphone), and animate the tongue.
#
#   recipes/mandarin/run.sh [options]
#
# Stages (--stage N starts at N, --stop-stage M ends after M; every step logs to EXP/log/):
#   0  corpus: a virtual speaker (SYNTHETIC; local/make_corpus.sh --speaker), unless --corpus DIR
#   1  articulatory features: ema2feat, x Δx Δ²x (eq. 1-3), normalised by training statistics
#   2  monophones: hmminit (HInit), hmmrest (HERest) x --iters; their state-duration models
#      (hmmdur: each training phone aligned to its model inside its labelled frames)
#   3  triphones: clone, re-estimate, cluster by decision trees (questions.hed), re-estimate;
#      state-duration models per triphone, clustered by trees of their own
#   4  acoustic models on wav2feat MFCCs, forced alignment of the test speech (hmmalign); the
#      speech alone: its syllables recognised (hmmdecode, a syllable loop and bigram) and then
#      aligned, and its phones recognised (a phone loop and bigram), with their accuracies
#      (hmmscore); the acoustic side of joint acoustic-articulatory Gaussians per state (hmmjoint)
#   5  generation (mlpg) for the test sentences, phone durations from the alignment and, to
#      compare, from the true labels and from the speech alone, with monophones and triphones;
#      each phone's frames shared among its states by the duration models and, to compare, in
#      proportion (1/(1 - a_ii)); and, beyond the paper, with each state's Gaussian conditioned
#      on the test speech's MFCCs, and from the prompt's text alone (durations predicted)
#   6  evaluation: Table 1 (RMS in mm and correlation per channel) -> EXP/results.{md,tsv}
#   7  animation: tdeform on the default tongue for --anim test sentences (OBJ sequences, with
#      and without volume preservation), pictures, track plots, a video with the sound, and a
#      bundle for the browser viewer (EXP/viewer/<id>)
#
# Options:
#   --speaker S      the virtual speaker of stage 0: espeak (espeak-ng speech, emasynth tongue)
#                    or vtl (VocalTractLab: speech and tongue from one simulated vocal tract)  [espeak]
#   --exp DIR        where everything goes         [recipes/mandarin/exp; exp-vtl with --speaker vtl]
#   --corpus DIR     a corpus in the layout of docs/corpus.md    [EXP/corpus, the virtual speaker]
#   --limit N        only the first N prompts of the virtual speaker (quick runs)     [all 380]
#   --iters N        re-estimation passes per training step     [4]
#   --anim N         test sentences to animate                  [2]
#   --subdivide N    the animations' frames subdivided N times (smooth; tdeform --subdivide) [1]
#   --model M        the animations' deformation model (tdeform --model): smooth, no triangle
#                    turns over; or paper, the paper's energy alone                 [smooth]
#   --context DIR    a folder with palate.obj and jaw.obj in the tongue's frame (mm): the mouth
#                    around the tongue in the pictures, the video and the viewer; none: without
#                                                   [the default tongue's: build/share/glossa]
#   --nj N           parallel jobs of each stage                 [2]
#   --cmd CMD        what runs them: recipes/utils/run_jobs.sh with its options, e.g.
#                    "recipes/utils/run_jobs.sh --backend slurm --mem 2G" (docs/cluster.md)  [cmd.sh's: local]
#   --chunk N        utterances per chunk of the training statistics (hmmrest --chunk-size):
#                    the models are the same bytes for any --nj up to the number of chunks, on
#                    any backend; 0: an eighth of the training set (eight chunks)  [0]
#   --stage N, --stop-stage M
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
conf=$root/recipes/mandarin/conf
steps=$root/recipes/steps
. "$root/recipes/mandarin/cmd.sh"
speaker=espeak exp="" corpus="" context="" model=smooth limit=0 iters=4 anim=2 subdivide=1 nj=2 chunk=0 stage=0 stop_stage=7
. "$root/recipes/utils/parse_options.sh"
[ $# -eq 0 ] || { echo "$0: unexpected argument $1 (see --help)" >&2; exit 2; }
case "$model" in smooth|paper) ;; *) echo "$0: --model must be smooth or paper, not '$model'" >&2; exit 2 ;; esac
case "$speaker" in espeak) : "${exp:=$root/recipes/mandarin/exp}" ;; vtl) : "${exp:=$root/recipes/mandarin/exp-vtl}" ;;
  *) echo "$0: --speaker must be espeak or vtl, not '$speaker'" >&2; exit 2 ;; esac
for v in limit iters anim subdivide nj chunk stage stop_stage; do
  [[ "${!v}" =~ ^[0-9]+$ ]] || { echo "$0: --${v//_/-} must be a non-negative integer" >&2; exit 2; }
done
[ "$nj" -ge 1 ] && [ "$iters" -ge 1 ] || { echo "$0: --nj and --iters must be at least 1" >&2; exit 2; }
mkdir -p "$exp/log"
exp=$(cd "$exp" && pwd)
[ -n "$corpus" ] || corpus=$exp/corpus
# GLOSSA_BUILD: the build tree whose programs run (the tests point it at theirs, e.g. the
# sanitizer build).
build=${GLOSSA_BUILD:-$root/build}
export GLOSSA_BUILD=$build
export PATH=$build:$PATH
tongue=$build/share/glossa
windows=(-w "$conf/win/win1" -w "$conf/win/win2" -w "$conf/win/win3")

# step NAME CMD...: runs one logged step; a failure stops the run and names the log.
step() {
  local name=$1; shift
  local log=$exp/log/$name.log
  echo "$(date +%T) $name" >&2
  if ! ( "$@" ) > "$log" 2>&1; then
    echo "$0: step '$name' failed; see $log (resume with --stage $current)" >&2
    tail -3 "$log" | sed 's/^/  | /' >&2
    exit 1
  fi
}
# jobstep NAME N LOG COMMAND...: one logged step of N jobs through $cmd (JOB in LOG and COMMAND
# is each job's number); a failed job stops the run and names its log.
jobstep() {
  local name=$1 n=$2; shift 2
  # shellcheck disable=SC2086  # $cmd is a command with its options
  step "$name" $cmd "JOB=1:$n" "$@"
}
# parts N LIST PREFIX [B]: LIST split into at most N parts PREFIX.1.. (cut at multiples of B
# lines); prints how many
parts() {
  local n=$1 list=$2 prefix=$3 multiple=${4:-1} lines
  lines=$(wc -l < "$list")
  [ "$n" -le $(( (lines + multiple - 1) / multiple )) ] || n=$(( (lines + multiple - 1) / multiple ))
  rm -f "$prefix".[0-9]*
  "$root/recipes/utils/split_scp.sh" --multiple "$multiple" "$n" "$list" "$prefix"
  echo "$n"
}
# Baum-Welch passes follow the paths within 2000 of each frame's best (glossa's forward beam):
# on these features as exact as every path, several times faster (docs/tools/hmmrest.md).
fb_beam=(-t 2000 --forward-beam)
# accumulate NAME IN OUT SCP MLF LIST FLOORS [MERGE-OPTIONS...]: one Baum-Welch pass as HERest
# does it on a cluster: --nj hmmrest -p jobs over SCP cut at multiples of --chunk, then one
# -p 0 merge that updates IN/hmmdefs into OUT (the same bytes for any --nj).
accumulate() {
  local name=$1 in=$2 out=$3 scp=$4 mlf=$5 list=$6 floors=$7 n accs=() b=$chunk
  shift 7
  mkdir -p "$out"
  [ "$b" -gt 0 ] || b=$(( ($(wc -l < "$scp") + 7) / 8 ))
  n=$(parts "$nj" "$scp" "$out/train.scp" "$b")
  jobstep "$name.acc" "$n" "$exp/log/$name.acc.JOB.log" hmmrest -A "${fb_beam[@]}" --chunk-size "$b" -p JOB -H "$in/hmmdefs" -H "$floors" \
    -S "$out/train.scp.JOB" -I "$mlf" -M "$out" "$list"
  for j in $(seq "$n"); do accs+=("$out/HER$j.acc"); done
  step "$name" hmmrest -A -m 1 -p 0 -H "$in/hmmdefs" -H "$floors" -M "$out" "$@" "$list" "${accs[@]}"
  rm -f "${accs[@]}" "$out"/train.scp.[0-9]*
}
# reestimate NAME DIR FROM SCP MLF LIST FLOORS: --iters passes DIR/FROM0 -> DIR/FROM1..N, the
# last copied to DIR/final.
reestimate() {
  local name=$1 d=$2 from=$3 scp=$4 mlf=$5 list=$6 floors=$7 i
  for i in $(seq "$iters"); do
    accumulate "$name$i" "$d/$from$((i - 1))" "$d/$from$i" "$scp" "$mlf" "$list" "$floors"
  done
  rm -rf "$d/final" && cp -r "$d/$from$iters" "$d/final"
}
in_stage() { current=$1; [ "$stage" -le "$1" ] && [ "$stop_stage" -ge "$1" ]; }
lists() { [ -s "$corpus/train.list" ] && [ -s "$corpus/test.list" ] || { echo "$0: $corpus has no train.list/test.list" >&2; exit 1; }; }

# --- 0: corpus -------------------------------------------------------------------------------
if in_stage 0; then
  if [ "$corpus" = "$exp/corpus" ]; then
    step corpus "$root/recipes/mandarin/local/make_corpus.sh" --speaker "$speaker" --nj "$nj" --cmd "$cmd" --limit "$limit" "$corpus"
  fi
  lists
fi

# --- 1: articulatory features ------------------------------------------------------------------
if in_stage 1; then
  lists
  for set in train test; do
    mkdir -p "$exp/data/$set"
    awk -v c="$corpus" '{ print $1, c "/ema/" $1 ".tsv" }' "$corpus/$set.list" > "$exp/data/$set/ema.scp"
    awk -v c="$corpus" '{ print $1, c "/lab/" $1 ".lab" }' "$corpus/$set.list" > "$exp/data/$set/labels.scp"
  done
  win_opts="${windows[*]}"
  step feats.train "$steps/make_ema_feats.sh" --corpus glossa --nj "$nj" --cmd "$cmd" --ema2feat-opts "$win_opts" \
    --lab2htk-opts --clip --stats "$exp/feats/norm.stats" --train "$exp/data/train" "$exp/feats/train"
  step feats.test "$steps/make_ema_feats.sh" --corpus glossa --nj "$nj" --cmd "$cmd" --ema2feat-opts "$win_opts" \
    --lab2htk-opts --clip --stats "$exp/feats/norm.stats" "$exp/data/test" "$exp/feats/test"
  # the reference tracks in mm, statics only, for the evaluation
  mkdir -p "$exp/feats/ref"
  n=$(parts "$nj" "$corpus/test.list" "$exp/feats/ref/test.list")
  jobstep feats.ref "$n" "$exp/log/feats.ref.JOB.log" bash -c "for id in \$(cat '$exp/feats/ref/test.list.JOB'); do
      ema2feat --corpus glossa -w '$conf/win/win1' --raw '$corpus/ema/'\$id.tsv '$exp/feats/ref/'\$id.f32 || exit 1; done"
  rm -f "$exp/feats/ref"/test.list.[0-9]*
fi

train_scp=$exp/feats/train/feats.scp train_mlf=$exp/feats/train/labels.mlf
# --- 2: monophones ---------------------------------------------------------------------------
if in_stage 2; then
  grep -v '^[#".]' "$train_mlf" | awk 'NF >= 3 { print $3 }' | sort -u > "$exp/phones"
  d=$exp/mono
  step mono.init hmminit -A -m 1 -f 0.01 -S "$train_scp" -I "$train_mlf" -M "$d/hmm0" "$exp/phones"
  reestimate mono.rest "$d" hmm "$train_scp" "$train_mlf" "$exp/phones" "$d/hmm0/vFloors"
  # state durations: where the final models put the state boundaries inside each training phone
  step mono.durations hmmdur -A -H "$d/final/hmmdefs" -S "$train_scp" -I "$train_mlf" -M "$d/dur"
fi

# --- 3: triphones ----------------------------------------------------------------------------
if in_stage 3; then
  d=$exp/tri
  mkdir -p "$d"
  step tri.lists mono2tri --ci sil,sp --skip sp -i "$d/tri.mlf" -l "$d/triphones" --phones "$exp/phones" \
    --full-list "$d/fulllist" "$train_mlf"
  { echo "CL $d/triphones"; while read -r p; do echo "TI \"T_$p\" {($p,*-$p+*,$p+*,*-$p).transP}"; done < "$exp/phones"; } > "$d/mktri.hed"
  step tri.clone hhed-cluster -H "$exp/mono/final/hmmdefs" -H "$exp/mono/hmm0/vFloors" -M "$d/hmm0" "$d/mktri.hed" "$exp/phones"
  for i in 1 2; do
    stats=(); [ "$i" -eq 2 ] && stats=(-s "$d/hmm2/stats")
    accumulate "tri.rest$i" "$d/hmm$((i - 1))" "$d/hmm$i" "$train_scp" "$d/tri.mlf" "$d/triphones" "$exp/mono/hmm0/vFloors" "${stats[@]}"
  done
  { echo "RO 50 $d/hmm2/stats"; grep '^QS' "$conf/questions.hed"
    while read -r p; do for s in 2 3 4 5 6; do echo "TB 0 \"${p}_s${s}_\" {($p,*-$p+*,$p+*,*-$p).state[$s]}"; done; done < "$exp/phones"
    echo "ST $d/trees"; echo "AU $d/fulllist"; echo "CO $d/tiedlist"; } > "$d/tree.hed"
  step tri.cluster hhed-cluster -m -H "$d/hmm2/hmmdefs" -H "$exp/mono/hmm0/vFloors" -M "$d/tied0" "$d/tree.hed" "$d/triphones"
  reestimate tri.tied "$d" tied "$train_scp" "$d/tri.mlf" "$d/tiedlist" "$exp/mono/hmm0/vFloors"
  # state durations per triphone, clustered (MDL) with trees of their own for unseen contexts
  step tri.durations hmmdur -A -H "$d/final/hmmdefs" --list "$d/tiedlist" -S "$train_scp" -I "$d/tri.mlf" -M "$d/dur"
  { echo "RO 3 $d/dur/durations.stats"; grep '^QS' "$conf/questions.hed"
    while read -r p; do echo "TB 0 \"dur_${p}_\" {($p,*-$p+*,$p+*,*-$p).state[2]}"; done < "$exp/phones"
    echo "ST $d/dur/trees"; echo "AU $d/fulllist"; echo "CO $d/dur/tiedlist"; } > "$d/dur/tree.hed"
  step tri.durations.cluster hhed-cluster -m -H "$d/dur/durations.mmf" -M "$d/dur/tied" "$d/dur/tree.hed" "$d/dur/durations.list"
fi

# --- 4: acoustic models and forced alignment of the test speech -------------------------------
if in_stage 4; then
  lists
  d=$exp/am
  mkdir -p "$d/mfc"
  for id in $(cat "$corpus/train.list" "$corpus/test.list"); do echo "$corpus/wav/$id.wav $d/mfc/$id.mfc"; done > "$d/wav2mfc.scp"
  n=$(parts "$nj" "$d/wav2mfc.scp" "$d/wav2mfc.scp")
  jobstep am.mfcc "$n" "$exp/log/am.mfcc.JOB.log" wav2feat -C "$conf/mfcc.conf" --resample -S "$d/wav2mfc.scp.JOB"
  rm -f "$d"/wav2mfc.scp.[0-9]*
  for set in train test; do
    sed "s|.*|$d/mfc/&.mfc|" "$corpus/$set.list" > "$d/$set.scp"
    step "am.labels.$set" bash -c "lab2htk --feature-dir '$d/mfc' --feature-ext mfc --clip -i '$d/$set.mlf' \
      \$(sed 's|.*|$corpus/lab/&.lab|' '$corpus/$set.list')"
  done
  step am.init hmminit -A -m 1 -f 0.01 -S "$d/train.scp" -I "$d/train.mlf" -M "$d/hmm0" "$exp/phones"
  reestimate am.rest "$d" hmm "$d/train.scp" "$d/train.mlf" "$exp/phones" "$d/hmm0/vFloors"
  n=$(parts "$nj" "$d/test.scp" "$d/test.scp")
  jobstep am.align "$n" "$exp/log/am.align.JOB.log" hmmalign -A -H "$d/final/hmmdefs" -S "$d/test.scp.JOB" --pinyin "$corpus/prompts.tsv" \
    --lexicon "$conf/lexicon" --sp sp -i "$d/aligned.JOB.mlf" "$exp/phones"
  { echo '#!MLF!#'; for j in $(seq "$n"); do tail -n +2 "$d/aligned.$j.mlf"; done; } > "$d/aligned.mlf"
  rm -f "$d"/aligned.[0-9]*.mlf "$d"/test.scp.[0-9]*
  step am.accuracy "$steps/align_accuracy.sh" "$d/test.mlf" "$d/aligned.mlf"
  cat "$exp/log/am.accuracy.log" >&2
  # the speech alone: the test speech's syllables recognised (hmmdecode on the syllable loop of
  # local/syllable_network.sh), then aligned as a given pinyin would be; the syllables' and the
  # phones' accuracies (hmmscore) against the prompts and the true labels
  step am.syllables "$root/recipes/mandarin/local/syllable_network.sh" --corpus "$corpus" "$exp/phones" "$d/syllables"
  n=$(parts "$nj" "$d/test.scp" "$d/test.scp")
  jobstep am.recognise "$n" "$exp/log/am.recognise.JOB.log" hmmdecode -A -T 1 -H "$d/final/hmmdefs" -S "$d/test.scp.JOB" \
    -w "$d/syllables/bgnet" -s 5 -p -10 -t 200 -l '*' -i "$d/recognised.JOB.syl.mlf" "$d/syllables/dict" "$exp/phones"
  { echo '#!MLF!#'; for j in $(seq "$n"); do tail -n +2 "$d/recognised.$j.syl.mlf"; done; } > "$d/recognised.syl.mlf"
  awk '/^"/ { if (id != "") print id "\t" s; id = $0; gsub(/"|.*\/|\.rec/, "", id); s = ""; next }
       /^[0-9]/ && $3 != "sil" { s = s (s == "" ? "" : " ") $3 } END { if (id != "") print id "\t" s }' "$d/recognised.syl.mlf" > "$d/recognised.tsv"
  jobstep am.realign "$n" "$exp/log/am.realign.JOB.log" hmmalign -A -H "$d/final/hmmdefs" -S "$d/test.scp.JOB" --pinyin "$d/recognised.tsv" \
    --lexicon "$conf/lexicon" --sp sp -i "$d/recognised.JOB.mlf" "$exp/phones"
  { echo '#!MLF!#'; for j in $(seq "$n"); do tail -n +2 "$d/recognised.$j.mlf"; done; } > "$d/recognised.mlf"
  rm -f "$d"/recognised.[0-9]*.mlf "$d"/recognised.[0-9]*.syl.mlf "$d"/test.scp.[0-9]*
  # (the prompts' pauses are no syllables: silences are left out of the syllables' score)
  step am.syllable.accuracy hmmscore -e '???' sil -I "$d/syllables/test.mlf" "$d/syllables/words" "$d/recognised.syl.mlf"
  step am.phone.accuracy hmmscore -I "$d/test.mlf" "$exp/phones" "$d/recognised.mlf"
  # and with no lexicon: a loop of the phones weighted by a phone bigram of the training labels
  # (HLStats -b, HBuild -n); the recognised phones and their times are the durations themselves
  loop=$d/phoneloop
  mkdir -p "$loop"
  { cat "$exp/phones"; echo '!ENTER'; echo '!EXIT'; } > "$loop/wordlist"
  { awk '{ print $1, $1 }' "$exp/phones"; echo '!ENTER []'; echo '!EXIT []'; } > "$loop/dict"
  step am.phoneloop bash -c "lab2bigram -b '$loop/bigram' '$exp/phones' '$d/train.mlf' && bigram2net -n '$loop/bigram' '$loop/wordlist' '$loop/bgnet'"
  n=$(parts "$nj" "$d/test.scp" "$d/test.scp")
  jobstep am.recognise.phones "$n" "$exp/log/am.recognise.phones.JOB.log" hmmdecode -A -T 1 -H "$d/final/hmmdefs" -S "$d/test.scp.JOB" \
    -w "$loop/bgnet" -s 5 -p -10 -t 200 -l '*' -y lab -i "$d/recognised.phones.JOB.mlf" "$loop/dict" "$exp/phones"
  { echo '#!MLF!#'; for j in $(seq "$n"); do tail -n +2 "$d/recognised.phones.$j.mlf"; done; } > "$d/recognised.phones.mlf"
  rm -f "$d"/recognised.phones.[0-9]*.mlf "$d"/test.scp.[0-9]*
  step am.phoneloop.accuracy hmmscore -I "$d/test.mlf" "$exp/phones" "$d/recognised.phones.mlf"
  # the acoustic side of joint Gaussians: each training frame's MFCCs along the articulatory
  # models' occupancies (the same utterances, in the same order as the features)
  awk -v d="$d/mfc" '{ f = $0; sub(/.*\//, "", f); sub(/\.[^.]*$/, "", f); print d "/" f ".mfc" }' "$train_scp" > "$d/joint.scp"
  step mono.joint hmmjoint -A "${fb_beam[@]}" -H "$exp/mono/final/hmmdefs" -S "$train_scp" -I "$train_mlf" --acoustic-scp "$d/joint.scp" \
    -M "$exp/mono/joint"
  step tri.joint hmmjoint -A "${fb_beam[@]}" -H "$exp/tri/final/hmmdefs" --list "$exp/tri/tiedlist" -S "$train_scp" -I "$exp/tri/tri.mlf" \
    --acoustic-scp "$d/joint.scp" -M "$exp/tri/joint"
fi

# --- 5: generation -----------------------------------------------------------------------------
if in_stage 5; then
  lists
  # label files of the test set: the forced alignment and the truth
  mkdir -p "$exp/gen/labels/aligned" "$exp/gen/labels/true"
  step gen.labels bash -c "
    awk -v d='$exp/gen/labels/aligned' '/^\"/ { f = \$0; gsub(/\"|.*\\//, \"\", f); f = d \"/\" f; next }
                                        /^#!MLF|^\\.\$/ { next } { print > f }' '$exp/am/aligned.mlf'
    for id in \$(cat '$corpus/test.list'); do lab2htk '$corpus/lab/'\$id.lab '$exp/gen/labels/true/'\$id.lab || exit 1; done"
  # and from the speech alone: the alignment of the recognised syllables, and the phone loop's phones
  mkdir -p "$exp/gen/labels/recognised" "$exp/gen/labels/phoneloop"
  step gen.labels.recognised awk -v d="$exp/gen/labels/recognised" '/^"/ { f = $0; gsub(/"|.*\//, "", f); f = d "/" f; next }
                                        /^#!MLF|^\.$/ { next } { print > f }' "$exp/am/recognised.mlf"
  step gen.labels.phoneloop awk -v d="$exp/gen/labels/phoneloop" '/^"/ { f = $0; gsub(/"|.*\//, "", f); f = d "/" f; next }
                                        /^#!MLF|^\.$/ { next } { print > f }' "$exp/am/recognised.phones.mlf"
  for sys in mono tri; do
    hmm_opts=(-H "$exp/$sys/final/hmmdefs")
    durs=(--dur-mmf "$exp/$sys/dur/durations.mmf")
    if [ "$sys" = tri ]; then
      hmm_opts+=(--triphones --tree "$exp/tri/trees" --list "$exp/tri/tiedlist")
      durs=(--dur-mmf "$exp/tri/dur/tied/durations.mmf" --dur-tree "$exp/tri/dur/trees" --dur-list "$exp/tri/dur/tiedlist")
    fi
    for dur in aligned true recognised phoneloop; do
      # gen/SYS.DUR: states by the duration models (the default); gen/SYS.DUR.prop: in proportion
      for split in durations proportional; do
        case $dur in recognised|phoneloop) [ "$split" = proportional ] && continue ;; esac
        out=$exp/gen/$sys.$dur
        [ "$split" = proportional ] && out=$out.prop
        mkdir -p "$out"
        n=$(parts "$nj" "$corpus/test.list" "$out/test.list")
        jobstep "gen.$sys.$dur.$split" "$n" "$exp/log/gen.$sys.$dur.$split.JOB.log" bash -c "for id in \$(cat '$out/test.list.JOB'); do
            mlpg ${hmm_opts[*]} ${durs[*]} --split $split ${windows[*]} -o '$out/'\$id.norm.f32 '$exp/gen/labels/$dur/'\$id.lab || exit 1
            '$root/recipes/mandarin/local/denormalise.sh' '$exp/feats/norm.stats' < '$out/'\$id.norm.f32 > '$out/'\$id.f32 || exit 1
          done"
        rm -f "$out"/test.list.[0-9]*
      done
    done
    # gen/SYS.DUR.joint: aligned (or recognised) durations, each frame's Gaussian conditioned on its MFCCs
    for dur in aligned recognised phoneloop; do
      out=$exp/gen/$sys.$dur.joint
      mkdir -p "$out"
      n=$(parts "$nj" "$corpus/test.list" "$out/test.list")
      jobstep "gen.$sys.$dur.joint" "$n" "$exp/log/gen.$sys.$dur.joint.JOB.log" bash -c "for id in \$(cat '$out/test.list.JOB'); do
          mlpg ${hmm_opts[*]} ${durs[*]} --joint '$exp/$sys/joint/joint' --acoustic '$exp/am/mfc/'\$id.mfc ${windows[*]} \
            -o '$out/'\$id.norm.f32 '$exp/gen/labels/$dur/'\$id.lab || exit 1
          '$root/recipes/mandarin/local/denormalise.sh' '$exp/feats/norm.stats' < '$out/'\$id.norm.f32 > '$out/'\$id.f32 || exit 1
        done"
      rm -f "$out"/test.list.[0-9]*
    done
    # gen/SYS.text: from the prompt's pinyin alone, durations predicted by the duration models;
    # warped onto the true timing to be compared (local/warp_to_labels.sh, which also writes the
    # duration error)
    out=$exp/gen/$sys.text
    mkdir -p "$out"
    n=$(parts "$nj" "$corpus/test.list" "$out/test.list")
    jobstep "gen.$sys.text" "$n" "$exp/log/gen.$sys.text.JOB.log" bash -c "for id in \$(cat '$out/test.list.JOB'); do
        pinyin=\$(awk -F'\t' -v id=\$id '\$1 == id { print \$NF }' '$corpus/prompts.tsv')
        mlpg ${hmm_opts[*]} ${durs[*]} ${windows[*]} --pinyin \"\$pinyin\" --lexicon '$conf/lexicon' --state-labels '$out/'\$id.states \
          -o '$out/'\$id.pred.norm.f32 || exit 1
        '$root/recipes/mandarin/local/denormalise.sh' '$exp/feats/norm.stats' < '$out/'\$id.pred.norm.f32 > '$out/'\$id.pred.f32 || exit 1
        '$root/recipes/mandarin/local/warp_to_labels.sh' 6 '$out/'\$id.pred.f32 '$out/'\$id.states '$exp/gen/labels/true/'\$id.lab \
          '$out/'\$id.durations > '$out/'\$id.f32 || exit 1
      done"
    rm -f "$out"/test.list.[0-9]*
  done
fi

# --- 6: evaluation -----------------------------------------------------------------------------
if in_stage 6; then
  step evaluate "$root/recipes/mandarin/local/table1.sh" --corpus "$corpus" --exp "$exp"
  cat "$exp/results.md"
fi

# --- 7: animation ------------------------------------------------------------------------------
if in_stage 7; then
  lists
  # the mouth around the tongue (its palate and jaw, in its frame) in every picture and the viewer
  [ -n "$context" ] || context=$tongue
  context_opts=()
  if [ "$context" != none ]; then
    for m in palate jaw; do
      [ -s "$context/$m.obj" ] || { echo "$0: --context: no $context/$m.obj" >&2; exit 1; }
    done
    context_opts=(--context "$context/palate.obj" --context "$context/jaw.obj")
  fi
  context_args=""
  [ ${#context_opts[@]} -eq 0 ] || context_args=$(printf ' %q' "${context_opts[@]}")
  head -n "$anim" "$corpus/test.list" > "$exp/anim.list"
  read -r -a mean < <(awk '!/^#/ && NF == 3 { printf "%s ", $2 } END { print "" }' "$exp/feats/norm.stats")
  # one job a sentence (animate.sh renders it too): JOB is its line in anim.list
  jobstep anim "$(wc -l < "$exp/anim.list")" "$exp/log/anim.JOB.log" bash -c "id=\$(sed -n JOBp '$exp/anim.list')
    '$root/recipes/mandarin/local/animate.sh' --tongue '$tongue' --ref '${mean[*]:0:6}' --wav '$corpus/wav/'\$id.wav \
      --reference '$exp/feats/ref/'\$id.f32 --prediction '$exp/gen/tri.aligned/'\$id.f32 --subdivide $subdivide --model $model$context_args --out '$exp/anim/'\$id"
  echo "$0: animations in $exp/anim/ ($(cat "$exp/anim.list" | tr '\n' ' '))" >&2
  # the browser viewer's bundle of the first animated sentence
  id=$(head -1 "$exp/anim.list")
  synthetic=()
  grep -qs SYNTHETIC "$corpus/README.md" && synthetic=(--synthetic)
  step "viewer.$id" "$steps/make_viewer_bundle.sh" --mesh "$tongue/tongue.off" --keys "$tongue/tongue.keys" \
    --trajectory "$exp/gen/tri.aligned/$id.f32" --registration "$exp/anim/$id/registration" \
    --reference "$exp/feats/ref/$id.f32" --wav "$corpus/wav/$id.wav" --title "$id (triphones, aligned durations)" \
    --subdivide "$subdivide" --model "$model" "${synthetic[@]}" "${context_opts[@]}" "$exp/viewer/$id"
  echo "$0: to watch $id with its sound: python3 -m http.server -d $exp/viewer/$id 8000, then open http://localhost:8000/" >&2
fi
echo "$0: done; results in $exp/results.md" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
