#!/usr/bin/env bash
# cpack -G DEB makes capek_VERSION_ARCH.deb (into OUT_DIR, not the build folder, so that a test
# run leaves the build folder as it was).
# Usage: deb_build.sh BUILD_DIR OUT_DIR VERSION
. "$(dirname "$0")/common.sh"
build=$1 out=$2 version=$3
rm -rf "$out"
mkdir -p "$out"
log="$out/cpack.log"
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$out" >"$log" 2>&1 || fail "cpack -G DEB: $(tail -20 "$log")"
deb="$out/capek_${version}_$(dpkg --print-architecture).deb"
[ -s "$deb" ] || fail "no $deb; cpack made: $(ls "$out")"
echo "ok: $deb, $(du -k "$deb" | cut -f1) KiB"
