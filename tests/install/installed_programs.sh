#!/usr/bin/env bash
# The installed programs work from the installed tree alone (an empty current folder, nothing of
# the build on PATH): each --version names this build's version; capek fk answers as the built
# capek does; capek sim with the installed cell settings writes a meta.json with the version.
# Usage: installed_programs.sh BIN_DIR BUILT_CAPEK VERSION WITH_CONSOLE(0|1)
. "$(dirname "$0")/common.sh"
bin=$1 built=$2 version=$3 console=$4
programs="capek capek-sim"
[ "$console" = 1 ] && programs="$programs capek-console"
for p in $programs; do
  out=$(run_clean "$bin" "$p" --version) || fail "$p --version exited $?"
  [ "$out" = "$p $version" ] || fail "$p --version printed '$out', expected '$p $version'"
done

joints=(0 0 0 0 0 0 0)
installed=$(run_clean "$bin" capek fk --joints "${joints[@]}") || fail "installed capek fk exited $?"
expected=$("$built" fk --joints "${joints[@]}") || fail "built capek fk exited $?"
[ "$installed" = "$expected" ] || fail "installed capek fk printed '$installed', the build's '$expected'"
case "$installed" in *'"T"'*'"points"'*) ;; *) fail "capek fk: no T and points in '$installed'" ;; esac

# The benchmarks are not installed: capek bench says so in one line and exits 2, no crash.
set +e
err=$(run_clean "$bin" capek bench ik 2>&1 >/dev/null)
rc=$?
set -e
[ "$rc" = 2 ] || fail "installed capek bench ik exited $rc: $err"
case "$err" in "capek: bench: $bin/capek-bench is not built"*) ;; *) fail "capek bench ik said '$err'" ;; esac
[ "$(printf '%s\n' "$err" | wc -l)" = 1 ] || fail "capek bench ik: more than one line: $err"

# A run that writes a meta.json, reading a file installed in share/capek/.
share=$(cd "$bin/../share/capek" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run_clean "$bin" capek sim --pose P3 --duration 0.05 --settings "$share/sim/cell.yaml" --out "$out/run" >/dev/null ||
  fail "capek sim --settings $share/sim/cell.yaml exited $?"
meta=$(tr -d ' ' <"$out/run/meta.json")
grep -qF "\"program_version\":\"$version\"" <<<"$meta" ||
  fail "meta.json does not record version $version: $(grep program_version "$out/run/meta.json")"
echo "ok: $programs report $version; fk and sim work from $bin"
