#!/usr/bin/env bash
# test_deb.sh [BUILD_DIR]: the Debian package of the C++ side. cpack makes the .deb from the
# Release build tree (default build/, which scripts/test.sh has built); the package is unpacked
# with `dpkg -x` into a scratch root (nothing is installed into the system), its contents and
# control fields are checked, tests/install/consumer is configured and built against the
# unpacked root (find_package(gimbal) with CMAKE_PREFIX_PATH, and pkg-config), and the unpacked
# `gimbal demo` runs; the copyright file and the lintian basics are checked (below).
# GIMBAL_SKIP_DEB=1 skips it. About 15 s on 2 cores.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
if [ "${GIMBAL_SKIP_DEB:-0}" = 1 ]; then echo "== .deb package: skipped (GIMBAL_SKIP_DEB=1)"; exit 0; fi
echo "== .deb package (cpack, dpkg -x into a scratch root, copyright, consumer project, gimbal demo)"
start=$(date +%s)
scratch=$build/deb-test
rm -rf "$scratch"
mkdir -p "$scratch/out"
fail() { echo "test_deb: FAILED: $*" >&2; exit 1; }

# The package: cpack first brings the tree up to date (`preinstall`: nothing to do after
# scripts/test.sh's build), then installs the default component (not "python") and packs it.
(cd "$build" && cpack -G DEB -B "$scratch/out" >"$scratch/cpack.log" 2>&1) \
  || { cat "$scratch/cpack.log"; fail "cpack"; }
deb=$(ls "$scratch"/out/gimbal_*.deb)
echo "   $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
dpkg-deb --info "$deb" >"$scratch/info.txt"
dpkg-deb --contents "$deb" >"$scratch/contents.txt"
for field in "Package: gimbal" "Version: 0.1.0" "Architecture: amd64"; do
  grep -q "^ $field\$" "$scratch/info.txt" || { cat "$scratch/info.txt"; fail "control field '$field'"; }
done
grep -q "^ Depends:.*libc6" "$scratch/info.txt" || { cat "$scratch/info.txt"; fail "no shlibdeps Depends"; }

root=$scratch/root
dpkg -x "$deb" "$root"
has_batch=0
grep -q "^GIMBAL_BUILD_BATCH:BOOL=ON" "$build/CMakeCache.txt" && has_batch=1
expect=(usr/bin/gimbal usr/include/gimbal/gimbal.hpp usr/lib/cmake/gimbal/gimbalConfig.cmake
        usr/lib/cmake/gimbal/gimbalConfigVersion.cmake usr/lib/cmake/gimbal/gimbalTargets.cmake
        usr/lib/pkgconfig/gimbal.pc)
[ $has_batch = 1 ] && expect+=(usr/lib/libgimbal_batch.a usr/lib/pkgconfig/gimbal-batch.pc)
for f in "${expect[@]}"; do [ -e "$root/$f" ] || { cat "$scratch/contents.txt"; fail "missing /$f"; }; done
# Nothing of the Python module, nothing outside /usr, no path of the build tree in the files.
if grep -E "python|_gimbal" "$scratch/contents.txt"; then fail "the Python module is in the .deb"; fi
if awk '{print $6}' "$scratch/contents.txt" | grep -vE '^\./(usr/.*)?$'; then fail "files outside /usr"; fi
if grep -rl "$here" "$root/usr/lib" "$root/usr/include"; then fail "build paths in the package"; fi

# /usr/share/doc/gimbal/copyright: Debian's machine-readable format, gimbal's licence (Expat,
# the text of LICENSE) and a stand-alone licence paragraph for every licence a Files paragraph
# names; and the lintian basics that are cheap to check by hand: root-owned files, 0755 folders
# and programs, 0644 otherwise, md5sums in the control archive, the fields a package needs.
copyright=$root/usr/share/doc/gimbal/copyright
[ -f "$copyright" ] || { cat "$scratch/contents.txt"; fail "no /usr/share/doc/gimbal/copyright"; }
grep -qE '^-rw-r--r-- root/root .* \./usr/share/doc/gimbal/copyright$' "$scratch/contents.txt" ||
  fail "copyright: not a 0644 root-owned file"
[ "$(head -1 "$copyright")" = "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" ] ||
  fail "copyright: the first line is not the format URL"
awk '/^Files: \*$/ {f = 1; next} f && /^License: / {print $2; exit}' "$copyright" | grep -qx Expat ||
  fail "copyright: Files: * is not under License: Expat"
