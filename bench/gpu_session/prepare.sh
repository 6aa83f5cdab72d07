#!/usr/bin/env bash
# Here, on a machine with pip and PyPI: download the wheels the GPU machine lacks
# (bench/gpu_session/wheels.txt) for its Python (3.12, x86-64 manylinux) and lay them out as
# folders of at most GPU_PART_MIB MiB (default 55), one per `run` call, under .gpu/ of the
# checkout (ignored through .git/info/exclude). warp-lang's wheel (~150 MB, CUDA binaries
# for every architecture) is split into parts; device.sh joins and checks them (SHA256SUMS).
#
#   bash bench/gpu_session/prepare.sh            # -> .gpu/1 .gpu/2 .gpu/3, each <= 57 MiB
#   GPU_PYTHON=3.11 bash bench/gpu_session/prepare.sh   # other Python (local tests)
#   GPU_SKIP_DOWNLOAD=1 ...   lay out the wheels already in $GPU_WHEELS_DIR/download (tests)
#
# Run it in the checkout the session was started in: the `run` tool sends that one (also
# when a helper calls it from its own worktree). docs/warp.md lists the calls.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(git -C "$here" rev-parse --show-toplevel)
dest=${GPU_WHEELS_DIR:-$root/.gpu}
pyver=${GPU_PYTHON:-3.12}
part_mib=${GPU_PART_MIB:-55}
pip=${PIP:-python3 -m pip}

exclude=$(cd "$root" && git rev-parse --path-format=absolute --git-path info/exclude)
mkdir -p "$(dirname "$exclude")"
if [ "$dest" = "$root/.gpu" ] && ! grep -qx '/.gpu/' "$exclude" 2>/dev/null; then
  echo '/.gpu/' >>"$exclude"
fi

if [ -z "${GPU_SKIP_DOWNLOAD:-}" ]; then
  rm -rf "$dest"
  mkdir -p "$dest/download"
  platforms=()
  for p in manylinux_2_39 manylinux_2_35 manylinux_2_34 manylinux_2_31 manylinux_2_28 \
           manylinux_2_27 manylinux_2_24 manylinux_2_17 manylinux2014 manylinux1; do
    platforms+=(--platform "${p}_x86_64")
  done
  mapfile -t reqs < <(grep -v '^\s*#' "$here/wheels.txt" | grep -v '^\s*$')
  $pip download -q --no-deps --only-binary=:all: --python-version "$pyver" --implementation cp \
    "${platforms[@]}" -d "$dest/download" "${reqs[@]}"
  n=$(find "$dest/download" -name '*.whl' | wc -l)
  if [ "$n" -ne "${#reqs[@]}" ]; then
    echo "prepare.sh: expected ${#reqs[@]} wheels, got $n in $dest/download" >&2
    exit 1
  fi
fi

(cd "$dest/download" && sha256sum -- *.whl) >"$dest/SHA256SUMS"
big=$(find "$dest/download" -name 'warp_lang-*.whl')
split -b "${part_mib}M" -d -a 1 "$big" "$dest/download/$(basename "$big").part"
rm "$big"
parts=("$dest"/download/*.part[0-9])
k=0
for part in "${parts[@]}"; do
  k=$((k + 1))
  mkdir -p "$dest/$k"
  mv "$part" "$dest/$k/"
done
# The small wheels and the checksums ride with the last part (the call that installs).
mv "$dest"/download/*.whl "$dest/$k/"
cp "$dest/SHA256SUMS" "$dest/$k/"
echo "${#parts[@]}" >"$dest/$k/NPARTS"
rmdir "$dest/download"

tree_bytes=$(cd "$root" && git ls-files -z | xargs -0 stat -c %s 2>/dev/null \
             | awk '{s += $1} END {print s + 0}')
limit=$((64 * 1024 * 1024))
for d in $(seq 1 "$k"); do
  bytes=$(du -sb "$dest/$d" | cut -f1)
  total=$((bytes + tree_bytes))
  awk -v d="$d" -v b="$bytes" -v t="$tree_bytes" 'BEGIN {
    printf ".gpu/%s: %5.1f MiB (+ %4.1f MiB of tracked files = %5.1f of 64 MiB per call)\n",
           d, b / 1048576, t / 1048576, (b + t) / 1048576 }'
  if [ "$total" -gt "$limit" ]; then
    echo "prepare.sh: call $d would send more than 64 MiB; lower GPU_PART_MIB" >&2
    exit 1
  fi
done
echo "ready: $k calls (docs/warp.md, 'The GPU session')"
