# Sourced by the data generators: sets $cli to the deltamatch-cli given as $1, or to the first one
# found in build*/app/ below the repository root $root; exits 2 when there is none.
cli=${1:-}
if [ -z "$cli" ]; then
  for candidate in "$root"/build/app/deltamatch-cli "$root"/build*/app/deltamatch-cli; do
    if [ -x "$candidate" ]; then cli=$candidate; break; fi
  done
fi
if [ -z "$cli" ] || [ ! -x "$cli" ]; then
  echo "$(basename "$0"): deltamatch-cli not found; pass its path as the first argument" >&2
  exit 2
fi
