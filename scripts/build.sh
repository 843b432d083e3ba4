#!/usr/bin/env bash
# Shared by run.sh and test.sh: install what is missing, then configure (once) and build.
# Both use the same Release build folder with the same flags, so a second run rebuilds
# only what changed. CAPEK_BUILD_DIR and CAPEK_CMAKE_ARGS override the defaults. Arguments name
# the targets to build (run.sh: only the console and the CLI); none builds everything.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/.." && pwd)

bash "$here/install-deps.sh"

build_dir=${CAPEK_BUILD_DIR:-$top/build}
jobs=$(nproc 2>/dev/null || echo 2)
# shellcheck disable=SC2086
cmake -S "$top" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCAPEK_WERROR=ON ${CAPEK_CMAKE_ARGS:-} >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
