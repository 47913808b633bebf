#!/usr/bin/env bash
# Table 1 of the paper from a run: RMS error (mm) and correlation of the predicted tongue
# sensors against the reference, per channel and on average, monophone against triphone;
# durations from the forced alignment of the speech (the paper's setting) and, to compare,
# from the true labels; each phone's frames shared among its states by the state-duration
# models and, to compare, in proportion; and each state's Gaussian conditioned on the test
# speech's MFCCs (joint acoustic-articulatory states); from the speech alone, the recognised
# syllables aligned, and the phones of a phone loop; and from the text alone, durations predicted. Writes EXP/results.tsv,
# EXP/durations.tsv and EXP/results.md.
#
#   recipes/mandarin/local/table1.sh --corpus DIR --exp DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
corpus="" exp=""
. "$root/recipes/utils/parse_options.sh"
[ -n "$corpus" ] && [ -n "$exp" ] || { sed -n '7p' "$0" >&2; exit 2; }
ids=$(cat "$corpus/test.list")
{
  printf 'system\tdurations\tchannel\trms_mm\tcorrelation\tframes\tsplit\n'
  for sys in mono tri; do for dur in aligned true text recognised phoneloop; do for split in durations proportional joint; do
    gen=$exp/gen/$sys.$dur
    [ "$dur" = text ] && [ "$split" != durations ] && continue
    case $dur in recognised|phoneloop) [ "$split" = proportional ] && continue ;; esac
    [ "$split" = proportional ] && gen=$gen.prop
    if [ "$split" = joint ]; then [ "$dur" = true ] && continue; [ "$dur" = text ] && continue; gen=$gen.joint; fi
    SYS=$sys DUR=$dur SPLIT=$split perl -e '
      my ($ref, $gen, @ids) = @ARGV; my @ch = qw(T1x T1y T2x T2y T3x T3y); my (@se, @sx, @sy, @sxx, @syy, @sxy); my $n = 0;
      for my $id (@ids) {
        local $/; open R, "$ref/$id.f32" or die "$ref/$id.f32: $!\n"; binmode R; my @r = unpack("f*", <R>);
        open G, "$gen/$id.f32" or die "$gen/$id.f32: $!\n"; binmode G; my @g = unpack("f*", <G>);
        my $t = @r < @g ? @r / 6 : @g / 6;
        for my $i (0 .. $t - 1) { for my $c (0 .. 5) { my ($x, $y) = ($g[6 * $i + $c], $r[6 * $i + $c]);
          $se[$c] += ($x - $y) ** 2; $sx[$c] += $x; $sy[$c] += $y; $sxx[$c] += $x * $x; $syy[$c] += $y * $y; $sxy[$c] += $x * $y } }
        $n += $t }
      die "no frames\n" unless $n;
      my ($ra, $ca) = (0, 0);
      for my $c (0 .. 5) { my $rms = sqrt($se[$c] / $n);
        my $cov = $sxy[$c] / $n - $sx[$c] * $sy[$c] / $n / $n; my $vx = $sxx[$c] / $n - ($sx[$c] / $n) ** 2; my $vy = $syy[$c] / $n - ($sy[$c] / $n) ** 2;
        my $r = $vx > 0 && $vy > 0 ? $cov / sqrt($vx * $vy) : 0; $ra += $rms / 6; $ca += $r / 6;
        printf "%s\t%s\t%s\t%.3f\t%.3f\t%d\t%s\n", $ENV{SYS}, $ENV{DUR}, $ch[$c], $rms, $r, $n, $ENV{SPLIT} }
      printf "%s\t%s\tAverage\t%.3f\t%.3f\t%d\t%s\n", $ENV{SYS}, $ENV{DUR}, $ra, $ca, $n, $ENV{SPLIT}' "$exp/feats/ref" "$gen" $ids
  done; done; done
} > "$exp/results.tsv"
# the duration error of the text-only route: RMS over the test phones of predicted - true (ms)
{
  printf 'system\tphones\trms_ms\tmean_true_ms\n'
  for sys in mono tri; do
    cat "$exp/gen/$sys.text/"*.durations | awk -F'\t' -v s=$sys '{ n++; e += ($3 - $2) ^ 2; t += $2 }
      END { printf "%s\t%d\t%.1f\t%.1f\n", s, n, sqrt(e / n), t / n }'
  done
} > "$exp/durations.tsv"

# The Markdown table, laid out like Table 1, the paper's numbers beside ours.
synthetic="$corpus (as given)"
if [ -f "$corpus/README.md" ] && grep -q SYNTHETIC "$corpus/README.md"; then
  if grep -q VocalTractLab "$corpus/README.md"; then
    synthetic="the VocalTractLab speaker (SYNTHETIC: speech and tongue of one simulated vocal tract; docs/corpus.md)"
  else
    synthetic="the virtual speaker (SYNTHETIC: espeak-ng speech, emasynth tongue tracks; docs/corpus.md)"
  fi
