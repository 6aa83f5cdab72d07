"""Compare page render time with 150 runs of 2,500 points per curve (issue 5).

Starts ``hddrl serve`` (API and built dashboard) on a free port with a fresh data
directory, seeds it through the HTTP API the way workers do (a study of every architecture
of the catalogue x runs / architectures seeds: 8 x 18 by default; per run 2,500 iterations
of the episode curves, a checkpoint, an evaluation of 100 episodes on each of the three
terrains), then drives Debian's Chromium with
``frontend/bench/compare-timing.mjs``: navigation to ``/compare?task=1`` until the table
and the mean/std charts are drawn, cold and warm. Prints a table; the last line is one
JSON object.

    .venv/bin/python bench/dashboard.py [--runs 150] [--points 2500] [--repeats 5]
    .venv/bin/python bench/dashboard.py --serve      # seed, then keep serving (Ctrl-C ends)

Needs ``frontend/dist`` (``npm run build``) and ``/usr/bin/chromium``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Final

from worker.config.catalog import architectures

ROOT: Final = Path(__file__).resolve().parent.parent
FRONTEND: Final = ROOT / "frontend"
ARCHS: Final = tuple(a["code"] for a in architectures())
"""Every architecture of the catalogue (the paper's six and the per-joint ones)."""
TERRAINS: Final = (1.0, 0.8, 0.6)
BATCH: Final = 16_000
"""Physics steps per iteration: 2,500 iterations make the paper's 40M steps."""
KEYS: Final = ("episode/return", "episode/success_ratio", "episode/power_success",
               "episode/length", "steps_per_second")
# Where each architecture's synthetic success curve rises, and how high it gets.
SHAPE: Final = {"cen": (0.25, 0.95), "dec": (0.05, 0.99), "cc": (0.45, 0.88),
                "cd": (0.2, 0.94), "dd": (0.12, 0.97), "dc": (0.3, 0.93)}


class Api:
    """JSON over HTTP with the bearer token; errors carry the service's message."""

    def __init__(self, base: str, token: str) -> None:
        self.base = base
        self.token = token

    def call(self, method: str, path: str, body: Any = None, raw: bytes | None = None,
             headers: dict[str, str] | None = None) -> Any:
        data = raw if raw is not None else (json.dumps(body).encode() if body is not None else None)
        req = urllib.request.Request(self.base + path, data=data, method=method)
        req.add_header("Authorization", f"Bearer {self.token}")
        req.add_header("Content-Type", "application/octet-stream" if raw is not None
                       else "application/json")
        for k, v in (headers or {}).items():
            req.add_header(k, v)
        try:
            with urllib.request.urlopen(req, timeout=300) as resp:
                text = resp.read()
        except urllib.error.HTTPError as exc:
            raise RuntimeError(f"{method} {path}: {exc.code} {exc.read()[:300]!r}") from None
        return json.loads(text) if text else None


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def wait_healthy(base: str, proc: subprocess.Popen[bytes], timeout: float = 120) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"the server exited with {proc.returncode}")
        try:
            with urllib.request.urlopen(base + "/api/health", timeout=2):
                return
        except OSError:
            time.sleep(0.3)
    raise RuntimeError("the server did not answer /api/health in time")


def curve(arch: str, seed: int, frac: float) -> dict[str, float]:
    """Plausible episode statistics at a fraction of training (deterministic per seed)."""
    rise, top = SHAPE.get(arch, (0.35, 0.9))  # architectures the paper did not run
    wobble = math.sin(frac * 40 + seed * 1.7) * 0.02 + math.sin(frac * 333 + seed) * 0.015
    spread = 1 + 0.08 * math.sin(seed * 2.3)
    ratio = max(0.0, min(1.0, top / (1 + math.exp(-(frac - rise * spread) * 18)) + wobble))
    return {
        "episode/return": -60 + 165 * ratio + 8 * wobble * 10,
        "episode/success_ratio": ratio,
        "episode/power_success": 1400 - 700 * ratio + 40 * math.sin(frac * 50 + seed),
        "episode/length": 300 - 200 * ratio + 10 * wobble * 10,
        "steps_per_second": 5200 + 300 * math.sin(frac * 20 + seed),
    }


