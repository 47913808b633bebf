# SPDX-License-Identifier: GPL-3.0-or-later
"""The deformable tongue: the loft as mrcontour2mesh builds it, frames as tdeform deforms
them (bit for bit in its float32), mesh sequences as tdeform writes them."""
import numpy as np
import pytest

import glossa
from conftest import DATA, SOURCE, TONGUE, need, program_error, run

pytestmark = pytest.mark.skipif(not glossa.has_mesh, reason="built without the mesh component")
MESH, KEYS = TONGUE / "tongue.off", TONGUE / "tongue.keys"


def haskins(tmp_path, fps=None):
    ema = need(DATA / "ema" / "haskins" / "F01_B01_S01_R01_N.tsv")
    (tmp_path / "w1").write_text("1 1.0\n")
    run("ema2feat", "--corpus", "haskins", "-w", tmp_path / "w1", "--raw", ema, tmp_path / "t.f32")
    return np.fromfile(tmp_path / "t.f32", dtype=np.float32).reshape(-1, 6)


def test_loft_is_mrcontour2mesh(tmp_path):
    contours = SOURCE / "data" / "tongue" / "badin_tongue.contours"
    stack = glossa.read_contours(contours)
    assert len(stack["contours"]) > 10 and stack["first_apex"].shape[1] == 3
    v, f, keys = glossa.loft(**stack)
    pv, pf = glossa.read_mesh(MESH)
    np.testing.assert_array_equal(f, pf)
    np.testing.assert_allclose(v, pv, atol=5e-7)  # the OFF file's 6 decimals
    assert list(keys) == glossa.read_keys(KEYS)
    assert abs(glossa.mesh_volume(v, f) - glossa.TongueDeformer(MESH, KEYS).rest_volume) < 1e-3


def test_animate_is_tdeform(tmp_path):
    traj = haskins(tmp_path)
    for extra in ([], ["--fps", 60], ["--no-volume"]):
        run("tdeform", "-m", MESH, "-k", KEYS, *extra, "--save-registration", tmp_path / "reg", "--raw", tmp_path / "r.f32", tmp_path / "t.f32")
        tongue = glossa.TongueDeformer(MESH, KEYS, preserve_volume="--no-volume" not in extra)
        fps = extra[1] if extra[:1] == ["--fps"] else 0
        frames = tongue.animate(traj, fps=fps)
        prog = np.fromfile(tmp_path / "r.f32", dtype=np.float32).reshape(frames.shape)
        assert (frames.astype(np.float32) == prog).all(), extra
        if "--no-volume" not in extra:
            volumes = [glossa.mesh_volume(x, tongue.faces) for x in frames]
            assert max(abs(v / tongue.rest_volume - 1) for v in volumes) < 1e-9
    # the registration tdeform saved is the one used
    line = next(x for x in (tmp_path / "reg").read_text().splitlines() if x.strip() and not x.startswith("#"))
    s, a, tx, ty = (float(x) for x in line.split())
    np.testing.assert_allclose(tongue.registration, (s, a, tx, ty), rtol=1e-6, atol=1e-6)


def test_smooth_model_is_tdeforms(tmp_path):
    traj = haskins(tmp_path)
    for extra, kw in (([], {}), (["--handle-radius", 0, "--bending-length", 5], {"handle_radius": 0, "bending_length": 5})):
        run("tdeform", "--model", "smooth", "-m", MESH, "-k", KEYS, *extra, "--raw", tmp_path / "r.f32", tmp_path / "t.f32")
        frames = glossa.TongueDeformer(MESH, KEYS, model="smooth", **kw).animate(traj)
        prog = np.fromfile(tmp_path / "r.f32", dtype=np.float32).reshape(frames.shape)
        assert (frames.astype(np.float32) == prog).all(), extra
    paper = glossa.TongueDeformer(MESH, KEYS).animate(traj)
    assert np.abs(paper - frames).max() > 0.1  # another model
    with pytest.raises(ValueError, match="model must be"):
        glossa.TongueDeformer(MESH, KEYS, model="arap")
    with pytest.raises(ValueError, match="bending_length"):
        glossa.TongueDeformer(MESH, KEYS, model="smooth", bending_length=0)
    with pytest.raises(ValueError, match="needs the smooth model"):
        glossa.TongueDeformer(MESH, KEYS, bending_length=5)


