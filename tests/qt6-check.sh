#!/usr/bin/env bash
# A by-hand check of the Qt 6 build (CI builds Qt 5 only): configures DeltaMatch against Debian's Qt 6
# and a Qwt >= 6.2 built for Qt 6 that is already installed in QWT6_PREFIX (this script neither fetches
# nor builds Qwt; README "Building against Qt 6" says how), builds with warnings as errors and runs
# every test offscreen.
# Usage: QWT6_PREFIX=/opt/qwt-qt6 bash tests/qt6-check.sh   (DM_QT6_BUILD_DIR picks the build folder,
# DM_JOBS the parallel jobs; extra arguments go to ctest, e.g. -L widgets)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
: "${QWT6_PREFIX:?set QWT6_PREFIX to the install prefix of a Qwt >= 6.2 built for Qt 6}"
pc_dir=""
for d in "$QWT6_PREFIX"/lib/pkgconfig "$QWT6_PREFIX"/lib/*/pkgconfig "$QWT6_PREFIX"/lib64/pkgconfig; do
  if [ -f "$d/Qt6Qwt6.pc" ]; then pc_dir=$d; break; fi
done
if [ -z "$pc_dir" ]; then
  echo "qt6-check: no Qt6Qwt6.pc under $QWT6_PREFIX/lib*/" >&2
  exit 1
fi
lib_dir=$(dirname "$pc_dir")
build=${DM_QT6_BUILD_DIR:-$root/build-qt6}
jobs=${DM_JOBS:-$(nproc)}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

echo "== configure ($build): Qt 6 with Qwt from $QWT6_PREFIX"
CMAKE_PREFIX_PATH="$QWT6_PREFIX${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}" \
PKG_CONFIG_PATH="$pc_dir${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}" \
  cmake -S . -B "$build" -G Ninja -DDM_QT_MAJOR=6 -DDM_WERROR=ON -DCMAKE_BUILD_TYPE=Release \
  -DDM_BUILD_TESTS=ON "${launcher[@]}"
echo "== build"
cmake --build "$build" -j "$jobs"
echo "== tests (offscreen)"
cd "$build"
QT_QPA_PLATFORM=offscreen LD_LIBRARY_PATH="$lib_dir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  ctest --output-on-failure -j "$jobs" --timeout 600 "$@"
