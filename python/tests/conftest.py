# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared set-up for the Python module's tests: the programs the bindings mirror (on PATH, as
ctest puts them), the real data in ../shared/data, and a small model set trained by the
programs themselves (hmmsample -> hmminit -> hmmrest)."""
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("GLOSSA_SOURCE", pathlib.Path(__file__).resolve().parents[2]))
BUILD = pathlib.Path(os.environ.get("GLOSSA_BUILD", SOURCE / "build"))
DATA = pathlib.Path(os.environ.get("GLOSSA_SHARED_DATA", SOURCE.parent / "shared" / "data"))
TONGUE = BUILD / "share" / "glossa"


def run(*args, check=True):
    """Runs a program; returns the completed process (stdout bytes, stderr text)."""
    p = subprocess.run([str(a) for a in args], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if check and p.returncode != 0:
        raise AssertionError(f"{args[0]} failed ({p.returncode}): {p.stderr.decode()}")
    p.stderr = p.stderr.decode()
    return p


def program_error(*args):
    """The one-line message a program prints for bad input, without its 'program: ' prefix."""
    p = run(*args, check=False)
    assert p.returncode == 1, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    prefix = f"{pathlib.Path(str(args[0])).name}: "
    assert lines[0].startswith(prefix)
    return lines[0][len(prefix):]


def need(path):
    if not pathlib.Path(path).exists():
        pytest.skip(f"no {path}")
    return pathlib.Path(path)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """Models trained by the programs on data sampled from a known set: 6 phones, 3 dimensions
    (1 static and its 2 dynamics, as mlpg reads them), 5 emitting states."""
    d = tmp_path_factory.mktemp("trained")
    run("hmmsample", "--truth", 6, "--dim", 3, "--states", 5, "--seed", 3, "-M", d)
    run("hmmsample", "-H", d / "truth.mmf", "--list", d / "list", "--utts", 60, "--seed", 4, "-M", d)
    run("hmminit", "--rounded-segments", "-S", d / "train.scp", "-I", d / "train.mlf", "-M", d / "hmm0", d / "list")
    run("hmmrest", "-H", d / "hmm0" / "hmmdefs", "-S", d / "train.scp", "-I", d / "train.mlf", "-M", d / "hmm1", d / "list")
    return d
