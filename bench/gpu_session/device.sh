#!/usr/bin/env bash
# On the GPU machine, in the repository root (the `run` tool's working directory), with the
# folders bench/gpu_session/prepare.sh made here carried one per call (docs/warp.md lists the
# calls and their order):
#
#   bash bench/gpu_session/device.sh stash          calls 1, 2: keep the carried .gpu/<N>
#   bash bench/gpu_session/device.sh run [SECONDS]  call 3: stash, join, install, measure
#   bash bench/gpu_session/device.sh install        stash, join, install and check imports
#   bash bench/gpu_session/device.sh join           stash and join only
#
# The parts wait under $GPU_WORK (/tmp/hddrl-gpu), which lives as long as the machine stays
# warm (30 s after a call): make the calls back to back. `run` then installs the wheels with
# pip --no-index --no-deps into $GPU_WORK/site (PYTHONPATH; a venv there would not see the
# image's CUDA torch), and within SECONDS (default 470) runs bench/gpu_pack.py, the CUDA
# variant of tests/worker/engine/test_device.py and the Dec learning check on Warp with the time
# left. Logs and results go to $OUT (what comes back); the last line is one JSON object.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${GPU_WORK:-/tmp/hddrl-gpu}
out=${OUT:-$work/out}
py=${PYTHON:-python3}
dev=${GPU_DEVICE:-cuda}  # cpu: a local rehearsal of the pipeline (with the two below)
pack_args=${GPU_PACK_ARGS:---steps 100 --warmup 10 --budget-s 200}
learn_args=${GPU_LEARN_ARGS:-}
mkdir -p "$out"

fail() {
  echo "device.sh: $*" >&2
  exit 2
}

stash() {
  mkdir -p "$work/parts"
  local found=0 d
  for d in "$root"/.gpu/*/; do
    [ -d "$d" ] || continue
    cp -f "$d"* "$work/parts/"
    found=1
    echo "stashed $(basename "$d"): $(cd "$d" && ls | tr '\n' ' ')"
  done
  [ "$found" = 1 ] || fail "no carried .gpu/<N> folder here: name it in the call's carry"
  echo "waiting in $work/parts: $(cd "$work/parts" && ls | tr '\n' ' ')"
}

join() {
  local parts="$work/parts" wheels="$work/wheels" n k name
  [ -f "$parts/NPARTS" ] || fail "the last folder (with NPARTS, SHA256SUMS and the small" \
    "wheels) has not been carried; carry it in the call that runs 'run'"
  n=$(cat "$parts/NPARTS")
  name=$(cd "$parts" && ls -- *.part0 2>/dev/null | head -1) || true
  [ -n "$name" ] || fail "part 0 of the split wheel is missing: the machine was given back" \
    "between the calls (warm for 30 s only); make all the calls again, back to back"
  name=${name%.part0}
  for k in $(seq 0 $((n - 1))); do
    [ -f "$parts/$name.part$k" ] || fail "part $k of $name (call $((k + 1))) is missing:" \
      "the machine was given back between the calls; make all the calls again, back to back"
  done
  rm -rf "$wheels"
  mkdir -p "$wheels"
  for k in $(seq 0 $((n - 1))); do cat "$parts/$name.part$k"; done >"$wheels/$name"
  cp "$parts"/*.whl "$wheels/"
  (cd "$wheels" && sha256sum --quiet -c "$parts/SHA256SUMS") \
    || fail "a wheel does not match its checksum (SHA256SUMS): a part is damaged"
  echo "joined $name from $n parts; $(ls "$wheels" | wc -l) wheels, checksums match"
}

install() {
  stash
  join
  rm -rf "$work/site"
  "$py" -m pip install -q --no-index --no-deps --no-compile --no-cache-dir --upgrade \
    --target "$work/site" "$work"/wheels/*.whl
  export PYTHONPATH="$work/site:$root${PYTHONPATH:+:$PYTHONPATH}"
  export MUJOCO_GL=${MUJOCO_GL:-disable}  # no rendering here: never load an OpenGL backend
  "$py" - <<'PY' 2>&1 | tee "$out/env.txt"
import importlib, platform
for name in ("numpy", "torch", "mujoco", "warp", "mujoco_warp", "gymnasium", "stable_baselines3"):
    mod = importlib.import_module(name)
    print(f"{name} {getattr(mod, '__version__', '?')} from {mod.__file__}")
import torch
print("python", platform.python_version(), "| torch cuda:", torch.cuda.is_available(),
      torch.cuda.get_device_name(0) if torch.cuda.is_available() else "-")
import worker.engine, worker.sim.warp_env  # noqa: E401  the engine imports with these wheels
print("engine imports: ok")
PY
}

elapsed() { echo $(($(date +%s) - start)); }

run() {
  local budget=${1:-470} left status_tests=skipped status_pack status_learn
  start=$(date +%s)
  install
  export PYTHONUNBUFFERED=1 HDDRL_WARP_CACHE="$work/warp-cache"
  cd "$root"

  echo "== bench/gpu_pack.py ($(elapsed) s)"
  status_pack=ok
  # shellcheck disable=SC2086  # word splitting of the argument strings is wanted
  timeout 270 "$py" bench/gpu_pack.py --device "$dev" $pack_args 2>&1 \
    | grep -v '^Module .* load on device' | tee "$out/gpu_pack.txt" || status_pack=failed

  left=$((budget - $(elapsed)))
  if [ "$left" -gt 150 ]; then
    echo "== tests/worker/engine/test_device.py, CUDA Task 1 ($(elapsed) s)"
    status_tests=passed
    timeout 90 "$py" -m pytest -q --noconftest -p no:cacheprovider -o addopts="" \
      tests/worker/engine/test_device.py -k "$dev and dec" 2>&1 | tee "$out/tests.txt" \
      || status_tests=failed
  fi

  left=$((budget - $(elapsed) - 45))  # an iteration may overrun the budget; then the summary
  status_learn=skipped
  if [ "$left" -gt 60 ]; then
    echo "== Dec learning check on Warp, $left s ($(elapsed) s)"
    status_learn=ok
    timeout $((left + 40)) "$py" bench/gpu_session/learning_check.py --device "$dev" \
      --seconds "$left" --out "$work/dec" $learn_args 2>&1 | grep -v '^Module .* load on device' \
      | tee "$out/learning.txt" || status_learn=failed
    if [ "$status_learn" = failed ] && [ -d "$work/dec" ]; then
      "$py" bench/gpu_session/learning_check.py --summary-only --device "$dev" --out "$work/dec" 2>&1 \
        | tee -a "$out/learning.txt" || true
    fi
    (cd "$work" && tar -czf "$out/dec_metrics.tar.gz" dec/seed-*/metrics.jsonl \
      dec/seed-*/config.json) 2>/dev/null || true
  fi

  echo "== done in $(elapsed) s"
  "$py" - "$out" "$status_pack" "$status_tests" "$status_learn" <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
