#!/usr/bin/env bash
# Installs exactly the Debian 12 packages Capek Console needs that are not yet installed.
# Non-interactive; refreshes apt's package lists first, because on a fresh machine they are empty.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  qtbase5-dev libqt5charts5-dev libqt5opengl5-dev qttools5-dev qttools5-dev-tools
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
  liborocos-kdl-dev
  libmujoco-dev libqhull-dev
  nanopb libnanopb-dev
  xvfb xauth fonts-dejavu-core
  # Issue 17: the icon's PNGs, the Debian package (dpkg-shlibdeps, file) and its checks.
  librsvg2-bin dpkg-dev file desktop-file-utils lintian
  # Issue 16: Qt's own dialogs (the file dialog, message boxes) in Czech.
  qttranslations5-l10n
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} Debian packages are present"
  exit 0
fi

echo "install-deps: missing: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    SUDO=(sudo -n)
  else
    echo "install-deps: not root. Install them as root, then run this again:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=()
fi

export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -q
"${SUDO[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${#missing[@]} package(s)"
