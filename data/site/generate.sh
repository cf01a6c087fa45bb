#!/bin/sh
# Regenerates the demonstration site in data/site/: demo.dmsite, truth.json, logs/*.csv and the two charts of
# pile P1. Usage: data/site/generate.sh [path/to/deltamatch-cli]
# Deterministic records and truth (CliSiteDemo.BundledSiteIsWhatTheGeneratorMakes); matching takes minutes.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$(dirname "$here")")
. "$here/../find-cli.sh" "${1:-}"
cd "$root"
"$cli" site demo data/site --seed 19
"$cli" site chart data/site/demo.dmsite --pile P1 --kind depth --out data/site/P1_depth.png
"$cli" site chart data/site/demo.dmsite --pile P1 --kind setup --out data/site/P1_setup.png
"$cli" site summary data/site/demo.dmsite > data/site/summary.txt
"$cli" site export-csv data/site/demo.dmsite --out data/site/results.csv
