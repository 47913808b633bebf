# SPDX-License-Identifier: GPL-3.0-or-later
"""mlpg: pdf mode against `mlpg -i 0`, model mode against `mlpg -H`, bit for bit in the
programs' float32."""
import pathlib

import numpy as np
import pytest

import glossa
from conftest import program_error, run


def pdfs(T, M, W, seed=5):
    r = np.random.default_rng(seed)
    t = np.arange(T)[:, None]
    means = (2 * np.sin(t / 9 + np.arange(M * W)) + r.uniform(-0.5, 0.5, (T, M * W))).astype(np.float32)
    variances = r.uniform(0.05, 1.05, (T, M * W)).astype(np.float32)
    return means, variances


def test_pdf_mode_is_the_programs(tmp_path):
    means, variances = pdfs(300, 4, 3)
    np.hstack([means, variances]).tofile(tmp_path / "p.f32")
    run("mlpg", "-l", 4, "-d", -0.5, 0, 0.5, "-d", 1, -2, 1, "-o", tmp_path / "c.f32", tmp_path / "p.f32")
    prog = np.fromfile(tmp_path / "c.f32", dtype=np.float32).reshape(-1, 4)
    c = glossa.mlpg(means, variances)
    assert c.shape == (300, 4) and c.dtype == np.float32  # float32 in, float32 out
    assert (c == prog).all()
    c64 = glossa.mlpg(means.astype(np.float64), variances.astype(np.float64))
    assert c64.dtype == np.float64 and (c64.astype(np.float32) == c).all()
    # the same pdfs with the windows as files, and with two windows only
    (tmp_path / "w1").write_text("1 1.0\n")
    (tmp_path / "w2").write_text("3 -0.5 0.0 0.5\n")
    (tmp_path / "w3").write_text("3 1.0 -2.0 1.0\n")
    np.testing.assert_array_equal(glossa.mlpg(means, variances, windows=[tmp_path / "w1", tmp_path / "w2", tmp_path / "w3"]), c)
    c2 = glossa.mlpg(means[:, :8], variances[:, :8], windows=[[1.0], [-0.5, 0, 0.5]])
    assert c2.shape == (300, 4)


def test_model_mode_is_the_programs(tmp_path, trained):
    lab = tmp_path / "u.lab"
    lab.write_text("0 1000000 sil\n1000000 1850000 p2\n1850000 2300000 p4\n2300000 3000000 sil\n")
    mmf = trained / "hmm1" / "hmmdefs"
    run("mlpg", "-H", mmf, "--state-labels", tmp_path / "st.lab", "-o", tmp_path / "u.f32", lab)
    prog = np.fromfile(tmp_path / "u.f32", dtype=np.float32).reshape(-1, 1)
    system = glossa.ModelSystem(mmf)
    c, states = system.generate(lab, state_labels=True)
    assert c.shape == (60, 1)
    assert (c.astype(np.float32) == prog).all()
    glossa.write_labels(tmp_path / "py.lab", states)
    assert (tmp_path / "py.lab").read_bytes() == (tmp_path / "st.lab").read_bytes()
    # labels as objects; untimed labels take the expected durations
    np.testing.assert_array_equal(system.generate(glossa.read_labels(lab)), c)
    untimed = [glossa.Label(-1, -1, n) for n in ("sil", "p3", "sil")]
    assert system.generate(untimed).shape[0] > 15


def test_model_errors_are_the_programs(tmp_path, trained):
    lab = tmp_path / "u.lab"
    lab.write_text("0 1000000 sil\n1000000 1850000 nonesuch\n")
    mmf = trained / "hmm1" / "hmmdefs"
    message = program_error("mlpg", "-H", mmf, "-o", tmp_path / "o.f32", lab)
    with pytest.raises(glossa.Error) as e:
        glossa.ModelSystem(mmf).generate(lab)
    assert str(e.value) == message


