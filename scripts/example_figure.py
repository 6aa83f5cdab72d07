"""Render the example study's learning curves as a PNG, from its shipped data.

Usage: python scripts/example_figure.py SOURCE [--out docs/img/example-study.png]
       python scripts/example_figure.py SOURCE --table    # the README's table, as Markdown

SOURCE is a bundle (``examples/*.tar``, ``hddrl export``'s format) or a directory holding run
directories (``config.json`` + ``metrics.jsonl`` each, at any depth). One panel per metric
(training success ratio, episode return) against physics steps; per architecture the mean over
seeds as a line and the band between the lowest and the highest seed. Each seed's series is
first averaged over a window of iterations (``--window``, default 4 iterations = 64k steps),
since one iteration holds only ~50 episodes. Drawn with Pillow (a base dependency), so no
plotting library is needed.
"""

from __future__ import annotations

import argparse
import json
import sys
import tarfile
from collections import defaultdict
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

LABELS = {"cen": "Cen", "dec": "Dec", "cc": "C_C", "cd": "C_D", "dd": "D_D", "dc": "D_C"}
# Colour-blind-safe pair (Okabe-Ito), the same order as the dashboard's palette.
COLOURS = [(0, 114, 178), (213, 94, 0), (0, 158, 115), (204, 121, 167), (230, 159, 0),
           (86, 180, 233)]
METRICS = (("episode/success_ratio", "training success ratio", (0.0, 1.0)),
           ("episode/return", "episode return (training)", None))
# The paper's Table 1 (Task 1, 40M steps): return, success ratio, power of successful episodes
# on s = 1.0 / 0.8 / 0.6 (shared/spec/reference.md).
PAPER = {"cen": ((99.08, 0.971, 879.47), (97.16, 0.965, 867.22), (94.55, 0.932, 938.32)),
         "dec": ((104.47, 0.993, 578.29), (103.12, 0.988, 585.96), (99.41, 0.963, 625.93))}
TERRAINS = ("1.0", "0.8", "0.6")
SCALE = 2  # drawn at twice the size, then downsampled: smooth lines without anti-aliasing


@dataclass(frozen=True)
class Series:
    arch: str
    seed: int
    steps: np.ndarray
    values: dict[str, np.ndarray]


def _parse(config: dict, lines: list[str]) -> Series:
    steps, values = [], defaultdict(list)
    for line in lines:
        if not line.strip():
            continue
        row = json.loads(line)
        steps.append(int(row["step"]))
        for key, _, _ in METRICS:
            values[key].append(float(row["metrics"].get(key, np.nan)))
    return Series(str(config["arch"]), int(config["seed"]), np.asarray(steps),
                  {k: np.asarray(v) for k, v in values.items()})


def read_runs(source: Path) -> Iterator[Series]:
    """Every run in a bundle or a directory tree, found by its ``config.json``."""
    if source.is_dir():
        for cfg in sorted(source.rglob("config.json")):
            metrics = cfg.with_name("metrics.jsonl")
            if metrics.exists():
                yield _parse(json.loads(cfg.read_text()), metrics.read_text().splitlines())
        return
    with tarfile.open(source) as tar:
        members = {m.name: m for m in tar.getmembers() if m.isfile()}
        for name in sorted(members):
            if not name.endswith("/config.json"):
                continue
            metrics = name[: -len("config.json")] + "metrics.jsonl"
            if metrics not in members:
                continue
            cfg_file, met_file = tar.extractfile(members[name]), tar.extractfile(members[metrics])
            assert cfg_file is not None and met_file is not None
            yield _parse(json.loads(cfg_file.read()), met_file.read().decode().splitlines())


def read_evaluations(bundle: Path) -> list[tuple[str, int, list[dict]]]:
    """(arch, seed, episodes) of every paper-protocol evaluation in a bundle: 100 sampled
    episodes on each terrain, the run's own draws, nominal condition."""
    out = []
    with tarfile.open(bundle) as tar:
        manifest = json.load(tar.extractfile("hddrl-bundle.json"))  # type: ignore[arg-type]
        for run in manifest["runs"]:
            cfg = json.load(tar.extractfile(f"{run['dir']}/config.json"))  # type: ignore[arg-type]
            for ev in run.get("evaluations") or []:
                c = ev.get("config") or {}
                if (c.get("episodes") != 100 or c.get("deterministic")
                        or c.get("draws") != "run"
                        or (c.get("condition") or {}).get("name", "nominal") != "nominal"):
                    continue
                result = json.load(tar.extractfile(ev["file"]))  # type: ignore[arg-type]
                out.append((str(cfg["arch"]), int(cfg["seed"]), result["episodes"]))
    return out


