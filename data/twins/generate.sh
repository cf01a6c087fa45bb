#!/bin/sh
# Regenerates the thesis twins in data/twins/ from the thesis tables (data/thesis) and the shear split
# (data/twins/shear_split.csv). Usage: data/twins/generate.sh [path/to/deltamatch-cli]
# Deterministic: a second run gives byte-identical files (ThesisTwinsCli.BundledTwinsAreWhatTheGeneratorMakes).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$(dirname "$here")")
cli=${1:-}
if [ -z "$cli" ]; then
  for candidate in "$root"/build/app/deltamatch-cli "$root"/build*/app/deltamatch-cli; do
    if [ -x "$candidate" ]; then cli=$candidate; break; fi
  done
fi
if [ -z "$cli" ] || [ ! -x "$cli" ]; then
  echo "generate.sh: deltamatch-cli not found; pass its path as the first argument" >&2
  exit 2
fi
cd "$root"
"$cli" twins --thesis data/thesis --shear data/twins/shear_split.csv --out data/twins
