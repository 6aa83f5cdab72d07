"""Metric points: idempotent batched appends and curve queries.

A point is keyed by (run, key, step); appends use ``INSERT ... ON CONFLICT DO NOTHING``,
so a batch the worker retries after a lost reply stores nothing twice. Metric names are
stored once in ``metric_keys`` and cached per process.
"""

from __future__ import annotations

import itertools
import operator
import threading
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt
import sqlalchemy as sa
from sqlalchemy import event
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import InvalidInputError
from backend.models import JobKind, MetricKey, Run
from backend.schemas import MAX_METRIC_VALUES, MetricRecord
from backend.services import aggregates
from backend.services import jobs as jobs_service
from backend.services.runs import get_run

_INSERT_KEY = sa.text("INSERT INTO metric_keys (name) VALUES (:n) ON CONFLICT DO NOTHING")


def _placeholder(session: Session) -> str:
    """The DB-API parameter marker: rows go straight to ``executemany`` (fast path)."""
    return "?" if session.get_bind().dialect.paramstyle == "qmark" else "%s"


class KeyCache:
    """name -> id of metric keys, and the names each run has used.

    Only what a transaction committed is cached: a key inserted by a batch that then
    rolled back (disk full, I/O error, lock timeout) does not exist, and on SQLite its id
    may go to another name next, so remembering it would file points under the wrong
    metric.
    """

    MAX_RUNS = 4096
    """Runs whose key names are remembered (least recently used are dropped)."""

    def __init__(self) -> None:
        self._ids: dict[str, int] = {}
        self._runs: OrderedDict[int, frozenset[str]] = OrderedDict()
        self._lock = threading.Lock()

    def ids(self, session: Session, names: set[str]) -> dict[str, int]:
        """Ids of ``names``, creating missing keys in the session's transaction."""
        with self._lock:
            known = {n: self._ids[n] for n in names if n in self._ids}
        missing = [n for n in names if n not in known]
        if missing:
            session.execute(_INSERT_KEY, [{"n": n} for n in missing])
            found = {name: int(i) for name, i in session.execute(
                sa.select(MetricKey.name, MetricKey.id).where(MetricKey.name.in_(missing)))}
            known.update(found)
            self._after_commit(session, lambda: self._ids.update(found))
        return known

    def run_names(self, session: Session, run_id: int) -> frozenset[str]:
        """The metric names the run has points of (committed ones)."""
        with self._lock:
            cached = self._runs.get(run_id)
            if cached is not None:
                self._runs.move_to_end(run_id)
                return cached
        rows = session.execute(sa.text(
            "SELECT k.name FROM metric_keys k WHERE k.id IN "
            "(SELECT DISTINCT key_id FROM metric_points WHERE run_id = :r)"), {"r": run_id})
        names = frozenset(str(n) for n in rows.scalars())
        with self._lock:
            self._runs[run_id] = names
            while len(self._runs) > self.MAX_RUNS:
                self._runs.popitem(last=False)
        return names

    def add_run_names(self, session: Session, run_id: int, names: frozenset[str]) -> None:
        def remember() -> None:
            if run_id in self._runs:
                self._runs[run_id] = self._runs[run_id] | names

        self._after_commit(session, remember)

    def _after_commit(self, session: Session, update: Callable[[], None]) -> None:
        def on_commit(_session: Session) -> None:
            with self._lock:
                update()

        event.listen(session, "after_commit", on_commit, once=True)

    def lookup(self, session: Session, names: Sequence[str]) -> dict[str, int]:
        """Ids of existing keys only (reads never create keys)."""
        with self._lock:
            known = {n: self._ids[n] for n in names if n in self._ids}
        rest = [n for n in names if n not in known]
        if rest:
            for name, i in session.execute(sa.select(MetricKey.name, MetricKey.id)
                                           .where(MetricKey.name.in_(rest))).all():
                known[name] = int(i)
        return known


def append(
    db: Database, keys: KeyCache, job_id: int, lease: str, records: Sequence[MetricRecord],
    max_keys_per_run: int,
) -> tuple[int, int]:
    """Store a batch for the job's run; returns (points received, points new)."""
    n = sum(len(r.values) for r in records)
    if n > MAX_METRIC_VALUES:
        raise InvalidInputError(f"records: {n} points in one batch; at most {MAX_METRIC_VALUES}",
                                field="records")
    if n == 0:
        with db.read() as s:
            jobs_service.held_job(s, job_id, lease)
        return 0, 0
    with db.write() as s:
        job = jobs_service.held_job(s, job_id, lease)
        if job.kind != JobKind.TRAIN:
            raise InvalidInputError("records: only training jobs report metrics",
                                    field="records")
        run_id = job.run_id
        names = {k for r in records for k in r.values}
        had = keys.run_names(s, run_id)
        new = frozenset(names - had)
        if new and len(had) + len(new) > max_keys_per_run:
            raise InvalidInputError(
                f"records: run {run_id} would have {len(had) + len(new)} metric keys; at most "
                f"{max_keys_per_run} (HDDRL_MAX_METRIC_KEYS_PER_RUN)", field="records")
        inserted = store_points(s, keys, run_id, [(r.step, r.wall_time, r.values)
                                                  for r in records])
        top = max(r.step for r in records)
        if inserted:
            s.execute(sa.update(Run).where(Run.id == run_id).values(
                steps_done=sa.case((Run.steps_done < top, top), else_=Run.steps_done),
                metrics_version=Run.metrics_version + 1,
            ))
        if new:
            keys.add_run_names(s, run_id, new)
        return n, inserted


