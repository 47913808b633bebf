#!/usr/bin/env bash
# Install the Debian packages glossa builds, tests and benchmarks with.
# Idempotent: asks apt only for what is missing, and prints nothing when all is there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libcgal-dev libopenmesh-dev      # numerics and meshes
  libsndfile1-dev libsamplerate0-dev libmatio-dev # audio, resampling, MATLAB files
  libespeak-ng-dev espeak-ng-data                 # the virtual speaker's voice
  libfftw3-dev                                    # FFTs of the MFCC front end
  libcli11-dev                                    # option parsing
  googletest libgtest-dev                         # C++ unit tests
  bats bats-support bats-assert                   # program tests
  sptk                                            # reference tools for tests and benchmarks
  libhtsengine-dev                                # hts_engine API 1.10: reads the voices htsvoice exports, in tests
  python3-numpy                                   # the HTK interchange corpus (make_train_bench.py) in tests and benchmarks
  python3-dev pybind11-dev python3-pytest         # the Python module and its tests
  python3-venv samplerate-programs                # the VocalTractLab speaker's venv, and libsamplerate's resampler
  slurm-wlm munge                                 # a one-node Slurm for the cluster tests
  bc perl curl time                               # arithmetic, binary and HTTP helpers, peak memory in tests and benchmarks
  gnuplot-nox ffmpeg                              # plots and the tongue video in docs and recipes
  chromium                                        # the viewer's tests, in a real browser
  clang libclang-rt-14-dev                        # libFuzzer and its sanitizers (make fuzz)
  clang-format-14                                 # the C++ layout (make format-check)
)
# The viewer's npm packages need node and npm; Debian's unless a newer node is already there.
command -v npm >/dev/null || packages+=(nodejs npm)

# A one-node Grid Engine for the cluster tests. Its packages need a mailx: mailutils is installed
# first, or apt pulls in exim4, whose set-up fails on machines without an init system; and its
# cell is made at install from the answers preseeded here (this host as the master).
grid_engine=(gridengine-master gridengine-exec gridengine-client)

missing_of() {
  local p status
  for p in "$@"; do
    status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
    [ "$status" = installed ] || echo "$p"
  done
}
mapfile -t missing < <(missing_of "${packages[@]}")
mapfile -t missing_ge < <(missing_of mailutils "${grid_engine[@]}")
[ ${#missing[@]} -eq 0 ] && [ ${#missing_ge[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if [ ${#missing_ge[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing_ge[*]}" >&2
  $sudo apt-get install -y -qq --no-install-recommends mailutils >/dev/null
  for p in gridengine-common gridengine-client gridengine-master; do
    printf '%s shared/gridengineconfig boolean true\n%s shared/gridenginecell string default\n%s shared/gridenginemaster string %s\n' \
      "$p" "$p" "$p" "$(hostname)"
  done | $sudo debconf-set-selections
  $sudo apt-get install -y -qq --no-install-recommends "${grid_engine[@]}" >/dev/null 2>&1 ||
    { echo "install-deps: Grid Engine did not install (apt-get install ${grid_engine[*]})" >&2; exit 1; }
fi
# SPDX-License-Identifier: GPL-3.0-or-later
