#!/bin/sh
# Regenerates the data-quality test set (issue #15) from data/faults/models/*.json with the seeded
# generator (`deltamatch-cli simulate`). Each model carries one measurement fault in its "faults" list
# (clean_* carry none); the .truth.json beside each record names the fault, its drawn magnitude and the
# check that must flag it ("faults": [{"name", "check", ...}]).
# Usage: data/faults/generate.sh [path/to/deltamatch-cli]. The output is deterministic.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$(dirname "$here")")
. "$here/../find-cli.sh" "${1:-}"

cd "$here"
for model in models/*.json; do
  name=$(basename "$model" .json)
  echo "$cli simulate $model --out $name.csv --truth $name.truth.json"
  "$cli" simulate "$model" --out "$name.csv" --truth "$name.truth.json"
done
