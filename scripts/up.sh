#!/usr/bin/env bash
# Set up from nothing (virtual environment, the package, the dashboard build) and start the
# whole platform locally: migrations, API, dashboard, 3D viewer and local workers on an
# embedded SQLite database. Arguments go to `hddrl up`, e.g.
#   bash scripts/up.sh --port 8000 --workers 2 --data-dir data
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/_venv.sh ""
(cd frontend && npm ci --no-audit --no-fund --loglevel=error && npm run build)
exec .venv/bin/hddrl up "$@"
