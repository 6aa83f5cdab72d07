"""``hddrl ray-workers``: worker loops as actors on a Ray cluster.

Each actor runs the ordinary worker loop (:class:`worker.service.loop.Worker`): it claims jobs,
heartbeats and reports over HTTP exactly like a local worker, and Ray only decides where it
runs, by the CPUs it asks for. Nodes share nothing but the service's URL and token: the
driver reads the token file and hands the token to each actor, and each actor keeps its run
directories in a private temporary directory on its node.

An actor that is lost (its node died, or it was killed) is replaced by the driver; its job
is requeued by the service's heartbeat timeout and resumes from its last checkpoint on
whichever worker claims it next. SIGTERM / Ctrl-C stops every loop the way a local worker
stops (checkpoint, hand the job back), then disconnects.

Needs the ``ray`` extra (``pip install 'hddrl[ray]'``) here and on every node.
"""

from __future__ import annotations

import dataclasses
import logging
import os
import shutil
import signal
import socket
import sys
import tempfile
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType
from typing import Any, Final

import ray
from ray.exceptions import RayActorError, RayError

from worker.service.errors import WorkerError
from worker.service.loop import Worker
from worker.service.options import WorkerOptions
from worker.service.protocol import safe_name
from worker.service.restarts import Restarts

log = logging.getLogger("hddrl.ray")

FORWARDED_ENV: Final = ("HDDRL_CHECKPOINT_INTERVAL_S", "HDDRL_POLL_S", "HDDRL_RETRY_MAX_S",
                         "HDDRL_LIVE_EVERY", "HDDRL_PACK_SIZE")
"""Worker settings the actors take from the driver's environment. Not ``HDDRL_WORK_DIR``:
that is a path of the node, read from the node's own environment."""
STOP_WORKERS_S: Final = 12.0
"""How long the loops get to checkpoint and hand their jobs back before they are killed."""
LOCAL_OBJECT_STORE_BYTES: Final = 128 * 2**20
"""Nothing travels through Ray's object store (artifacts go over HTTP), so keep it small."""
PLACEMENT_GRACE_S: Final = 2.0


def worker_name(node: str, index: int) -> str:
    """``ray-<node>-<n>``, the name the service records with each job the loop runs."""
    safe = safe_name(node, 150) or "node"
    return f"ray-{safe}-{index}"


def forwarded_env(environ: Mapping[str, str]) -> dict[str, str]:
    return {k: environ[k] for k in FORWARDED_ENV if k in environ}