def store_points(session: Session, keys: KeyCache, run_id: int,
                 records: Sequence[tuple[int, float, Mapping[str, float]]]) -> int:
    """Insert (step, wall_time, values) records of a run and roll them up (the caller
    checked them); returns the points new."""
    ids = keys.ids(session, {k for _, _, values in records for k in values})
    rows = [(run_id, ids[k], step, v, wall_time)
            for step, wall_time, values in records for k, v in values.items()]
    if not rows:
        return 0
    rows.sort(key=lambda row: (row[1], row[2]))  # primary-key order: fewer page splits
    p = _placeholder(session)
    result = session.connection().exec_driver_sql(
        "INSERT INTO metric_points (run_id, key_id, step, value, wall_time) "
        f"VALUES ({p}, {p}, {p}, {p}, {p}) ON CONFLICT DO NOTHING", rows)
    inserted = max(0, int(result.rowcount))
    aggregates.roll_up(session, run_id, ids, rows, all_new=inserted == len(rows))
    return inserted


def list_keys(db: Database, run_id: int) -> list[str]:
    with db.read() as s:
        get_run(s, run_id)
        rows = s.execute(sa.text(
            "SELECT k.name FROM metric_keys k WHERE k.id IN "
            "(SELECT DISTINCT key_id FROM metric_points WHERE run_id = :r) ORDER BY k.name"
        ), {"r": run_id}).scalars().all()
        return list(rows)


def curves(
    db: Database, keys: KeyCache, run_id: int, names: Sequence[str], max_points: int | None,
) -> dict[str, dict[str, list[Any]]]:
    """Per key, ``{"steps", "values", "wall_times"}`` in step order (downsampled if asked)."""
    out: dict[str, dict[str, list[Any]]] = {
        n: {"steps": [], "values": [], "wall_times": []} for n in names}
    with db.read() as s:
        get_run(s, run_id)
        ids = keys.lookup(s, names)
        if not ids:
            return out
        by_id = {i: name for name, i in ids.items()}
        p = _placeholder(s)
        # The DB-API cursor directly: wrapping 50,000 rows in Result objects triples the time.
        cursor = s.connection().connection.cursor()
        try:
            cursor.execute(
                f"SELECT key_id, step, value, wall_time FROM metric_points WHERE run_id = {p} "
                f"AND key_id IN ({', '.join([p] * len(by_id))}) ORDER BY key_id, step",
                (run_id, *by_id))
            rows = cursor.fetchall()
        finally:
            cursor.close()
    for key_id, group in itertools.groupby(rows, key=operator.itemgetter(0)):
        pts = list(group)
        if max_points is not None and len(pts) > max_points:
            idx = lttb(np.asarray([r[1] for r in pts], dtype=np.float64),
                       np.asarray([r[2] for r in pts], dtype=np.float64), max_points)
            pts = [pts[i] for i in idx]
        out[by_id[key_id]] = {"steps": [r[1] for r in pts], "values": [r[2] for r in pts],
                              "wall_times": [r[3] for r in pts]}
    return out


def lttb(x: npt.NDArray[np.float64], y: npt.NDArray[np.float64], n_out: int) -> list[int]:
    """Largest-Triangle-Three-Buckets: indices of ``n_out`` points that keep the curve's shape.

    First and last points are kept; each bucket in between keeps the point forming the
    largest triangle with the previously kept point and the mean of the next bucket, so
    peaks and dips survive where plain striding would skip them.
    """
    n = len(x)
    if n_out >= n or n <= 2:
        return list(range(n))
    if n_out < 3:
        return [0, n - 1][:max(n_out, 1)]
    edges = np.linspace(1, n - 1, n_out - 1).astype(np.int64)  # n_out - 2 inner buckets
    keep = [0]
    a = 0
    for b in range(n_out - 2):
        lo, hi = int(edges[b]), int(max(edges[b + 1], edges[b] + 1))
        nlo, nhi = hi, int(edges[b + 2]) if b + 2 < len(edges) else n
        if nlo >= nhi:  # the last bucket's "next" is the final point
            nlo, nhi = n - 1, n
        cx, cy = x[nlo:nhi].mean(), y[nlo:nhi].mean()
        xs, ys = x[lo:hi], y[lo:hi]
        area = np.abs((x[a] - cx) * (ys - y[a]) - (x[a] - xs) * (cy - y[a]))
        a = lo + int(np.argmax(area))
        keep.append(a)
    keep.append(n - 1)
    return keep
