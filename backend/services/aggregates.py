"""Aggregates stored beside the raw data, so the comparison never rereads it.

- Evaluation summaries: per (evaluation, terrain) the counts, sums and squared deviations
  from which pooled table cells and the seed bootstrap follow exactly; written with the
  episodes (:func:`summarize`).
- Curve rollups: per (run, metric) sums and counts in ``BINS`` bins over (0, span],
  span = 1000 x 2^k; updated with each metric batch (:func:`roll_up`). A comparison grid of
  ``g`` buckets (``g`` divides ``BINS``) over a task span ``2^d x span`` is a union of whole
  bins, so its bucket means are exact.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Final

import numpy as np
import numpy.typing as npt
import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.models import CurveRollup, EvaluationSummary, MetricKey

BINS: Final = 500
"""Bins of a stored rollup; every grid the comparison offers divides it."""
GRID_POINTS: Final = (10, 25, 50, 100, 250, 500)
"""Points per comparison curve that may be asked for."""
COMPARE_CURVES: Final = {"episode/success_ratio": "Success ratio", "episode/return": "Return",
                         "episode/power_success": "Power (successful)",
                         "episode/length": "Episode length"}
"""Curves the comparison offers, with their labels."""
ROLLUP_KEYS: Final = tuple(COMPARE_CURVES)
"""Their rollups are kept as points arrive."""
LATEST_KEYS: Final = ("episode/success_ratio", "steps_per_second", "system/rss_peak_mb",
                      "system/cpu_percent", "system/cores", "system/gpu_memory_peak_mb")
"""Metrics whose last value the runs list carries (the runs table's columns)."""

FArray = npt.NDArray[np.float64]
UArray = npt.NDArray[np.uint32]


def nice_span(max_step: int) -> int:
    """The grid's extent: 1000 x 2^k >= the furthest step, so it moves rarely as runs train."""
    span = 1000
    while span < max_step:
        span *= 2
    return span


# ---------------------------------------------------------------------------- evaluations


def summarize(evaluation_id: int, episodes: Iterable[Mapping[str, Any]]
              ) -> list[dict[str, Any]]:
    """Summary rows (one per terrain) of episode rows as ``evaluation_episodes`` stores them."""
    by_terrain: dict[str, list[Mapping[str, Any]]] = {}
    for ep in episodes:
        by_terrain.setdefault(str(ep["smoothness"]), []).append(ep)
    out = []
    for smoothness, eps in by_terrain.items():
        ret = np.array([e["ret"] for e in eps], dtype=np.float64)
        success = np.array([bool(e["success"]) for e in eps])
        power = np.array([np.nan if e["power"] is None else e["power"] for e in eps],
                         dtype=np.float64)
        ok = power[success & np.isfinite(power)]
        out.append({
            "evaluation_id": evaluation_id, "smoothness": smoothness,
            "episodes": int(ret.size), "successes": int(success.sum()),
            "return_sum": float(ret.sum()), "return_m2": float(((ret - ret.mean()) ** 2).sum()),
            "power_n": int(ok.size), "power_sum": float(ok.sum()),
            "power_m2": float(((ok - ok.mean()) ** 2).sum()) if ok.size else 0.0,
            "length_sum": float(sum(float(e["length"]) for e in eps)),
        })
    return out


def store_summaries(session: Session, evaluation_id: int,
                    episodes: Sequence[Mapping[str, Any]]) -> None:
    session.execute(sa.delete(EvaluationSummary)
                    .where(EvaluationSummary.evaluation_id == evaluation_id))
    rows = summarize(evaluation_id, episodes)
    if rows:
        session.execute(sa.insert(EvaluationSummary), rows)


# ---------------------------------------------------------------------------- curves


@dataclass
class Rollup:
    """One run's curve as per-bin sums and counts over (0, span]."""

    span: int
    sums: FArray
    counts: UArray

    @classmethod
    def empty(cls, span: int, bins: int = BINS) -> Rollup:
        return cls(span, np.zeros(bins), np.zeros(bins, dtype=np.uint32))

    @classmethod
    def of(cls, steps: npt.ArrayLike, values: npt.ArrayLike, span: int | None = None,
           bins: int = BINS) -> Rollup:
        st = np.asarray(steps, dtype=np.int64)
        r = cls.empty(span if span is not None else nice_span(int(st.max(initial=0))), bins)
        r.add(st, np.asarray(values, dtype=np.float64))
        return r

    @property
    def nbytes(self) -> int:
        return int(self.sums.nbytes + self.counts.nbytes) + 64

    def widen(self, span: int) -> None:
        """Re-bin onto a span 2^d times this one (neighbouring bins merge pairwise)."""
        n = self.sums.size
        while self.span < span:
            self.sums = np.concatenate([self.sums.reshape(-1, 2).sum(axis=1), np.zeros(n // 2)])
            self.counts = np.concatenate([self.counts.reshape(-1, 2).sum(axis=1, dtype=np.uint32),
                                          np.zeros(n // 2, dtype=np.uint32)])
            self.span *= 2

    def add(self, steps: npt.NDArray[np.int64], values: FArray) -> None:
        if steps.size == 0:
            return
        self.widen(nice_span(int(steps.max())))
        n = self.sums.size
        # Right-closed bins: (b * span / n, (b + 1) * span / n]; step 0 falls in bin 0.
        b = np.clip((steps * n - 1) // self.span, 0, n - 1)
        np.add.at(self.sums, b, values)
        np.add.at(self.counts, b, 1)

    def means(self, span: int, g: int) -> FArray:
        """Bucket means on a grid of ``g`` buckets over (0, span] (NaN where empty)."""
        if span < self.span or self.sums.size % g:
            raise ValueError(f"a rollup over {self.span} cannot give {g} buckets over {span}")
        r = Rollup(self.span, self.sums.copy(), self.counts.copy())
        r.widen(span)
        sums = r.sums.reshape(g, -1).sum(axis=1)
        counts = r.counts.reshape(g, -1).sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)

    def row(self) -> dict[str, Any]:
        return {"span": self.span, "sums": self.sums.astype("<f8").tobytes(),
                "counts": self.counts.astype("<u4").tobytes()}

    @classmethod
    def from_row(cls, span: int, sums: bytes, counts: bytes) -> Rollup:
        return cls(int(span), np.frombuffer(sums, dtype="<f8").astype(np.float64),
                   np.frombuffer(counts, dtype="<u4").astype(np.uint32))


def roll_up(session: Session, run_id: int, key_ids: Mapping[str, int],
            rows: Sequence[tuple[int, int, int, float, float]], all_new: bool) -> None:
    """Fold a stored batch of (run, key, step, value, wall_time) rows into the rollups.

    ``all_new``: every row was inserted. Otherwise (a retried batch, some points already
    stored) the affected rollups are rebuilt from the stored points, so nothing counts twice.
    """
    wanted = {key_ids[k] for k in ROLLUP_KEYS if k in key_ids}
    if not wanted:
        return
    points: dict[int, tuple[list[int], list[float]]] = {k: ([], []) for k in wanted}
    for _run, key, step, value, _wall in rows:
        if key in points:
            points[key][0].append(step)
            points[key][1].append(value)
    held = {r.key_id: r for r in session.scalars(
        sa.select(CurveRollup).where(CurveRollup.run_id == run_id,
                                     CurveRollup.key_id.in_(wanted)).with_for_update())}
    for key, (steps, values) in points.items():
        stored = held.get(key)
        if stored is None or not all_new:
            pts = session.execute(sa.text(
                "SELECT step, value FROM metric_points WHERE run_id = :r AND key_id = :k"),
                {"r": run_id, "k": key}).all()
            rollup = Rollup.of([p[0] for p in pts], [p[1] for p in pts])
        else:
            rollup = Rollup.from_row(stored.span, stored.sums, stored.counts)
            rollup.add(np.asarray(steps, dtype=np.int64), np.asarray(values, dtype=np.float64))
        if stored is None:
            session.add(CurveRollup(run_id=run_id, key_id=key, **rollup.row()))
        else:
            for name, value in rollup.row().items():
                setattr(stored, name, value)
    session.flush()


def stored_rollups(session: Session, key_id: int, run_ids: Sequence[int]) -> dict[int, Rollup]:
    out: dict[int, Rollup] = {}
    for chunk in range(0, len(run_ids), 500):
        part = run_ids[chunk:chunk + 500]
        for run_id, span, sums, counts in session.execute(
                sa.select(CurveRollup.run_id, CurveRollup.span, CurveRollup.sums,
                          CurveRollup.counts)
                .where(CurveRollup.key_id == key_id, CurveRollup.run_id.in_(part))).all():
            out[int(run_id)] = Rollup.from_row(span, sums, counts)
    return out


def computed_rollups(session: Session, key_id: int, run_ids: Sequence[int], span: int
                     ) -> dict[int, Rollup]:
    """Rollups over ``span`` from the points themselves (keys without stored rollups)."""
    out = {r: Rollup.empty(span) for r in run_ids}
    for chunk in range(0, len(run_ids), 500):
        part = run_ids[chunk:chunk + 500]
        ids = ", ".join(str(int(r)) for r in part)
        rows = session.execute(sa.text(
            "SELECT run_id, CASE WHEN step >= :span THEN :n - 1 WHEN step <= 0 THEN 0 "
            "ELSE (step * :n - 1) / :span END AS b, SUM(value), COUNT(*) FROM metric_points "
            f"WHERE key_id = :k AND run_id IN ({ids}) GROUP BY run_id, b"
        ), {"n": BINS, "span": span, "k": key_id}).all()
        for run_id, b, total, count in rows:
            r = out[int(run_id)]
            r.sums[int(b)] = total
            r.counts[int(b)] = count
    return out


def latest_values(session: Session, run_ids: Sequence[int],
                  names: Sequence[str] = LATEST_KEYS) -> dict[int, dict[str, float]]:
    """run id -> {metric: value at its last step} (one index seek per run and metric)."""
    out: dict[int, dict[str, float]] = {}
    if not run_ids or not names:
        return out
    keys = session.execute(sa.select(MetricKey.id, MetricKey.name)
                           .where(MetricKey.name.in_(list(names)))).all()
    if not keys:
        return out
    name_of = {int(i): str(n) for i, n in keys}
    key_list = ", ".join(str(i) for i in name_of)
    for chunk in range(0, len(run_ids), 500):
        ids = ", ".join(str(int(r)) for r in run_ids[chunk:chunk + 500])
        rows = session.execute(sa.text(
            "SELECT r.id, k.id, (SELECT p.value FROM metric_points p WHERE p.run_id = r.id "
            "AND p.key_id = k.id ORDER BY p.step DESC LIMIT 1) FROM runs r, metric_keys k "
            f"WHERE r.id IN ({ids}) AND k.id IN ({key_list})")).all()
        for run_id, key_id, value in rows:
            if value is not None:
                out.setdefault(int(run_id), {})[name_of[int(key_id)]] = float(value)
    return out