def _configure_logging() -> None:
    if not logging.getLogger().handlers:
        logging.basicConfig(level=logging.INFO, stream=sys.stderr,
                            format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    logging.getLogger("hddrl").setLevel(logging.INFO)
    logging.getLogger("httpx").setLevel(logging.WARNING)


# ---------------------------------------------------------------------------- the actor


class WorkerActor:
    """One worker loop in a Ray actor process.

    Created with ``max_concurrency=2`` so that ``stop`` runs while ``run`` is busy; ``run``
    is then not on the main thread, and the loop installs no signal handlers of its own.
    """

    def __init__(self, env: Mapping[str, str], cpus: int) -> None:
        os.environ.update(env)  # the actor has its process to itself
        self.cpus = cpus
        self.lock = threading.Lock()
        self.worker: Worker | None = None
        self.stopped = False

    def run(self, server: str, token: str, index: int, max_jobs: int | None) -> int:
        """Take jobs until ``stop`` (or ``max_jobs`` jobs); the loop's exit code."""
        _configure_logging()
        name = worker_name(socket.gethostname(), index)
        base = os.environ.get("HDDRL_WORK_DIR") or None
        if base is not None:
            Path(base).mkdir(parents=True, exist_ok=True)
        # Fresh each time: a directory left by another service's run of the same id would
        # hold a different config.
        private = Path(tempfile.mkdtemp(prefix=f"hddrl-{name}-", dir=base))
        try:
            try:
                opts = self._options(server, token, name, private)
            except WorkerError as exc:
                log.error("%s", exc)
                return 2
            worker = Worker(opts)
            with self.lock:
                self.worker = worker
                if self.stopped:
                    worker.shutdown.set()
            log.info("worker %s (%d CPU): taking jobs from %s", name, self.cpus, opts.server)
            return worker.run(max_jobs)
        finally:
            shutil.rmtree(private, ignore_errors=True)

    def name(self, index: int) -> str:
        """The loop's name, once Ray has placed the actor (its node is known then)."""
        return worker_name(socket.gethostname(), index)

    def stop(self) -> None:
        with self.lock:
            self.stopped = True
            if self.worker is not None:
                self.worker.shutdown.set()

    def _options(self, server: str, token: str, name: str, private: Path) -> WorkerOptions:
        # The loop reads its token from a file; this one lives only until it is read.
        token_file = private / "token"
        fd = os.open(token_file, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(token)
        try:
            opts = WorkerOptions.from_env(server, str(token_file), name)
        finally:
            token_file.unlink(missing_ok=True)
        # The actor's parent is Ray's raylet, not ``hddrl up``.
        return dataclasses.replace(opts, work_dir=private / "work", cpus=self.cpus,
                                   parent_pid=None)


# ---------------------------------------------------------------------------- the driver


@dataclass
class _Slot:
    index: int
    actor: Any = None
    """The actor handle, while one is alive or being created."""
    ref: Any = None
    """The ObjectRef of its ``run`` call."""
    placed: Any = None
    """The ObjectRef of its ``name`` call: ready once the actor runs on a node."""
    name: str | None = None
    restarts: Restarts = field(default_factory=Restarts)
    starts: int = 0
    exit_code: int | None = None
    """Set once the loop ended by itself (stopped, ``max_jobs``, bad settings): not restarted."""


class RayWorkerPool:
    """N worker actors on the connected Ray cluster; a lost one is replaced.

    ``tick`` does the bookkeeping and never blocks; the caller decides how often to call it.
    """

    def __init__(self, server: str, token: str, num_workers: int, cpus_per_worker: int = 1,
                 env: Mapping[str, str] | None = None, max_jobs: int | None = None) -> None:
        if num_workers < 1 or cpus_per_worker < 1:
            raise ValueError("num_workers and cpus_per_worker must be at least 1")
        self.server = server
        self.token = token
        self.cpus = cpus_per_worker
        self.env = dict(env or {})
        self.max_jobs = max_jobs
        self.actor_class = ray.remote(WorkerActor).options(
            num_cpus=cpus_per_worker, max_concurrency=2, max_restarts=0)
        self.slots = [_Slot(i) for i in range(num_workers)]

    @property
    def done(self) -> bool:
        """Every loop ended by itself."""
        return all(s.exit_code is not None for s in self.slots)

    @property
    def exit_code(self) -> int:
        return max((s.exit_code or 0) for s in self.slots)

    def tick(self) -> None:
        """Note where actors were placed, collect the loops that ended, start missing ones."""
        self._collect_placements()
        running = [s for s in self.slots if s.ref is not None]
        if running:
            ready, _ = ray.wait([s.ref for s in running], num_returns=len(running), timeout=0)
            for slot in running:
                if slot.ref in ready:
                    self._ended(slot)
        now = time.monotonic()
        for slot in self.slots:
            if slot.ref is None and slot.exit_code is None and slot.restarts.due(now):
                self._start(slot, now)

    def _collect_placements(self, timeout: float = 0.0) -> None:
        waiting = [s for s in self.slots if s.ref is not None and s.name is None]
        if waiting:
            ready, _ = ray.wait([s.placed for s in waiting], num_returns=len(waiting),
                                timeout=timeout)
            for slot in waiting:
                if slot.placed in ready:
                    self._placed(slot)

    def _start(self, slot: _Slot, now: float) -> None:
        slot.actor = self.actor_class.remote(self.env, self.cpus)
        slot.ref = slot.actor.run.remote(self.server, self.token, slot.index, self.max_jobs)
        slot.placed = slot.actor.name.remote(slot.index)
        slot.name = None
        slot.restarts.start(now)
        slot.starts += 1
        log.info("worker %d: actor requested (%d CPU)", slot.index, self.cpus)

    def _placed(self, slot: _Slot) -> None:
        try:
            slot.name = str(ray.get(slot.placed))
        except RayError:
            return  # lost before it ran: ``_ended`` says so
        log.info("worker %d: running as %s", slot.index, slot.name)

    def _ended(self, slot: _Slot) -> None:
        try:
            code = int(ray.get(slot.ref))
        except RayActorError as exc:
            log.warning("worker %d: actor lost (%s); its job resumes after the heartbeat "
                        "timeout", slot.index, type(exc).__name__)
        except RayError as exc:
            log.error("worker %d: loop crashed: %s", slot.index, exc)
            ray.kill(slot.actor)
        else:
            log.info("worker %d: loop ended with %d", slot.index, code)
            slot.exit_code = code
            slot.actor = slot.ref = slot.placed = None
            return
        delay = slot.restarts.ended(time.monotonic())
        slot.actor = slot.ref = slot.placed = None
        if delay:
            log.warning("worker %d: replaced in %.0f s", slot.index, delay)

    def stop(self, timeout: float) -> None:
        """Ask every loop to hand its job back; kill those still busy after ``timeout``.

        Actors that Ray has not placed yet (no free CPUs) hold no job: they go at once.
        """
        # A moment for actors that have just started, so that none is killed holding a job.
        self._collect_placements(timeout=PLACEMENT_GRACE_S)
        live = [s for s in self.slots if s.ref is not None and s.name is not None]
        for slot in live:
            slot.actor.stop.remote()
        ready: list[Any] = []
        if live:
            ready, _ = ray.wait([s.ref for s in live], num_returns=len(live), timeout=timeout)
        live_ids = {s.index for s in live}
        for slot in self.slots:
            if slot.actor is None:
                continue
            if slot.index in live_ids:
                if slot.ref in ready:
                    log.info("worker %d (%s) stopped", slot.index, slot.name)
                else:
                    log.warning("worker %d (%s) did not stop in %.0f s; killing it",
                                slot.index, slot.name, timeout)
            # A finished actor's process stays until its handle goes; kill frees its CPUs now.
            ray.kill(slot.actor)
            slot.actor = slot.ref = slot.placed = None


def connect(address: str, num_cpus: int | None = None) -> None:
    """``local`` starts a Ray instance here; anything else (``auto``, ``ray://host:port``,
    ``host:port``) joins that cluster."""
    if address == "local":
        # Named explicitly: no address would join a cluster found through RAY_ADDRESS or
        # /tmp/ray (someone else's `ray start` on this machine).
        ray.init(address="local", num_cpus=num_cpus, include_dashboard=False,
                 object_store_memory=LOCAL_OBJECT_STORE_BYTES)
    else:
        ray.init(address=address)


def _warn_if_short(needed: int) -> None:
    cpus = float(ray.cluster_resources().get("CPU", 0.0))
    if cpus < needed:
        log.warning("the cluster has %g CPUs and the workers ask for %d: the others wait "
                    "until CPUs free up (or nodes join)", cpus, needed)


def run_ray_workers(server: str, token_file: str, address: str, num_workers: int,
                    cpus_per_worker: int = 1) -> int:
    """Keep ``num_workers`` loops running on the cluster until SIGTERM / Ctrl-C; exit code."""
    _configure_logging()
    try:
        # The same checks as a local worker's, once here instead of in every actor.
        opts = WorkerOptions.from_env(server, token_file, "ray-driver")
    except WorkerError as exc:
        log.error("%s", exc)
        return 2
    try:
        connect(address)
    except (ConnectionError, RuntimeError, ValueError) as exc:
        log.error("cannot use the Ray cluster at %s: %s", address, exc)
        return 2
    stop = threading.Event()

    def _stop(signum: int, _frame: FrameType | None) -> None:
        log.info("received %s; stopping the workers", signal.Signals(signum).name)
        stop.set()

    # After ray.init, which installs handlers of its own.
    signal.signal(signal.SIGTERM, _stop)
    signal.signal(signal.SIGINT, _stop)
    pool = RayWorkerPool(opts.server, opts.token, num_workers, cpus_per_worker,
                         env=forwarded_env(os.environ))
    _warn_if_short(num_workers * cpus_per_worker)
    log.info("%d workers x %d CPU on Ray (%s), taking jobs from %s", num_workers,
             cpus_per_worker, address, opts.server)
    try:
        while not stop.is_set() and not pool.done:
            pool.tick()
            stop.wait(1.0)
    finally:
        pool.stop(STOP_WORKERS_S)
        ray.shutdown()
    return 0 if stop.is_set() else pool.exit_code
