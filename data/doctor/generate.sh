#!/bin/sh
# Regenerates the hidden-effect test set of the doctor (issue #6) from data/doctor/models/*.json with the
# seeded generator (`deltamatch-cli simulate`). Each model hides one catalogue effect in its "effects"
# list (none_* hide nothing); the records do not name it, the .truth.json files beside them do.
# Usage: data/doctor/generate.sh [path/to/deltamatch-cli]. The output is deterministic.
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
