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

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = installed ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
# SPDX-License-Identifier: GPL-3.0-or-later
