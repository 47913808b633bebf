#!/usr/bin/env bash
# scripts/wheel-check.sh WHEEL [CHROOT] — the repaired wheel (make wheel) on a machine that has
# none of glossa's libraries: a minimal Debian 12 (debootstrap --variant=minbase, with python3,
# python3-venv and python3-pip only) in CHROOT (default /tmp/glossa-wheel-chroot, made once and
# kept), the wheel installed into a fresh venv there, then every library the module links at
# work on the shared recordings (ema2feat: libsamplerate, matio; wav2feat: libsndfile, FFTW;
# MMFs and MLPG; the deformable tongue and the loft: CGAL). Needs root and the Debian and PyPI
# mirrors; not part of make test.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 WHEEL [CHROOT]" >&2; exit 2; }
wheel=$(readlink -f "$1")
root=${2:-/tmp/glossa-wheel-chroot}
src=$(cd "$(dirname "$0")/.." && pwd)
data="$src/../shared/data"
[ -f "$wheel" ] || { echo "wheel-check: no wheel $wheel" >&2; exit 1; }
[ "$(id -u)" = 0 ] || { echo "wheel-check: needs root (debootstrap, chroot)" >&2; exit 1; }
if ! [ -x "$root/usr/bin/python3" ]; then
  command -v debootstrap >/dev/null || apt-get install -y -q debootstrap >/dev/null
  debootstrap --variant=minbase --include=python3,python3-venv,python3-pip bookworm "$root" http://deb.debian.org/debian >/dev/null
fi
# this machine's certificates and pip settings (a proxy's CA), so pip reaches PyPI from inside
mkdir -p "$root/etc/ssl/certs" "$root/work"
cp /etc/ssl/certs/ca-certificates.crt "$root/etc/ssl/certs/"
[ -f /etc/pip.conf ] && cp /etc/pip.conf "$root/etc/pip.conf"
mountpoint -q "$root/proc" || mount -t proc proc "$root/proc"
mountpoint -q "$root/dev" || mount --bind /dev "$root/dev"
trap 'umount "$root/proc" "$root/dev" 2>/dev/null || true' EXIT
rm -rf "$root/work/venv" "$root/work/data"
cp "$wheel" "$root/work/"
mkdir -p "$root/work/data"
cp "$data"/ema/haskins/F01_B01_S01_R01_N.* "$data"/ema/mocha/fsew0_001.* "$root/work/data/"
cp "$src/data/tongue/badin_tongue.contours" "$root/work/data/"
# what is there besides python: none of the libraries the module needs
for lib in libCGAL libgmp libmpfr libsndfile libfftw3 libsamplerate libmatio libespeak-ng; do
  if chroot "$root" /bin/sh -c "ls /usr/lib/x86_64-linux-gnu/$lib*.so* >/dev/null 2>&1"; then echo "wheel-check: $lib is in the chroot: $(chroot "$root" /bin/sh -c "ls /usr/lib/x86_64-linux-gnu/$lib*")"; fi
done
chroot "$root" /bin/sh -c "python3 -m venv /work/venv && /work/venv/bin/pip install -q /work/$(basename "$wheel")" 2>&1 | grep -v "find-links\|/opt/wheels" || true
chroot "$root" /work/venv/bin/python - <<'PY'
import glossa, numpy as np
print("glossa", glossa.__version__, glossa.revision)
f = glossa.ema2feat("/work/data/F01_B01_S01_R01_N.tsv", corpus="haskins")
print("ema2feat:", f.data.shape)
m = glossa.wav2feat("/work/data/F01_B01_S01_R01_N.wav", config={"TARGETKIND": "MFCC_0", "TARGETRATE": 100000.0, "WINDOWSIZE": 250000.0})
print("wav2feat:", m.data.shape)
x = f.data[:, :6].astype(np.float64)
traj = glossa.mlpg(np.hstack([x, np.zeros_like(x), np.zeros_like(x)]), np.ones((len(x), 18)))
print("mlpg:", traj.shape, float(np.abs(traj - x).max()))
t = glossa.default_tongue()
d = glossa.TongueDeformer(str(t["mesh"]), str(t["keys"]))
frames = d.animate(traj[:50] * 0 + traj[0], fps=100)
print("animate:", frames.shape)
v, faces, keys = glossa.loft(**glossa.read_contours("/work/data/badin_tongue.contours"))
print("loft:", v.shape, faces.shape, "volume", round(glossa.mesh_volume(v, faces), 1))
PY
echo "wheel-check: $(basename "$wheel") installs and runs in $root"
# SPDX-License-Identifier: GPL-3.0-or-later
