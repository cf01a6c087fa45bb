#!/bin/sh
# Regenerates the thesis twins in data/twins/ from the thesis tables (data/thesis) and the shear split
# (data/twins/shear_split.csv). Usage: data/twins/generate.sh [path/to/deltamatch-cli]
# Deterministic: a second run gives byte-identical files (ThesisTwinsCli.BundledTwinsAreWhatTheGeneratorMakes).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$(dirname "$here")")
. "$here/../find-cli.sh" "${1:-}"
cd "$root"
"$cli" twins --thesis data/thesis --shear data/twins/shear_split.csv --out data/twins
