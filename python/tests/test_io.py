# SPDX-License-Identifier: GPL-3.0-or-later
"""HTK parameter files, labels, MLFs, MMFs and windows: what the bindings write is what the
programs write, byte for byte; bad files raise the programs' messages."""
import numpy as np
import pytest

import glossa
from conftest import DATA, need, program_error, run


def test_htk_files_round_trip_byte_for_byte(tmp_path):
    ema = need(DATA / "ema" / "haskins" / "F01_B01_S01_R01_N.tsv")
    for flags in ([], ["--natural"], ["--crc"]):
        out = tmp_path / "prog.htk"
        run("ema2feat", "--corpus", "haskins", *flags, ema, out)
        f = glossa.read_htk(out, natural="--natural" in flags)
        assert f.kind == "USER_D_A" and f.dim == 18 and f.sample_period == 50000 and f.frame_rate == 200
        assert f.data.dtype == np.float32 and f.data.shape == (f.frames, 18)
        glossa.write_htk(tmp_path / "py.htk", f, natural="--natural" in flags, crc="--crc" in flags)
        assert (tmp_path / "py.htk").read_bytes() == out.read_bytes()
    # a file made from an array
    g = glossa.HtkFile(f.data, sample_period=f.sample_period, kind="USER_D_A")
    glossa.write_htk(tmp_path / "arr.htk", g, crc=True)
    assert (tmp_path / "arr.htk").read_bytes() == out.read_bytes()


def test_labels_and_mlfs_round_trip_byte_for_byte(tmp_path, trained):
    # state-level labels with auxiliary names, as mlpg writes them
    (tmp_path / "u.lab").write_text("0 1000000 sil\n1000000 1850000 p2\n1850000 2300000 p4\n2300000 3000000 sil\n")
    run("mlpg", "-H", trained / "hmm1" / "hmmdefs", "--state-labels", tmp_path / "st.lab", "-o", tmp_path / "u.f32", tmp_path / "u.lab")
    labels = glossa.read_labels(tmp_path / "st.lab")
    assert labels[0].name == "sil[2]" and labels[0].aux == [("sil", None)] and labels[0].start == 0
    glossa.write_labels(tmp_path / "py.lab", labels)
    assert (tmp_path / "py.lab").read_bytes() == (tmp_path / "st.lab").read_bytes()
    # an MLF as hmmalign writes it, with scores
    scp = tmp_path / "two.scp"
    scp.write_text("".join((trained / "train.scp").read_text().splitlines(True)[:2]))
    run("hmmalign", "-H", trained / "hmm1" / "hmmdefs", "-S", scp, "-I", trained / "train.mlf", "--scores", "-i", tmp_path / "a.mlf",
        trained / "list")
    mlf = glossa.read_mlf(tmp_path / "a.mlf")
    assert len(mlf) == 2 and all(lab.score is not None for labels in mlf.values() for lab in labels)
    glossa.write_mlf(tmp_path / "py.mlf", mlf)
    assert (tmp_path / "py.mlf").read_bytes() == (tmp_path / "a.mlf").read_bytes()


def test_models_load_inspect_change_save(tmp_path, trained):
    path = trained / "hmm1" / "hmmdefs"
    m = glossa.read_mmf(path)
    assert len(m) == 6 and sorted(m.names) == ["p2", "p3", "p4", "p5", "p6", "sil"] and "p3" in m and m.vector_size == 3
    assert m.num_states("p2") == 7
    assert m.means("p2").shape == (5, 3) and m.variances("p2").shape == (5, 3)
    np.testing.assert_array_equal(m.mean("p2", 3), m.means("p2")[1])
    a = m.transitions("p2")
    assert a.shape == (7, 7) and a[0, 1] == 1.0
    np.testing.assert_allclose(a[1:6].sum(axis=1), 1, atol=1e-9)
    m.save(tmp_path / "same")
    assert (tmp_path / "same").read_bytes() == path.read_bytes()  # hmmrest's bytes
    m.set_mean("p2", 3, [1.5, 2.5, 3.5])
    m.save(tmp_path / "changed")
    assert glossa.read_mmf(tmp_path / "changed").mean("p2", 3).tolist() == [1.5, 2.5, 3.5]
    with pytest.raises(ValueError, match=r"mean: expected an array of shape \(3,\), got \(2,\)"):
        m.set_mean("p2", 3, [1.0, 2.0])
    with pytest.raises(ValueError, match="variances must be positive"):
        m.set_variance("p2", 3, [1.0, 0.0, 1.0])
    with pytest.raises(KeyError):
        m.means("nonesuch")
    with pytest.raises(IndexError):
        m.mean("p2", 7)


