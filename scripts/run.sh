#!/usr/bin/env bash
# Quick start, first command: install what is missing, build (Release) and start Capek.
# Until the console exists this runs the command line's help; extra arguments go to capek.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bash "$here/build.sh"
build_dir=${CAPEK_BUILD_DIR:-$here/../build}
if [ $# -eq 0 ]; then set -- --help; fi
exec "$build_dir/bin/capek" "$@"
