#!/bin/sh
# Regenerates the precompression-ramp test set (issue #15, part 4b) from data/ramps/models/*.json with the
# seeded generator (`deltamatch-cli simulate`). Each model's "precompression" names the ramp's shape and
# length; the .truth.json beside each record holds the impact time (impact_time_s, the ram touching the
# cushion), S_p (precompression_N) and the ramp's duration (precompression_ramp_s).
# Usage: data/ramps/generate.sh [path/to/deltamatch-cli]. The output is deterministic.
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
