# SPDX-License-Identifier: GPL-3.0-or-later
"""The signatures pybind11 writes on the first line of each docstring, as inspect.Signature
objects (for inspect.signature and help) and as stub lines (the .pyi that type checkers read)."""
import ast
import inspect
import re


def signature_line(doc):
    """'name(a: int, *, b: str = 'x') -> float' of a pybind11 docstring, or None."""
    line = (doc or "").split("\n", 1)[0].strip()
    return line if re.match(r"^\w+\(.*\)( -> .+)?$", line) else None


def typing_text(text):
    """pybind11's type names as Python's: the module's own names bare, List[float[3]] as List[float]."""
    text = text.replace("glossa._glossa.", "")
    return re.sub(r"\b(\w+)\[\d+\]", r"\1", text)


def _parsed(line):
    """The line as an ast.FunctionDef, its defaults that are no literal replaced by ..."""
    line = typing_text(line)
    # defaults that are reprs (<... object at 0x...>, array(...)) are no Python: elided
    line = re.sub(r"= <[^>]*>", "= ...", line)
    try:
        return ast.parse("def " + line + ": ...").body[0]
    except SyntaxError:
        return None


def signature_of(doc):
    """An inspect.Signature from a pybind11 docstring, or None when it has none (overloads)."""
    line = signature_line(doc)
    tree = _parsed(line) if line else None
    if tree is None:
        return None
    a = tree.args

    def default(node):
        try:
            return ast.literal_eval(node)
        except ValueError:
            return ...

    params = []
    positional = a.posonlyargs + a.args
    first_default = len(positional) - len(a.defaults)
    for i, p in enumerate(positional):
        d = default(a.defaults[i - first_default]) if i >= first_default else inspect.Parameter.empty
        params.append(inspect.Parameter(p.arg, inspect.Parameter.POSITIONAL_OR_KEYWORD, default=d,
                                        annotation=ast.unparse(p.annotation) if p.annotation else inspect.Parameter.empty))
    for p, d in zip(a.kwonlyargs, a.kw_defaults):
        params.append(inspect.Parameter(p.arg, inspect.Parameter.KEYWORD_ONLY, default=inspect.Parameter.empty if d is None else default(d),
                                        annotation=ast.unparse(p.annotation) if p.annotation else inspect.Parameter.empty))
    returns = ast.unparse(tree.returns) if tree.returns else inspect.Signature.empty
    return inspect.Signature(params, return_annotation=returns)


def stub_def(name, doc, indent=""):
    """A stub's 'def name(...) -> ...: ...' line for a pybind11 function."""
    line = signature_line(doc)
    tree = _parsed(line) if line else None
    if tree is None:
        return f"{indent}def {name}(*args, **kwargs): ..."
    tree.name = name
    tree.body = [ast.Expr(ast.Constant(...))]
    return indent + ast.unparse(tree).replace("\n    ...", " ...").replace(": ...", ": ...", 1)
