# Sphinx configuration of gimbal's Python API reference, built by scripts/docs.sh (sphinx-build
# -W: warnings are errors) from the installed module's docstrings.
#
# The docstrings are written for help(): plain text with NumPy-style sections and formulas such
# as |R^T R - I| that reStructuredText would read as markup. So each one is shown as it is, as a
# literal block under the signature autodoc takes from its first line; nothing is reinterpreted.
import types

import gimbal

project = "gimbal"
release = version = gimbal.__version__
copyright = "the gimbal authors (MIT license)"
extensions = ["sphinx.ext.autodoc"]
autodoc_default_options = {"members": True, "undoc-members": True}
html_theme = "alabaster"


def _leading_signature(name, doc):
    """(args, return annotation, lines used) of a signature that opens `doc`, wrapped over
    several lines as pybind11 docstrings have it ("f(a, b,\n   c) -> ndarray"), or None."""
    short = name.rsplit(".", 1)[-1]
    lines = (doc or "").splitlines()
    if not lines or not lines[0].startswith(short + "("):
        return None
    text, depth = "", 0
    for used, line in enumerate(lines, 1):
        text += (" " if text else "") + line.strip()
        depth = text.count("(") - text.count(")")
        if depth == 0:
            break
    if depth != 0:
        return None
    args, _, ret = text[len(short):].partition(" -> ")
    return args, (ret or None), used


def _one_line_signature(fn):
    """`fn` (a pybind11 function) behind a thin wrapper whose docstring opens with its signature
    on one line, the form autodoc reads (for this build only; the module is not changed)."""
    found = _leading_signature(fn.__name__, fn.__doc__)
    if not found:
        return fn
    args, ret, used = found

    def wrapper(*a, **k):
        return fn(*a, **k)

    wrapper.__name__ = wrapper.__qualname__ = fn.__name__
    wrapper.__module__ = "gimbal"
    head = fn.__name__ + args + (f" -> {ret}" if ret else "")
    wrapper.__doc__ = "\n".join([head] + fn.__doc__.splitlines()[used:])
    return wrapper


for _name in gimbal.__all__:
    if isinstance(getattr(gimbal, _name), types.BuiltinFunctionType):
        setattr(gimbal, _name, _one_line_signature(getattr(gimbal, _name)))


def _docstring_as_literal(app, what, name, obj, options, lines):
    if what == "module" or not any(line.strip() for line in lines):
        return
    while lines and not lines[0].strip():
        lines.pop(0)
    while lines and not lines[-1].strip():
        lines.pop()
    lines[:] = ["::", ""] + [("    " + line) if line.strip() else "" for line in lines] + [""]


def setup(app):
    app.connect("autodoc-process-docstring", _docstring_as_literal)
