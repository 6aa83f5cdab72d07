"""One browser's panels beside the scene: the episode's text and its power and latent plots
(one power series per robot side by side)."""

from __future__ import annotations

import time
from typing import Any, Final

import numpy as np
import viser
import viser.uplot

from backend.viewer.episode import Episode
from backend.viewer.labels import LIVE, terrain_label, watch_table

PLOT_EVERY_S: Final = 0.5
"""Plots grow while playing; redrawing them at most twice a second keeps traffic low."""
LATENT_COLORS: Final = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                        "#e377c2", "#7f7f7f")
POWER_SERIES: Final = ({"label": "power", "stroke": "#d62728", "width": 1.5},)


class Panels:
    """The info text and the plots of one browser's GUI."""

    def __init__(self, gui: viser.GuiApi) -> None:
        self.gui = gui
        self.info = gui.add_markdown("Loading ...")
        self.power_plot = self._plot("Power per step", POWER_SERIES)
        self.latent_plot = self._plot("High-level latent", tuple(
            {"label": f"z{i}", "stroke": c, "width": 1.0} for i, c in enumerate(LATENT_COLORS)))
        self.power_series = 1
        self.last_plot = 0.0

    def _plot(self, title: str, series: tuple[dict[str, Any], ...]) -> viser.GuiUplotHandle:
        empty = np.zeros(1)
        return self.gui.add_uplot(
            data=(empty, *(empty for _ in series)),
            series=({"label": "t (s)"}, *series),  # type: ignore[arg-type]
            title=title, scales={"x": {"time": False}}, aspect=2.0, visible=False)

    def due(self, force: bool) -> bool:
        """Whether to redraw now: when forced, else at most every :data:`PLOT_EVERY_S`."""
        now = time.monotonic()
        if force or now - self.last_plot >= PLOT_EVERY_S:
            self.last_plot = now
            return True
        return False

    def for_episodes(self, episodes: list[Episode], colours: list[str] | None) -> None:
        """One power series, or one per robot in its colour (a watch)."""
        if len(episodes) == 1 and self.power_series == 1:
            return
        self.power_plot.remove()
        if len(episodes) == 1:
            series: tuple[dict[str, Any], ...] = POWER_SERIES
        else:
            series = tuple({"label": f"{e.summary.get('arch') or '?'} #{e.summary['run_id']}",
                            "stroke": colours[i] if colours else LATENT_COLORS[i % 8],
                            "width": 1.5} for i, e in enumerate(episodes))
        self.power_plot = self._plot("Power per step", series)
        self.power_series = len(episodes)

    def plot(self, episodes: list[Episode], frames: int, frame: int) -> None:
        """The plots up to ``frame`` (``episodes`` on one clock of ``frames`` frames)."""
        ep = episodes[0]
        if len(episodes) > 1:
            # One clock: a robot whose episode has ended draws no more power.
            n = max(1, min(frame, frames - 1))
            t = (np.arange(1, n + 1) * ep.dt).astype(np.float64)
            cols = []
            for e in episodes:
                col = np.zeros(n)
                k = min(n, e.power.size)
                col[:k] = e.power[:k]
                cols.append(col)
            self.power_plot.data = (t, *cols)
            x_span = {"x": {"time": False, "auto": False,
                            "range": (0.0, max(1, frames - 1) * ep.dt)}}
            self.power_plot.scales = x_span  # type: ignore[assignment]
            self.power_plot.visible = any(e.power.size for e in episodes)
            self.latent_plot.visible = False
            return
        n = max(1, min(frame, ep.power.size))
        t = (np.arange(1, n + 1) * ep.dt).astype(np.float64)
        x_range = {"x": {"time": False, "auto": False, "range": (0.0, max(1, ep.frames - 1)
                                                                  * ep.dt)}}
        if ep.power.size:
            self.power_plot.data = (t, ep.power[:n])
            self.power_plot.scales = x_range  # type: ignore[assignment]
        self.power_plot.visible = bool(ep.power.size)
        if ep.latents.shape[0]:
            # Each decision holds until the next one: one value per environment step.
            which = np.clip(np.searchsorted(ep.latent_t, np.arange(n), side="right") - 1, 0,
                            ep.latents.shape[0] - 1)
            held = ep.latents[which]
            self.latent_plot.data = (t, *(held[:, i] for i in range(held.shape[1])))
            self.latent_plot.scales = x_range  # type: ignore[assignment]
        self.latent_plot.visible = bool(ep.latents.shape[0])

    def describe(self, episodes: list[Episode], frame: int,
                 watch: dict[str, Any] | None) -> None:
        """The text of ``frame``: a watch's table, or the episode, its outcome and power."""
        ep = episodes[0]
        if watch is not None and len(episodes) > 1:
            self.info.content = watch_table(watch, episodes, frame)
            return
        s = ep.summary
        where = (f"live, policy at step {s['step']:,}" if s["source"] == LIVE
                 and s.get("step") is not None else
                 f"evaluation #{s.get('evaluation_id')}, episode {s.get('episode')}")
        power = f"{ep.power[frame - 1]:.2f}" if 0 < frame <= ep.power.size else "-"
        latent = "" if ep.latents.shape[0] else "\n\nFlat architecture: no high-level latent."
        ret = s.get("return")
        self.info.content = (
            f"**Run #{s['run_id']}** · Task {ep.task} · {s.get('arch') or '?'} · {where} · "
            f"terrain {terrain_label(s.get('smoothness'))}\n\n"
            f"**{ep.outcome()}**" + (f" · return {ret:.2f}" if ret is not None else "") +
            f"\n\nt = {frame * ep.dt:.2f} s · step {frame} / {ep.frames - 1} · "
            f"power {power}{latent}")
