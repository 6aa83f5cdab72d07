"""Experiment service benchmark: metric ingestion and query latency against a real server.

1. Ingestion, through the worker protocol as workers send it: (a) catch-up batches (a
   worker delivering 20 buffered iterations of 50 metrics at once) from 4 concurrent
   workers, and (b) live reports (one iteration of 50 metrics per request) from 8
   concurrent workers. Goal: at least 50,000 points/s.
2. Queries over 150 runs x 20 metrics x 2,500 points (7.5M points, loaded through the
   API) with an evaluation of 100 episodes x 3 terrains per run: one curve, one curve
   downsampled to 500 points, all 20 curves of a run, and the comparison of the task
   (table cells with bootstrap intervals plus seed-averaged curves). Goal: p95 < 100 ms.

Run: ``.venv/bin/python bench/api.py [--quick]``. The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx
import numpy as np

from worker.config.catalog import architectures

ARCHS = tuple(a["code"] for a in architectures())
"""Every architecture of the catalogue (the paper's six and the per-joint ones)."""
KEYS = [f"bench/metric_{i:02d}" for i in range(20)]
LIVE_KEYS = [f"live/metric_{i:02d}" for i in range(50)]


def free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Service:
    def __init__(self, data_dir: Path) -> None:
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        code = ("import sys; from backend.cli import serve; "
                f"sys.exit(serve('127.0.0.1', {self.port}, {str(data_dir)!r}))")
        self.log = (data_dir.parent / "server.log").open("wb")
        self.proc = subprocess.Popen([sys.executable, "-c", code], stdout=self.log,
                                     stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                if httpx.get(f"{self.url}/api/health", timeout=1).status_code == 200:
                    break
            except httpx.TransportError:
                time.sleep(0.2)
        else:
            raise RuntimeError("the service did not start")
        self.token = (data_dir / "token").read_text().strip()

    def client(self) -> httpx.Client:
        return httpx.Client(base_url=self.url, timeout=120,
                            headers={"Authorization": f"Bearer {self.token}"})

    def stop(self) -> None:
        self.proc.terminate()
        self.proc.wait(30)


def claim_runs(c: httpx.Client, n: int, seed0: int) -> list[dict[str, Any]]:
    """Queue ``n`` Task-1 runs (archs x seeds) and claim their jobs as a worker would."""
    wanted = set()
    for i in range(n):
        r = c.post("/api/runs", json={"task": 1, "arch": ARCHS[i % len(ARCHS)],
                                      "seed": seed0 + i // len(ARCHS),
                                      "total_steps": 2_500_000})
        r.raise_for_status()
        wanted.add(r.json()["id"])
    jobs: list[dict[str, Any]] = []
    while len(jobs) < n:
        r = c.post("/api/worker/claim", json={"worker": "bench"})
        r.raise_for_status()
        job = r.json()
        if job["run"]["id"] in wanted:
            jobs.append(job)
    return jobs


def post_metrics(c: httpx.Client, job: dict[str, Any], records: list[dict[str, Any]]) -> int:
    r = c.post(f"/api/worker/jobs/{job['job_id']}/metrics",
               json={"lease": job["lease"], "records": records})
    r.raise_for_status()
    return int(r.json()["received"])


def parallel(n_threads: int, work: Callable[[int, httpx.Client], int], svc: Service) -> int:
    totals = [0] * n_threads

    def run(i: int) -> None:
        with svc.client() as c:
            totals[i] = work(i, c)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(n_threads)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return sum(totals)


def bench_ingest(svc: Service, iterations: int) -> dict[str, float]:
    with svc.client() as c:
        jobs = claim_runs(c, 12, seed0=10_000)
    rng = np.random.default_rng(0)

    def catch_up(i: int, c: httpx.Client) -> int:
        job, n = jobs[i], 0
        for start in range(0, iterations, 20):
            recs = [{"step": (start + k + 1) * 16_000, "wall_time": float(start + k),
                     "values": dict(zip(LIVE_KEYS, rng.normal(size=50).tolist(), strict=True))}
                    for k in range(20)]
            n += post_metrics(c, job, recs)
        return n

    t0 = time.perf_counter()
    points = parallel(4, catch_up, svc)
    batch_rate = points / (time.perf_counter() - t0)

    def live(i: int, c: httpx.Client) -> int:
        job, n = jobs[4 + i], 0
        for k in range(iterations // 4):
            rec = {"step": (k + 1) * 16_000, "wall_time": float(k),
                   "values": dict(zip(LIVE_KEYS, rng.normal(size=50).tolist(), strict=True))}
            n += post_metrics(c, job, [rec])
        return n

    t0 = time.perf_counter()
    live_points = parallel(8, live, svc)
    live_rate = live_points / (time.perf_counter() - t0)
    print(f"ingestion  catch-up batches (20 x 50 points, 4 workers): {batch_rate:10,.0f} "
          f"points/s ({points:,} points)")
    print(f"ingestion  live reports     (1 x 50 points, 8 workers):  {live_rate:10,.0f} "
          f"points/s ({live_points:,} points)")
    return {"ingest_batched_points_per_s": batch_rate, "ingest_live_points_per_s": live_rate}


def load_dataset(svc: Service, n_runs: int, n_points: int) -> list[dict[str, Any]]:
    """Metrics of ``n_runs`` runs, then each run finished and evaluated."""
    with svc.client() as c:
        jobs = claim_runs(c, n_runs, seed0=0)
    steps = (np.arange(1, n_points + 1) * 16_000).tolist()
    rng = np.random.default_rng(1)

    def load(i: int, c: httpx.Client) -> int:
        n = 0
        for job in jobs[i::4]:
            curves = {k: (np.cumsum(rng.normal(size=n_points)) / 10).tolist() for k in KEYS}
            for start in range(0, n_points, 500):
                recs = [{"step": steps[j], "wall_time": float(j),
                         "values": {k: curves[k][j] for k in KEYS}}
                        for j in range(start, min(start + 500, n_points))]
                n += post_metrics(c, job, recs)
        return n

    t0 = time.perf_counter()
    total = parallel(4, load, svc)
    dt = time.perf_counter() - t0
    print(f"loaded     {total:,} points in {dt:.0f} s ({total / dt:,.0f} points/s, "
          "10,000-point batches)")

    def finish(i: int, c: httpx.Client) -> int:
        for job in jobs[i::4]:
            base = f"/api/worker/jobs/{job['job_id']}"
            c.put(f"{base}/artifacts/checkpoints/latest.pt", content=b"bench",
                  params={"kind": "checkpoint", "step": steps[-1]},
                  headers={"X-Lease": job["lease"]}).raise_for_status()
            c.post(f"{base}/finish", json={"lease": job["lease"], "outcome": "succeeded"}
                   ).raise_for_status()
            c.post(f"/api/runs/{job['run']['id']}/evaluations",
                   json={"episodes": 100, "smoothness": [1.0, 0.8, 0.6]}).raise_for_status()
        return 0

    parallel(4, finish, svc)
    with svc.client() as c:
        while True:
            r = c.post("/api/worker/claim", json={"worker": "bench-eval"})
            if r.status_code == 204:
                break
            job = r.json()
            eps = [{"smoothness": s, "index": i, "return": float(rng.normal(90, 20)),
                    "success": bool(rng.random() < 0.9), "power": float(rng.uniform(300, 900)),
                    "length": int(rng.integers(40, 300))}
                   for s in (1.0, 0.8, 0.6) for i in range(100)]
            terrains = {k: {"episodes": 100} for k in ("1.0", "0.8", "0.6")}
            c.post(f"/api/worker/jobs/{job['job_id']}/finish",
                   json={"lease": job["lease"], "outcome": "succeeded",
                         "result": {"terrains": terrains, "episodes": eps}}).raise_for_status()
    return jobs


def latency(c: httpx.Client, paths: list[tuple[str, dict[str, Any]]]) -> dict[str, float]:
    times = []
    for path, params in paths:
        t0 = time.perf_counter()
        r = c.get(path, params=params)
        times.append((time.perf_counter() - t0) * 1000)
        r.raise_for_status()
    times.sort()
    return {"p50": statistics.median(times), "p95": times[int(0.95 * (len(times) - 1))],
            "max": times[-1]}


def bench_queries(svc: Service, jobs: list[dict[str, Any]], n: int) -> dict[str, float]:
    rng = np.random.default_rng(2)
    runs = [j["run"]["id"] for j in jobs]
    out: dict[str, float] = {}
    with svc.client() as c:
        cases = {
            "curve": [(f"/api/runs/{rng.choice(runs)}/metrics", {"keys": rng.choice(KEYS)})
                      for _ in range(n)],
            "curve_500": [(f"/api/runs/{rng.choice(runs)}/metrics",
                           {"keys": rng.choice(KEYS), "max_points": 500}) for _ in range(n)],
            "curves_all_keys": [(f"/api/runs/{rng.choice(runs)}/metrics",
                                 {"keys": ",".join(KEYS)}) for _ in range(n // 2)],
            "compare": [("/api/compare", {"task": 1, "curve_keys": f"{KEYS[0]},{KEYS[1]}"})
                        for _ in range(n // 2)],
        }
        t0 = time.perf_counter()
        c.get("/api/compare", params={"task": 1, "curve_keys": KEYS[2]}).raise_for_status()
        out["compare_first_ms"] = (time.perf_counter() - t0) * 1000
        for name, paths in cases.items():
            stats = latency(c, paths)
            print(f"latency    {name:16s} p50 {stats['p50']:7.1f} ms   p95 {stats['p95']:7.1f} ms"
                  f"   max {stats['max']:7.1f} ms   ({len(paths)} requests)")
            out[f"{name}_p95_ms"] = stats["p95"]
    print(f"latency    compare, first call (table cells computed, not cached): "
          f"{out['compare_first_ms']:.0f} ms")
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="30 runs x 500 points")
    args = parser.parse_args()
    n_runs, n_points = (30, 500) if args.quick else (150, 2500)
    tmp = Path(tempfile.mkdtemp(prefix="hddrl-bench-"))
    os.environ.setdefault("HDDRL_HEARTBEAT_TIMEOUT_S", "3600")
    svc = Service(tmp / "data")
    try:
        result: dict[str, Any] = {"bench": "api", "runs": n_runs, "metrics": len(KEYS),
                                  "points_per_metric": n_points}
        result.update(bench_ingest(svc, iterations=200 if args.quick else 1000))
        jobs = load_dataset(svc, n_runs, n_points)
        result.update(bench_queries(svc, jobs, n=40 if args.quick else 100))
        result["goal_ingest_points_per_s"] = 50_000
        result["goal_p95_ms"] = 100
        print(json.dumps({k: round(v, 1) if isinstance(v, float) else v
                          for k, v in result.items()}))
    finally:
        svc.stop()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
