#!/usr/bin/env bash
# cmake --install into an empty PREFIX, then the tree holds what issue 17 lists and nothing of
# the tests or benchmarks: the three programs alone in bin/.
# Usage: install_tree.sh BUILD_DIR PREFIX WITH_CONSOLE(0|1)
. "$(dirname "$0")/common.sh"
build=$1 prefix=$2 console=$3
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null || fail "cmake --install $build --prefix $prefix"

programs="capek capek-sim"
[ "$console" = 1 ] && programs="capek capek-console capek-sim"
actual=$(cd "$prefix/bin" && ls | sort | tr '\n' ' ')
expected=$(echo "$programs" | tr ' ' '\n' | sort | tr '\n' ' ')
[ "$actual" = "$expected" ] || fail "bin/ holds '$actual', expected '$expected'"
for p in $programs; do
  [ -x "$prefix/bin/$p" ] || fail "bin/$p is not executable"
  [ -s "$prefix/share/man/man1/$p.1.gz" ] || fail "no man page share/man/man1/$p.1.gz"
done
for f in share/capek/shoes/builtin.yaml share/capek/robots/iiwa7.yaml share/capek/sim/cell.yaml \
         share/capek/poses.yaml share/doc/capek/copyright share/doc/capek/changelog.gz; do
  [ -s "$prefix/$f" ] || fail "no $f"
done
if [ "$console" = 1 ]; then
  [ -s "$prefix/share/applications/capek-console.desktop" ] || fail "no desktop entry"
  [ -s "$prefix/share/icons/hicolor/scalable/apps/capek-console.svg" ] || fail "no SVG icon"
  for s in 16 22 24 32 48 64 128 256; do
    png="$prefix/share/icons/hicolor/${s}x${s}/apps/capek-console.png"
    [ -s "$png" ] || fail "no ${s} px icon"
    # The PNG's own header (width and height, big-endian, at bytes 16–23) says its size.
    size=$(od -An -tu1 -j16 -N8 "$png" | awk '{print $3*256+$4 "x" $7*256+$8}')
    [ "$size" = "${s}x${s}" ] || fail "the ${s} px icon is $size"
  done
fi
# Nothing from the build's other targets: no test runner, no benchmark, no static library.
stray=$(find "$prefix" -name '*test*' -o -name '*bench*' -o -name '*.a')
[ -z "$stray" ] || fail "test or bench files installed: $stray"
echo "installed $(find "$prefix" -type f | wc -l) files into $prefix"
