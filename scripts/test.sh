#!/usr/bin/env bash
# Quick start, second command: the same set-up as run.sh, then the whole test suite
# through ctest (GUI tests offscreen). `--sanitize` builds into build-asan with
# AddressSanitizer + UndefinedBehaviorSanitizer and runs the same suite there.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/.." && pwd)
if [ "${1:-}" = "--sanitize" ]; then
  export CAPEK_BUILD_DIR=${CAPEK_BUILD_DIR:-$top/build-asan}
  export CAPEK_CMAKE_ARGS="${CAPEK_CMAKE_ARGS:-} -DCAPEK_SANITIZE=ON -DCAPEK_BUILD_BENCH=OFF"
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  shift
fi
bash "$here/build.sh"
build_dir=${CAPEK_BUILD_DIR:-$top/build}
export QT_QPA_PLATFORM=offscreen
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" "$@"
