"""The type stubs of the SciPy-compatible classes (gimbal/__init__.pyi) against the classes
themselves: every public method, property and protocol method the class defines is declared,
with the parameters it takes (names, order and which are keyword-only), and nothing is declared
that the class lacks. The module functions' stubs are checked in test_interface.py."""

from __future__ import annotations

import ast
import inspect
import pathlib

import pytest

import gimbal

CLASSES = ("Rotation", "RigidTransform", "Slerp", "RotationSpline")
# Protocol methods a SciPy user calls through syntax; the stub must declare each one the class
# defines. Pickling and repr hooks (__getstate__, __reduce__, __repr__) are object's in type
# checkers' eyes and need no declaration.
PROTOCOL = {"__init__", "__call__", "__mul__", "__rmul__", "__pow__", "__len__", "__bool__",
            "__iter__", "__getitem__", "__setitem__"}


def _stub_classes() -> dict:
    tree = ast.parse(pathlib.Path(gimbal.__file__).with_name("__init__.pyi").read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef) and node.name in CLASSES:
            members = {}
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    a = item.args
                    params = [x.arg for x in a.posonlyargs + a.args]
                    members.setdefault(item.name, (params, [x.arg for x in a.kwonlyargs]))
            out[node.name] = members
    return out


def _runtime_members(cls) -> dict:
    out = {}
    for name, value in vars(cls).items():
        if name.startswith("_") and name not in PROTOCOL:
            continue
        if isinstance(value, property):
            out[name] = None
            continue
        fn = value.__func__ if isinstance(value, (staticmethod, classmethod)) else value
        if not callable(fn):
            continue
        sig = inspect.signature(fn)
        positional = [p.name for p in sig.parameters.values()
                      if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
        keyword = [p.name for p in sig.parameters.values() if p.kind == p.KEYWORD_ONLY]
        out[name] = (positional, keyword)
    return out


@pytest.mark.parametrize("name", CLASSES)
def test_class_stubs_declare_every_public_member_with_its_parameters(name):
    stubs = _stub_classes()
    assert name in stubs, f"{name} has no class in __init__.pyi"
    declared, runtime = stubs[name], _runtime_members(getattr(gimbal, name))
    assert sorted(declared) == sorted(runtime), (
        f"{name}: missing from the stub {sorted(set(runtime) - set(declared))}, "
        f"declared but absent {sorted(set(declared) - set(runtime))}")
    for member, params in runtime.items():
        if params is None:  # a property: the stub declares a getter taking self
            assert declared[member] == (["self"], []), (name, member, declared[member])
            continue
        assert declared[member] == params, (name, member, declared[member], params)
