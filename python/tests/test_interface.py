"""The array interface: shapes, dtypes (float32 computes in float32), non-contiguous input,
degrees, out=, and the ValueError messages for bad input."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import gimbal
from conftest import (
    ALL_SEQS, FLOAT32_TOL, ROTATION_TOL, angle_diff, frobenius, random_quaternions,
    random_rotations,
)


def test_conventions_lists_the_24_scipy_names():
    assert gimbal.conventions() == ALL_SEQS
    assert "rzyx" in gimbal.valid_convention_names()


# --- shapes ---


@pytest.mark.parametrize("batch", [(), (1,), (7,), (2, 3), (2, 1, 4), (0,), (3, 0)])
def test_any_leading_batch_shape(batch, rng):
    n = int(np.prod(batch, dtype=int))
    R_flat = random_rotations(rng, max(n, 1))[:n]
    R = R_flat.reshape(batch + (3, 3))
    q = gimbal.matrix_to_quaternion(R, scalar_first=True)
    e = gimbal.matrix_to_euler(R, "ZXZ")
    assert q.shape == batch + (4,) and e.shape == batch + (3,)
    assert gimbal.quaternion_to_matrix(q, scalar_first=True).shape == batch + (3, 3)
    assert gimbal.euler_to_matrix(e, "ZXZ").shape == batch + (3, 3)
    assert gimbal.euler_to_quaternion(e, "ZXZ", scalar_first=True).shape == batch + (4,)
    assert gimbal.quaternion_to_euler(q, "ZXZ", scalar_first=True).shape == batch + (3,)
    assert gimbal.nearest_rotation(R).shape == batch + (3, 3)
    ok = gimbal.is_rotation(R)
    _, (lock, *_) = gimbal.matrix_to_euler(R, "ZXZ", return_lock=True)
    if batch == ():
        assert isinstance(ok, bool) and isinstance(lock, bool)
    else:
        assert ok.shape == batch and ok.dtype == np.bool_ and lock.shape == batch
    # Batched results are the flat results, element by element.
    np.testing.assert_array_equal(e.reshape(-1, 3), gimbal.matrix_to_euler(R_flat, "ZXZ"))
    if n:
        # A lone matrix takes the scalar path, element 0 of 8 or more the SIMD kernel: the same
        # within the batch engine's 4-ulp budget (docs/batch.md), not always to the bit.
        np.testing.assert_array_max_ulp(e.reshape(-1, 3)[0],
                                        gimbal.matrix_to_euler(R_flat[0], "ZXZ"), maxulp=4)


def test_python_lists_and_integers_become_float64():
    R = gimbal.euler_to_matrix([0, 0, 0], "ZYX")
    assert R.dtype == np.float64
    np.testing.assert_array_equal(R, np.eye(3))
    e = gimbal.matrix_to_euler(np.eye(3, dtype=np.int32), "ZYX")
    assert e.dtype == np.float64 and (e == 0).all()
    # A 90-degree turn about z as an integer matrix.
    Rz = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]], dtype=np.int64)
    np.testing.assert_allclose(gimbal.matrix_to_euler(Rz, "ZYX"), [np.pi / 2, 0, 0], atol=1e-15)
    np.testing.assert_array_equal(gimbal.matrix_to_quaternion(Rz.astype(np.int8), scalar_first=True),
                                  gimbal.matrix_to_quaternion(Rz.astype(np.float64), scalar_first=True))
    np.testing.assert_array_equal(gimbal.matrix_to_quaternion(np.eye(3, dtype=np.uint16), scalar_first=True), [1, 0, 0, 0])


# --- float32 ---


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yxy"])
def test_float32_computes_in_float32(seq, rng):
    R64 = random_rotations(rng, 4000)
    R32 = R64.astype(np.float32)
    e32 = gimbal.matrix_to_euler(R32, seq)
    assert e32.dtype == np.float32
    # Against the float64 computation on the same (rounded) input: within float tolerance.
    e64 = gimbal.matrix_to_euler(R32.astype(np.float64), seq)
    far = np.abs(np.cos(e64[:, 1]) if seq[0].lower() != seq[2].lower() else np.sin(e64[:, 1])) > 1e-2
    assert angle_diff(e32, e64)[far].max() <= FLOAT32_TOL
    # Not a float64 computation rounded at the end: that would equal e64 rounded everywhere.
    assert (e32 != e64.astype(np.float32)).any()
    for fn, arg in [(gimbal.matrix_to_quaternion, R32), (gimbal.nearest_rotation, R32),
                    (gimbal.euler_to_matrix, (e32, seq)), (gimbal.euler_to_quaternion, (e32, seq))]:
        out = fn(*arg) if isinstance(arg, tuple) else fn(arg)
        assert out.dtype == np.float32
    q32 = gimbal.matrix_to_quaternion(R32, scalar_first=True)
    assert gimbal.quaternion_to_matrix(q32, scalar_first=True).dtype == np.float32
    assert gimbal.quaternion_to_euler(q32, seq, scalar_first=True).dtype == np.float32
    assert frobenius(gimbal.euler_to_matrix(e32, seq), R64).max() <= FLOAT32_TOL
    assert bool(gimbal.is_rotation(R32).all())  # float32 default tolerance 1e-4


# --- memory layout ---


def test_non_contiguous_and_byte_swapped_input_give_the_same_result(rng):
    R = random_rotations(rng, 200)
    ref = gimbal.matrix_to_euler(R, "ZYX")
    big = np.zeros((400, 3, 3))
    big[::2] = R
    strided = big[::2]
    assert not strided.flags.c_contiguous
    np.testing.assert_array_equal(gimbal.matrix_to_euler(strided, "ZYX"), ref)
    fortran = np.asfortranarray(R)
    np.testing.assert_array_equal(gimbal.matrix_to_euler(fortran, "ZYX"), ref)
    transposed = np.ascontiguousarray(R.transpose(0, 2, 1)).transpose(0, 2, 1)  # R, as a view
    np.testing.assert_array_equal(gimbal.matrix_to_euler(transposed, "ZYX"), ref)
    swapped = R.astype(">f8")
    np.testing.assert_array_equal(gimbal.matrix_to_euler(swapped, "ZYX"), ref)
    angles = np.asfortranarray(ref)
    np.testing.assert_array_equal(gimbal.euler_to_matrix(angles, "ZYX"),
                                  gimbal.euler_to_matrix(ref, "ZYX"))
    np.testing.assert_array_equal(R, strided)  # the input is not modified


def test_out_argument(rng):
    R = random_rotations(rng, 50)
    out = np.empty((50, 3))
    got = gimbal.matrix_to_euler(R, "ZYX", out=out)
    assert got is out
    np.testing.assert_array_equal(out, gimbal.matrix_to_euler(R, "ZYX"))
    q = np.empty((50, 4))
    assert gimbal.matrix_to_quaternion(R, out=q, scalar_first=True) is q
    M = np.empty((50, 3, 3))
    assert gimbal.euler_to_matrix(out, "ZYX", out=M) is M
    assert frobenius(M, R).max() <= ROTATION_TOL
    with pytest.raises(ValueError, match=r"out: expected shape \(50, 3\), got \(50, 4\)"):
        gimbal.matrix_to_euler(R, "ZYX", out=q)
    with pytest.raises(ValueError, match="out: dtype must be float64, got float32"):
        gimbal.matrix_to_euler(R, "ZYX", out=out.astype(np.float32))
    with pytest.raises(ValueError, match="out: must be C-contiguous"):
        gimbal.matrix_to_euler(R, "ZYX", out=np.empty((3, 50)).T)
    ro = np.empty((50, 3))
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="out: is read-only"):
        gimbal.matrix_to_euler(R, "ZYX", out=ro)
    with pytest.raises(ValueError, match="out: overlaps the input"):
        gimbal.matrix_to_quaternion(R, out=R.reshape(-1)[: 50 * 4].reshape(50, 4), scalar_first=True)


# --- degrees ---


def test_degrees_convert_at_the_edges(rng):
    R = random_rotations(rng, 100)
    for seq in ("ZYX", "zxz"):
        rad = gimbal.matrix_to_euler(R, seq)
        np.testing.assert_array_equal(gimbal.matrix_to_euler(R, seq, degrees=True), np.rad2deg(rad))
        q = gimbal.matrix_to_quaternion(R, scalar_first=True)
        np.testing.assert_array_equal(gimbal.quaternion_to_euler(q, seq, degrees=True, scalar_first=True),
                                      np.rad2deg(gimbal.quaternion_to_euler(q, seq, scalar_first=True)))
        deg = np.rad2deg(rad)
        np.testing.assert_array_equal(gimbal.euler_to_matrix(deg, seq, degrees=True),
                                      gimbal.euler_to_matrix(np.deg2rad(deg), seq))
        np.testing.assert_array_equal(gimbal.euler_to_quaternion(deg, seq, degrees=True, scalar_first=True),
                                      gimbal.euler_to_quaternion(np.deg2rad(deg), seq, scalar_first=True))
    np.testing.assert_allclose(gimbal.euler_to_matrix([90, 0, 0], "ZYX", degrees=True),
                               [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-16)
    assert gimbal.euler_to_matrix(np.float32([90, 0, 0]), "ZYX", degrees=True).dtype == np.float32


# --- seq spellings ---


def test_every_convention_spelling(rng):
    R = random_rotations(rng, 20)
    same = {"ZYX": ["ypr", "rzyx"], "XYZ": ["rxyz"], "xyz": ["rpy", "sxyz"],
            "zxz": ["szxz"], "YZY": ["ryzy"]}
    for base, aliases in same.items():
        for a in aliases:
            np.testing.assert_array_equal(gimbal.matrix_to_euler(R, a), gimbal.matrix_to_euler(R, base))
    # Lower case = extrinsic, upper = intrinsic, as SciPy: extrinsic xyz = intrinsic ZYX reversed.
    np.testing.assert_allclose(gimbal.matrix_to_euler(R, "xyz")[:, ::-1],
                               gimbal.matrix_to_euler(R, "ZYX"), atol=1e-15)


# --- errors ---


@pytest.mark.parametrize("fn, arg, name, expected", [
    (gimbal.matrix_to_euler, np.zeros((4, 3)), "R", r"\(3, 3\) or \(\.\.\., 3, 3\), got \(4, 3\)"),
    (gimbal.matrix_to_euler, np.zeros(9), "R", r"got \(9,\)"),
    (gimbal.matrix_to_euler, np.zeros((2, 3, 4)), "R", r"got \(2, 3, 4\)"),
    (gimbal.matrix_to_quaternion, np.zeros((3,)), "R", r"got \(3,\)"),
    (gimbal.nearest_rotation, np.zeros((3, 2)), "R", r"got \(3, 2\)"),
    (gimbal.is_rotation, np.float64(1.0), "R", r"got \(\)"),
    (gimbal.quaternion_to_matrix, np.zeros((5, 3)), "q", r"\(4,\) or \(\.\.\., 4\), got \(5, 3\)"),
    (gimbal.quaternion_to_euler, np.zeros((2, 2)), "q", r"got \(2, 2\)"),
    (gimbal.euler_to_matrix, np.zeros((3, 4)), "angles", r"\(3,\) or \(\.\.\., 3\), got \(3, 4\)"),
    (gimbal.euler_to_quaternion, [1.0, 2.0], "angles", r"got \(2,\)"),
])
def test_wrong_shape_names_argument_and_shape(fn, arg, name, expected):
    args = (arg, "ZYX") if fn in (gimbal.matrix_to_euler, gimbal.quaternion_to_euler,
                                  gimbal.euler_to_matrix, gimbal.euler_to_quaternion) else (arg,)
    with pytest.raises(ValueError, match=rf"^{name}: expected shape .*{expected}$"):
        fn(*args)


@pytest.mark.parametrize("bad", [
    np.zeros((3, 3), dtype=np.complex128), np.zeros((3, 3), dtype=bool),
    np.zeros((3, 3), dtype=np.float16), np.zeros((3, 3), dtype=np.longdouble),
    np.zeros((3, 3), dtype=object), np.full((3, 3), "a"),
])
def test_wrong_dtype(bad):
    with pytest.raises(ValueError, match=rf"^R: dtype {bad.dtype} is not supported; pass float64 or float32"):
        gimbal.matrix_to_euler(bad, "ZYX")
    with pytest.raises(ValueError, match=r"^R: dtype"):
        gimbal.is_rotation(bad)


def test_ragged_input():
    with pytest.raises(ValueError):
        gimbal.euler_to_matrix([[1.0, 2.0, 3.0], [1.0, 2.0]], "ZYX")


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_values_name_argument_and_index(value, rng):
    R = random_rotations(rng, 12).reshape(3, 4, 3, 3)
    R[2, 1, 0, 2] = value
    text = "inf" if value == np.inf else "-inf" if value == -np.inf else "nan"
    for fn in (lambda x: gimbal.matrix_to_euler(x, "ZYX"), gimbal.matrix_to_quaternion,
               gimbal.nearest_rotation, lambda x: gimbal.matrix_to_euler(x.astype(np.float32), "zxz")):
        with pytest.raises(ValueError, match=rf"^R: non-finite value {text} at index \(2, 1, 0, 2\)$"):
            fn(R)
    q = random_quaternions(rng, 5)
    q[4, 3] = value
    for fn in (gimbal.quaternion_to_matrix, lambda x: gimbal.quaternion_to_euler(x, "XYZ", scalar_first=True)):
        with pytest.raises(ValueError, match=rf"^q: non-finite value {text} at index \(4, 3\)$"):
            fn(q)
    a = np.zeros(3)
    a[1] = value
    for fn in (gimbal.euler_to_matrix, gimbal.euler_to_quaternion):
        with pytest.raises(ValueError, match=rf"^angles: non-finite value {text} at index \(1,\)$"):
            fn(a, "ZYX")
    # The check covers every chunk, not just the first (the wrapper works in 256 KiB chunks).
    big = np.zeros((20000, 3))
    big[-1, 2] = value
    with pytest.raises(ValueError, match=r"at index \(19999, 2\)"):
        gimbal.euler_to_matrix(big, "ZYX")
    # is_rotation answers instead of raising.
    assert gimbal.is_rotation(R).tolist() == [[True] * 4, [True] * 4, [True, False, True, True]]


def test_bad_seq_lists_the_valid_names():
    for bad in ["ZZY", "XYz", "abc", "", "rZYX", "xyzx", "zyxz"]:
        with pytest.raises(ValueError, match=rf"^seq: unknown Euler convention '{bad}'; valid: intrinsic") as e:
            gimbal.matrix_to_euler(np.eye(3), bad)
        for name in ALL_SEQS + ["rzyx", "sxyz", "rpy", "ypr"]:
            assert name in str(e.value)
    for fn in (gimbal.euler_to_matrix, gimbal.euler_to_quaternion):
        with pytest.raises(ValueError, match="^seq: unknown"):
            fn(np.zeros(3), "ABC")
    with pytest.raises(ValueError, match="^seq: unknown"):
        gimbal.quaternion_to_euler([1.0, 0, 0, 0], "XX", scalar_first=True)


def test_zero_quaternion_and_non_unit_quaternions(rng):
    q = random_quaternions(rng, 10)
    R = gimbal.quaternion_to_matrix(q, scalar_first=True)
    # Non-unit quaternions are normalised, as SciPy does, when asked (orthonormalize=True).
    scale = rng.uniform(1e-3, 1e3, size=(10, 1))
    kw = dict(scalar_first=True, orthonormalize=True)
    assert frobenius(gimbal.quaternion_to_matrix(q * scale, **kw), R).max() <= ROTATION_TOL
    assert frobenius(gimbal.quaternion_to_matrix(q * scale, **kw), Rotation.from_quat((q * scale)[:, [1, 2, 3, 0]]).as_matrix()).max() <= ROTATION_TOL
    assert angle_diff(gimbal.quaternion_to_euler(q * scale, "ZYX", **kw), gimbal.quaternion_to_euler(q, "ZYX", scalar_first=True)).max() <= 1e-14
    np.testing.assert_allclose(gimbal.quaternion_to_matrix([2, 0, 0, 0], **kw), np.eye(3), atol=0)
    q[7] = 0
    with pytest.raises(ValueError, match=r"^q: zero quaternion \(no rotation\) at index \(7,\)$"):
        gimbal.quaternion_to_matrix(q, scalar_first=True)
    with pytest.raises(ValueError, match=r"^q: zero quaternion"):
        gimbal.quaternion_to_euler(np.zeros(4), "ZYX", scalar_first=True)


def test_matrices_are_checked_by_default(rng):
    R = random_rotations(rng, 6)
    R[4] *= 1.01
    with pytest.raises(ValueError, match=r"^R: not a rotation matrix at index \(4,\): max \|R\^T R - I\| = 0.0201"):
        gimbal.matrix_to_euler(R, "ZYX")
    gimbal.matrix_to_euler(R, "ZYX", check=False)  # the caller vouches for the input
    R[4] = -R[3]
    with pytest.raises(ValueError, match=r"^R: not a rotation matrix at index \(4,\): det = -1 <= 0"):
        gimbal.matrix_to_quaternion(R, scalar_first=True)


def test_bad_keywords():
    with pytest.raises(ValueError, match="^lock_split: must be 'third' or 'first'"):
        gimbal.matrix_to_euler(np.eye(3), "ZYX", lock_split="second")
    with pytest.raises(ValueError, match="^lock_tolerance: must be a finite number >= 0"):
        gimbal.matrix_to_euler(np.eye(3), "ZYX", lock_tolerance=-1.0)
    with pytest.raises(ValueError, match="^previous: only used with continuous=True"):
        gimbal.matrix_to_euler(np.eye(3), "ZYX", previous=[0, 0, 0])
    with pytest.raises(ValueError, match=r"^previous: expected shape \(3,\)"):
        gimbal.matrix_to_euler(np.eye(3), "ZYX", continuous=True, previous=[0, 0])
    with pytest.raises(ValueError, match="^previous: non-finite"):
        gimbal.matrix_to_euler(np.eye(3), "ZYX", continuous=True, previous=[0, np.nan, 0])
    with pytest.raises(ValueError, match="^tol: must be a number >= 0"):
        gimbal.is_rotation(np.eye(3), tol=-1)
    with pytest.raises(TypeError):
        gimbal.matrix_to_euler(np.eye(3), "ZYX", True, True)  # options are keyword-only


def test_docstrings_carry_the_conventions():
    for fn in (gimbal.matrix_to_euler, gimbal.quaternion_to_euler, gimbal.euler_to_matrix, gimbal.euler_to_quaternion):
        doc = fn.__doc__
        assert doc.startswith(fn.__name__ + "(")
        for word in ("intrinsic", "extrinsic", "'ZYX'", "rzyx", "degrees", "ValueError"):
            assert word in doc, (fn.__name__, word)
    for word in ("alternate", "continuous", "return_lock", "lock_split", "[-pi/2, pi/2]", "[0, pi]"):
        assert word in gimbal.matrix_to_euler.__doc__
    assert "(x, y, z, w)" in gimbal.matrix_to_quaternion.__doc__


def test_stubs_match_the_module():
    """__init__.pyi declares exactly the public functions, with the keywords they accept."""
    import ast
    import inspect
    import pathlib
    import re

    stub = pathlib.Path(gimbal.__file__).with_name("__init__.pyi")
    assert pathlib.Path(gimbal.__file__).with_name("py.typed").exists()
    tree = ast.parse(stub.read_text())
    declared = {}
    classes = {node.name for node in tree.body if isinstance(node, ast.ClassDef)}
    assert {"LockInfo", "RotationSpline", "IdentifyResult"} <= classes
    assert gimbal.LockInfo._fields == ("locked", "combination", "value", "distance")
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            a = node.args
            declared[node.name] = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
        elif isinstance(node, ast.ClassDef):  # a class: the keywords of its constructor
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and item.name == "__init__":
                    a = item.args
                    declared[node.name] = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs][1:]
    # Classes the stub gives no constructor (LockInfo, the identify result types) are returned,
    # not called: only functions and constructors are compared with the docstrings.
    assert sorted(declared) == sorted(set(gimbal.__all__) - (classes - set(declared)))
    for name, params in declared.items():
        first_line = inspect.getdoc(getattr(gimbal, name)).split(")")[0]
        in_doc = re.findall(r"(\w+)(?:=[^,]*)?(?:,|$)", first_line.split("(", 1)[1].replace("*,", ""))
        assert params == in_doc, (name, params, in_doc)
