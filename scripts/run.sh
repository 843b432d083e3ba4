#!/usr/bin/env bash
# Quick start, first command: install what is missing, build (Release) and start the operator
# console on the embedded simulated cell. Extra arguments go to capek-console
# (`bash scripts/run.sh --language cs`, `--screenshot out.png --after 3`, `--help`); the command
# line is build/bin/capek.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Only what it starts: the console and the command line, not the test suite (test.sh builds that).
bash "$here/build.sh" capek-console capek
build_dir=${CAPEK_BUILD_DIR:-$here/../build}
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
  case " $* " in
    *" --help "* | *" -h "* | *" --version "* | *" -v "*) ;;
    *)
      echo "run.sh: no display (DISPLAY is not set). On a headless machine try:" >&2
      echo "  xvfb-run -a bash scripts/run.sh --screenshot console.png --after 3" >&2
      exit 1
      ;;
  esac
fi
exec "$build_dir/bin/capek-console" "$@"
