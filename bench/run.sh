#!/usr/bin/env bash
# make bench: glossa against the reference tools Debian ships, on the same input, as ratios.
# Times are the best of N runs of whole commands (the machines are shared and noisy).
set -euo pipefail
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
export PATH="$(cd "$build" && pwd):$(cd "$build" && pwd)/tests:/usr/libexec/sptk/bin:$PATH"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for b in "$here"/*.bench; do
  # shellcheck source=/dev/null
  WORK="$work" source "$b"
done
