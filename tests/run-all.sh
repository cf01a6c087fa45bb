#!/usr/bin/env bash
# README command (b): install what is missing, build everything with warnings as errors, check
# formatting and lint, run every test (core, CLI, widgets offscreen), then the sanitizer and fuzzing
# job (tests/run-sanitizers.sh: clang ASan + UBSan build, core and CLI tests, 60 s per fuzz harness).
# CI runs exactly this. DM_SKIP_SANITIZERS=1 skips the last job (a developer's quick run).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
bash .ci/install-deps.sh
build=${DM_BUILD_DIR:-$root/build}
jobs=${DM_JOBS:-$(nproc)}

echo "== configure ($build)"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDM_WERROR=ON -DDM_BUILD_TESTS=ON -DDM_BUILD_BENCH=ON
echo "== build"
cmake --build "$build" -j "$jobs"

echo "== clang-format check"
mapfile -t sources < <(git ls-files 'core/*.h' 'core/*.cpp' 'widgets/*.h' 'widgets/*.cpp' 'app/*.h' 'app/*.cpp' 'tests/*.h' 'tests/*.cpp' 2>/dev/null || true)
if ((${#sources[@]})); then
  clang-format --dry-run -Werror "${sources[@]}"
fi

echo "== clang-tidy (bugprone-*, readability-identifier-naming) on core/ and app/cli/"
# dm_core and deltamatch-cli are unity builds: tidy their unity sources (one parse per batch of 8, about a
# third of the time), with the included .cpp files in the header filter and the unity file's own #include of
# them not flagged; then the sources that no unity batch includes (own compile options, other targets).
mapfile -t tidy < <(git ls-files 'core/*.cpp' 'app/cli/*.cpp' 2>/dev/null || true)
mapfile -t unity < <(find "$build/core/CMakeFiles/dm_core.dir/Unity" "$build/app/CMakeFiles/deltamatch-cli.dir/Unity" \
  -name '*.cxx' 2>/dev/null | sort)
single=()
for f in "${tidy[@]}"; do
  grep -qF "$root/$f\"" "${unity[@]}" /dev/null 2>/dev/null || single+=("$f")
done
echo "   ${#unity[@]} unity sources, ${#single[@]} single sources"
if ((${#unity[@]})); then
  printf '%s\n' "${unity[@]}" | xargs -P "$jobs" -n 2 clang-tidy -p "$build" --quiet \
    --extra-arg=-Wno-unknown-warning-option --checks=-bugprone-suspicious-include \
    --header-filter='(core/[a-z]+|app/(cli|gui)|widgets)/[A-Za-z]+\.(h|cpp)$' 2>/dev/null
fi
if ((${#single[@]})); then
  printf '%s\n' "${single[@]}" | xargs -P "$jobs" -n 4 clang-tidy -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option 2>/dev/null
fi

echo "== core purity: no Qt in core/"
if grep -rlE '#include *<Q[A-Za-z]' core; then echo "core/ includes Qt headers" >&2; exit 1; fi

echo "== tests"
cd "$build"
QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j "$jobs" --timeout 600
cd "$root"

if [ "${DM_SKIP_SANITIZERS:-0}" != "1" ]; then
  bash tests/run-sanitizers.sh
fi
