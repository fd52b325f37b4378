"""The web page's "copy as" snippets for SciPy, transforms3d and gimbal Python, executed (gimbal
C++ and Eigen compiled and run): each must give the rotation the page shows (its matrix, from
gimbal's core compiled to WebAssembly) to 1e-12.

The snippets come from the WebAssembly module itself (web/tests/dump_snippets.mjs under Node),
so the test needs the built page (bash scripts/web.sh --build-only, or scripts/test_web.sh) and
node; without them it is skipped, with the reason.
"""

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
WEB_DIR = Path(os.environ.get("GIMBAL_WEB_DIR", REPO / "build" / "web"))


def _cases():
    if shutil.which("node") is None:
        pytest.skip("node is not installed")
    if not (WEB_DIR / "gimbal.wasm").exists():
        pytest.skip(f"{WEB_DIR / 'gimbal.wasm'} not built (bash scripts/web.sh --build-only)")
    out = subprocess.run(
        ["node", str(REPO / "web" / "tests" / "dump_snippets.mjs")],
        check=True, capture_output=True, text=True, env={**os.environ, "GIMBAL_WEB_DIR": str(WEB_DIR)},
    )
    return json.loads(out.stdout)


@pytest.fixture(scope="module")
def cases():
    return _cases()


def _run(code: str) -> dict:
    namespace: dict = {}
    exec(compile(code, "<snippet>", "exec"), namespace)  # the snippet is the page's own text
    return namespace


def test_scipy_snippets_give_the_page_rotation(cases):
    assert len(cases) > 50
    for case in cases:
        ns = _run(case["snippets"]["scipy"])
        got = ns["rotation"].as_matrix()
        want = np.array(case["matrix"]).reshape(3, 3)
        assert np.max(np.abs(got - want)) <= 1e-12, (case["input"], case["snippets"]["scipy"], got, want)


def test_transforms3d_snippets_give_the_page_rotation(cases):
    for case in cases:
        ns = _run(case["snippets"]["transforms3d"])
        got = np.asarray(ns["world_from_body"], dtype=float)
        want = np.array(case["matrix"]).reshape(3, 3)
        assert np.max(np.abs(got - want)) <= 1e-12, (case["input"], case["snippets"]["transforms3d"], got, want)


def test_gimbal_python_snippets_give_the_page_rotation(cases):
    # Needs the built module (PYTHONPATH=build/python: ctest python_tests, scripts/test_web.sh
    # once the module is built). Quaternions are x y z w unless the snippet says scalar_first=True.
    pytest.importorskip("gimbal", reason="the gimbal module is not built (cmake --build build --target gimbal_python)")
    for case in cases:
        code = case["snippets"]["python"]
        if case["input"]["from"] == "quat":
            assert "scalar_first=True" in code, code
        ns = _run(code)
        got = np.asarray(ns["world_from_body"], dtype=float)
        want = np.array(case["matrix"]).reshape(3, 3)
        assert np.max(np.abs(got - want)) <= 1e-12, (case["input"], code, got, want)


def test_every_snippet_names_the_input_convention(cases):
    # The SciPy sequence and the transforms3d axes follow docs/conventions.md's peer table.
    for case in cases:
        rep = case["input"]["from"]
        if not rep.startswith("euler:"):
            continue
        s = case["snippets"]
        assert "from_euler(" in s["scipy"]
        assert "axes=\"" in s["transforms3d"]
        assert rep in s["cli"]


_CPP_MAIN = r"""
#include <cmath>
#include <cstdio>
#include <Eigen/Geometry>
#include "gimbal/gimbal.hpp"

static void print(const gimbal::Mat3d& m) {
  for (double v : m.m) std::printf("%.17g ", v);
  std::printf("\n");
}
static void print(const gimbal::Quatd& q) { print(gimbal::to_matrix(q)); }
static void print(const Eigen::Matrix3d& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) std::printf("%.17g ", m(i, j));
  std::printf("\n");
}
static void print(const Eigen::Quaterniond& q) { print(Eigen::Matrix3d(q.toRotationMatrix())); }
static void print(const Eigen::AngleAxisd& a) { print(Eigen::Matrix3d(a.toRotationMatrix())); }

int main() {
"""


def _body(snippet: str) -> str:
    return "\n".join(line for line in snippet.splitlines() if not line.startswith("#include"))


def test_cpp_and_eigen_snippets_compile_and_give_the_page_rotation(cases, tmp_path):
    # One program: every gimbal C++ and Eigen snippet in its own block, printing its matrix.
    compiler = shutil.which("g++") or shutil.which("c++")
    if compiler is None:
        pytest.skip("no C++ compiler")
    chosen = [c for c in cases if c["input"]["from"] in ("euler:ZYX", "euler:zxz", "euler:rpy", "matrix", "quat",
                                                          "quat:xyzw", "axisangle", "rotvec")]
    assert len(chosen) >= 12
    source = _CPP_MAIN
    for case in chosen:
        for key in ("cpp", "eigen"):
            source += "{\n" + _body(case["snippets"][key]) + "\nprint(world_from_body);\n}\n"
    source += "}\n"
    (tmp_path / "snippets.cpp").write_text(source)
    subprocess.run([compiler, "-std=c++17", "-O1", f"-I{REPO / 'include'}", "-I/usr/include/eigen3",
                    str(tmp_path / "snippets.cpp"), "-o", str(tmp_path / "snippets")], check=True)
    rows = subprocess.run([str(tmp_path / "snippets")], check=True, capture_output=True, text=True).stdout.split("\n")
    k = 0
    for case in chosen:
        want = np.array(case["matrix"])
        for key in ("cpp", "eigen"):
            got = np.array([float(x) for x in rows[k].split()])
            k += 1
            assert np.max(np.abs(got - want)) <= 1e-12, (case["input"], key, case["snippets"][key], got, want)