def table(bundle: Path) -> str:
    """Markdown: per architecture and terrain, mean (std over seeds) of the runs' return,
    success ratio and power of successful episodes, beside the paper's values."""
    per: dict[str, dict[str, list[tuple[float, float, float]]]] = defaultdict(
        lambda: defaultdict(list))
    seeds: dict[str, set[int]] = defaultdict(set)
    for arch, seed, episodes in read_evaluations(bundle):
        seeds[arch].add(seed)
        for t in TERRAINS:
            eps = [e for e in episodes if f"{float(e['smoothness']):.1f}" == t]
            wins = [e["power"] for e in eps if e["success"] and e.get("power") is not None]
            per[arch][t].append((float(np.mean([e["return"] for e in eps])),
                                 float(np.mean([e["success"] for e in eps])),
                                 float(np.mean(wins)) if wins else float("nan")))

    def ms(values: list[float], digits: int) -> str:
        v = np.asarray(values, dtype=float)
        v = v[np.isfinite(v)]
        if not len(v):
            return "-"
        return f"{v.mean():.{digits}f} ({v.std(ddof=1) if len(v) > 1 else 0.0:.{digits}f})"

    lines = ["| arch | seeds | s | return | success | power (successful) | paper (40M): "
             "return / success / power |", "|---|---|---|---|---|---|---|"]
    for arch in sorted(per, key=list(LABELS).index):
        for i, t in enumerate(TERRAINS):
            rows = per[arch][t]
            paper = PAPER.get(arch)
            ref = (f"{paper[i][0]:.1f} / {paper[i][1]:.3f} / {paper[i][2]:.0f}" if paper
                   else "-")
            lines.append(f"| {LABELS[arch]} | {len(seeds[arch])} | {t} | "
                         f"{ms([r[0] for r in rows], 1)} | {ms([r[1] for r in rows], 3)} | "
                         f"{ms([r[2] for r in rows], 0)} | {ref} |")
    return "\n".join(lines)


def _window(values: np.ndarray, n: int) -> np.ndarray:
    """Trailing mean over ``n`` iterations (fewer at the start)."""
    out = np.empty_like(values)
    for i in range(len(values)):
        out[i] = np.nanmean(values[max(0, i - n + 1): i + 1])
    return out


def _nice_step(raw: float) -> float:
    """The 1, 2 or 5 times a power of ten nearest above ``raw``: round tick spacing."""
    if raw <= 0:
        return 1.0
    base = 10 ** np.floor(np.log10(raw))
    return float(next(m * base for m in (1, 2, 5, 10) if m * base >= raw))


def _font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    return ImageFont.load_default(size=size * SCALE)