grep -qF "$(grep -m1 '^Permission is hereby granted' "$here/LICENSE")" "$copyright" ||
  fail "copyright: LICENSE's text is not in it"
bad=$(grep -nvE '^$|^[A-Z][A-Za-z-]*: |^[A-Z][A-Za-z-]*:$|^ ' "$copyright" || true)
[ -z "$bad" ] || fail "copyright: lines that are neither fields nor continuations: $bad"
# Every licence named in a Files paragraph has its own License paragraph with the text.
used=$(awk '/^Files:/ {f = 1} /^$/ {f = 0} f && /^License: / {print $2}' "$copyright" | sort -u)
for lic in $used; do
  awk -v l="$lic" 'prev == "" && $0 == "License: " l {getline; if ($0 ~ /^ /) ok = 1} {prev = $0}
    END {exit !ok}' "$copyright" || fail "copyright: no License: $lic paragraph with its text"
done
echo "   copyright: $(wc -l <"$copyright") lines, licences $(echo $used)"
if awk '{print $2}' "$scratch/contents.txt" | grep -v '^root/root$' | head -1 | grep .; then fail "files not owned by root"; fi
while read -r mode _ _ _ _ path; do
  case $mode in
    d*) [ "$mode" = drwxr-xr-x ] || fail "$path: $mode, not 0755" ;;
    -*) case $path in
          ./usr/bin/*) [ "$mode" = -rwxr-xr-x ] || fail "$path: $mode, not 0755" ;;
          *) [ "$mode" = -rw-r--r-- ] || fail "$path: $mode, not 0644" ;;
        esac ;;
  esac
done <"$scratch/contents.txt"
dpkg-deb --ctrl-tarfile "$deb" | tar -t | grep -qx './md5sums' || fail "no md5sums in the control archive"
for field in Maintainer Description Section Priority Installed-Size; do
  grep -q "^ $field: ." "$scratch/info.txt" || { cat "$scratch/info.txt"; fail "control field $field missing"; }
done

# The consumer project against the unpacked root only (the source tree is not on any path).
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
cmake -S "$here/tests/install/consumer" -B "$scratch/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$root/usr" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  >"$scratch/consumer.log" 2>&1 || { cat "$scratch/consumer.log"; fail "consumer configure"; }
gimbal_dir=$(sed -n 's/^gimbal_DIR:PATH=//p' "$scratch/consumer/CMakeCache.txt")
[ "$gimbal_dir" = "$root/usr/lib/cmake/gimbal" ] || fail "find_package(gimbal) found $gimbal_dir, not the .deb's"
cmake --build "$scratch/consumer" >>"$scratch/consumer.log" 2>&1 || { cat "$scratch/consumer.log"; fail "consumer build"; }
grep -q -- "-I$here/include\|$here/include" "$scratch/consumer/CMakeFiles/consumer.dir/flags.make" \
  && fail "the consumer compiled against the source tree's headers"
out=$("$scratch/consumer/consumer") || fail "consumer run"
echo "   find_package consumer: $out"
if [ $has_batch = 1 ] && ! grep -q "batch(" <<<"$out"; then fail "consumer did not run the batch engine"; fi

# pkg-config from the unpacked root: the header-only core with its Cflags alone.
cflags=$(PKG_CONFIG_PATH=$root/usr/lib/pkgconfig PKG_CONFIG_LIBDIR=/nonexistent pkg-config --cflags gimbal)
inc=$(sed -n 's/^-I\([^ ]*\).*/\1/p' <<<"$cflags")
[ -n "$inc" ] && [ "$(realpath "$inc")" = "$root/usr/include" ] || fail "pkg-config --cflags gimbal: '$cflags'"
"$cxx" -std=c++17 $cflags "$here/tests/install/consumer/consumer.cpp" -o "$scratch/consumer_pc"
echo "   pkg-config consumer: $("$scratch/consumer_pc")"

# The packaged CLI: gimbal demo prints the worked example.
"$root/usr/bin/gimbal" --version
"$root/usr/bin/gimbal" demo >"$scratch/demo.txt" || { cat "$scratch/demo.txt"; fail "gimbal demo"; }
cmp -s "$scratch/demo.txt" <("$build/apps/cli/gimbal" demo) || fail "the packaged gimbal demo differs from build/'s"
echo "   gimbal demo: $(wc -l <"$scratch/demo.txt") lines, as the build tree's"
echo "== .deb package passed ($(( $(date +%s) - start )) s)"
