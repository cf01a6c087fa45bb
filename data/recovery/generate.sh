#!/bin/sh
# Regenerates the recovery study's blows (data/recovery/README.md): the same 24 seeded blows twice, once
# with the generator's lumped chain at 300 elements (lumped/) and once with its characteristics pile
# (characteristics/). Usage: data/recovery/generate.sh [path/to/deltamatch-cli]
# Deterministic: a second run gives byte-identical files.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$(dirname "$here")")
. "$here/../find-cli.sh" "${1:-}"
cd "$root"
"$cli" recovery-set --out data/recovery/lumped --seed 2026 --count 24 --pile-model lumped --elements 300
"$cli" recovery-set --out data/recovery/characteristics --seed 2026 --count 24 --pile-model characteristics --elements 300
