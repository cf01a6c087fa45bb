#!/bin/sh
# Regenerates the bundled synthetic records in data/ from data/models/*.json.
# Usage: data/generate.sh [path/to/deltamatch-cli]
# Without an argument the CLI is looked up in build*/app/ below the repository root.
# The output is deterministic: running it again gives byte-identical files.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
. "$here/find-cli.sh" "${1:-}"

cd "$root"
run() {
  echo "$cli simulate data/models/$1.json --out data/$1.csv --truth data/$1.truth.json"
  "$cli" simulate "data/models/$1.json" --out "data/$1.csv" --truth "data/$1.truth.json"
}
run f60_mixed
run f60_mixed_us
run steel10_toe
run hpile30_friction
run concrete20_cohesive
run toledo_slow_rise
