#!/usr/bin/env bash
# Lintian finds no error and no warning in the package (informational tags are allowed: the
# README's Install section lists them with the reason each is kept).
# Usage: lintian.sh DEB_DIR VERSION
. "$(dirname "$0")/common.sh"
dir=$1 version=$2
deb="$dir/capek_${version}_$(dpkg --print-architecture).deb"
[ -s "$deb" ] || fail "no $deb (the install.deb test makes it)"
# As root lintian says that it would rather not be; that line is no finding.
out=$(lintian --fail-on error,warning "$deb" 2>&1) || fail "lintian: $(printf '%s\n' "$out" | grep -v 'root privileges')"
findings=$(printf '%s\n' "$out" | grep -E '^[EW]: ' || true)
[ -z "$findings" ] || fail "lintian: $findings"
echo "ok: lintian finds no error or warning in $deb"
