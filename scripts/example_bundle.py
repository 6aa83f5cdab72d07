"""Make a bundle small enough to ship in the repository: keep every run's config, metrics,
checkpoints and evaluation results, but only a few replays.

Usage: python scripts/example_bundle.py FULL.tar OUT.tar [--replays-per-terrain 3]

FULL.tar is what ``hddrl export --study ID`` wrote. Replays are kept only for the
evaluations on paired draws (the ones the side-by-side view and videos use), the first
``--replays-per-terrain`` episodes of each terrain; every other replay file is left out
(its episode stays in the evaluation's results, without a replay). The bundle is checked
on reading (checksums, format) and written with a fresh manifest, so ``hddrl import``
checks it as any other; the runs keep their keys, so a full and a small bundle of the same
study import as the same runs.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from pathlib import Path
from typing import Any

from worker.run.bundle import BundleError, read_bundle, write_bundle

EPISODE = re.compile(r"(?:^|[/_])s(\d+\.\d+)_ep(\d+)\.npz$")


def kept_replays(manifest: dict[str, Any], per_terrain: int) -> set[str]:
    keep: set[str] = set()
    for run in manifest["runs"]:
        for ev in run.get("evaluations") or []:
            if (ev.get("config") or {}).get("draws") != "paired" or not ev.get("replays"):
                continue
            prefix = str(ev["replays"]).rstrip("/") + "/"
            for name in manifest["files"]:
                m = EPISODE.search(name)
                if name.startswith(prefix) and m and int(m.group(2)) < per_terrain:
                    keep.add(name)
    return keep


def shrink(full: Path, out: Path, per_terrain: int) -> dict[str, Any]:
    with tempfile.TemporaryDirectory(prefix="hddrl-example-") as tmp:
        work = Path(tmp)
        manifest = read_bundle(full, work)
        replays = {n for n in manifest["files"] if n.endswith(".npz")}
        keep = kept_replays(manifest, per_terrain)
        files = {n: work / n for n in manifest["files"] if n not in replays or n in keep}
        head = {k: v for k, v in manifest.items() if k not in ("files", "format", "version")}
        head["origin"] = {**(manifest.get("origin") or {}),
                          "replays_kept": f"paired evaluations, first {per_terrain} episodes "
                                          "per terrain"}
        return write_bundle(out, head, files)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("full", type=Path, help="the bundle hddrl export wrote")
    ap.add_argument("out", type=Path, help="the small bundle to write")
    ap.add_argument("--replays-per-terrain", type=int, default=3)
    args = ap.parse_args(argv)
    if args.replays_per_terrain < 0:
        sys.stderr.write("--replays-per-terrain: must be 0 or more\n")
        return 2
    try:
        manifest = shrink(args.full, args.out, args.replays_per_terrain)
    except BundleError as exc:
        sys.stderr.write(f"{args.full}: {exc}\n")
        return 2
    n = sum(1 for name in manifest["files"] if name.endswith(".npz"))
    sys.stdout.write(f"wrote {args.out}: {len(manifest['runs'])} runs, {n} replays, "
                     f"{args.out.stat().st_size / 2**20:.1f} MiB\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
