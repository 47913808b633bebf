# SPDX-License-Identifier: GPL-3.0-or-later
"""The speech front end: MFCCs as wav2feat writes them, forced alignment as hmmalign does it."""
import numpy as np
import pytest

import glossa
from conftest import DATA, SOURCE, need, program_error, run

MFCC_CONF = SOURCE / "recipes" / "mandarin" / "conf" / "mfcc.conf"


def test_wav2feat_writes_the_programs_bytes(tmp_path):
    wav = need(DATA / "ema" / "haskins" / "F01_B01_S01_R01_N.wav")
    run("wav2feat", "-C", MFCC_CONF, "--resample", wav, tmp_path / "prog.mfc")
    f = glossa.wav2feat(wav, config=MFCC_CONF, resample=True)
    assert f.kind == "MFCC_D_A_0" and f.dim == 39
    glossa.write_htk(tmp_path / "py.mfc", f, crc=True)  # SAVEWITHCRC defaults to T, as in HTK
    assert (tmp_path / "py.mfc").read_bytes() == (tmp_path / "prog.mfc").read_bytes()
    # a dict configuration is the same configuration
    keys = {"SOURCERATE": 625.0, "TARGETKIND": "MFCC_0_D_A", "TARGETRATE": 50000.0, "WINDOWSIZE": 250000.0, "USEHAMMING": True,
            "PREEMCOEF": 0.97, "NUMCHANS": 26, "NUMCEPS": 12, "CEPLIFTER": 22, "ADDDITHER": 1.0}
    np.testing.assert_array_equal(glossa.wav2feat(wav, config=keys, resample=True).data, f.data)


def test_mfcc_of_samples(tmp_path):
    t = np.arange(16000) / 16000.0
    samples = (8000 * np.sin(2 * np.pi * 440 * t)).astype(np.float32)
    f = glossa.mfcc(samples, 16000, {"TARGETKIND": "MFCC_E", "TARGETRATE": 100000.0, "WINDOWSIZE": 250000.0})
    assert f.kind == "MFCC_E" and f.dim == 13 and f.frames == 98
    with pytest.raises(ValueError, match=r"samples: expected an array of shape \(T,\)"):
        glossa.mfcc(samples.reshape(2, -1), 16000)


def test_align_is_hmmaligns(tmp_path, trained):
    feats = (trained / "train.scp").read_text().split()[:3]
    scp = tmp_path / "three.scp"
    scp.write_text("\n".join(feats) + "\n")
    mmf, hmms = trained / "hmm1" / "hmmdefs", trained / "list"
    (tmp_path / "prog").mkdir()
    run("hmmalign", "-H", mmf, "-S", scp, "-I", trained / "train.mlf", "-f", "--scores", "-l", tmp_path / "prog", hmms)
    truth = glossa.read_mlf(trained / "train.mlf")
    for f in feats:
        stem = f.rsplit("/", 1)[-1].rsplit(".", 1)[0]
        phones = next(v for k, v in truth.items() if k.endswith(f"/{stem}.lab"))
        got = glossa.align(mmf, hmms, f, [p.name for p in phones], states=True, scores=True)
        glossa.write_labels(tmp_path / "py.lab", got)
        assert (tmp_path / "py.lab").read_bytes() == (tmp_path / "prog" / f"{stem}.lab").read_bytes()
        # phone level, the features given as an HtkFile: each phone spans its five states
        level = glossa.align(mmf, hmms, glossa.read_htk(f), phones)
        assert [(p.start, p.end, p.name) for p in level] == [(s.start, e.end, s.aux[0][0]) for s, e in zip(got[::5], got[4::5])]


def test_align_errors_are_hmmaligns(tmp_path, trained):
    feat = (trained / "train.scp").read_text().split()[0]
    mmf, hmms = trained / "hmm1" / "hmmdefs", trained / "list"
    (tmp_path / "bad.mlf").write_text('#!MLF!#\n"*/' + feat.rsplit("/", 1)[-1].rsplit(".", 1)[0] + '.lab"\nsil\nzz\nsil\n.\n')
    message = program_error("hmmalign", "-H", mmf, "-I", tmp_path / "bad.mlf", "-i", tmp_path / "o.mlf", hmms, feat)
    with pytest.raises(glossa.Error) as e:
        glossa.align(mmf, hmms, feat, ["sil", "zz", "sil"])
    assert str(e.value) == message
