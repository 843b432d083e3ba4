#!/usr/bin/env bash
# A man page from a program's own --help and --version (issue 17), so that the page cannot say
# other than the program: the usage lines as SYNOPSIS, the rest of --help verbatim (no filling:
# the help's columns and indentation are its layout) as DESCRIPTION, then the sections of
# SECTIONS_FILE (roff: FILES, SEE ALSO, what --help does not say). help2man was tried first: its
# heuristics tore capek's multi-line command list apart.
# Usage: help_to_man.sh PROGRAM NAME SUMMARY SECTIONS_FILE DATE OUT.1
set -euo pipefail
prog=$1 name=$2 summary=$3 sections=$4 date=$5 out=$6

help=$("$prog" --help) || { echo "help_to_man: $prog --help exited $?" >&2; exit 1; }
version_line=$("$prog" --version) || { echo "help_to_man: $prog --version exited $?" >&2; exit 1; }
version=${version_line#"$name "}
if [ "$version" = "$version_line" ]; then
  echo "help_to_man: $prog --version printed '$version_line', not '$name VERSION'" >&2
  exit 1
fi
help=${help//"$prog"/$name}  # Qt's usage line names the program by the path it was started as

# roff-safe text: a backslash as \e, every - as \- (a minus, as typed), a line starting with . or '
# protected by \& (else a request).
roff() { sed -e 's/\\/\\e/g' -e 's/-/\\-/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }
# The usage: the line "Usage: …" and the indented lines right after it (their continuation).
usage() { awk '/^Usage:/ { u = 1; sub(/^Usage: */, ""); print; next } u && /^[ \t]/ { sub(/^       /, ""); print; next } { u = 0 }'; }
not_usage() { awk '/^Usage:/ { u = 1; next } u && /^[ \t]/ { next } { u = 0; print }' | sed '/./,$!d'; }
# Indented lines keep their layout (no filling: the help's columns); the help's unindented prose
# lines are filled to the reader's width.
layout() { awk '/^[ \t]/ { if (mode != "nf") print ".nf"; mode = "nf" } /^[^ \t]/ { if (mode != "fi") print ".fi"; mode = "fi" } { print }'; }

{
  echo ".\\\" Generated from \`$name --help\` and \`$name --version\` by man/help_to_man.sh; do not edit."
  echo ".TH \"$(echo "$name" | tr '[:lower:]' '[:upper:]')\" 1 \"$date\" \"Capek $version\" \"Capek Console\""
  echo ".SH NAME"
  echo "$name \\- $summary" | sed -e 's/\([^\\]\)-/\1\\-/g'
  echo ".SH SYNOPSIS"
  echo ".nf"
  printf '%s\n' "$help" | usage | roff
  echo ".fi"
  echo ".SH DESCRIPTION"
  echo ".ad l"
  echo ".nh"
  printf '%s\n' "$help" | not_usage | roff | layout
  echo ".fi"
  cat "$sections"
  echo ".SH VERSION"
  echo "This page describes $name $(echo "$version" | roff), the version it was built with."
} >"$out"
