# SPDX-License-Identifier: GPL-3.0-or-later
"""docs/api.md's Python example runs, and animates what `mlpg -H | tdeform` animates."""
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import glossa
from conftest import SOURCE, TONGUE, run


def doc_block(marker, lang):
    text = (SOURCE / "docs" / "api.md").read_text()
    m = re.search(rf"<!-- {marker} -->\n```{lang}\n(.*?)\n```\n", text, re.S)
    assert m, f"no {marker} block in docs/api.md"
    return m.group(1)


def obj_vertices(path):
    return np.array([[float(x) for x in line.split()[1:4]] for line in path.read_text().splitlines() if line.startswith("v ")])


@pytest.mark.skipif(not glossa.has_mesh, reason="built without the mesh component")
def test_the_python_example(tmp_path):
    (tmp_path / "animate.py").write_text(doc_block("api-example-python", "python"))
    run("hmmsample", "--truth", 4, "--dim", 18, "--states", 5, "--seed", 7, "-M", tmp_path / "m")
    lab = tmp_path / "u.lab"
    lab.write_text("0 1500000 sil\n1500000 3000000 p2\n3000000 4000000 p3\n4000000 5500000 sil\n")
    mmf, mesh, keys = tmp_path / "m" / "truth.mmf", TONGUE / "tongue.off", TONGUE / "tongue.keys"
    p = subprocess.run([sys.executable, tmp_path / "animate.py", mmf, lab, mesh, keys, tmp_path / "frames"], capture_output=True, text=True,
                       env=os.environ)
    assert p.returncode == 0, p.stderr
    assert re.match(r"110 frames, volume within [0-9.]+e-(09|1[0-9]) of the rest volume", p.stdout), p.stdout
    traj = run("mlpg", "-H", mmf, lab).stdout
    (tmp_path / "t.f32").write_bytes(traj)
    run("tdeform", "-m", mesh, "-k", keys, "--subdivide", 1, "-o", tmp_path / "prog", tmp_path / "t.f32")
    for k in (0, 55, 109):
        name = f"frame_{k:05d}.obj"
        assert np.abs(obj_vertices(tmp_path / "frames" / name) - obj_vertices(tmp_path / "prog" / name)).max() <= 1e-3
