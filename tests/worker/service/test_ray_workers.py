"""Worker loops as Ray actors: a real local Ray instance (two CPUs) and a real service;
and the deployment recipe (docker-compose.yml) checked against the command line.

One Ray instance serves the module, started here with ``connect("local")``: the pool test
drives it from this process, and the command-line test runs ``hddrl ray-workers`` as a
second driver that joins it by address, as it would join a cluster.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx
import pytest
import ray
import yaml

from hddrl.cli import build_parser
from tests.backend.server import TINY, ServerProcess, create_run, running_server, wait_for
from worker.service.ray import RayWorkerPool, connect, worker_name

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[3]

FAST_WORKER = {"HDDRL_CHECKPOINT_INTERVAL_S": "0", "HDDRL_POLL_S": "0.3",
               "HDDRL_RETRY_MAX_S": "0.5", "HDDRL_LIVE_EVERY": "0"}
CHECKPOINT = "checkpoints/latest.pt"


@dataclass(frozen=True)
class Cluster:
    address: str
    work_dir: Path
    """HDDRL_WORK_DIR of the node: every actor's private directory is made in it."""


@pytest.fixture(scope="module")
def cluster(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Cluster]:
    work = tmp_path_factory.mktemp("ray-node")
    with pytest.MonkeyPatch.context() as mp:
        # The node's environment, which Ray's processes inherit at start.
        mp.delenv("RAY_ADDRESS", raising=False)
        mp.setenv("HDDRL_WORK_DIR", str(work))
        connect("local", num_cpus=2)
    try:
        assert ray.cluster_resources()["CPU"] == 2.0
        yield Cluster(ray.get_runtime_context().gcs_address, work)
    finally:
        ray.shutdown()


@pytest.fixture(scope="module")
def service(tmp_path_factory: pytest.TempPathFactory) -> Iterator[ServerProcess]:
    """A short heartbeat timeout, so a lost actor's job is requeued within seconds."""
    with running_server(tmp_path_factory.mktemp("ray-svc") / "data",
                        HDDRL_HEARTBEAT_TIMEOUT_S=5, HDDRL_RECOVERY_INTERVAL_S=0.3) as server:
        yield server


def run_state(c: httpx.Client, run_id: int) -> dict[str, Any]:
    r: dict[str, Any] = c.get(f"/api/runs/{run_id}").json()
    assert r["status"] not in {"failed", "cancelled"}, r
    return r


def artifact_names(c: httpx.Client, run_id: int) -> set[str]:
    return {a["name"] for a in c.get(f"/api/runs/{run_id}/artifacts").json()}


def artifact_text(c: httpx.Client, run_id: int, name: str) -> str:
    art = next(a for a in c.get(f"/api/runs/{run_id}/artifacts").json() if a["name"] == name)
    return c.get(f"/api/artifacts/{art['id']}").text


@pytest.mark.timeout(240)
def test_cli_workers_claim_finish_and_hand_back_on_sigterm(
        cluster: Cluster, service: ServerProcess, tmp_path: Path) -> None:
    before = set(cluster.work_dir.iterdir())
    log_path = tmp_path / "ray-workers.log"
    with log_path.open("wb") as log:
        proc = subprocess.Popen(
            [sys.executable, "-m", "worker.cli", "ray-workers", "--server", service.url,
             "--token-file", str(service.token_file), "--address", cluster.address,
             "--num-workers", "1", "--cpus-per-worker", "1"],
            env={**os.environ, **FAST_WORKER}, stdout=log, stderr=subprocess.STDOUT,
            start_new_session=True)
    try:
        with service.client() as c:
            # Asks for more threads than the actor's one CPU: the worker caps them.
            run = create_run(c, overrides={**TINY, "torch_threads": 2, "env_workers": 2})
            done = wait_for(lambda: (r := run_state(c, run["id"]))["status"] == "succeeded"
                            and r, 150, "the Ray worker to finish the run", 0.3)
            assert done["worker"] == worker_name(socket.gethostname(), 0)
            assert done["attempts"] == 1 and done["steps_done"] == 400
            assert {CHECKPOINT, "config.json", "run.json", "metrics.jsonl"} <= artifact_names(
                c, run["id"])
            used = json.loads(artifact_text(c, run["id"], "config.json"))
            assert (used["torch_threads"], used["env_workers"]) == (1, 1)
            assert done["config"]["torch_threads"] == 2  # the run's own config is unchanged
            (private,) = set(cluster.work_dir.iterdir()) - before

            # SIGTERM mid-run: the loop checkpoints and hands the job back.
            long = create_run(c, seed=1, total_steps=1_000_000)
            wait_for(lambda: run_state(c, long["id"])["steps_done"] >= 400, 60,
                     "the long run to progress", 0.2)
            t0 = time.monotonic()
            proc.send_signal(signal.SIGTERM)
            assert proc.wait(30) == 0
            assert time.monotonic() - t0 < 20
            back = run_state(c, long["id"])
            assert back["status"] == "queued" and back["steps_done"] >= 400
            assert CHECKPOINT in artifact_names(c, long["id"])
            assert c.post(f"/api/runs/{long['id']}/cancel").status_code == 200
        assert not private.exists()  # the actor removed its run directories
        text = log_path.read_text(errors="replace")
        assert "worker 0: running as " + done["worker"] in text
        assert "worker 0 (" + done["worker"] + ") stopped" in text
        assert service.token not in text
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