def test_wrong_shapes_are_value_errors():
    with pytest.raises(ValueError, match=r"variances: expected an array of shape \(10, 3\), got \(10, 6\)"):
        glossa.mlpg(np.zeros((10, 3)), np.ones((10, 6)))
    with pytest.raises(ValueError, match="not a multiple of the 3 windows"):
        glossa.mlpg(np.zeros((10, 4)), np.ones((10, 4)))
    with pytest.raises(ValueError, match="not positive"):
        glossa.mlpg(np.zeros((10, 3)), np.zeros((10, 3)))


def test_nnmnkwiis_call_shape():
    means, variances = pdfs(120, 2, 3)
    means, variances = means.astype(np.float64), variances.astype(np.float64)
    c = glossa.mlpg(means, variances)
    # windows as (l, u, coefficients), as nnmnkwii gives them
    triples = [(0, 0, np.array([1.0])), (1, 1, np.array([-0.5, 0.0, 0.5])), (1, 1, np.array([1.0, -2.0, 1.0]))]
    np.testing.assert_array_equal(glossa.mlpg(means, variances, triples), c)
    # an asymmetric window is centred with zeros: (1, 0, [-1, 1]) is [-1, 1, 0]
    np.testing.assert_array_equal(glossa.mlpg(means[:, :4], variances[:, :4], [(0, 0, [1.0]), (1, 0, [-1.0, 1.0])]),
                                  glossa.mlpg(means[:, :4], variances[:, :4], [[1.0], [-1.0, 1.0, 0.0]]))
    # global variances, 1-D: the same every frame
    g = variances.mean(axis=0)
    np.testing.assert_array_equal(glossa.mlpg(means, g), glossa.mlpg(means, np.tile(g, (120, 1))))
    with pytest.raises(ValueError, match=r"variances \(global\): expected an array of shape \(6,\)"):
        glossa.mlpg(means, g[:4])
    with pytest.raises(ValueError, match=r"needs l, u >= 0 and l \+ u \+ 1 coefficients"):
        glossa.mlpg(means, variances, [(0, 0, [1.0]), (1, 1, [0.5, 0.5]), (1, 1, [1.0, -2.0, 1.0])])


def test_numbers_that_are_not_numbers_are_errors():
    means, variances = pdfs(50, 2, 3)
    bad = means.copy()
    bad[10, 3] = np.nan
    with pytest.raises(ValueError, match=r"means: frame 10, element 3 is nan, not a finite number"):
        glossa.mlpg(bad, variances)
    bad[10, 3] = np.inf
    with pytest.raises(ValueError, match=r"means: frame 10, element 3 is inf"):
        glossa.mlpg(bad, variances)
    v = variances.copy()
    v[7, 0] = np.nan
    with pytest.raises(ValueError, match=r"variances: element 42 is nan, not positive"):
        glossa.mlpg(means, v)
    # no static information anywhere (infinite static variances), finite dynamics: singular
    v = variances.copy()
    v[:, :2] = np.inf
    with pytest.raises(glossa.Error, match=r"the equations are singular at frame \d+, dimension \d \(no static information there\)"):
        glossa.mlpg(means, v)
    # one frame without static information, its neighbours with: well posed
    v = variances.copy()
    v[20, :2] = np.inf
    assert np.isfinite(glossa.mlpg(means, v)).all()
    assert glossa.mlpg(np.zeros((0, 6)), np.ones((0, 6))).shape == (0, 2)


def test_labels_as_tuples(trained):
    system = glossa.ModelSystem(trained / "hmm1" / "hmmdefs")
    labels = [(0, 1000000, "sil"), (1000000, 1850000, "p2"), (1850000, 3000000, "sil")]
    np.testing.assert_array_equal(system.generate(labels), system.generate([glossa.Label(*l) for l in labels]))
    with pytest.raises(TypeError, match=r"labels: item 1 has 2 values; expected \(start, end, name\)"):
        system.generate([(0, 1000000, "sil"), (1000000, "p2")])
    with pytest.raises(TypeError, match=r"labels: item 0 is not \(start, end, name\[, score\]\) with integer times"):
        system.generate([(0.5, 500000, 3)])
    with pytest.raises(TypeError, match=r"labels: item 0 is a int; expected a Label"):
        system.generate([5])