def render(runs: list[Series], out: Path, window: int, note: str) -> None:
    archs = sorted({r.arch for r in runs}, key=list(LABELS).index)
    w, h, pad_l, pad_r, pad_t, pad_b = 560, 330, 64, 16, 40, 48
    gap, head = 24, 74
    width = (w * len(METRICS) + gap * (len(METRICS) - 1) + 20) * SCALE
    height = (h + head + 40) * SCALE
    img = Image.new("RGB", (width, height), "white")
    draw = ImageDraw.Draw(img, "RGBA")
    seeds = {a: sorted({r.seed for r in runs if r.arch == a}) for a in archs}
    title = ("Task 1 learning curves: "
             + ", ".join(f"{LABELS[a]} ({len(seeds[a])} seeds)" for a in archs)
             + f"; line: mean over seeds, band: lowest to highest seed; {window}-iteration mean")
    draw.text((10 * SCALE, 8 * SCALE), title, fill="black", font=_font(13))
    draw.text((10 * SCALE, 28 * SCALE), note, fill=(90, 90, 90), font=_font(12))
    x_max = max(int(r.steps.max()) for r in runs)
    for p, (key, label, y_range) in enumerate(METRICS):
        ox = (10 + p * (w + gap)) * SCALE
        oy = head * SCALE
        left, top = ox + pad_l * SCALE, oy + pad_t * SCALE
        right, bottom = ox + (w - pad_r) * SCALE, oy + (h - pad_b) * SCALE
        curves = {}
        for a in archs:
            mine = [r for r in runs if r.arch == a]
            n = min(len(r.steps) for r in mine)
            stack = np.stack([_window(r.values[key][:n], window) for r in mine])
            curves[a] = (mine[0].steps[:n], stack.mean(0), stack.min(0), stack.max(0))
        if y_range is None:
            lo = min(float(c[2].min()) for c in curves.values())
            hi = max(float(c[3].max()) for c in curves.values())
            step = _nice_step((hi - lo) / 5)
            y_range = (np.floor(lo / step) * step, np.ceil(hi / step) * step)
        y0, y1 = y_range
        y_step = _nice_step((y1 - y0) / 5)

        def px(x: float, y: float, y0: float = y0, y1: float = y1, left: int = left,
               right: int = right, top: int = top, bottom: int = bottom) -> tuple[float, float]:
            return (left + (right - left) * x / x_max,
                    bottom - (bottom - top) * (y - y0) / (y1 - y0))

        draw.text((left, oy + 10 * SCALE), label, fill="black", font=_font(13))
        for y in np.arange(y0, y1 + y_step / 2, y_step):  # grid and ticks
            _, yy = px(0, y)
            draw.line([(left, yy), (right, yy)], fill=(225, 225, 225), width=SCALE)
            draw.text((ox + 4 * SCALE, yy - 8 * SCALE), f"{y:.1f}" if y_step < 1
                      else f"{y:.0f}", fill=(60, 60, 60), font=_font(11))
        x_step = _nice_step(x_max / 5)
        for x in np.arange(0, x_max + 1, x_step):
            xx, _ = px(x, y0)
            draw.line([(xx, top), (xx, bottom)], fill=(235, 235, 235), width=SCALE)
            draw.text((xx - 14 * SCALE, bottom + 6 * SCALE), f"{x / 1e6:g}M",
                      fill=(60, 60, 60), font=_font(11))
        draw.text((left + (right - left) // 2 - 40 * SCALE, bottom + 24 * SCALE),
                  "physics steps", fill=(60, 60, 60), font=_font(11))
        draw.rectangle([left, top, right, bottom], outline=(120, 120, 120), width=SCALE)
        for i, a in enumerate(archs):
            steps, mean, lo_, hi_ = curves[a]
            colour = COLOURS[i % len(COLOURS)]
            band = [px(x, y) for x, y in zip(steps, hi_, strict=True)] + \
                   [px(x, y) for x, y in zip(steps[::-1], lo_[::-1], strict=True)]
            draw.polygon(band, fill=(*colour, 60))
            draw.line([px(x, y) for x, y in zip(steps, mean, strict=True)], fill=colour,
                      width=3 * SCALE, joint="curve")
            lx, ly = left + 12 * SCALE, top + (10 + 20 * i) * SCALE
            draw.line([(lx, ly + 8 * SCALE), (lx + 22 * SCALE, ly + 8 * SCALE)], fill=colour,
                      width=4 * SCALE)
            draw.text((lx + 28 * SCALE, ly), LABELS[a], fill="black", font=_font(12))
    img = img.resize((width // SCALE, height // SCALE), Image.LANCZOS)
    out.parent.mkdir(parents=True, exist_ok=True)
    img.save(out, optimize=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("source", type=Path, help="a bundle (.tar) or a directory of run directories")
    ap.add_argument("--out", type=Path, default=Path("docs/img/example-study.png"))
    ap.add_argument("--table", action="store_true",
                    help="print the evaluation table (Markdown) instead of drawing")
    ap.add_argument("--window", type=int, default=4, help="iterations averaged per point")
    ap.add_argument("--note", default="The paper (40M steps): Dec reaches ~1.0 within ~1M "
                    "steps, Cen ~0.9 only after 3-5M.")
    args = ap.parse_args(argv)
    if not args.source.exists():
        sys.stderr.write(f"source: {args.source} does not exist\n")
        return 2
    if args.window < 1:
        sys.stderr.write("--window: must be at least 1\n")
        return 2
    if args.table:
        if args.source.is_dir():
            sys.stderr.write("--table: needs a bundle (.tar)\n")
            return 2
        sys.stdout.write(table(args.source) + "\n")
        return 0
    runs = list(read_runs(args.source))
    if not runs:
        sys.stderr.write(f"source: {args.source} holds no run (config.json + metrics.jsonl)\n")
        return 2
    render(runs, args.out, args.window, args.note)
    sys.stdout.write(f"wrote {args.out} ({len(runs)} runs)\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
