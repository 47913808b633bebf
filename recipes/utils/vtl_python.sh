#!/usr/bin/env bash
# Prints the Python that runs the VocalTractLab speaker, making its venv on first use:
# vocaltractlab-cython 0.0.17 (GPL-3.0, from PyPI; never vendored) and numpy, nothing else.
#
#   recipes/utils/vtl_python.sh        -> /path/to/venv/bin/python
#
# The venv is GLOSSA_VTL_VENV, else ~/.cache/glossa/vtl-0.0.17 (XDG_CACHE_HOME honoured). It is
# made under a lock, so parallel jobs wait for one install, and it counts only once pip has
# finished (a broken install is made again).
set -euo pipefail
version=0.0.17
venv=${GLOSSA_VTL_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/glossa/vtl-$version}
if [ ! -e "$venv/.complete" ]; then
  mkdir -p "$(dirname "$venv")"
  exec 9> "$venv.lock"
  flock 9
  if [ ! -e "$venv/.complete" ]; then
    rm -rf "$venv"
    echo "vtl_python.sh: making $venv (pip install vocaltractlab-cython==$version)" >&2
    python3 -m venv "$venv" >&2 || { echo "vtl_python.sh: python3 -m venv failed (Debian: python3-venv)" >&2; exit 1; }
    "$venv/bin/pip" install --quiet --disable-pip-version-check "vocaltractlab-cython==$version" >&2 ||
      { echo "vtl_python.sh: pip could not install vocaltractlab-cython==$version" >&2; exit 1; }
    "$venv/bin/python" -c 'import vocaltractlab_cython' ||
      { echo "vtl_python.sh: vocaltractlab_cython does not import in $venv" >&2; exit 1; }
    touch "$venv/.complete"
  fi
fi
echo "$venv/bin/python"
# SPDX-License-Identifier: GPL-3.0-or-later