def train_job(api: Api, job: dict[str, Any], points: int) -> None:
    run, lease, jid = job["run"], job["lease"], job["job_id"]
    records = []
    for i in range(points):
        step = (i + 1) * BATCH
        values = curve(run["arch"], run["seed"], (i + 1) / points)
        records.append({"step": step, "wall_time": step / 5200, "values": values})
    per_batch = max(1, 150_000 // len(KEYS))
    for lo in range(0, len(records), per_batch):
        api.call("POST", f"/api/worker/jobs/{jid}/metrics",
                 {"lease": lease, "records": records[lo:lo + per_batch]})
    steps = points * BATCH
    api.call("PUT", f"/api/worker/jobs/{jid}/artifacts/checkpoints/latest.pt"
             f"?kind=checkpoint&step={steps}", raw=b"synthetic checkpoint",
             headers={"x-lease": lease})
    api.call("POST", f"/api/worker/jobs/{jid}/finish",
             {"lease": lease, "outcome": "succeeded", "steps": steps})


def eval_job(api: Api, job: dict[str, Any], episodes: int) -> None:
    run, lease, jid = job["run"], job["lease"], job["job_id"]
    base = curve(run["arch"], run["seed"], 1.0)["episode/success_ratio"]
    terrains: dict[str, dict[str, Any]] = {}
    eps: list[dict[str, Any]] = []
    for s in TERRAINS:
        p = base * (0.75 + 0.25 * s)
        rows = []
        for i in range(episodes):
            u = ((i * 7919 + run["seed"] * 104729 + int(s * 10)) % 1000) / 1000
            ok = u < p
            rows.append({"smoothness": s, "index": i, "return": 40 + 70 * p + 30 * (u - 0.5),
                         "success": ok, "power": 500 + 900 * (1 - p) + 300 * u if ok else None,
                         "length": int(60 + 200 * u)})
        eps += rows
        ret = [r["return"] for r in rows]
        pw = [r["power"] for r in rows if r["success"]]
        m = sum(ret) / len(ret)
        pm = sum(pw) / len(pw) if pw else None
        terrains[f"{s:.1f}"] = {
            "episodes": episodes, "return_mean": m,
            "return_std": math.sqrt(sum((x - m) ** 2 for x in ret) / len(ret)),
            "success_ratio": len(pw) / episodes, "successes": len(pw),
            "power_success_mean": pm,
            "power_success_std": (math.sqrt(sum((x - pm) ** 2 for x in pw) / len(pw))
                                  if pm is not None else None),
            "length_mean": sum(r["length"] for r in rows) / episodes,
        }
    api.call("POST", f"/api/worker/jobs/{jid}/finish", {
        "lease": lease, "outcome": "succeeded",
        "result": {"terrains": terrains, "episodes": eps}})


def work(api: Api, name: str, points: int, episodes: int) -> int:
    """Play a worker until the queue is empty; returns jobs done."""
    done = 0
    while True:
        job = api.call("POST", "/api/worker/claim", {"worker": name})
        if not job:
            return done
        if job["kind"] == "train":
            train_job(api, job, points)
        else:
            eval_job(api, job, episodes)
        done += 1


def seed(api: Api, runs: int, points: int, episodes: int, workers: int) -> dict[str, float]:
    t0 = time.perf_counter()
    per_arch = max(1, runs // len(ARCHS))
    study = api.call("POST", "/api/studies", {
        "name": "dashboard benchmark", "tasks": [1], "archs": list(ARCHS),
        "seeds": list(range(per_arch)), "total_steps": points * BATCH})
    ids: list[int] = study["run_ids"]
    with ThreadPoolExecutor(workers) as pool:
        list(pool.map(lambda i: work(api, f"bench-{i}", points, episodes), range(workers)))
    t_train = time.perf_counter()
    for run_id in ids:
        api.call("POST", f"/api/runs/{run_id}/evaluations",
                 {"episodes": episodes, "smoothness": list(TERRAINS)})
    with ThreadPoolExecutor(workers) as pool:
        list(pool.map(lambda i: work(api, f"bench-{i}", points, episodes), range(workers)))
    return {"runs": len(ids), "seed_curves_s": t_train - t0,
            "seed_evals_s": time.perf_counter() - t_train}


def browser_timing(base: str, repeats: int) -> dict[str, Any]:
    out = subprocess.run(
        ["node", str(FRONTEND / "bench" / "compare-timing.mjs"), "--url", base,
         "--path", "/compare?task=1", "--repeats", str(repeats)],
        cwd=FRONTEND, capture_output=True, text=True, timeout=600)
    if out.returncode != 0:
        raise RuntimeError(f"the browser timing failed:\n{out.stderr[-3000:]}")
    result: dict[str, Any] = json.loads(out.stdout.strip().splitlines()[-1])
    return result


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--runs", type=int, default=150)
    p.add_argument("--points", type=int, default=2500, help="iterations (points per curve)")
    p.add_argument("--episodes", type=int, default=100, help="evaluation episodes per terrain")
    p.add_argument("--repeats", type=int, default=5, help="page loads after the first (cold) one")
    p.add_argument("--workers", type=int, default=2, help="simulated workers seeding in parallel")
    p.add_argument("--serve", action="store_true", help="seed, then keep serving until Ctrl-C")
    p.add_argument("--port", type=int, default=0)
    a = p.parse_args()
    if not (FRONTEND / "dist" / "index.html").is_file():
        print("frontend/dist is missing: run 'npm run build' in frontend/ first", file=sys.stderr)
        return 2

    data = Path(tempfile.mkdtemp(prefix="hddrl-bench-dash-"))
    port = a.port or free_port()
    base = f"http://127.0.0.1:{port}"
    env = {**os.environ, "HDDRL_DASHBOARD_DIR": str(FRONTEND / "dist")}
    proc = subprocess.Popen([sys.executable, "-m", "hddrl", "serve", "--port", str(port),
                             "--data-dir", str(data)], cwd=ROOT, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        wait_healthy(base, proc)
        api = Api(base, (data / "token").read_text().strip())
        seeded = seed(api, a.runs, a.points, a.episodes, a.workers)
        if a.serve:
            print(f"seeded {seeded['runs']} runs; dashboard at {base}/#token={api.token}")
            print("Ctrl-C stops the server")
            signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
            try:
                while True:
                    time.sleep(3600)
            except KeyboardInterrupt:
                return 0
        timing = browser_timing(base, a.repeats)
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        shutil.rmtree(data, ignore_errors=True)

    loads = timing["loads"]
    print(f"Compare page, Task 1: {seeded['runs']} runs x {a.points} points per curve "
          f"({len(KEYS)} curves each), {a.episodes} evaluation episodes per terrain")
    print(f"seeding: curves {seeded['seed_curves_s']:.1f} s, evaluations "
          f"{seeded['seed_evals_s']:.1f} s")
    print("ready: navigation start to table and charts drawn; api: the /api/compare request;")
    print("render: from its response to drawn. 'cold': first view (empty browser cache, the")
    print("service's comparison not computed yet); 'warm': the page opened again.")
    print(f"{'load':<8}{'ready ms':>10}{'api ms':>9}{'render ms':>11}{'rows':>6}{'charts':>8}")
    for i, r in enumerate(loads):
        print(f"{'cold' if i == 0 else f'warm {i}':<8}{r['ready_ms']:>10.0f}{r['api_ms']:>9.0f}"
              f"{r['render_ms']:>11.0f}{r['rows']:>6}{r['charts']:>8}")
    warm = [r["ready_ms"] for r in loads[1:]] or [loads[0]["ready_ms"]]
    summary = {
        "bench": "dashboard_compare", "runs": seeded["runs"], "points_per_curve": a.points,
        "cold_ready_ms": round(loads[0]["ready_ms"]), "warm_ready_ms_median":
            round(sorted(warm)[len(warm) // 2]),
        "render_ms_median": round(sorted(r["render_ms"] for r in loads)[len(loads) // 2]),
        "cold_api_ms": round(loads[0]["api_ms"]),
        "warm_under_1s": all(r["ready_ms"] < 1000 for r in loads[1:]),
        "cold_under_1s": loads[0]["ready_ms"] < 1000, "browser": timing["browser"],
    }
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
