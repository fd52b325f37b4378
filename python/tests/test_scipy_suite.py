"""SciPy's own test files for Rotation, Slerp, RotationSpline and RigidTransform, run against
gimbal's classes.

The files ship inside SciPy's wheel (scipy/spatial/transform/tests/). This test copies them
from the installed SciPy into a temporary folder, swaps the import of the classes
(`from scipy.spatial.transform import Rotation, ...` -> `from gimbal import ...`), and runs them
in a separate pytest with a small conftest: an `xp` fixture that is NumPy (SciPy's array-API
backends are SciPy's business), tests of SciPy internals skipped with a reason, and the
deliberate differences (docs/python.md, "Switching from SciPy") marked as strict expected
failures, so a new failure and a fixed one both fail this test. test_rigid_transform.py runs
whole, with no expected failure (SciPy 1.17.1 and 1.18.1).

Only SciPy 1.17 and 1.18 have a list here (the N-d API arrived in 1.17); other versions skip
with the reason. The counts of the last run are printed (pytest -s) and kept in docs/python.md.
"""

from __future__ import annotations

import json
import pathlib
import re
import subprocess
import sys

import pytest

scipy = pytest.importorskip("scipy")

SUITE_FILES = ("test_rotation.py", "test_rotation_spline.py", "test_rotation_groups.py",
               "test_rigid_transform.py")
SUPPORTED = ("1.17", "1.18")

# Tests of SciPy's internals, not of the classes' behaviour: skipped, with the reason.
# (pattern on the test's name, reason)
INTERNALS = [
    (r"^test_cython_backend_selection$", "SciPy's choice between its Cython and array-API backends"),
    (r"^test_.*_device\b|^test_device", "array-API devices (SciPy's array-API support)"),
]

# Deliberate differences: expected to fail, strictly (an unexpected pass fails too). Keys are
# regular expressions matched against the whole test name (with or without its [...] id); each
# reason names the difference as docs/python.md, "Switching from SciPy", documents it. The same
# list holds for SciPy 1.17.1 and 1.18.1 (measured).
_NO_WARNING = "gimbal lock: gimbal never warns (as_euler(..., return_lock=True) reports it)"
_ULP = ("as_matrix: gimbal writes the diagonal as 1 - 2 (y^2 + z^2), so where SciPy's "
        "w^2 + x^2 - y^2 - z^2 is exactly 0 gimbal gives 2.2e-16 (one ulp of 1); the test "
        "asks atol=1e-16")
_SIGN = ("quaternion sign: gimbal's constructors from matrices, Euler angles, rotation vectors "
         "and align_vectors return the canonical sign (w >= 0); SciPy's depend on the algorithm "
         "(same rotation, the same as_quat(canonical=True))")
_ULP_SPLINE = ("RotationSpline of equal rotations: gimbal's compiled spline gives a rate of "
               "5.6e-17 (one rounding of q_k^-1 q_(k+1) for equal q) where SciPy's is exactly 0; "
               "the test asks atol=1e-17")
EXPECTED_FAILURES: dict[str, str] = {
    r"test_as_euler_degenerate_(a?symmetric)_axes\[numpy-False-.*\]": _NO_WARNING,
    r"test_as_davenport_degenerate\[numpy-False\]": _NO_WARNING,
    r"test_as_matrix_single_nd_quaternion\[numpy-[1-5]\]": _ULP,
    r"test_as_matrix_from_square_input": _ULP,
    r"test_as_matrix_from_generic_input": _ULP,
    r"test_repr_rotation_sequence": _ULP + " (the repr prints it)",
    r"test_align_vectors_no_noise": _SIGN,
    r"test_compare_from_davenport_from_euler": _SIGN,
    r"test_constant_attitude": _ULP_SPLINE,
}

CONFTEST = '''
import json, re
import numpy
import pytest

_rules = json.loads({rules!r})


def _numpy_namespace():
    """NumPy as SciPy's own `xp` fixture gives it: NumPy 2 itself, older NumPy through SciPy's
    vendored array_api_compat wrapper (xp.concat, __array_namespace_info__, ...)."""
    if int(numpy.__version__.split(".")[0]) >= 2:
        return numpy
    try:
        from scipy._external.array_api_compat import numpy as compat
    except ImportError:
        from scipy._lib.array_api_compat import numpy as compat
    return compat


@pytest.fixture(params=[pytest.param(_numpy_namespace(), id="numpy")])
def xp(request):
    return request.param


@pytest.fixture
def devices():
    pytest.skip("array-API devices: SciPy's array-API support, not the classes")


def pytest_collection_modifyitems(config, items):
    for item in items:
        name = item.name.split("[")[0]
        for pattern, reason in _rules["internals"]:
            if re.search(pattern, name):
                item.add_marker(pytest.mark.skip(reason="SciPy internal: " + reason))
        for pattern, reason in _rules["xfail"].items():
            if re.fullmatch(pattern, item.name) or re.fullmatch(pattern, name):
                item.add_marker(pytest.mark.xfail(reason=reason, strict=True))
                break
'''


def _suite_dir() -> pathlib.Path | None:
    here = pathlib.Path(scipy.__file__).parent / "spatial" / "transform" / "tests"
    return here if all((here / f).exists() for f in SUITE_FILES) else None


def _rewrite(source: str) -> str:
    """Imports of the public classes from gimbal; everything else (SciPy's helpers, private
    functions the spline test checks) stays SciPy's."""
    source = re.sub(r"from scipy\.spatial\.transform import ([A-Za-z_, ]+)\n",
                    lambda m: f"from gimbal import {m.group(1)}\n", source)
    # SciPy's marks read its table of array-API capabilities, keyed by SciPy's own methods:
    # no marks for gimbal's (the `xp` fixture is NumPy alone).
    first = re.search(r"^(pytestmark|def |class |@)", source, flags=re.M)
    stubs = ("def make_xp_pytest_marks(*args, **kwargs):\n    return []\n\n\n"
             "def make_xp_test_case(*args, **kwargs):\n    return lambda f: f\n\n\n")
    return source[:first.start()] + stubs + source[first.start():]


def test_scipy_suite_against_gimbal(tmp_path):
    version = ".".join(scipy.__version__.split(".")[:2])
    if version not in SUPPORTED:
        pytest.skip(f"SciPy {scipy.__version__}: the adapter has expected-failure lists for SciPy "
                    f"{', '.join(SUPPORTED)} (the N-d Rotation API and its tests came with 1.17)")
    source = _suite_dir()
    if source is None:
        pytest.skip(f"SciPy {scipy.__version__} does not ship {', '.join(SUITE_FILES)}")
    suite = tmp_path / "scipy_suite"
    suite.mkdir()
    for name in SUITE_FILES:
        (suite / name).write_text(_rewrite((source / name).read_text()))
    rules = json.dumps({"internals": INTERNALS, "xfail": EXPECTED_FAILURES})
    (suite / "conftest.py").write_text(CONFTEST.format(rules=rules))
    report = tmp_path / "report.xml"
    proc = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-rfEX",
         "-W", "ignore::pytest.PytestUnknownMarkWarning", f"--junitxml={report}",
         "--rootdir", str(suite), str(suite)],
        cwd=tmp_path, capture_output=True, text=True, timeout=1800)
    tail = proc.stdout[-6000:] + proc.stderr[-2000:]
    counts = re.findall(r"(\d+) (passed|failed|skipped|xfailed|xpassed|errors?)", proc.stdout)
    print(f"\nSciPy {scipy.__version__} suite against gimbal:", ", ".join(f"{n} {k}" for n, k in counts))
    assert proc.returncode == 0, tail
