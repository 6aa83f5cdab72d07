#!/usr/bin/env bash
# Regenerate src/api/schema.d.ts from the backend's OpenAPI schema (no server needed).
# The generated file is committed, so building the dashboard needs no Python.
#   --check: fail (exit 1) if the committed file differs from what the backend generates now.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-../.venv/bin/python}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$PY" scripts/dump_openapi.py > "$tmp/openapi.json"
"$PY" scripts/dump_meta.py > "$tmp/meta.sample.json"
npx --no-install openapi-typescript "$tmp/openapi.json" -o "$tmp/schema.d.ts" \
  --root-types --alphabetize --default-non-nullable false >/dev/null
if [ "${1:-}" = "--check" ]; then
  for f in schema.d.ts meta.sample.json; do
    if ! diff -q "$tmp/$f" "src/api/$f" >/dev/null; then
      echo "src/api/$f is out of date with the backend: run 'npm run gen:api'" >&2
      exit 1
    fi
  done
  echo "src/api/schema.d.ts and src/api/meta.sample.json are up to date"
else
  cp "$tmp/schema.d.ts" src/api/schema.d.ts
  cp "$tmp/meta.sample.json" src/api/meta.sample.json
  echo "wrote src/api/schema.d.ts and src/api/meta.sample.json"
fi
