# Sourced by up.sh and test.sh: create .venv from nothing (Python 3.11) and install the
# package with the extras named in $1 (e.g. "dev,ray"; empty for the plain install).
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null 2>&1 || PY=python3
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/pip install -q --upgrade pip
if [ -n "${1:-}" ]; then
  .venv/bin/pip install -q -e ".[$1]"
else
  .venv/bin/pip install -q -e .
fi
