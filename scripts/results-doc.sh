#!/usr/bin/env bash
# docs/results.md from runs of recipes/mandarin/run.sh: Table 1, the alignment accuracy, the
# run's time and size, and the pictures of the first animated sentence (copied to docs/img/);
# with a second run on the VocalTractLab speaker, its Table 1 beside, and what the two differ in.
#
#   scripts/results-doc.sh EXP [SECONDS [VTL-EXP [VTL-SECONDS]]]
#   e.g. after: time make demo; time recipes/mandarin/run.sh --speaker vtl
#     ->  scripts/results-doc.sh exp/demo 610 recipes/mandarin/exp-vtl 700
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 1 ] || { sed -n '6p' "$0" >&2; exit 2; }
exp=$1 secs=${2:-} vtl=${3:-} vtl_secs=${4:-}
for e in "$exp" ${vtl:+"$vtl"}; do
  [ -s "$e/results.md" ] || { echo "$0: $e/results.md: missing (run the recipe first)" >&2; exit 1; }
done
# avg EXP SYSTEM DURATIONS SPLIT -> the average RMS of that row family
avg() { awk -F'\t' -v s="$2" -v d="$3" -v p="$4" '$1 == s && $2 == d && $7 == p && $3 == "Average" { print $4 }' "$1/results.tsv"; }
# gain A B -> how much lower B is than A, in %
gain() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", 100 * (a - b) / a }'; }
id=$(head -1 "$exp/anim.list")
mkdir -p "$root/docs/img"
for f in profile volume tracks; do cp "$exp/anim/$id/$f.png" "$root/docs/img/results-$f.png"; done
{
  echo "# Results of the Mandarin recipe"
  echo
  echo "Made by \`scripts/results-doc.sh\` from a run of \`recipes/mandarin/run.sh\` (\`make demo\`) on"
  echo "$(date -u +%Y-%m-%d), $(nproc) cores${secs:+, $secs s wall time}, $(du -sm "$exp" | cut -f1) MB written."
  echo "**The corpus is synthetic** (the virtual speaker, [corpus.md](corpus.md)): these numbers say"
  echo "how well the toolchain recovers tongue movements that a known model generated, not how well"
  echo "it predicts a person's tongue."
  echo
  sed 's/^# /## /' "$exp/results.md"
  echo
  echo "## Forced alignment of the test speech"
  echo
  echo "    $(cat "$exp/log/am.accuracy.log")"
  echo
  echo "## Animation of $id (triphones, durations from the alignment)"
  echo
  echo "Profile view at four moments (the paper's Fig. 3), deformed by tdeform's smooth model (no"
  echo "triangle turns over: [tdeform.md](tools/tdeform.md#the-smooth-model-a-tongue-that-never-folds));"
  echo "the black dots are the key vertices, and"
  echo "the grey lines the same speaker's palate (with the upper teeth and the pharyngeal wall) and"
  echo "jaw cut at the midsagittal plane. The tongue is drawn whole (every edge, seen from the side),"
  echo "the mouth only at the midline; the deformation does not know the mouth, so nothing keeps the"
  echo "tongue out of it:"
  echo
  echo "![profile](img/results-profile.png)"
  echo
  echo "Without and with volume preservation, at the frame where they differ most (Fig. 4; the paper's"
  echo "model against the smooth one is in [tdeform.md](tools/tdeform.md#the-smooth-model-a-tongue-that-never-folds)):"
  echo
  echo "![volume](img/results-volume.png)"
  echo
  echo "Predicted (red) against reference (black) sensor tracks:"
  echo
  echo "![tracks](img/results-tracks.png)"
  echo
  echo "The video with the sentence's sound is \`$exp/anim/$id/tongue.mp4\` after a run."
  if [ -n "$vtl" ]; then
    echo
    echo "# The VocalTractLab speaker"
    echo
    echo "The same experiment on the second virtual speaker (\`recipes/mandarin/run.sh --speaker vtl\`;"
    echo "$(nproc) cores${vtl_secs:+, $vtl_secs s wall time after its corpus was made}, $(du -sm "$vtl" | cut -f1) MB written): the same"
    echo "prompts with the same phones at the same times, but speech and tongue both come from"
    echo "VocalTractLab's simulated vocal tract ([corpus.md](corpus.md)). **It is synthetic too.**"
    echo
    sed 's/^# /## /' "$vtl/results.md"
    echo
    vid=$(head -1 "$vtl/anim.list")
    cp "$vtl/anim/$vid/tracks.png" "$root/docs/img/results-vtl-tracks.png"
    echo "Predicted (red) against reference (black) sensor tracks of $vid (triphones, durations from"
    echo "the alignment):"
    echo
    echo "![tracks of the VocalTractLab speaker](img/results-vtl-tracks.png)"
    echo
    echo "## Forced alignment of its test speech"
    echo
    echo "    $(cat "$vtl/log/am.accuracy.log")"
    echo
    echo "## What the two speakers tell apart"
    echo
    em=$(avg "$exp" mono aligned durations) et=$(avg "$exp" tri aligned durations) ej=$(avg "$exp" tri aligned joint)
    vm=$(avg "$vtl" mono aligned durations) vt=$(avg "$vtl" tri aligned durations) vj=$(avg "$vtl" tri aligned joint)
    etr=$(avg "$exp" tri true durations) vtr=$(avg "$vtl" tri true durations)
    etx=$(avg "$exp" tri text durations) vtx=$(avg "$vtl" tri text durations)
    # within ACCURACY-LOG -> the share of boundaries within 20 ms
    within() { sed -n 's/^boundaries within 20 ms: \([0-9.]* %\).*/\1/p' "$1"; }
    echo "Average RMS (mm); the first five columns with durations from the alignment:"
    echo
    echo "| speaker | monophone | triphone | triphone gain | triphone + acoustics | acoustic gain | boundaries within 20 ms | triphone, true durations | triphone, text |"
    echo "|---|---|---|---|---|---|---|---|---|"
    echo "| espeak-ng + emasynth | $em | $et | $(gain "$em" "$et") % | $ej | $(gain "$et" "$ej") % | $(within "$exp/log/am.accuracy.log") | $etr | $etx |"
    echo "| VocalTractLab | $vm | $vt | $(gain "$vm" "$vt") % | $vj | $(gain "$vt" "$vj") % | $(within "$vtl/log/am.accuracy.log") | $vtr | $vtx |"
    echo "| the paper's real speaker | 2.58 | 2.06 | 20.2 % | | | | | |"
    echo
    echo "On the first speaker the tongue tracks are generated from the phone labels alone (emasynth),"
    echo "and the speech (espeak-ng) is made from the same labels by another program: the speech says"
    echo "nothing about the tongue that the phones and their times do not, so what the acoustics add"
    echo "there is what the alignment already knew."
    echo
    echo "On the VocalTractLab speaker one tract makes both:"
    echo "its gestures overlap and its tongue moves by its own dynamics, and the spectrum is that"
    echo "tongue's. The triphone gain measures how much context-dependent coarticulation the tracks"
    echo "hold; the acoustic gain how much of the tongue the speech carries beyond its phones."
    echo
    echo "The alignment is harder on the VocalTractLab speech (fewer boundaries within 20 ms), so"
    echo "there the aligned durations cost more against the true ones. The text-only rows are"
    echo "stretched onto the true phone boundaries to be compared frame by frame, so they are to be"
    echo "read against the true-duration rows (what the duration models' split inside each phone"
    echo "costs); their timing error is the duration RMS under each Table 1, nearly the same on both"
    echo "speakers, because both say each phone at the same times."
  fi
} > "$root/docs/results.md"
echo "$0: wrote docs/results.md" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
