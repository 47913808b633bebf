# SPDX-License-Identifier: GPL-3.0-or-later
"""python make_stubs.py DIR: writes DIR/glossa/_glossa.pyi, the stub of the built module, from the
signatures pybind11 puts in its docstrings (PYTHONPATH=DIR, where the module is)."""
import importlib
import inspect
import pathlib
import sys

sys.path.insert(0, sys.argv[1])
mod = importlib.import_module("glossa._glossa")
from glossa._signatures import stub_def, typing_text  # noqa: E402

out = ["# Generated from the built module by python/make_stubs.py: do not edit.",
       "from typing import Any, Callable, Dict, Iterable, Iterator, List, Optional, Sequence, Tuple, Union", "import os",
       "import numpy", ""]
for name, obj in sorted(vars(mod).items()):
    if name.startswith("__") and name != "__version__":
        continue
    if inspect.isclass(obj):
        base = "RuntimeError" if issubclass(obj, BaseException) else ""
        out.append(f"class {name}({base}):")
        body = []
        for attr, member in sorted(vars(obj).items()):
            if attr.startswith("__") and attr not in ("__init__", "__eq__", "__hash__", "__repr__", "__getstate__", "__setstate__"):
                continue
            if isinstance(member, property):
                ret = "Any"
                if member.fget is not None and member.fget.__doc__:
                    first = member.fget.__doc__.split("\n", 1)[0]
                    if " -> " in first:
                        ret = typing_text(first.rsplit(" -> ", 1)[1])
                body.append(f"    @property\n    def {attr}(self) -> {ret}: ...")
            elif callable(member) and getattr(member, "__doc__", None):
                body.append(stub_def(attr, member.__doc__, "    "))
        out.extend(body or ["    ..."])
        out.append("")
    elif callable(obj):
        out.append(stub_def(name, obj.__doc__))
    else:
        out.append(f"{name}: {type(obj).__name__}")
pathlib.Path(sys.argv[1], "glossa", "_glossa.pyi").write_text("\n".join(out) + "\n")
