"""Batches of task environments stepped together: in this process (one after the other, or
in a persistent pool of threads: ``mujoco.mj_step`` releases the GIL) or in worker processes.

All kinds return the same :class:`StepBatch` arrays (no per-step info dicts) and reset
finished episodes automatically, so the trainer and the evaluator run unchanged on either.
Environments are seeded identically in both, so they give bit-identical trajectories.
"""

from __future__ import annotations

import itertools
import multiprocessing as mp
import os
import subprocess
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from multiprocessing.connection import Connection
from typing import Any

import numpy as np
import numpy.typing as npt

from worker.sim import rewards as R
from worker.sim.envs import AntTaskEnv

F64 = npt.NDArray[np.float64]
Bools = npt.NDArray[np.bool_]
EnvFactory = Callable[[], AntTaskEnv]


@dataclass
class StepBatch:
    """One step of every environment (E envs)."""

    obs: F64
    """(E, D) observation after the step; the first of a new episode where one ended."""
    terms: F64
    """(E, n_terms) reward terms in :data:`R.TERM_NAMES` order."""
    power: F64
    """(E,) this step's power."""
    terminated: Bools
    truncated: Bools
    success: Bools
    fell: Bools
    hl_decision: Bools
    length: npt.NDArray[np.int64]
    """(E,) the episode's step counter after this step (its length where it ended)."""
    final_obs: F64
    """(E, D) the last observation of the episode that ended (rows of others: unused)."""
    qpos: F64
    """(E, 15) qpos after the step (before any reset)."""


def obs_dim(env: AntTaskEnv) -> int:
    shape = env.observation_space.shape
    assert shape is not None
    return int(shape[0])


def _step_one(env: AntTaskEnv, action: F64) -> tuple[Any, ...]:
    out = env.advance(action)
    t = out.terms
    terms = [t[n] for n in R.TERM_NAMES]
    qpos = env.data.qpos.copy()
    obs = final = out.obs
    if out.terminated or out.truncated:
        obs, _ = env.reset()
    return (obs, terms, out.power, out.terminated, out.truncated, out.success, out.fell,
            out.hl_decision, out.t, final, qpos)


def _pack(rows: Sequence[tuple[Any, ...]]) -> StepBatch:
    cols = list(zip(*rows, strict=True))
    return StepBatch(
        obs=np.stack(cols[0]), terms=np.asarray(cols[1], dtype=np.float64),
        power=np.asarray(cols[2], dtype=np.float64),
        terminated=np.asarray(cols[3], dtype=bool), truncated=np.asarray(cols[4], dtype=bool),
        success=np.asarray(cols[5], dtype=bool), fell=np.asarray(cols[6], dtype=bool),
        hl_decision=np.asarray(cols[7], dtype=bool), length=np.asarray(cols[8], dtype=np.int64),
        final_obs=np.stack(cols[9]), qpos=np.stack(cols[10]),
    )


class SerialVectorEnv:
    """Environments stepped one after the other in this process."""

    def __init__(self, factories: Sequence[EnvFactory]) -> None:
        self.envs = [f() for f in factories]
        self.n = len(self.envs)
        self.obs_dim = obs_dim(self.envs[0])

    def reset(self, seeds: Sequence[int | None], ids: Sequence[int] | None = None) -> F64:
        """Reset envs ``ids`` (all by default) with ``seeds``; their first observations."""
        ids = list(range(self.n)) if ids is None else list(ids)
        return np.stack([self.envs[i].reset(seed=s)[0] for i, s in zip(ids, seeds, strict=True)])

    def qpos(self, ids: Sequence[int]) -> F64:
        return np.stack([self.envs[i].data.qpos.copy() for i in ids])

    def step(self, actions: F64, ids: Sequence[int] | None = None) -> StepBatch:
        """Step envs ``ids`` (all by default) with ``actions`` (len(ids), 8)."""
        ids = list(range(self.n)) if ids is None else list(ids)
        return _pack([_step_one(self.envs[i], actions[k]) for k, i in enumerate(ids)])

    def close(self) -> None:
        self.envs = []


