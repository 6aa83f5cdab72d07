# Sourced by up.sh and test.sh: create .venv from nothing (Python 3.11) and install the
# package with the extras named in $1 (e.g. "dev,ray"; empty for the plain install), every
# dependency from the lock (requirements/*.txt, with hashes; refreshed by scripts/lock.sh).
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null 2>&1 || PY=python3
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
# The lock holds the CPU build of torch 2.13.0: pip takes it from its own wheel directory
# where it has one (this project's machines), else from PyTorch's CPU index.
torch_index=()
have_torch=""
for d in ${PIP_FIND_LINKS:-} $(.venv/bin/pip config get global.find-links 2>/dev/null || true); do
  ls "$d"/torch-2.13.0+cpu-* >/dev/null 2>&1 && have_torch=1
done
if [ -z "$have_torch" ]; then
  torch_index=(--extra-index-url "${TORCH_INDEX_URL:-https://download.pytorch.org/whl/cpu}")
fi
lock=(-r requirements/base.txt)
IFS=, read -r -a _extras <<<"${1:-}"
for e in "${_extras[@]}"; do
  [ -n "$e" ] && lock+=(-r "requirements/$e.txt")
done
.venv/bin/pip install -q --require-hashes -r requirements/build.txt
.venv/bin/pip install -q --require-hashes "${torch_index[@]}" "${lock[@]}"
if [ -n "${1:-}" ]; then
  .venv/bin/pip install -q --no-deps --no-build-isolation -e ".[$1]"
else
  .venv/bin/pip install -q --no-deps --no-build-isolation -e .
fi
