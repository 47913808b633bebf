# SPDX-License-Identifier: GPL-3.0-or-later
"""glossa: HTK/HTS-compatible speech-driven 3-D tongue animation.

The same code as glossa's programs, with numpy arrays in and out:

- HTK parameter files, labels, MLFs, text MMFs, HTS windows: read_htk, write_htk, HtkFile,
  read_labels, write_labels, read_mlf, write_mlf, read_mmf, Models, read_window, default_windows
- EMA to features (ema2feat): ema_statics, ema2feat, deltas
- trajectory generation (mlpg): mlpg (pdfs), ModelSystem (models + trees + labels), expand_triphones
- the speech front end (wav2feat, hmmalign): wav2feat, mfcc, align
- the deformable tongue (mrcontour2mesh, tdeform): TongueDeformer, loft, read_mesh, write_mesh,
  read_keys, write_keys, read_contours, mesh_volume, write_frames, default_tongue
- normalised features: read_stats, normalise, denormalise

Errors in files are glossa.Error (a RuntimeError) with the message the programs print; arrays
of the wrong shape raise ValueError. Times in labels are HTK's 100 ns units; lengths are mm.
"""
from ._glossa import *  # noqa: F401,F403
from ._glossa import __version__, revision  # noqa: F401


def _signed():
    """Each function and class of the module with the signature its docstring gives, so that
    inspect.signature and help() show its parameters (pybind11's own functions have none)."""
    import functools
    import inspect

    from . import _glossa
    from ._signatures import signature_of

    def wrap(f, sig):
        @functools.wraps(f)
        def call(*args, **kwargs):
            return f(*args, **kwargs)

        call.__signature__ = sig
        return call

    g = globals()
    for name, obj in vars(_glossa).items():
        if name.startswith("_"):
            continue
        if inspect.isclass(obj) and not issubclass(obj, BaseException):
            sig = signature_of(getattr(obj.__init__, "__doc__", None))
            if sig is not None:
                try:
                    obj.__signature__ = sig.replace(parameters=list(sig.parameters.values())[1:])  # without self
                except (AttributeError, TypeError):
                    pass
        elif callable(obj) and not inspect.isclass(obj):
            sig = signature_of(obj.__doc__)
            if sig is not None:
                g[name] = wrap(obj, sig)


_signed()


def default_tongue():
    """The default tongue and its mouth, shipped with the package: a dict of paths, 'mesh'
    (tongue.off, mm, the mrcontour2mesh build of the Badin speaker's MR contours), 'keys'
    (tongue.keys), 'palate' and 'jaw' (OBJ, in the tongue's frame); their terms in 'licence'.
    TongueDeformer(t["mesh"], t["keys"]) animates it."""
    import pathlib

    data = pathlib.Path(__file__).resolve().parent / "data"
    paths = {"mesh": data / "tongue.off", "keys": data / "tongue.keys", "palate": data / "palate.obj", "jaw": data / "jaw.obj",
             "licence": data / "SOURCES.md"}
    missing = [str(p) for p in paths.values() if not p.exists()]
    if missing:
        raise FileNotFoundError("glossa was built without the mesh component: no " + ", ".join(missing))
    return paths
