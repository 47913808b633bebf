#!/usr/bin/env bash
# docs/results.md from a run of recipes/mandarin/run.sh: Table 1, the alignment accuracy, the
# run's time and size, and the pictures of the first animated sentence (copied to docs/img/).
#
#   scripts/results-doc.sh EXP [SECONDS]      # e.g. after: time make demo  ->  scripts/results-doc.sh exp/demo 610
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 1 ] || { sed -n '5p' "$0" >&2; exit 2; }
exp=$1 secs=${2:-}
[ -s "$exp/results.md" ] || { echo "$0: $exp/results.md: missing (run the recipe first)" >&2; exit 1; }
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
  echo "Profile view at four moments (the paper's Fig. 3); the black dots are the key vertices:"
  echo
  echo "![profile](img/results-profile.png)"
  echo
  echo "Without and with volume preservation, at the frame where they differ most (Fig. 4):"
  echo
  echo "![volume](img/results-volume.png)"
  echo
  echo "Predicted (red) against reference (black) sensor tracks:"
  echo
  echo "![tracks](img/results-tracks.png)"
  echo
  echo "The video with the sentence's sound is \`$exp/anim/$id/tongue.mp4\` after a run."
} > "$root/docs/results.md"
echo "$0: wrote docs/results.md" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
