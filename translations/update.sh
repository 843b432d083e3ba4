#!/bin/bash
# Refreshes capek_cs.ts and capek_en.ts from the sources and fills them (fill_translations.py):
# the console's tr() texts (widgets/, app/capek-console/) and the core's phrases (core/, marked
# CAPEK_PHRASE, read as QT_TRANSLATE_NOOP). `--check` does the same in a temporary folder and fails
# when the result differs from the files kept in the repository or a text has no Czech: a text
# added without running this, or without its Czech, is then a failing test (translations.current).
# $LUPDATE names the lupdate to run (the build's Qt5::lupdate); `lupdate` on PATH otherwise.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
check=false
[[ ${1:-} == --check ]] && check=true
out=$here
if $check; then
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
  cp "$here"/capek_cs.ts "$here"/capek_en.ts "$here"/fill_translations.py "$here"/cs_*.py "$out"/
fi
cd "$root"
"${LUPDATE:-lupdate}" -silent -no-obsolete -locations none -tr-function-alias QT_TRANSLATE_NOOP+=CAPEK_PHRASE \
  core widgets app/capek-console -ts "$out"/capek_cs.ts "$out"/capek_en.ts \
  2> >(grep -v "Qualifying with unknown namespace/class ::Texts" >&2)
python3 "$out"/fill_translations.py
if $check; then
  for f in capek_cs.ts capek_en.ts; do
    if ! cmp -s "$here/$f" "$out/$f"; then
      echo "translations/$f is not up to date: run translations/update.sh and commit it" >&2
      diff -u "$here/$f" "$out/$f" | head -40 >&2
      exit 1
    fi
  done
  echo "translations up to date, every text has its Czech"
fi
