#!/usr/bin/env bash
# Set up from nothing and run everything: lint, types, the Python suite (engine, service,
# viewer) and the dashboard's unit and browser tests (Debian's chromium, never a download).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/_venv.sh "dev,ray,warp,postgres"
if ! command -v chromium >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  else
    echo "chromium is missing: sudo apt-get install chromium (needed by the browser tests)" >&2
  fi
fi
# PostgreSQL: the queue and recovery tests run against a real server too (they start
# their own with initdb in a temporary directory; HDDRL_TEST_POSTGRES=skip skips them).
if ! ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1 && ! command -v initdb >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq postgresql >/dev/null
  else
    echo "postgresql is missing: sudo apt-get install postgresql (needed by the queue tests)" >&2
  fi
fi
# Offscreen OpenGL for the video tests (MuJoCo's renderer): Mesa's EGL, which renders in
# software without a GPU or display (worker.render falls back to OSMesa if EGL is missing).
gl_libs=$(ldconfig -p 2>/dev/null || true)
if ! grep -q 'libEGL\.so\.1' <<<"$gl_libs" || ! grep -q 'libEGL_mesa' <<<"$gl_libs"; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri >/dev/null
  else
    echo "libEGL is missing: sudo apt-get install libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri (needed by the video tests)" >&2
  fi
fi
(cd frontend && npm ci --no-audit --no-fund --loglevel=error && npm run build)
.venv/bin/ruff check .
.venv/bin/mypy
.venv/bin/python -m pytest "$@"