def available_cpus() -> int:
    """CPUs this process may run on (its affinity mask, else the machine's count)."""
    if hasattr(os, "sched_getaffinity"):
        return max(1, len(os.sched_getaffinity(0)))
    return max(1, os.cpu_count() or 1)


class ThreadedVectorEnv(SerialVectorEnv):
    """Environments of this process stepped by a persistent pool of threads.

    The caller and ``threads - 1`` pool threads share the requested envs (each takes the
    next one left); the physics (``mj_step``) runs without the GIL, so they overlap.
    Every env keeps its own model, data and RNG, so the trajectories are bit-identical to
    :class:`SerialVectorEnv`'s.
    """

    def __init__(self, factories: Sequence[EnvFactory], threads: int) -> None:
        super().__init__(factories)
        self.threads = max(1, min(threads, self.n))
        self._pool = ThreadPoolExecutor(max(1, self.threads - 1), thread_name_prefix="hddrl-env")

    def _map(self, one: Callable[[int], Any], count: int) -> list[Any]:
        """``one(k)`` for k in range(count), results in order. The caller and the pool
        threads take the next k from a shared counter until none is left: a thread the OS
        wakes late (a loaded machine) takes fewer envs instead of holding the others up at
        the end of the step. Which thread steps an env never changes its result."""
        out: list[Any] = [None] * count
        todo = itertools.count()  # next() is atomic under the GIL

        def work() -> None:
            while (k := next(todo)) < count:
                out[k] = one(k)

        futures = [self._pool.submit(work) for _ in range(min(self.threads, count) - 1)]
        work()
        for f in futures:
            f.result()
        return out

    def step(self, actions: F64, ids: Sequence[int] | None = None) -> StepBatch:
        ids = list(range(self.n)) if ids is None else list(ids)
        if len(ids) <= 1 or self.threads == 1:
            return super().step(actions, ids)
        envs = self.envs
        return _pack(self._map(lambda k: _step_one(envs[ids[k]], actions[k]), len(ids)))

    def reset(self, seeds: Sequence[int | None], ids: Sequence[int] | None = None) -> F64:
        ids = list(range(self.n)) if ids is None else list(ids)
        envs = self.envs
        return np.stack(self._map(lambda k: envs[ids[k]].reset(seed=seeds[k])[0], len(ids)))

    def close(self) -> None:
        self._pool.shutdown(wait=True)
        super().close()


def _serve(conn: Connection) -> None:
    factories: Sequence[EnvFactory] = conn.recv()
    envs = [f() for f in factories]
    try:
        while True:
            cmd, payload = conn.recv()
            if cmd == "step":
                ids, actions = payload
                conn.send([_step_one(envs[i], actions[k]) for k, i in enumerate(ids)])
            elif cmd == "reset":
                ids, seeds = payload
                conn.send([envs[i].reset(seed=s)[0] for i, s in zip(ids, seeds, strict=True)])
            elif cmd == "qpos":
                conn.send([envs[i].data.qpos.copy() for i in payload])
            elif cmd == "dim":
                conn.send(obs_dim(envs[0]))
            else:
                break
    except (EOFError, KeyboardInterrupt):
        pass
    finally:
        conn.close()


