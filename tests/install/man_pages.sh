#!/usr/bin/env bash
# The installed man pages say what --help says: capek(1) names every command of capek --help's
# command list, capek-sim(1) and capek-console(1) every option of theirs, and each carries the
# version that --version prints.
# Usage: man_pages.sh PREFIX WITH_CONSOLE(0|1)
. "$(dirname "$0")/common.sh"
prefix=$1 console=$2
bin="$prefix/bin"
man="$prefix/share/man/man1"

# The commands: the lines of capek --help's "Commands:" block that begin with two spaces and a
# word (continuation lines are indented further or start with a bracket).
help=$(run_clean "$bin" capek --help)
commands=$(printf '%s\n' "$help" | sed -n '/^Commands:/,/^$/p' | sed -n 's/^  \([a-z][a-z-]*\)\b.*/\1/p' | sort -u)
[ "$(printf '%s\n' "$commands" | wc -l)" -ge 8 ] || fail "found only these commands in capek --help: $commands"
text=$(unman "$man/capek.1.gz")
for c in $commands; do
  grep -qE "(^|[^a-z-])$c([^a-z-]|$)" <<<"$text" || fail "capek.1 does not name the command '$c'"
done

# The options: every --name that --help shows.
programs="capek capek-sim"
[ "$console" = 1 ] && programs="$programs capek-console"
for p in $programs; do
  page="$man/$p.1.gz"
  [ -s "$page" ] || fail "no $page"
  text=$(unman "$page")
  options=$(run_clean "$bin" "$p" --help | grep -oE -- '--[a-z][a-z-]*' | sort -u)
  [ -n "$options" ] || fail "$p --help shows no option"
  for o in $options; do
    grep -qF -- "$o" <<<"$text" || fail "$p.1 does not name $o"
  done
  version=$(run_clean "$bin" "$p" --version)
  grep -qF -- "${version#"$p "}" <<<"$text" || fail "$p.1 does not carry the version of '$version'"
  echo "ok: $p.1 names $(printf '%s\n' "$options" | wc -l) options"
done
echo "ok: capek.1 names the $(printf '%s\n' "$commands" | wc -l) commands: $(echo $commands)"