@pytest.mark.timeout(240)
def test_killed_actor_job_resumes_from_its_checkpoint(cluster: Cluster,
                                                      service: ServerProcess) -> None:
    pool = RayWorkerPool(service.url, service.token, num_workers=2, cpus_per_worker=1,
                         env=FAST_WORKER)
    try:
        with service.client() as c:
            run = create_run(c, seed=2, total_steps=3000)

            def checkpointed() -> dict[str, Any] | None:
                pool.tick()
                r = run_state(c, run["id"])
                ready = (r["status"] == "running" and r["steps_done"] >= 600
                         and CHECKPOINT in artifact_names(c, run["id"]))
                return r if ready else None

            r = wait_for(checkpointed, 150, "progress and a checkpoint", 0.1)
            victim = next(s for s in pool.slots if s.name == r["worker"])
            ray.kill(victim.actor)

            def succeeded() -> dict[str, Any] | None:
                pool.tick()
                r = run_state(c, run["id"])
                return r if r["status"] == "succeeded" else None

            done = wait_for(succeeded, 150, "another actor to finish the run", 0.3)
            assert done["attempts"] == 2 and done["worker"].startswith("ray-")
            assert victim.starts == 2  # the lost actor was replaced
            steps = c.get(f"/api/runs/{run['id']}/metrics",
                          params={"keys": "physics_steps"}).json()["physics_steps"]["steps"]
            assert steps == list(range(200, 3200, 200))  # ordered, unique, none missing
            # The second attempt's own log starts after the checkpoint it resumed from.
            lines = artifact_text(c, run["id"], "metrics.jsonl").splitlines()
            first = json.loads(lines[0])["step"]
            assert 200 < first <= done["steps_done"] and json.loads(lines[-1])["step"] == 3000
    finally:
        pool.stop(15)
    assert all(s.actor is None for s in pool.slots)


# ---------------------------------------------------------------------------- docker-compose.yml


def compose_services() -> dict[str, Any]:
    spec = yaml.safe_load((ROOT / "docker-compose.yml").read_text())
    services: dict[str, Any] = spec["services"]
    for svc in services.values():
        for vol in svc.get("volumes", []):
            assert vol.split(":")[0] in spec["volumes"], vol
    return services


def hddrl_argv(command: list[str] | str) -> list[str]:
    """The arguments after ``hddrl`` in a service's command (list or ``sh -c`` string)."""
    words = command if isinstance(command, list) else shlex.split(command)
    if words[:2] == ["sh", "-c"]:
        # Compose hands the shell ``${VAR}`` for ``$${VAR}``; any positive number will do.
        script = re.sub(r"\$\$\{\w+\}", "1", words[2])
        words = shlex.split(script.split("exec hddrl", 1)[1])
        return words
    assert words[0] == "hddrl", words
    return words[1:]


def test_compose_services_use_the_command_line_as_it_is() -> None:
    services = compose_services()
    assert {"postgres", "api", "worker"} <= set(services)
    ray_profile = {n for n, s in services.items() if "ray" in s.get("profiles", [])}
    assert ray_profile == {"ray-head", "ray-node", "ray-driver"}
    for svc in services.values():
        assert set(svc.get("depends_on", {})) <= set(services)
    assert (ROOT / services["api"]["build"] / "Dockerfile").is_file()
    parser = build_parser()
    api = parser.parse_args(hddrl_argv(services["api"]["command"]))
    assert (api.command, api.host) == ("serve", "0.0.0.0")
    assert services["api"]["environment"]["HDDRL_DATABASE_URL"].startswith(
        "postgresql+psycopg://hddrl:${POSTGRES_PASSWORD}@postgres:")
    local = parser.parse_args(hddrl_argv(services["worker"]["command"]))
    assert (local.command, local.server) == ("worker", "http://api:8000")
    driver = parser.parse_args(hddrl_argv(services["ray-driver"]["command"]))
    assert (driver.command, driver.address, driver.server) == (
        "ray-workers", "auto", "http://api:8000")
    # The token the service writes is the file every worker reads.
    token = services["api"]["environment"]["HDDRL_TOKEN_FILE"]
    assert local.token_file == driver.token_file == token
    # The driver is stopped before the nodes, so its actors can hand their jobs back.
    assert "ray-node" in services["ray-driver"]["depends_on"]


def compose_client() -> list[str] | None:
    """``docker compose`` (the CLI plugin) or a standalone v2 ``docker-compose``, if here."""
    for cmd in (["docker", "compose"], ["docker-compose"]):
        if shutil.which(cmd[0]) is None:
            continue
        r = subprocess.run([*cmd, "version", "--short"], capture_output=True, text=True,
                           timeout=60)
        if r.returncode == 0 and r.stdout.strip().lstrip("v").startswith("2"):
            return cmd
    return None


def test_docker_compose_config_accepts_the_file(tmp_path: Path) -> None:
    client = compose_client()
    if client is None:
        pytest.skip("no Docker Compose v2 client on this machine")
    empty = tmp_path / "empty.env"  # not a developer's own .env
    empty.write_text("")
    base = [*client, "--project-directory", str(ROOT), "-f", str(ROOT / "docker-compose.yml"),
            "--env-file", str(empty)]
    env = {k: v for k, v in os.environ.items() if not k.startswith(("HDDRL_", "RAY_"))}
    env.pop("POSTGRES_PASSWORD", None)
    missing = subprocess.run([*base, "config", "-q"], env=env, capture_output=True, text=True,
                             timeout=60)
    assert missing.returncode != 0 and "POSTGRES_PASSWORD" in missing.stderr
    env["POSTGRES_PASSWORD"] = "0123456789abcdef"
    for profile in ([], ["--profile", "ray"]):
        r = subprocess.run([*base, *profile, "config", "-q"], env=env, capture_output=True,
                           text=True, timeout=60)
        assert r.returncode == 0, r.stderr
