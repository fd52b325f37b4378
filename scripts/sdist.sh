#!/usr/bin/env bash
# The source distribution of the Python package, one that builds with only C and C++ compilers
# and CMake present:
#   bash scripts/sdist.sh [OUTDIR]        (default dist/): OUTDIR/gimbal-<version>.tar.gz
#   bash scripts/sdist.sh --check-debian  compares third_party/'s tarballs with Debian's .dsc
# The sdist is the source tree as scikit-build-core packs it (pyproject.toml, `sdist.exclude`),
# which includes third_party/: Debian 12's source tarballs of Highway 1.0.3 and SLEEF 3.5.1,
# pinned by third_party/SHA256SUMS. Building it (`pip install gimbal-<version>.tar.gz`) takes
# scikit-build-core and pybind11 from PyPI (pyproject.toml's build requirements), CMake and
# Ninja from the system or else from PyPI, and Highway and SLEEF from the system when found,
# else builds the bundled ones (cmake/GimbalDependencies.cmake). The script checks the sums,
# builds the sdist without build isolation from a venv with python/requirements-build.txt
# (build/sdist/venv), and checks what is inside: the tarballs and the sources CMake needs, no
# build tree. scripts/test_sdist.sh installs the result where the system has no Highway, SLEEF
# or pybind11.
#
# --check-debian fetches sleef_3.5.1-3.dsc and highway_1.0.3-3+deb12u1.dsc from the Debian
# mirror that apt is configured with (apt-get indextargets; GIMBAL_DEBIAN_MIRROR overrides) and
# checks that their Checksums-Sha256 name the tarballs' sums (network; not part of the tests).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
fail() { echo "sdist: FAILED: $*" >&2; exit 1; }

# Where each tarball is in Debian's pool, and the .dsc that lists it.
declare -A dsc=(
  [highway_1.0.3.orig.tar.gz]=pool/main/h/highway/highway_1.0.3-3+deb12u1.dsc
  [sleef_3.5.1.orig.tar.gz]=pool/main/s/sleef/sleef_3.5.1-3.dsc
)

(cd third_party && sha256sum --quiet -c SHA256SUMS) || fail "third_party/SHA256SUMS does not match"

if [ "${1:-}" = --check-debian ]; then
  mirror=${GIMBAL_DEBIAN_MIRROR:-$(apt-get indextargets --format '$(REPO_URI)' 'Created-By: Packages' 2>/dev/null |
    grep -v -- '-security' | sort -u | head -1)}
  [ -n "$mirror" ] || fail "no Debian mirror in apt's sources (set GIMBAL_DEBIAN_MIRROR)"
  while read -r sum file; do
    text=$(curl -fsSL "${mirror%/}/${dsc[$file]}") || fail "cannot fetch ${dsc[$file]} from $mirror"
    grep -q "^ $sum [0-9]* $file\$" <<<"$text" || fail "$file: sha256 $sum is not in ${dsc[$file]}"
    echo "   $file: $sum, as in Debian's $(basename "${dsc[$file]}")"
  done <third_party/SHA256SUMS
  exit 0
fi

out=${1:-$here/dist}
mkdir -p "$out"
out=$(cd "$out" && pwd)
start=$SECONDS

# The build venv: any CPython that scripts/wheels.sh would use (the first one found).
work=$here/build/sdist
req=$here/python/requirements-build.txt
venv=$work/venv
py=$(bash scripts/wheels.sh --pythons 2>/dev/null | awk 'NR == 1 {print $2}')
[ -n "$py" ] || fail "no CPython with venv found"
if [ ! -x "$venv/bin/python" ] || ! cmp -s "$req" "$venv/.requirements"; then
  rm -rf "$venv"
  mkdir -p "$work"
  "$py" -m venv "$venv"
  "$venv/bin/pip" install -q -r "$req"
  cp "$req" "$venv/.requirements"
fi

version=$(sed -n 's/^project(gimbal VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
sdist=$out/gimbal-$version.tar.gz
rm -f "$sdist"
# Packed from a copy of exactly the files git would commit (tracked, and new ones not ignored by
# .gitignore or .git/info/exclude), so that nothing else lying in the tree gets in; outside a
# git checkout (an unpacked sdist), from the tree itself.
src=$here
if git -C "$here" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  src=$work/tree
  rm -rf "$src"
  mkdir -p "$src"
  git -C "$here" ls-files -z --cached --others --exclude-standard |
    (cd "$here" && xargs -0 sh -c 'for f; do [ -e "$f" ] && printf "%s\0" "$f"; done' sh) |
    tar -C "$here" --null -T - -cf - | tar -C "$src" -xf -
fi
"$venv/bin/python" -m build --sdist --no-isolation -o "$out" "$src" >"$work/sdist.log" 2>&1 ||
  { tail -30 "$work/sdist.log"; fail "python -m build --sdist (log: $work/sdist.log)"; }
[ -f "$sdist" ] || fail "no $sdist"

# What is inside: the bundled tarballs as pinned, what CMake and the package need, no build tree.
list=$(tar tzf "$sdist")
top=gimbal-$version
for f in PKG-INFO pyproject.toml CMakeLists.txt LICENSE README.md cmake/GimbalDependencies.cmake \
  cmake/FindSLEEF.cmake third_party/SHA256SUMS third_party/highway_1.0.3.orig.tar.gz \
  third_party/sleef_3.5.1.orig.tar.gz include/gimbal/gimbal.hpp src/batch/CMakeLists.txt \
  python/CMakeLists.txt python/gimbal/__init__.py python/src/gimbal_module.cpp; do
  grep -qx "$top/$f" <<<"$list" || fail "$f is not in the sdist"
done
if grep -E "^$top/(build[^/]*|dist|\.venv[^/]*|web|\.git)/" <<<"$list" | head -3 | grep .; then
  fail "build trees, venvs or the web page in the sdist"
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
tar xzf "$sdist" -C "$scratch" "$top/third_party"
(cd "$scratch/$top/third_party" && sha256sum --quiet -c SHA256SUMS) || fail "the sdist's tarballs do not match SHA256SUMS"
echo "== sdist: $(basename "$sdist") ($(du -k "$sdist" | cut -f1) KiB, $(wc -l <<<"$list") entries, Highway and SLEEF tarballs inside), $((SECONDS - start)) s"
