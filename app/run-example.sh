#!/usr/bin/env bash
# README command (a): install what is missing, build, and open the workstation on a bundled blow.
# Headless (QT_QPA_PLATFORM=offscreen, --headless, or no display): run the same analysis through
# deltamatch-cli, write the outputs to a folder (default out/example, or --out DIR) and say where.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
headless=0
out="$root/out/example"
record="$root/data/f60_mixed.csv"
while (($#)); do
  case "$1" in
    --headless) headless=1 ;;
    --out) out="$2"; shift ;;
    --record) record="$2"; shift ;;
    *) echo "usage: app/run-example.sh [--headless] [--out DIR] [--record FILE.csv]" >&2; exit 2 ;;
  esac
  shift
done
[ "${QT_QPA_PLATFORM:-}" = "offscreen" ] && headless=1
[ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && headless=1

bash .ci/install-deps.sh
build=${DM_BUILD_DIR:-$root/build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDM_WERROR=ON -DDM_BUILD_TESTS=ON -DDM_BUILD_BENCH=ON >/dev/null
cmake --build "$build" -j "$(nproc)" --target deltamatch deltamatch-cli

if ((headless == 0)); then
  echo "opening $record in the DeltaMatch workstation"
  exec "$build/app/deltamatch" "$record"
fi

cli="$build/app/deltamatch-cli"
mkdir -p "$out"
echo "== headless run on $record"
"$cli" info "$record" --json "$out/info.json"
"$cli" delta "$record" --out "$out/delta.csv"
"$cli" match "$record" --method thesis --json "$out/match-thesis.json"
loadtest="$root/data/loadtests/f60_field.csv"
if [ "$record" = "$root/data/f60_mixed.csv" ]; then
  "$cli" match "$record" --method auto --load-test "$loadtest" --json "$out/match-auto.json"
  QT_QPA_PLATFORM=offscreen "$build/app/deltamatch" "$record" --match auto --load-test "$loadtest" \
    --screenshot "$out/workstation.png" --size 1600x1000
else
  "$cli" match "$record" --method auto --json "$out/match-auto.json"
  QT_QPA_PLATFORM=offscreen "$build/app/deltamatch" "$record" --match auto --screenshot "$out/workstation.png" \
    --size 1600x1000
fi
echo "== the thesis's Table 3.4 regression (Table 3.6 'Analysis', Fig. 3.50 style)"
"$cli" stats data/thesis/table_3_4.csv --x wave_analysis_kip --y R_d_kip --exclude 12 \
  --json "$out/table36-analysis.json" --figure "$out/table36-analysis.png"
echo "== the Chapter III study on the 21 synthetic twins (data/twins)"
"$cli" batch data/twins/set*.csv --jobs "$(nproc)" --json "$out/twins-batch.json"
echo "== the doctor on a blow with a hidden signal lag (data/doctor/lag_steel18.csv)"
"$cli" diagnose data/doctor/lag_steel18.csv --json "$out/diagnose-lag.json"
echo
echo "outputs written to $out:"
ls -1 "$out" | sed 's/^/  /'
