# Sourced by the install and package tests (issue 17): strict mode, one-line failures, and the
# environment of a user's shell on a lab PC with the programs installed: no display (the
# programs' --help and --version need none), nothing of the build on PATH.
set -euo pipefail

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# run_clean DIR PROGRAM ARGS…: PROGRAM from DIR, an empty folder as the current one, a minimal
# environment, so that a program finding its files through the source or build tree is caught.
run_clean() {
  local dir=$1
  shift
  local cwd
  cwd=$(mktemp -d)
  (cd "$cwd" && env -i HOME="$cwd" PATH="$dir:/usr/bin:/bin" LANG=C.UTF-8 "$@")
  local rc=$?
  rm -rf "$cwd"
  return $rc
}

# unman FILE.gz: a man page's text without its comment lines, with the roff escapes of
# man/help_to_man.sh (\- \e \&) and font changes taken out, so that "--port" and "fk" are found
# as --help has them. (The tests match in variables, never with grep -q at a pipe's end: with
# pipefail, grep leaving early would fail the writer with SIGPIPE.)
unman() {
  gzip -dc "$1" | sed -e '/^\.\\"/d' -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' -e 's/\\&//g' -e 's/\\e/\\/g'
}