fi
# the speech-alone route's accuracies, as hmmscore (HResults) gives them
accuracy() { sed -n 's/^WORD: %Corr=\([0-9.]*\), Acc=\([-0-9.]*\) .*/\1 \2/p' "$exp/log/am.$1.accuracy.log" 2> /dev/null || true; }
read -r syl_corr syl_acc < <(accuracy syllable; echo)
read -r phone_corr phone_acc < <(accuracy phone; echo)
read -r loop_corr loop_acc < <(accuracy phoneloop; echo)
awk -F'\t' -v corpus="$synthetic" -v ntest="$(wc -l < "$corpus/test.list")" -v ntrain="$(wc -l < "$corpus/train.list")" \
  -v syl="${syl_corr:-?}% correct, ${syl_acc:-?}% accurate" -v phone="${phone_corr:-?}% correct, ${phone_acc:-?}% accurate" \
  -v loop="${loop_corr:-?}% correct, ${loop_acc:-?}% accurate" '
  FILENAME ~ /results.tsv$/ && FNR > 1 && $7 == "durations" { rms[$1, $2, $3] = $4; cor[$1, $2, $3] = $5; if ($2 == "aligned") frames = $6 }
  FILENAME ~ /results.tsv$/ && FNR > 1 && $7 == "proportional" { prop[$1, $2, $3] = $4 }
  FILENAME ~ /results.tsv$/ && FNR > 1 && $7 == "joint" { joint[$1, $2, $3] = $4; jcor[$1, $2, $3] = $5 }
  FILENAME ~ /durations.tsv$/ && FNR > 1 { durms[$1] = $3; durn = $2; durmean = $4 }
  END {
    split("T1x T1y T2x T2y T3x T3y Average", ch, " ")
    split("2.56 2.47 2.61 2.32 2.41 3.11 2.58", pm, " "); split("2.06 1.91 1.88 2.02 2.12 2.41 2.06", pt, " ")
    print "# Table 1: RMS error of predicted articulatory movements (mm)"
    print ""
    print "Corpus: " corpus ", " ntrain " sentences to train, " ntest " to test (" frames " test frames at 200 Hz)."
    print "The paper used 380 recorded Mandarin sentences of a real speaker; its numbers are beside ours"
    print "for the layout, not as a target: our tongue tracks are synthetic."
    print ""
    print "Durations from the forced alignment of the test speech (hmmalign), as in the paper:"
    print ""
    print "| channel | monophone HMM | triphone HMM | paper: monophone | paper: triphone | corr. mono | corr. tri |"
    print "|---|---|---|---|---|---|---|"
    for (i = 1; i <= 7; i++) printf "| %s | %s | %s | %s | %s | %s | %s |\n", ch[i], rms["mono", "aligned", ch[i]], rms["tri", "aligned", ch[i]], pm[i], pt[i], cor["mono", "aligned", ch[i]], cor["tri", "aligned", ch[i]]
    print ""
    print "Durations from the true labels (no alignment error):"
    print ""
    print "| channel | monophone HMM | triphone HMM | corr. mono | corr. tri |"
    print "|---|---|---|---|---|"
    for (i = 1; i <= 7; i++) printf "| %s | %s | %s | %s | %s |\n", ch[i], rms["mono", "true", ch[i]], rms["tri", "true", ch[i]], cor["mono", "true", ch[i]], cor["tri", "true", ch[i]]
    print ""
    print "Where the states of each phone begin and end. The phone boundaries are known (from the alignment"
    print "or the labels), but which of its five states, and so which Gaussian, each frame gets inside a phone"
    print "is decided by a rule. Above, the state-duration models (hmmdur; clustered for triphones) share the"
    print "frames as they make most likely; here the same runs with the frames shared in proportion to each"
    print "state'"'"'s expected duration 1/(1 - a_ii). Average RMS (mm):"
    print ""
    print "| phone durations | state split | monophone HMM | triphone HMM |"
    print "|---|---|---|---|"
    for (d = 1; d <= 2; d++) {
      dur = d == 1 ? "aligned" : "true"
      printf "| %s | duration models | %s | %s |\n", dur, rms["mono", dur, "Average"], rms["tri", dur, "Average"]
      printf "| %s | proportional | %s | %s |\n", dur, prop["mono", dur, "Average"], prop["tri", dur, "Average"]
    }
    print ""
    print "Beyond the paper, the speech itself drives the tongue: each state holds a joint Gaussian of the"
    print "articulatory features and the MFCCs (hmmjoint), and each frame'"'"'s articulatory Gaussian is"
    print "conditioned on that frame of the test speech (mlpg --joint --acoustic); durations from the"
    print "alignment. RMS (mm), alignment only against conditioned on the acoustics:"
    print ""
    print "| channel | monophone | monophone + acoustics | triphone | triphone + acoustics | corr. tri + acoustics |"
    print "|---|---|---|---|---|---|"
    for (i = 1; i <= 7; i++) printf "| %s | %s | %s | %s | %s | %s |\n", ch[i], rms["mono", "aligned", ch[i]], joint["mono", "aligned", ch[i]], rms["tri", "aligned", ch[i]], joint["tri", "aligned", ch[i]], jcor["tri", "aligned", ch[i]]
    print ""
    print "For scale, not as a target (the real EMA of another speaker and language): Ling et al. (2010),"
    print "HMMs and MLPG as here, give 1.945 mm from text alone, 1.076 mm from the acoustics alone and"
    print "0.90 mm from text and acoustics together."
    print ""
    print "From the speech alone: no text. The test speech'"'"'s syllables are recognised (hmmdecode: the"
    print "acoustic models on a loop of the lexicon'"'"'s syllables, weighted by a syllable bigram of the"
    print "training prompts), then aligned as a given pinyin would be, and the tongue generated from those"
    print "phones and times; + acoustics conditions each frame on the speech as above. Recognised"
    print "syllables: " syl " (silences aside); phones, aligned: " phone " (hmmscore against the prompts and the true labels). RMS (mm):"
    print ""
    print "| channel | mono: aligned | mono: speech alone | mono: speech alone + acoustics | tri: aligned | tri: speech alone | tri: speech alone + acoustics | corr. tri: speech alone |"
    print "|---|---|---|---|---|---|---|---|"
    for (i = 1; i <= 7; i++) printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", ch[i], rms["mono", "aligned", ch[i]], rms["mono", "recognised", ch[i]], joint["mono", "recognised", ch[i]], rms["tri", "aligned", ch[i]], rms["tri", "recognised", ch[i]], joint["tri", "recognised", ch[i]], cor["tri", "recognised", ch[i]]
    print ""
    print "From the speech alone with no lexicon either: a loop of the phones, weighted by a phone bigram"
    print "of the training labels (hmmdecode on lab2bigram + bigram2net, HLStats -b + HBuild -n); the"
    print "recognised phones and their times are the durations. Recognised phones: " loop " (hmmscore"
    print "against the true labels). RMS (mm):"
    print ""
    print "| channel | mono: syllable loop | mono: phone loop | mono: phone loop + acoustics | tri: syllable loop | tri: phone loop | tri: phone loop + acoustics | corr. tri: phone loop |"
    print "|---|---|---|---|---|---|---|---|"
    for (i = 1; i <= 7; i++) printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", ch[i], rms["mono", "recognised", ch[i]], rms["mono", "phoneloop", ch[i]], joint["mono", "phoneloop", ch[i]], rms["tri", "recognised", ch[i]], rms["tri", "phoneloop", ch[i]], joint["tri", "phoneloop", ch[i]], cor["tri", "phoneloop", ch[i]]
    print ""
    print "From text alone: no speech, the prompt'"'"'s pinyin through the lexicon, every state'"'"'s duration"
    print "predicted by the duration models (mlpg --pinyin; clustered duration trees for triphones). To"
    print "be compared with the recording frame by frame, each predicted phone is stretched onto its"
    print "true frames (local/warp_to_labels.sh); the duration error itself is below. RMS (mm):"
    print ""
    print "| channel | mono: aligned | mono: true | mono: text | tri: aligned | tri: true | tri: text | corr. tri: text |"
    print "|---|---|---|---|---|---|---|---|"
    for (i = 1; i <= 7; i++) printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", ch[i], rms["mono", "aligned", ch[i]], rms["mono", "true", ch[i]], rms["mono", "text", ch[i]], rms["tri", "aligned", ch[i]], rms["tri", "true", ch[i]], rms["tri", "text", ch[i]], cor["tri", "text", ch[i]]
    print ""
    printf "Duration error of the %d test phones (true mean %s ms): RMS %s ms with monophone duration models, %s ms with triphone ones. The gap between text-only and aligned durations, triphones: %+.3f mm.\n", durn, durmean, durms["mono"], durms["tri"], rms["tri", "text", "Average"] - rms["tri", "aligned", "Average"]
  }' "$exp/results.tsv" "$exp/durations.tsv" > "$exp/results.md"
# SPDX-License-Identifier: GPL-3.0-or-later
