#!/usr/bin/env bash
# The installed desktop entry: desktop-file-validate accepts it, it starts capek-console from
# PATH, names itself in English and Czech under Science and Robotics, and its icon is installed.
# Usage: desktop_entry.sh PREFIX
. "$(dirname "$0")/common.sh"
prefix=$1
entry="$prefix/share/applications/capek-console.desktop"
command -v desktop-file-validate >/dev/null || fail "desktop-file-validate missing (Debian desktop-file-utils; scripts/install-deps.sh)"
problems=$(desktop-file-validate "$entry" 2>&1) || fail "desktop-file-validate: $problems"
[ -z "$problems" ] || fail "desktop-file-validate: $problems"
key() { sed -n "s/^$1=//p" "$entry"; }
[ "$(key Exec)" = capek-console ] || fail "Exec is '$(key Exec)'"
[ "$(key Type)" = Application ] || fail "Type is '$(key Type)'"
for k in Name 'Name\[cs\]' Comment 'Comment\[cs\]'; do
  [ -n "$(key "$k")" ] || fail "no $k"
done
[ "$(key Name)" != "$(key 'Name\[cs\]')" ] || fail "Name[cs] is the English name"
[ "$(key Comment)" != "$(key 'Comment\[cs\]')" ] || fail "Comment[cs] is the English comment"
case ";$(key Categories)" in *";Science;"*) ;; *) fail "Categories '$(key Categories)' lack Science" ;; esac
case ";$(key Categories)" in *";Robotics;"*) ;; *) fail "Categories '$(key Categories)' lack Robotics" ;; esac
icon=$(key Icon)
[ -s "$prefix/share/icons/hicolor/scalable/apps/$icon.svg" ] || fail "Icon=$icon: not in the hicolor theme"
[ -s "$prefix/share/icons/hicolor/48x48/apps/$icon.png" ] || fail "Icon=$icon: no 48 px PNG"
echo "ok: $entry"