def test_animate_3d_is_tdeform_dim_9(tmp_path):
    traj = haskins(tmp_path)[:120]
    t9 = np.zeros((len(traj), 9), dtype=np.float32)
    for k in range(3):  # x y z per sensor; T3 drifts sideways
        t9[:, 3 * k : 3 * k + 2] = traj[:, 2 * k : 2 * k + 2]
        t9[:, 3 * k + 2] = 2 + (np.arange(len(traj)) / 40 if k == 2 else 0)
    t9.tofile(tmp_path / "t9.f32")
    run("tdeform", "--dim", 9, "-m", MESH, "-k", KEYS, "--raw", tmp_path / "r.f32", tmp_path / "t9.f32")
    tongue = glossa.TongueDeformer(MESH, KEYS)
    frames = tongue.animate(t9)
    prog = np.fromfile(tmp_path / "r.f32", dtype=np.float32).reshape(frames.shape)
    assert (frames.astype(np.float32) == prog).all()
    k3 = tongue.keys[2]
    rest_z = tongue.rest_vertices[k3, 2]
    np.testing.assert_allclose(frames[:, k3, 2], rest_z + tongue.registration[0] * (t9[:, 8] - t9[0, 8]), atol=1e-6)


def test_deform_puts_the_keys_on_their_targets():
    tongue = glossa.TongueDeformer(MESH, KEYS)
    rest = tongue.rest_vertices
    targets = rest[list(tongue.keys)] + [[0, 2, 0], [1, 0, 0], [0, -1, 0]]
    v = tongue.deform(targets)
    assert v.shape == rest.shape
    np.testing.assert_allclose(v[list(tongue.keys)], targets, atol=1e-9)
    assert abs(tongue.last_volume / tongue.rest_volume - 1) < 1e-9
    np.testing.assert_allclose(tongue.deform(rest[list(tongue.keys)]), rest, atol=1e-6)


def test_write_frames_is_tdeforms(tmp_path):
    traj = haskins(tmp_path)[:40]
    traj.tofile(tmp_path / "short.f32")
    run("tdeform", "-m", MESH, "-k", KEYS, "--subdivide", 1, "-o", tmp_path / "prog", tmp_path / "short.f32")
    tongue = glossa.TongueDeformer(MESH, KEYS)
    assert glossa.write_frames(tmp_path / "py", tongue.animate(traj), tongue.faces, subdivide=1) == 40
    for k in (0, 39):
        name = f"frame_{k:05d}.obj"
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "prog" / name).read_bytes()


def test_errors_are_tdeforms_and_shapes_are_value_errors(tmp_path):
    (tmp_path / "open.off").write_text("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n")
    (tmp_path / "t.f32").write_bytes(np.zeros(6, dtype=np.float32).tobytes())
    message = program_error("tdeform", "-m", tmp_path / "open.off", "-k", KEYS, "--raw", tmp_path / "o", tmp_path / "t.f32")
    with pytest.raises(glossa.Error) as e:
        glossa.TongueDeformer(tmp_path / "open.off", KEYS)
    assert str(e.value) == message
    tongue = glossa.TongueDeformer(MESH, KEYS)
    with pytest.raises(ValueError, match=r"trajectory: expected an array of shape \(T, 6\), got \(10, 4\)"):
        tongue.animate(np.zeros((10, 4)))
    with pytest.raises(ValueError, match=r"targets: expected an array of shape \(3, 3\)"):
        tongue.deform(np.zeros(9))
    with pytest.raises(ValueError, match=r"faces: row 0 names vertex 9"):
        glossa.mesh_volume(np.zeros((3, 3)), [[0, 1, 9]])


def random_walk(tongue, frames=150, seed=1):
    """A trajectory that starts at the rest keys (as the EMA frame) and wanders by a few mm."""
    rest = tongue.rest_vertices[list(tongue.keys)][:, :2].reshape(-1)
    return rest + np.cumsum(np.random.default_rng(seed).normal(0, 0.05, (frames, 6)), axis=0)