def test_triphones():
    l = [glossa.Label(0, 10, "sil"), glossa.Label(10, 20, "a"), glossa.Label(20, 30, "b"), glossa.Label(30, 40, "sil")]
    assert [x.name for x in glossa.expand_triphones(l)] == ["sil", "sil-a+b", "a-b+sil", "sil"]


def test_joint_generation_is_the_programs(tmp_path, trained):
    # acoustic features made from the articulatory ones (a known map plus noise), per utterance
    rng = np.random.default_rng(8)
    scp = (trained / "train.scp").read_text().split()
    with open(tmp_path / "acoustic.scp", "w") as out:
        for path in scp:
            x = glossa.read_htk(path).data
            y = np.hstack([2 * x[:, :1], -x[:, 1:2]]) + 0.3 * rng.standard_normal((x.shape[0], 2))
            glossa.write_htk(tmp_path / (pathlib.Path(path).stem + ".ac"), glossa.HtkFile(y.astype(np.float32), sample_period=glossa.read_htk(path).sample_period))
            out.write(str(tmp_path / (pathlib.Path(path).stem + ".ac")) + "\n")
    mmf = trained / "hmm1" / "hmmdefs"
    run("hmmjoint", "-H", mmf, "-S", trained / "train.scp", "-I", trained / "train.mlf", "--acoustic-scp", tmp_path / "acoustic.scp",
        "--min-occupancy", 20, "-M", tmp_path / "j")
    lab = tmp_path / "u.lab"
    lab.write_text("0 1000000 sil\n1000000 1850000 p2\n1850000 2300000 p4\n2300000 3000000 sil\n")
    speech = tmp_path / (pathlib.Path(scp[0]).stem + ".ac")
    run("mlpg", "-H", mmf, "--joint", tmp_path / "j" / "joint", "--acoustic", speech, "-o", tmp_path / "u.f32", lab)
    prog = np.fromfile(tmp_path / "u.f32", dtype=np.float32).reshape(-1, 1)
    system = glossa.ModelSystem(mmf, joint=tmp_path / "j" / "joint")
    assert system.has_joint
    c = system.generate(lab, acoustic=speech)
    assert (c.astype(np.float32) == prog).all()
    np.testing.assert_array_equal(system.generate(lab, acoustic=glossa.read_htk(speech)), c)
    assert not np.array_equal(c, glossa.ModelSystem(mmf).generate(lab))
    with pytest.raises(glossa.Error, match="a joint model needs the utterance's acoustic features"):
        system.generate(lab)


def test_from_text_is_the_programs(tmp_path, trained):
    mmf = trained / "hmm1" / "hmmdefs"
    run("hmmdur", "-H", mmf, "-S", trained / "train.scp", "-I", trained / "train.mlf", "-M", tmp_path / "dur")
    (tmp_path / "lexicon").write_text("ma p2 p3\nni p4\n")
    dur = tmp_path / "dur" / "durations.mmf"
    run("mlpg", "-H", mmf, "--dur-mmf", dur, "--pinyin", "ma1 ni3", "--lexicon", tmp_path / "lexicon", "--rate", 1.3,
        "-o", tmp_path / "t.f32")
    prog = np.fromfile(tmp_path / "t.f32", dtype=np.float32).reshape(-1, 1)
    assert [l.name for l in glossa.pinyin_labels("ma1 , ni3 .", tmp_path / "lexicon")] == ["sil", "p2", "p3", "sp", "p4", "sil"]
    labels = glossa.pinyin_labels("ma1 ni3", tmp_path / "lexicon")
    c = glossa.ModelSystem(mmf, dur_mmf=dur).generate(labels, rate=1.3)
    assert (c.astype(np.float32) == prog).all()
