#!/usr/bin/env bash
# The API reference, warnings as errors, then a check of every link in the pages:
#   bash scripts/docs.sh        -> build/docs/cpp/index.html (C++), build/docs/python/index.html
# 1. C++: Doxygen (Debian `doxygen`, which scripts/setup.sh installs) on include/gimbal with
#    docs/api/Doxyfile (WARN_AS_ERROR = FAIL_ON_WARNINGS).
# 2. Python: Sphinx (python/requirements-docs.txt, pinned) with autodoc on the installed module,
#    `sphinx-build -W`, in a venv from Debian's /usr/bin/python3 (build/docs/venv, made once and
#    refreshed when the pins change) with the cp311 wheel of scripts/wheels.sh (taken from
#    build/py/dist, as scripts/test_python.sh leaves it, or built there) and NumPy installed.
# 3. Links: every href and src in the generated pages that points inside them must name a file
#    that exists and, with a #fragment, an id or name in it. External links (http, https,
#    mailto) are listed by count, not fetched: the check runs offline.
# Environment: GIMBAL_PY_WORK (default build/py) as in scripts/test_python.sh.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
out=$here/build/docs
start=$SECONDS
mkdir -p "$out"
version=$(sed -nE 's/^project\(gimbal VERSION ([0-9.]+).*/\1/p' CMakeLists.txt)

echo "== docs: C++ (Doxygen)"
command -v doxygen >/dev/null || { echo "docs: doxygen not found (Debian: doxygen; scripts/setup.sh installs it)" >&2; exit 1; }
rm -rf "$out/cpp"
mkdir -p "$out/cpp"
GIMBAL_VERSION=$version GIMBAL_DOCS_CPP=$out/cpp doxygen docs/api/Doxyfile ||
  { echo "docs: doxygen reported warnings (they are errors)" >&2; exit 1; }
echo "   $out/cpp/index.html ($(find "$out/cpp" -name '*.html' | wc -l) pages)"
cpp_done=$SECONDS

echo "== docs: Python (Sphinx)"
py=/usr/bin/python3
tag=$("$py" -c 'import sys; print("cp%d%d" % sys.version_info[:2])')
minor=$("$py" -c 'import sys; print("%d.%d" % sys.version_info[:2])')
dist=${GIMBAL_PY_WORK:-$here/build/py}/dist
if ! ls "$dist"/gimbal-"$version"-"$tag"-"$tag"-manylinux*.whl >/dev/null 2>&1; then
  GIMBAL_PYTHONS=$py bash scripts/wheels.sh "$dist"
fi
wheel=$(ls "$dist"/gimbal-"$version"-"$tag"-"$tag"-manylinux*.whl)
venv=$out/venv
reqs=(python/requirements-docs.txt "python/requirements-py$minor.txt")
if [ ! -x "$venv/bin/python" ] || ! cat "${reqs[@]}" | cmp -s - "$venv/.requirements"; then
  rm -rf "$venv"
  "$py" -m venv "$venv"
  "$venv/bin/pip" install -q -r python/requirements-docs.txt "$(grep -E '^numpy==' "python/requirements-py$minor.txt")"
  cat "${reqs[@]}" >"$venv/.requirements"
fi
"$venv/bin/pip" install -q --force-reinstall --no-deps "$wheel"
rm -rf "$out/python"
(cd "$out" && "$venv/bin/sphinx-build" -q -W --keep-going -b html "$here/docs/api/python" "$out/python") ||
  { echo "docs: sphinx-build reported warnings (they are errors)" >&2; exit 1; }
echo "   $out/python/index.html (from $(basename "$wheel"))"
py_done=$SECONDS

echo "== docs: link check"
"$venv/bin/python" - "$out/cpp" "$out/python" <<'PY'
import html.parser, os, sys, urllib.parse

class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links, self.anchors = [], set()
    def handle_starttag(self, tag, attrs):
        for k, v in attrs:
            if k in ("id", "name") and v:
                self.anchors.add(v)
            if k in ("href", "src") and v is not None:
                self.links.append(v)

pages = {}
def page(path):
    if path not in pages:
        p = Page()
        with open(path, encoding="utf-8", errors="replace") as f:
            p.feed(f.read())
        pages[path] = p
    return pages[path]

broken, internal, external = [], 0, 0
for root in sys.argv[1:]:
    for d, _, files in os.walk(root):
        if "_sources" in d.split(os.sep):
            continue
        for name in sorted(files):
            if not name.endswith(".html"):
                continue
            src = os.path.join(d, name)
            for link in page(src).links:
                url = urllib.parse.urlsplit(link)
                if url.scheme in ("http", "https", "mailto", "ftp") or link.startswith("//"):
                    external += 1
                    continue
                if url.scheme == "javascript" or link == "":
                    continue
                internal += 1
                target = os.path.normpath(os.path.join(d, urllib.parse.unquote(url.path))) if url.path else src
                if os.path.isdir(target):
                    target = os.path.join(target, "index.html")
                if not os.path.exists(target):
                    broken.append(f"{src}: {link} (no file {target})")
                elif url.fragment and target.endswith(".html") and url.fragment not in page(target).anchors:
                    broken.append(f"{src}: {link} (no id {url.fragment!r} in {target})")
for b in broken[:50]:
    print("   broken:", b)
print(f"   {internal} internal links in {sum(1 for p in pages)} pages checked, {len(broken)} broken; "
      f"{external} external links not fetched")
sys.exit(1 if broken else 0)
PY
echo "== docs: $((SECONDS - start)) s (C++ $((cpp_done - start)) s, Python $((py_done - cpp_done)) s, links $((SECONDS - py_done)) s)"