class ProcessVectorEnv:
    """Environments split over ``n_workers`` processes (contiguous blocks), stepped in parallel.

    Each worker is a fresh interpreter (``python -m worker.sim.vector FD``) that receives
    its environment factories over a pipe: no fork of a process holding PyTorch's threads,
    and no re-import of the caller's main script (which multiprocessing's spawn would do).
    """

    def __init__(self, factories: Sequence[EnvFactory], n_workers: int) -> None:
        self.n = len(factories)
        n_workers = max(1, min(n_workers, self.n))
        bounds = np.linspace(0, self.n, n_workers + 1).round().astype(int)
        self.blocks = [list(range(bounds[k], bounds[k + 1])) for k in range(n_workers)]
        self.conns: list[Connection] = []
        self.procs: list[subprocess.Popen[bytes]] = []
        try:
            for block in self.blocks:
                parent, child = mp.Pipe()
                fd = child.fileno()
                proc = subprocess.Popen(
                    [sys.executable, "-m", "worker.sim.vector", str(fd)], pass_fds=(fd,),
                    stdin=subprocess.DEVNULL,
                )
                child.close()
                parent.send([factories[i] for i in block])
                self.conns.append(parent)
                self.procs.append(proc)
            self.owner = [(w, j) for w, block in enumerate(self.blocks) for j in range(len(block))]
            self.conns[0].send(("dim", None))
            self.obs_dim = int(self._recv(0))
        except BaseException:
            self.close()
            raise

    def _recv(self, w: int) -> Any:
        try:
            return self.conns[w].recv()
        except (EOFError, OSError):
            code = self.procs[w].poll()
            raise RuntimeError(f"environment worker {w} died (exit code {code})") from None

    def _split(self, ids: Sequence[int]) -> list[list[tuple[int, int]]]:
        per: list[list[tuple[int, int]]] = [[] for _ in self.blocks]
        for k, i in enumerate(ids):
            w, j = self.owner[i]
            per[w].append((k, j))
        return per

    def reset(self, seeds: Sequence[int | None], ids: Sequence[int] | None = None) -> F64:
        ids = list(range(self.n)) if ids is None else list(ids)
        per = self._split(ids)
        for w, items in enumerate(per):
            if items:
                self.conns[w].send(("reset", ([j for _, j in items],
                                              [seeds[k] for k, _ in items])))
        out: list[Any] = [None] * len(ids)
        for w, items in enumerate(per):
            if items:
                for (k, _), obs in zip(items, self._recv(w), strict=True):
                    out[k] = obs
        return np.stack(out)

    def qpos(self, ids: Sequence[int]) -> F64:
        per = self._split(ids)
        for w, items in enumerate(per):
            if items:
                self.conns[w].send(("qpos", [j for _, j in items]))
        out: list[Any] = [None] * len(ids)
        for w, items in enumerate(per):
            if items:
                for (k, _), q in zip(items, self._recv(w), strict=True):
                    out[k] = q
        return np.stack(out)

    def step(self, actions: F64, ids: Sequence[int] | None = None) -> StepBatch:
        ids = list(range(self.n)) if ids is None else list(ids)
        per = self._split(ids)
        for w, items in enumerate(per):
            if items:
                self.conns[w].send(("step", ([j for _, j in items],
                                             np.stack([actions[k] for k, _ in items]))))
        rows: list[Any] = [None] * len(ids)
        for w, items in enumerate(per):
            if items:
                for (k, _), row in zip(items, self._recv(w), strict=True):
                    rows[k] = row
        return _pack(rows)

    def close(self) -> None:
        for conn in self.conns:
            try:
                conn.send(("close", None))
                conn.close()
            except (BrokenPipeError, OSError):
                pass
        for proc in self.procs:
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        self.conns, self.procs = [], []

    def __del__(self) -> None:
        if getattr(self, "procs", None):
            self.close()


VectorEnv = SerialVectorEnv | ThreadedVectorEnv | ProcessVectorEnv


def make_vector_env(factories: Sequence[EnvFactory], workers: int,
                    threads: int | None = 1) -> VectorEnv:
    """``workers`` > 1: that many worker processes. Else in this process, stepped by
    ``threads`` threads (None: one per CPU this process may use; 1: serially)."""
    if workers > 1:
        return ProcessVectorEnv(factories, workers)
    n = available_cpus() if threads is None else threads
    if n <= 1 or len(factories) <= 1:
        return SerialVectorEnv(factories)
    return ThreadedVectorEnv(factories, n)


if __name__ == "__main__":
    _serve(Connection(int(sys.argv[1])))
