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
npx --no-install openapi-typescript "$tmp/openapi.json" -o "$tmp/schema.d.ts" \
  --root-types --alphabetize --default-non-nullable false >/dev/null
if [ "${1:-}" = "--check" ]; then
  if ! diff -q "$tmp/schema.d.ts" src/api/schema.d.ts >/dev/null; then
    echo "src/api/schema.d.ts is out of date with the backend: run 'npm run gen:api'" >&2
    exit 1
  fi
  echo "src/api/schema.d.ts is up to date"
else
  cp "$tmp/schema.d.ts" src/api/schema.d.ts
  echo "wrote src/api/schema.d.ts"
fi
