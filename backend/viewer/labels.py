"""The viewer's words: labels of runs, sources, terrains, episodes and robots, and the
markdown of a watch (pure functions of the API's records)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Final

import numpy as np

from backend.viewer.episode import Episode

if TYPE_CHECKING:
    pass

LIVE: Final = "live"


def source_key(replay: dict[str, Any]) -> str:
    if replay["source"] == "evaluation" and replay.get("evaluation_id") is not None:
        return f"evaluation:{replay['evaluation_id']}"
    return str(replay["source"])


def source_label(key: str) -> str:
    if key == LIVE:
        return "Live (while training)"
    if key.startswith("evaluation:"):
        return f"Evaluation #{key.split(':', 1)[1]}"
    return "Other replays"


def episode_label(r: dict[str, Any]) -> str:
    mark = {True: "ok", False: "fail", None: "?"}[r.get("success")]
    head = f"step {r['step']:,}" if r["source"] == LIVE and r.get("step") is not None \
        else f"episode {r.get('episode')}"
    return f"{head} · {mark} · {r.get('length')} steps · #{r['id']}"


def terrain_label(s: float | None) -> str:
    return "unknown" if s is None else f"{s:.1f}" + (" (flat)" if s == 1.0 else "")


SWATCHES: Final = {"🔵": (50, 120, 220), "🟠": (240, 150, 20), "🟣": (150, 90, 190),
                   "🟢": (40, 160, 90), "🔴": (215, 50, 40), "🟤": (140, 80, 50),
                   "🟡": (250, 210, 60), "⚫": (30, 30, 30), "⚪": (235, 235, 235)}
"""Markdown cannot colour text: the nearest coloured disc stands for a robot's colour."""


def swatch(colour: str) -> str:
    rgb = np.array([int(colour[i:i + 2], 16) for i in (1, 3, 5)], dtype=np.float64)
    return min(SWATCHES, key=lambda k: float(((np.array(SWATCHES[k]) - rgb) ** 2).sum()))


def robot_label(r: dict[str, Any]) -> str:
    """How a watch names one of its robots (in the scene, the plot and the table)."""
    return f"{r['label']} #{r['run_id']}"


def draw_label(w: dict[str, Any]) -> str:
    cond = w["condition"]
    params = ", ".join(f"{k} {v}" for k, v in cond.items() if k != "name")
    return (f"Task {w['task']} · terrain {terrain_label(w['smoothness'])} · seed {w['seed']}, "
            f"episode {w['episode']} · {cond['name']}" + (f" ({params})" if params else "")
            + (" · deterministic" if w["deterministic"] else ""))


def watch_progress(w: dict[str, Any]) -> str:
    """A watch whose episodes are still being rolled out (or whose rollout failed)."""
    head = ("**Side by side: a rollout failed.** Ask for the watch again on the dashboard."
            if w["state"] == "failed" else
            f"**Side by side: rolling out the episodes** ({w['ready']} of {len(w['runs'])} "
            "ready) ...")
    rows = "\n".join(f"| {swatch(r['colour'])} {robot_label(r)} | {r['state']} | "
                     f"{r.get('detail') or ''} |" for r in w["runs"])
    return f"{head}\n\n{draw_label(w)}\n\n| robot | state | |\n|---|---|---|\n{rows}"


def _fmt(value: Any, digits: int) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def watch_table(w: dict[str, Any], episodes: list[Episode], frame: int) -> str:
    """Side by side: the draw, then per robot its outcome, steps, return and power."""
    rows = []
    for r, ep in zip(w["runs"], episodes, strict=False):
        at = min(frame, ep.frames - 1)
        outcome = ep.outcome() if at == ep.frames - 1 else f"playing (step {at})"
        rows.append(f"| {swatch(r['colour'])} {robot_label(r)} | {outcome} | {r.get('length')} "
                    f"| {_fmt(r.get('return'), 2)} | {_fmt(r.get('power'), 1)} |")
    dt = episodes[0].dt if episodes else 0.05
    frames = max((e.frames for e in episodes), default=1)
    return (f"**Side by side** · {draw_label(w)}\n\n"
            "| robot | outcome | steps | return | power |\n|---|---|---|---|---|\n"
            + "\n".join(rows) + f"\n\nt = {frame * dt:.2f} s · step {frame} / {frames - 1}")