def last_json(name):
    p = out / name
    for line in reversed(p.read_text().splitlines() if p.exists() else []):
        if line.startswith("{"):
            return json.loads(line)
    return None
summary = {"gpu_pack": sys.argv[2], "device_tests": sys.argv[3], "learning": sys.argv[4],
           "pack": last_json("gpu_pack.txt"), "dec": last_json("learning.txt")}
summary["card"] = (summary["pack"] or summary["dec"] or {}).get("device")
(out / "summary.json").write_text(json.dumps(summary, indent=1))
print(json.dumps(summary))
PY
}

# Call 4 (optional, on the machine call 3 left warm): the training rollout's own cost per
# env step, the host loop against the device-resident one (bench/rollout_overhead.py).
rollout() {
  local budget=${1:-200}
  start=$(date +%s)
  if [ -d "$work/site" ]; then
    export PYTHONPATH="$work/site:$root${PYTHONPATH:+:$PYTHONPATH}"
    export MUJOCO_GL=${MUJOCO_GL:-disable}
  else
    install
  fi
  export PYTHONUNBUFFERED=1 HDDRL_WARP_CACHE="$work/warp-cache"
  cd "$root"
  echo "== bench/rollout_overhead.py ($(elapsed) s)"
  # shellcheck disable=SC2086  # word splitting of the pack list is wanted
  timeout "$budget" "$py" bench/rollout_overhead.py --backend warp --device "$dev" \
    --packs ${GPU_ROLLOUT_PACKS:-1 10 60} --steps "${GPU_ROLLOUT_STEPS:-64}" \
    --budget-s $((budget / 2)) 2>&1 \
    | grep -v '^Module .* load on device' | tee "$out/rollout.txt"
  echo "== done in $(elapsed) s"
}

case "${1:-}" in
  stash) stash ;;
  join) stash; join ;;
  install) install ;;
  run) run "${2:-470}" ;;
  rollout) rollout "${2:-200}" ;;
  *) echo "usage: device.sh stash | join | install | run [SECONDS] | rollout [SECONDS]" >&2
     exit 2 ;;
esac
