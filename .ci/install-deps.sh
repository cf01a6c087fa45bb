#!/usr/bin/env bash
# Installs the Debian 12 packages DeltaMatch needs, only those that are missing.
# Used by both README commands and by CI. Needs root (or sudo) when something is missing.
set -euo pipefail
pkgs=(build-essential cmake ninja-build pkg-config git
      libeigen3-dev nlohmann-json3-dev libcsv-dev libcli11-dev libsqlite3-dev
      libgtest-dev libgmock-dev libbenchmark-dev parallel
      qtbase5-dev libqt5svg5-dev libqt5opengl5-dev libqwt-qt5-dev
      clang clang-format clang-tidy libclang-rt-14-dev
      xvfb xauth poppler-utils imagemagick
      appstream desktop-file-utils librsvg2-bin dpkg-dev file shared-mime-info libglib2.0-bin)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