def test_one_deformer_shared_by_threads():
    from concurrent.futures import ThreadPoolExecutor

    shared = glossa.TongueDeformer(MESH, KEYS, model="smooth")
    trajs = [random_walk(shared, seed=s) for s in range(4)]
    alone = [glossa.TongueDeformer(MESH, KEYS, model="smooth").animate(t) for t in trajs]
    for _ in range(3):
        with ThreadPoolExecutor(4) as pool:
            got = list(pool.map(lambda k: shared.animate(trajs[k % 4]), range(8)))
        for k, g in enumerate(got):
            np.testing.assert_array_equal(g, alone[k % 4])  # each call a sequence of its own
    # objects of their own, in parallel
    own = [glossa.TongueDeformer(MESH, KEYS, model="smooth") for _ in range(4)]
    with ThreadPoolExecutor(4) as pool:
        got = list(pool.map(lambda k: own[k].animate(trajs[k]), range(4)))
    for k in range(4):
        np.testing.assert_array_equal(got[k], alone[k])
    # deform() and the properties beside animate() on other threads
    with ThreadPoolExecutor(3) as pool:
        jobs = [pool.submit(shared.animate, trajs[0]) for _ in range(2)]
        jobs += [pool.submit(lambda: (shared.deform(shared.rest_vertices[list(shared.keys)]), shared.last_volume)) for _ in range(6)]
        for j in jobs:
            j.result()


def test_animate_checks_its_numbers():
    tongue = glossa.TongueDeformer(MESH, KEYS)
    traj = random_walk(tongue, 40)
    first = tongue.animate(traj)
    bad = traj.copy()
    bad[10, 3] = np.nan
    with pytest.raises(ValueError, match=r"^trajectory: frame 10, column 3 is nan, not a finite number$"):
        tongue.animate(bad)  # frame 10 of this call, whatever came before
    bad = traj.copy()
    bad[0, 0] = np.inf
    with pytest.raises(ValueError, match=r"^trajectory: frame 0, column 0 is inf"):
        tongue.animate(bad)
    with pytest.raises(ValueError, match="fps"):
        tongue.animate(traj, fps=-5)
    with pytest.raises(ValueError, match="rate"):
        tongue.animate(traj, rate=0)
    with pytest.raises(ValueError, match="registration"):
        tongue.animate(traj, registration=(0, 0, 0, 0))
    empty = tongue.animate(np.zeros((0, 6)))
    assert empty.shape == (0, len(tongue.rest_vertices), 3)
    np.testing.assert_array_equal(tongue.animate(traj), first)


def test_a_tongue_from_arrays_and_through_pickle(tmp_path):
    import pickle

    v, f = glossa.read_mesh(MESH)
    keys = glossa.read_keys(KEYS)
    files = glossa.TongueDeformer(MESH, KEYS, model="smooth")
    arrays = glossa.TongueDeformer((v, f), keys, model="smooth")
    traj = random_walk(files, 60)
    np.testing.assert_array_equal(arrays.animate(traj), files.animate(traj))
    again = pickle.loads(pickle.dumps(files))
    np.testing.assert_array_equal(again.animate(traj), files.animate(traj))
    assert again.rest_volume == files.rest_volume and list(again.keys) == keys
    # the arrays written are the files read
    glossa.write_mesh(tmp_path / "t.off", v, f)
    glossa.write_keys(tmp_path / "t.keys", keys, v)
    v2, f2 = glossa.read_mesh(tmp_path / "t.off")
    np.testing.assert_array_equal(f2, f)
    np.testing.assert_allclose(v2, v, atol=1e-9)
    assert glossa.read_keys(tmp_path / "t.keys") == keys
    with pytest.raises(ValueError, match=r"keys: T2 is vertex 999999 of"):
        glossa.TongueDeformer((v, f), [keys[0], 999999, keys[2]])
    with pytest.raises(glossa.Error, match=r"^mesh: face 0: repeats a vertex$"):
        glossa.TongueDeformer((v, np.vstack([[0, 0, 1], f[1:]])), keys)
    with pytest.raises(TypeError, match=r"mesh: a mesh file's path or \(vertices"):
        glossa.TongueDeformer(v, keys)


def test_the_default_tongue_comes_with_the_package():
    t = glossa.default_tongue()
    assert t["mesh"].read_bytes() == MESH.read_bytes() and t["keys"].read_bytes() == KEYS.read_bytes()
    assert t["palate"].read_bytes() == (SOURCE / "data" / "tongue" / "palate.obj").read_bytes()
    v, f = glossa.read_mesh(t["jaw"])
    assert len(v) > 100 and "Badin" in t["licence"].read_text()
    tongue = glossa.TongueDeformer(t["mesh"], t["keys"])
    assert abs(tongue.rest_volume - glossa.TongueDeformer(MESH, KEYS).rest_volume) == 0