def test_windows(tmp_path):
    w = glossa.default_windows()
    assert [x.tolist() for x in w] == [[1.0], [-0.5, 0.0, 0.5], [1.0, -2.0, 1.0]]
    glossa.write_window(tmp_path / "win2", w[1])
    assert glossa.read_window(tmp_path / "win2").tolist() == [-0.5, 0.0, 0.5]


def test_bad_files_raise_the_programs_messages(tmp_path, trained):
    mmf, hmms = trained / "hmm1" / "hmmdefs", trained / "list"
    (tmp_path / "bad.lab").write_text("0 50000 sil\n100 50 p2\n")
    message = program_error("mlpg", "-H", mmf, "-o", tmp_path / "o.f32", tmp_path / "bad.lab")
    with pytest.raises(glossa.Error) as e:
        glossa.read_labels(tmp_path / "bad.lab")
    assert str(e.value) == message
    bad = tmp_path / "bad.htk"
    first = (trained / "train.scp").read_text().split()[0]
    with open(first, "rb") as f:
        bad.write_bytes(f.read()[:100])  # truncated
    message = program_error("hmmalign", "-H", mmf, "-I", trained / "train.mlf", "-i", tmp_path / "o.mlf", hmms, bad)
    with pytest.raises(glossa.Error) as e:
        glossa.read_htk(bad)
    assert str(e.value) == message
    (tmp_path / "bad.mmf").write_text("~o <VECSIZE> 3 <USER>\n~h \"a\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<MEAN> 2\n 0 0\n")
    message = program_error("mlpg", "-H", tmp_path / "bad.mmf", tmp_path / "bad.lab")
    with pytest.raises(glossa.Error) as e:
        glossa.read_mmf(tmp_path / "bad.mmf")
    assert str(e.value) == message
    assert isinstance(e.value, RuntimeError)


def test_labels_and_files_pickle_and_hash(tmp_path):
    import pickle

    a = glossa.Label(0, 500000, "sil", -3.5, [("x", 1.0), ("y", None)])
    b = pickle.loads(pickle.dumps(a))
    assert b == a and hash(b) == hash(a) and b.aux == a.aux and b.score == -3.5
    assert len({a, b, glossa.Label(0, 500000, "sil")}) == 2
    assert a != "sil"
    f = glossa.HtkFile(np.arange(12, dtype=np.float32).reshape(4, 3), 50000, "USER_D")
    g = pickle.loads(pickle.dumps(f))
    assert g.kind == "USER_D" and g.sample_period == 50000 and (g.data == f.data).all()


def test_a_folder_is_not_a_file(tmp_path):
    with pytest.raises(glossa.Error, match=r": cannot read: Is a directory$"):
        glossa.read_labels(tmp_path)


def test_signatures_and_stubs():
    import ast
    import inspect
    import pathlib

    sig = inspect.signature(glossa.mlpg)
    assert list(sig.parameters) == ["means", "variances", "windows"] and sig.parameters["windows"].default is None
    assert inspect.signature(glossa.read_htk).parameters["natural"].kind is inspect.Parameter.KEYWORD_ONLY
    assert "preserve_volume" in inspect.signature(glossa.TongueDeformer).parameters
    assert glossa.mlpg.__doc__.startswith("mlpg(") and glossa.mlpg.__name__ == "mlpg"
    package = pathlib.Path(glossa.__file__).parent
    assert (package / "py.typed").exists()
    stub = ast.parse((package / "_glossa.pyi").read_text())
    defined = {n.name for n in stub.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    public = {n for n in dir(glossa._glossa) if not n.startswith("_")}
    assert public - defined <= {"has_mesh", "revision"}, public - defined
    deformer = next(n for n in stub.body if isinstance(n, ast.ClassDef) and n.name == "TongueDeformer")
    animate = next(n for n in deformer.body if isinstance(n, ast.FunctionDef) and n.name == "animate")
    assert [a.arg for a in animate.args.kwonlyargs] == ["registration", "ref_frame", "rate", "fps"]
