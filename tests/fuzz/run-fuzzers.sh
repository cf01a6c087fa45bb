#!/usr/bin/env bash
# Runs every libFuzzer harness for SECONDS (default 60) on its seed corpus, two at a time, and prints
# the executions per harness. Exit 1 if a harness found a crash (the input is kept as crash-* in
# BUILD/fuzz-out/<harness>/; add it to tests/data/bad/ with a regression test).
# Usage: tests/fuzz/run-fuzzers.sh [SECONDS] [BUILD_DIR]   (BUILD_DIR configured with -DDM_BUILD_FUZZ=ON)
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
seconds=${1:-60}
build=${2:-$root/build-san}
declare -A seeds=(
  [FuzzRecordReader]="data tests/data/bad/record"
  [FuzzCsvImport]="tests/data/csvimport tests/data/bad/csvimport"
  [FuzzProjectFile]="tests/data/fuzz-seeds/project tests/data/bad/project"
  [FuzzLoadTestReader]="data/loadtests tests/data/loadtest tests/data/bad/loadtest"
)
status=0
run() {
  local name=$1 out="$build/fuzz-out/$1"
  rm -rf "$out"
  mkdir -p "$out/corpus"
  for dir in ${seeds[$name]}; do
    [ -d "$root/$dir" ] && find "$root/$dir" -maxdepth 1 -type f \( -name '*.csv' -o -name '*.dmproj' -o -name '*.txt' -o -name '*.json' \) \
      -size -200k -exec cp {} "$out/corpus/" \;
  done
  (cd "$out" && "$build/tests/fuzz/$name" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
     -print_final_stats=1 corpus >"$out/log.txt" 2>&1)
}
names=(FuzzRecordReader FuzzCsvImport FuzzProjectFile FuzzLoadTestReader)
for ((i = 0; i < ${#names[@]}; i += 2)); do
  pids=()
  for name in "${names[@]:i:2}"; do
    run "$name" &
    pids+=($!)
  done
  for k in "${!pids[@]}"; do
    if ! wait "${pids[$k]}"; then status=1; fi
  done
done
for name in "${names[@]}"; do
  out="$build/fuzz-out/$name"
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/log.txt" | grep -o '[0-9]*$' || echo "?")
  crash=$(ls "$out" | grep -E '^(crash|leak|timeout|oom)-' || true)
  printf '%-20s %ss  %12s execs  %s\n' "$name" "$seconds" "$execs" "${crash:+FOUND: $crash}"
  [ -n "$crash" ] && { tail -40 "$out/log.txt"; status=1; }
done
exit $status
