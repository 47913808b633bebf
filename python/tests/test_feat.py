# SPDX-License-Identifier: GPL-3.0-or-later
"""ema2feat's conversion and deltas against the program on the same recordings."""
import subprocess

import numpy as np
import pytest

import glossa
from conftest import DATA, SOURCE, need, run


@pytest.mark.parametrize("corpus,name", [("haskins", "haskins/F01_B01_S01_R01_N.tsv"), ("mocha", "mocha/fsew0_001.ema"),
                                         ("haskins", "haskins/M01_B01_S01_R01_N.mat")])
def test_ema2feat_writes_the_programs_bytes(tmp_path, corpus, name):
    ema = need(DATA / "ema" / name)
    run("ema2feat", "--corpus", corpus, "--lowpass", 15, ema, tmp_path / "prog.htk")
    f = glossa.ema2feat(ema, corpus=corpus, lowpass=15)
    assert f.kind == "USER_D_A" and f.dim == 18
    glossa.write_htk(tmp_path / "py.htk", f)
    assert (tmp_path / "py.htk").read_bytes() == (tmp_path / "prog.htk").read_bytes()


def test_statics_then_deltas_are_the_programs_raw_stream(tmp_path):
    ema = need(DATA / "ema" / "haskins" / "F01_B01_S01_R01_N.tsv")
    run("ema2feat", "--corpus", "haskins", "--rate", 100, "--raw", ema, tmp_path / "prog.f32")
    prog = np.fromfile(tmp_path / "prog.f32", dtype=np.float32).reshape(-1, 18)
    statics = glossa.ema_statics(ema, corpus="haskins", rate=100)
    assert statics.shape == (prog.shape[0], 6)
    np.testing.assert_array_equal(glossa.deltas(statics.astype(np.float32)), prog)  # ema2feat's float32 statics
    # the statics block is the statics; the delta is eq. 1
    np.testing.assert_array_equal(prog[:, :6], statics.astype(np.float32))
    x = statics.astype(np.float32)
    np.testing.assert_allclose(glossa.deltas(x)[1:-1, 6:12], 0.5 * (x[2:] - x[:-2]), atol=1e-4)


def test_tracks_from_an_array(tmp_path):
    ema = need(DATA / "ema" / "haskins" / "F01_B01_S01_R01_N.tsv")
    statics = glossa.ema_statics(ema, corpus="haskins")
    again = glossa.ema_statics(statics, source_rate=200)
    np.testing.assert_array_equal(again, statics)
    custom = glossa.ema2feat(statics, source_rate=200, windows=[[1.0], [-1.0, 0.0, 1.0]])
    assert custom.kind == "USER_D" and custom.dim == 12


def test_wrong_shapes_and_options_are_value_errors():
    with pytest.raises(ValueError, match=r"x: expected an array of shape \(T, N\), got \(5,\)"):
        glossa.deltas(np.zeros(5))
    with pytest.raises(ValueError, match="source_rate"):
        glossa.ema_statics(np.zeros((10, 6)))
    with pytest.raises(ValueError, match="odd number"):
        glossa.deltas(np.zeros((4, 2)), windows=[[1.0], [1.0, 1.0]])
    with pytest.raises(glossa.Error, match="no channel"):
        glossa.ema_statics(np.zeros((10, 3)), source_rate=200)


def test_deltas_keep_the_precision_they_are_given():
    x = np.random.default_rng(3).normal(size=(40, 6))
    d64 = glossa.deltas(x)
    d32 = glossa.deltas(x.astype(np.float32))
    assert d64.dtype == np.float64 and d32.dtype == np.float32 and d64.shape == (40, 18)
    np.testing.assert_allclose(d64, d32, atol=1e-6)
    np.testing.assert_array_equal(d64[:, :6], x)


def test_normalise_and_denormalise_are_the_recipes(tmp_path):
    ema = need(DATA / "ema" / "haskins" / "F01_B01_S01_R01_N.tsv")
    (tmp_path / "w1").write_text("1 1.0\n")
    run("ema2feat", "--corpus", "haskins", "-w", tmp_path / "w1", "--norm-out", tmp_path / "norm.stats", "--raw", ema, tmp_path / "z.f32")
    z = np.fromfile(tmp_path / "z.f32", dtype=np.float32).reshape(-1, 6)
    stats = glossa.read_stats(tmp_path / "norm.stats")
    assert stats.names == ["T1x", "T1y", "T2x", "T2y", "T3x", "T3y"] and stats.mean.shape == (6,)
    mm = glossa.denormalise(z, tmp_path / "norm.stats")
    script = SOURCE / "recipes" / "mandarin" / "local" / "denormalise.sh"
    with open(tmp_path / "z.f32", "rb") as f:
        p = subprocess.run([str(script), str(tmp_path / "norm.stats")], stdin=f, stdout=subprocess.PIPE, check=True)
    np.testing.assert_allclose(mm, np.frombuffer(p.stdout, dtype=np.float32).reshape(-1, 6), rtol=1e-6, atol=1e-5)
    assert mm.dtype == np.float32
    np.testing.assert_allclose(glossa.normalise(mm.astype(np.float64), stats), z, atol=1e-5)
    statics = glossa.ema_statics(ema, corpus="haskins")
    np.testing.assert_allclose(glossa.normalise(statics, stats), z, atol=1e-5)  # what --norm-out wrote
    with pytest.raises(ValueError, match=r"trajectory: expected an array of shape \(T, 6\)"):
        glossa.denormalise(np.zeros((3, 5)), stats)
