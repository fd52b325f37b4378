"""The finite rotation groups of Rotation.create_group (SciPy's names and arguments).

The polyhedral groups as unit quaternions (x, y, z, w), one of each +-q pair (Conway and
Smith, "On Quaternions and Octonions", ch. 3): T (12) is the unit Hurwitz quaternions (the
24-cell's vertices), O (24) adds (+-1, +-1, 0, 0)/sqrt(2) in every position, I (60) adds the
even permutations of (0, +-1, +-phi, +-1/phi)/2 on T. Cn: n turns of 2 pi k / n about `axis`;
Dn adds n half turns about axes at angles pi k / n in the plane perpendicular to it, the first
along the next coordinate axis (x -> y, y -> z, z -> x), as SciPy.
"""

from __future__ import annotations

import functools
import itertools

import numpy as np

from . import _gimbal

_PHI = (1 + np.sqrt(5)) / 2


def _unique_rotations(quats) -> np.ndarray:
    """One of each +-q pair, in the order first seen: each q with its first non-zero component
    made positive, the entries rounded (the tables are exact to a few ulps, their distinct
    entries differ by more than 0.1), then the first index of each distinct row."""
    q = np.asarray(quats, dtype=np.float64)
    first = np.argmax(np.abs(q) > 1e-12, axis=1)
    signed = q * np.sign(q[np.arange(len(q)), first])[:, None]
    _, index = np.unique(np.round(signed, 9), axis=0, return_index=True)
    return q[np.sort(index)]


def _signed(v):
    """Every sign choice of the non-zero entries of v."""
    nz = [i for i, x in enumerate(v) if x != 0]
    for signs in itertools.product((1.0, -1.0), repeat=len(nz)):
        w = list(v)
        for i, s in zip(nz, signs):
            w[i] = s * w[i]
        yield w


def _tetrahedral() -> list:
    quats = [list(row) for row in np.eye(4)]
    quats += list(_signed([0.5, 0.5, 0.5, 0.5]))
    return quats


def _octahedral() -> list:
    c = np.sqrt(0.5)
    extra = []
    for i, j in itertools.combinations(range(4), 2):
        v = [0.0] * 4
        v[i] = v[j] = c
        extra += list(_signed(v))
    return _tetrahedral() + extra


def _even_permutations():
    for p in itertools.permutations(range(4)):
        inversions = sum(1 for i in range(4) for j in range(i + 1, 4) if p[i] > p[j])
        if inversions % 2 == 0:
            yield p


def _icosahedral() -> list:
    base = [0.0, 0.5, _PHI / 2, 0.5 / _PHI]
    extra = []
    for p in _even_permutations():
        v = [base[p[k]] for k in range(4)]
        extra += list(_signed(v))
    return _tetrahedral() + extra


def _cyclic(n: int, axis: int) -> np.ndarray:
    rotvec = np.zeros((n, 3))
    rotvec[:, axis] = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return _gimbal.rotvec_to_quaternion(rotvec)


def _dihedral(n: int, axis: int) -> np.ndarray:
    theta = np.linspace(0, np.pi, n, endpoint=False)
    rotvec = np.zeros((n, 3))
    rotvec[:, (axis + 1) % 3] = np.pi * np.cos(theta)
    rotvec[:, (axis + 2) % 3] = np.pi * np.sin(theta)
    return np.concatenate([_cyclic(n, axis), _gimbal.rotvec_to_quaternion(rotvec)])


_AXES = ("x", "y", "z", "X", "Y", "Z")
_POLYHEDRAL = {"T": _tetrahedral, "O": _octahedral, "I": _icosahedral}


@functools.lru_cache(maxsize=None)
def _polyhedral(symbol: str) -> np.ndarray:
    """The table of T, O or I, made once (read-only; create_group returns copies)."""
    table = _unique_rotations(_POLYHEDRAL[symbol]())
    table.flags.writeable = False
    return table


def create_group(group, axis="Z") -> np.ndarray:
    """Quaternions (order, 4) of the group (a new array); SciPy's argument checks and
    messages."""
    if isinstance(group, str) and axis in _AXES and group in _POLYHEDRAL:
        return _polyhedral(group).copy()
    if not isinstance(group, str):
        raise ValueError("`group` argument must be a string")
    if axis not in _AXES:
        raise ValueError("`axis` must be one of " + ", ".join(_AXES))
    if group in ("I", "O", "T"):
        symbol, order = group, 1
    elif group[:1] in ("C", "D") and group[1:].isdigit():
        symbol, order = group[:1], int(group[1:])
    else:
        raise ValueError("`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'")
    if order < 1:
        raise ValueError("Group order must be positive")
    k = "xyz".index(axis.lower())
    if symbol in _POLYHEDRAL:
        return _polyhedral(symbol).copy()
    if symbol == "D":
        return _dihedral(order, k)
    return _cyclic(order, k)
