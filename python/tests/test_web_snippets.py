"""The web page's "copy as" snippets for SciPy and transforms3d, executed: each must give the
rotation the page shows (its matrix, from gimbal's core compiled to WebAssembly) to 1e-12.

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
