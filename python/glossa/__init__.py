# SPDX-License-Identifier: GPL-3.0-or-later
"""glossa: HTK/HTS-compatible speech-driven 3-D tongue animation.

The same code as glossa's programs, with numpy arrays in and out:

- HTK parameter files, labels, MLFs, text MMFs, HTS windows: read_htk, write_htk, HtkFile,
  read_labels, write_labels, read_mlf, write_mlf, read_mmf, Models, read_window, default_windows
- EMA to features (ema2feat): ema_statics, ema2feat, deltas
- trajectory generation (mlpg): mlpg (pdfs), ModelSystem (models + trees + labels), expand_triphones
- the speech front end (wav2feat, hmmalign): wav2feat, mfcc, align
- the deformable tongue (mrcontour2mesh, tdeform): TongueDeformer, loft, read_mesh, read_keys,
  read_contours, mesh_volume, write_frames

Errors in files are glossa.Error (a RuntimeError) with the message the programs print; arrays
of the wrong shape raise ValueError. Times in labels are HTK's 100 ns units; lengths are mm.
"""
from ._glossa import *  # noqa: F401,F403
from ._glossa import __version__, revision  # noqa: F401
