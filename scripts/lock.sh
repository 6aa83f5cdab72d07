#!/usr/bin/env bash
# Refresh the lock, requirements/*.txt, from pyproject.toml (uv pip compile, with hashes):
#   bash scripts/lock.sh            (needs uv: .venv/bin/uv from the dev extra, or UV=...)
# One resolution of every extra together (requirements/all.txt) fixes the versions; from it
# requirements/base.txt holds the base install, requirements/<extra>.txt what each extra
# adds (any combination installs the same versions) and requirements/build.txt pip and the
# build backend. scripts/_venv.sh and the Dockerfile install from these. Linux x86-64, Python 3.11, the CPU
# build of torch (pip's local wheel directory where it has one, else PyTorch's CPU index).
# tests/test_lock.py fails when the lock and pyproject.toml disagree.
set -euo pipefail
cd "$(dirname "$0")/.."
UV=${UV:-.venv/bin/uv}
command -v "$UV" >/dev/null 2>&1 || UV=uv
EXTRAS=(dev ray warp postgres)
links=()
local_torch=""
for d in ${PIP_FIND_LINKS:-} $(pip config get global.find-links 2>/dev/null || true); do
  if [ -d "$d" ]; then
    links+=(--find-links "$d")
    ls "$d"/torch-2.13.0+cpu-* >/dev/null 2>&1 && local_torch=1
  fi
done
if [ -z "$local_torch" ]; then
  links+=(--extra-index-url "${TORCH_INDEX_URL:-https://download.pytorch.org/whl/cpu}"
          --index-strategy unsafe-best-match)
fi
common=(--python-version 3.11 --python-platform x86_64-manylinux_2_28 --generate-hashes
        --custom-compile-command "bash scripts/lock.sh" --quiet "${links[@]}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
all_extras=()
for e in "${EXTRAS[@]}"; do all_extras+=(--extra "$e"); done
"$UV" pip compile pyproject.toml "${all_extras[@]}" "${common[@]}" -o requirements/all.txt
"$UV" pip compile pyproject.toml -c requirements/all.txt "${common[@]}" -o requirements/base.txt
# pip itself and what building the editable install needs ([build-system] requires).
python3 -c 'import tomllib; print("\n".join(["pip", *tomllib.load(open("pyproject.toml", "rb"))
            ["build-system"]["requires"]]))' > requirements/build.in
"$UV" pip compile requirements/build.in -c requirements/all.txt "${common[@]}" -o requirements/build.txt
for e in "${EXTRAS[@]}"; do
  "$UV" pip compile pyproject.toml --extra "$e" -c requirements/all.txt "${common[@]}" \
    -o "$tmp/$e.txt"
  # What the extra adds to the base install (the same pins: both follow all.txt).
  python3 scripts/lock_extra.py requirements/base.txt "$tmp/$e.txt" "$e" > "requirements/$e.txt"
done
python3 scripts/lock_extra.py --inputs > requirements/inputs.sha256
echo "wrote requirements/{all,base,build,$(IFS=,; echo "${EXTRAS[*]}")}.txt"
