#!/usr/bin/env bash
# The package as dpkg sees it: its control fields (Depends from shlibdeps: the Qt run-time
# libraries, no -dev package; maintainer, description), and dpkg-deb -x gives the same programs
# as the installed tree, reporting the same version and answering capek fk alike.
# Usage: deb_contents.sh DEB_DIR VERSION INSTALL_PREFIX WITH_CONSOLE(0|1)
. "$(dirname "$0")/common.sh"
dir=$1 version=$2 prefix=$3 console=$4
deb="$dir/capek_${version}_$(dpkg --print-architecture).deb"
[ -s "$deb" ] || fail "no $deb (the package.deb test makes it)"

info=$(dpkg-deb -I "$deb")
field() { printf '%s\n' "$info" | sed -n "s/^ $1: //p"; }
[ "$(field Package)" = capek ] || fail "Package is '$(field Package)'"
[ "$(field Version)" = "$version" ] || fail "Version is '$(field Version)', expected $version"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
[ -n "$(field Description)" ] || fail "no Description"
depends=$(field Depends)
[ -n "$depends" ] || fail "no Depends"
# One package name a line, the version constraints and alternatives' bars dropped.
names=$(printf '%s\n' "$depends" | tr ',|' '\n\n' | sed -e 's/(.*)//' -e 's/ //g' | sed '/^$/d' | sort -u)
for lib in libc6 libstdc++6 libyaml-cpp0.7 libmujoco2.2.2; do
  grep -qx "$lib" <<<"$names" || fail "Depends lacks $lib: $depends"
done
if [ "$console" = 1 ]; then
  for lib in libqt5core5a libqt5gui5 libqt5widgets5 libqt5charts5; do
    grep -qx "$lib" <<<"$names" || fail "Depends lacks $lib: $depends"
  done
fi
# Qt's own dialogs in the console's language (a recommendation: English works without it); without
# the console there is no Qt to translate.
expected_recommends=$([ "$console" = 1 ] && echo qttranslations5-l10n || true)
[ "$(field Recommends)" = "$expected_recommends" ] || fail "Recommends is '$(field Recommends)', expected '$expected_recommends'"

if printf '%s\n' "$names" | grep -E -- '-dev$|gtest|gmock|benchmark|kdl|nanopb' ; then
  fail "Depends names a package of the build: $depends"
fi

root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
dpkg-deb -x "$deb" "$root" || fail "dpkg-deb -x"
packaged=$(cd "$root/usr/bin" && ls | sort | tr '\n' ' ')
installed=$(cd "$prefix/bin" && ls | sort | tr '\n' ' ')
[ "$packaged" = "$installed" ] || fail "the package's usr/bin holds '$packaged', the installed bin/ '$installed'"
for p in $packaged; do
  out=$(run_clean "$root/usr/bin" "$p" --version) || fail "packaged $p --version exited $?"
  [ "$out" = "$p $version" ] || fail "packaged $p --version printed '$out'"
  # Stripped (lintian's unstripped-binary-or-object): no symbol table left.
  sections=$(readelf -S "$root/usr/bin/$p") || fail "readelf -S usr/bin/$p"
  if grep -q '\.symtab' <<<"$sections"; then fail "usr/bin/$p is not stripped"; fi
done
joints=(0 0.39 0 -1.18 0 1.57 0)
[ "$(run_clean "$root/usr/bin" capek fk --joints "${joints[@]}")" = "$(run_clean "$prefix/bin" capek fk --joints "${joints[@]}")" ] ||
  fail "the packaged and the installed capek fk answer differently"
# The same files as cmake --install, under /usr.
packaged_files=$(cd "$root/usr" && find . -type f | sort)
installed_files=$(cd "$prefix" && find . -type f | sort)
[ "$packaged_files" = "$installed_files" ] ||
  fail "the package and the install differ: $(diff <(printf '%s\n' "$packaged_files") <(printf '%s\n' "$installed_files") | head)"
echo "ok: Depends: $depends"
echo "ok: $(printf '%s\n' "$packaged_files" | wc -l) files, the same as the install"
