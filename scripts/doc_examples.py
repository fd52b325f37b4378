#!/usr/bin/env python3
"""Runs every code example in README.md and docs/*.md (scripts/test_docs_examples.sh).

What is run (the convention, written down for doc writers in README.md, "Examples in the docs"):
  ```python   executed with the built module; a line `print(...)  # TEXT` must print TEXT.
  ```cpp      compiled against include/ and the batch library and run (exit status 0); lines
              that are not #include / using-directives go into main() unless the block has one.
  ```sh       each command run with the built `gimbal` first on PATH, in a scratch folder that
              holds the small input files the examples read (FIXTURES below); exit status 0.
  ```         (no language) a transcript when its first line starts with `$ `: each `$ command`
              is run and its output compared with the lines shown under it; `$ cat FILE` of a
              file that is not there writes FILE with the lines shown. Other plain blocks are
              text (synopses, tables of measured figures) and are not run.
  `gimbal check` may exit 3 (its verdict: not a rotation); every other command must exit 0.
Markers, an HTML comment on the line(s) just before the fence:
  <!-- example: skip REASON -->     not run; the reason is printed.
  <!-- example: excerpt -->         the transcript shows some of the output lines: they must
                                    appear in that order; a line ending in "..." matches any
                                    line that starts with the text before the dots.
  <!-- example: setup              code run first, not shown on the page (the names a fragment
  ...                               uses: inputs, a rotation R); for C++ its #include lines go
  -->                               after the block's, the rest at the top of main().
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The input files the shell examples read, made in the scratch folder.
FIXTURES = {
    "poses.csv": "1,0,0,0,1,0,0,0,1\n0,-1,0,1,0,0,0,0,1\n",
    "imu.csv": ("t,qx,qy,qz,qw,frame\n0.00,0,0,0.9999619,0.0087265,imu\n"
                "0.01,0,0,0.9999619,-0.0087265,imu\n0.02,0,0,0.9998477,-0.0174524,imu\n"),  # as docs/cli.md shows it
    "log50hz.csv": ("t,qx,qy,qz,qw\n0.00,0,0,0,1\n0.02,0,0,0.0087265,0.9999619\n"
                    "0.04,0,0,0.0174524,0.9998477\n"),
    "pose.csv": ("t,qx,qy,qz,qw\n0.00,0,0,0,1\n0.01,0,0,0.0087265,0.9999619\n"
                 "0.02,0,0,0.0174524,0.9998477\n"),
    "transforms.txt": "1 0 0 1 0 1 0 2 0 0 1 3 0 0 0 1\n0 -1 0 0 1 0 0 0 0 0 1 0 0 0 0 1\n",
    "points.csv": "t,x,y,z\n0.0,1,0,0\n0.1,0,1,0\n",
    "velocities.csv": "1 0 0\n0 1 0\n",
}


class Block:
    def __init__(self, path, line, lang, lines, markers):
        self.path, self.line, self.lang, self.lines, self.markers = path, line, lang, lines, markers

    @property
    def where(self):
        return f"{os.path.relpath(self.path, HERE)}:{self.line}"


def parse_markers(text_lines, fence_index):
    """The <!-- example: ... --> comments just before the fence (blank lines between allowed)."""
    markers = {}
    i = fence_index - 1
    while i >= 0 and not text_lines[i].strip():
        i -= 1
    while i >= 0 and text_lines[i].rstrip().endswith("-->"):
        end = i
        while i >= 0 and "<!--" not in text_lines[i]:
            i -= 1
        comment = "\n".join(text_lines[i:end + 1]).strip()
        m = re.match(r"<!--\s*example:\s*(\w[\w-]*)(.*?)-->$", comment, re.S)
        if not m:
            break
        markers[m.group(1)] = m.group(2).strip("\n").rstrip() if m.group(1) == "setup" \
            else m.group(2).strip()
        i -= 1
    for k in markers:
        if k not in ("skip", "excerpt", "setup"):
            raise SystemExit(f"unknown example marker '{k}' before line {fence_index + 1}")
    return markers


def blocks_of(path):
    with open(path, encoding="utf-8") as f:
        text = f.read().split("\n")
    out, i = [], 0
    while i < len(text):
        m = re.match(r"^```(\S*)\s*$", text[i])
        if m:
            j = i + 1
            while j < len(text) and not text[j].startswith("```"):
                j += 1
            out.append(Block(path, i + 1, m.group(1), text[i + 1:j], parse_markers(text, i)))
            i = j + 1
        else:
            i += 1
    return out


def logical_lines(lines):
    """Joins backslash-continued lines; yields (first line index, text)."""
    i = 0
    while i < len(lines):
        start, cur = i, lines[i]
        while cur.endswith("\\") and i + 1 < len(lines):
            i += 1
            cur = cur[:-1] + " " + lines[i].strip()
        yield start, cur
        i += 1


def run_cmd(cmd, cwd, env):
    p = subprocess.run(["bash", "-c", cmd], cwd=cwd, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=60)
    ok_codes = (0, 3) if re.match(r"\s*gimbal\s+check\b", cmd) else (0,)
    return p.returncode, p.stdout, p.returncode in ok_codes


def clean(lines):
    lines = [l.rstrip() for l in lines]
    while lines and not lines[-1]:
        lines.pop()
    return lines


def match_output(shown, actual, excerpt):
    shown, actual = clean(shown), clean(actual)
    if not excerpt:
        return shown == actual
    k = 0
    for s in shown:
        while k < len(actual):
            a = actual[k]
            k += 1
            if a == s or (s.endswith("...") and a.startswith(s[:-3].rstrip())):
                break
        else:
            return False
    return True


def shell_env(ctx):
    env = dict(os.environ)
    env["PATH"] = os.path.dirname(ctx["cli"]) + os.pathsep + env["PATH"]
    return env


def run_sh(b, ctx, work):
    env = shell_env(ctx)
    if "setup" in b.markers:
        code, out, ok = run_cmd(b.markers["setup"], work, env)
        if code:
            return f"setup failed ({code}):\n{out}"
    for idx, cmd in logical_lines(b.lines):
        if not cmd.strip() or cmd.lstrip().startswith("#"):
            continue
        code, out, ok = run_cmd(cmd, work, env)
        if not ok:
            return f"line {b.line + 1 + idx}: `{cmd.strip()}` exited {code}:\n{out}"
    return None


def run_transcript(b, ctx, work):
    env = shell_env(ctx)
    cmds, cur = [], None
    for idx, line in logical_lines(b.lines):
        if line.startswith("$ "):
            cur = [idx, line[2:], []]
            cmds.append(cur)
        else:
            cur[2].append(line)
    for idx, cmd, shown in cmds:
        m = re.match(r"cat\s+(\S+)\s*$", cmd)
        if m and not os.path.exists(os.path.join(work, m.group(1))):
            with open(os.path.join(work, m.group(1)), "w") as f:
                f.write("\n".join(shown) + "\n")
            continue
        code, out, ok = run_cmd(cmd, work, env)
        where = f"{os.path.relpath(b.path, HERE)}:{b.line + 1 + idx}"
        if not ok:
            return f"{where}: `{cmd}` exited {code}:\n{out}"
        if not match_output(shown, out.split("\n"), "excerpt" in b.markers):
            return (f"{where}: `{cmd}` printed something else{' (excerpt)' if 'excerpt' in b.markers else ''}"
                    f"\n--- the doc shows:\n" + "\n".join(shown) + "\n--- it printed:\n" + out)
    return None


PY_RUNNER = r'''
import builtins, io, json, sys
src, path, first = sys.argv[1], sys.argv[2], int(sys.argv[3])
printed = {}
_print = builtins.print
def _recording_print(*a, **k):
    if k.get("file") is None:
        buf = io.StringIO(); _print(*a, **{**k, "file": buf})
        ln = sys._getframe(1).f_lineno
        printed.setdefault(ln, []).append(buf.getvalue())
        sys.stdout.write(buf.getvalue())
    else:
        _print(*a, **k)
builtins.print = _recording_print
g = {"__name__": "__main__"}
exec(compile(src, path, "exec"), g)
sys.stdout.flush()
sys.stderr.write("\n@@PRINTED@@" + json.dumps({str(k): "".join(v) for k, v in printed.items()}) + "\n")
'''


def run_python(b, ctx, work):
    setup = b.markers.get("setup", "")
    pad = setup.count("\n") + 1 if setup else 0
    # Setup first, then the block; line numbers refer to the block (setup lines come before 1).
    src = (setup + "\n" if setup else "") + "\n".join(b.lines) + "\n"
    env = dict(os.environ, PYTHONPATH=ctx["pythonpath"], PYTHONDONTWRITEBYTECODE="1")
    p = subprocess.run([ctx["python"], "-c", PY_RUNNER, src, b.where, "1"], cwd=work, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=120)
    err, _, printed = p.stderr.partition("\n@@PRINTED@@")
    if p.returncode:
        return f"python exited {p.returncode}:\n{p.stdout}{err}"
    import json
    printed = json.loads(printed)
    for i, line in enumerate(b.lines):
        m = re.match(r"^\s*print\(.*\)\s*#\s?(.*)$", line)
        if not m:
            continue
        shown = m.group(1).strip()
        got = printed.get(str(i + 1 + pad), "").strip()
        if " ".join(got.split()) != " ".join(shown.split()):
            return (f"{os.path.relpath(b.path, HERE)}:{b.line + 1 + i}: printed something else"
                    f"\n--- the doc shows:\n{shown}\n--- it printed:\n{got}")
    return None


def run_cpp(b, ctx, work):
    head, body = ["#include <cstdio>"], []
    has_main = any(re.match(r"^\s*int\s+main\s*\(", l) for l in b.lines)
    for l in b.lines:
        if not has_main and (l.startswith("#include") or l.startswith("using namespace")):
            head.append(l)
        else:
            body.append(l)
    setup_lines = b.markers.get("setup", "").split("\n")
    head += [l for l in setup_lines if l.startswith("#include")]
    setup = "\n".join(l for l in setup_lines if not l.startswith("#include"))
    if has_main:
        src = "\n".join(head + [setup] + body)
    else:
        # The setup needs the block's includes and using-directives; they come first.
        src = "\n".join(head + ["int main() {", setup, f'#line {b.line + 1} "{os.path.relpath(b.path, HERE)}"'] + body
                        + ["  return 0;", "}"])
    name = re.sub(r"\W", "_", b.where)
    cpp, exe = os.path.join(work, name + ".cpp"), os.path.join(work, name)
    with open(cpp, "w") as f:
        f.write(src + "\n")
    cmd = [ctx["cxx"], "-std=c++17", "-O1", "-Wall", "-Wno-unused", "-Wno-unused-value",
           "-I", os.path.join(HERE, "include"), cpp, "-o", exe] + ctx["batch_libs"]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
    if p.returncode:
        return f"does not compile:\n{p.stdout}"
    p = subprocess.run([exe], cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=60)
    if p.returncode:
        return f"exited {p.returncode}:\n{p.stdout}"
    return None


def main():
    import argparse
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(HERE, "build"))
    ap.add_argument("--python", default="/usr/bin/python3")
    ap.add_argument("--cxx", default=os.environ.get("CXX", "g++"))
    ap.add_argument("-j", type=int, default=os.cpu_count() or 2)
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    batch = os.path.join(build, "src", "batch", "libgimbal_batch.a")
    ctx = {
        "cli": os.path.join(build, "apps", "cli", "gimbal"),
        "pythonpath": os.path.join(build, "python"),
        "python": a.python,
        "cxx": a.cxx,
        "batch_libs": [batch, "-lhwy", "-lsleef", "-pthread"],
    }
    files = a.files or [os.path.join(HERE, "README.md")] + sorted(
        os.path.join(HERE, "docs", f) for f in os.listdir(os.path.join(HERE, "docs"))
        if f.endswith(".md"))
    jobs, skipped, text = [], [], 0
    for path in files:
        for b in blocks_of(os.path.abspath(path)):
            transcript = b.lang == "" and b.lines and b.lines[0].startswith("$ ")
            if b.lang == "" and not transcript:
                text += 1
                continue
            if "skip" in b.markers:
                skipped.append(b)
                continue
            kind = "transcript" if transcript else b.lang
            fn = {"python": run_python, "cpp": run_cpp, "sh": run_sh, "transcript": run_transcript}.get(kind)
            if fn is None:
                raise SystemExit(f"{b.where}: no runner for ```{b.lang} (mark it <!-- example: skip REASON -->)")
            jobs.append((b, kind, fn))

    needs = {"sh": ctx["cli"], "transcript": ctx["cli"], "cpp": batch,
             "python": os.path.join(ctx["pythonpath"], "gimbal", "__init__.py")}
    for kind in sorted({k for _, k, _ in jobs}):
        if not os.path.exists(needs[kind]):
            raise SystemExit(f"doc examples: {needs[kind]} is missing (build {build} first)")
    scratch = tempfile.mkdtemp(prefix="gimbal-doc-examples-")

    def one(job):
        b, kind, fn = job
        work = os.path.join(scratch, re.sub(r"\W", "_", b.where))
        os.makedirs(work)
        for name, content in FIXTURES.items():
            with open(os.path.join(work, name), "w") as f:
                f.write(content)
        t = time.time()
        try:
            err = fn(b, ctx, work)
        except subprocess.TimeoutExpired as e:
            err = f"timed out: {e}"
        return b, kind, err, time.time() - t

    failures = 0
    try:
        with ThreadPoolExecutor(max_workers=a.j) as ex:
            for b, kind, err, dt in ex.map(one, jobs):
                status = "ok" if err is None else "FAILED"
                print(f"  {status:6} {kind:10} {b.where} ({dt:.1f} s)")
                if err:
                    failures += 1
                    print("    " + err.replace("\n", "\n    "))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    for b in skipped:
        print(f"  skip   {b.lang or 'transcript':10} {b.where}: {b.markers['skip']}")
    print(f"doc examples: {len(jobs) - failures} passed, {failures} failed, {len(skipped)} skipped "
          f"(marked), {text} text blocks")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
