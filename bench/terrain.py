"""Benchmark: milliseconds per terrain draw, fast path vs the literal reference.

Usage: python bench/terrain.py [--draws N] [--reference-draws M] [--smoothness S]

The last line printed is one JSON object. Goal (not asserted anywhere): a terrain drawn
and written into the model in <= 8 ms (the env reset budget is 20 ms).
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from collections.abc import Callable

import numpy as np

from worker.sim import terrain


def _time_ms(fn: Callable[[], object], repeats: int) -> tuple[float, float]:
    """(median, min) wall time of ``fn`` in ms over ``repeats`` calls, after one warm-up."""
    fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append((time.perf_counter() - start) * 1e3)
    return statistics.median(times), min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--draws", type=int, default=200)
    parser.add_argument("--reference-draws", type=int, default=3)
    parser.add_argument("--smoothness", type=float, default=0.6)
    args = parser.parse_args()
    s = terrain.validate_smoothness(args.smoothness)

    rng = np.random.default_rng(0)
    sampler = terrain.TerrainSampler()
    model_buffer = np.zeros(
        terrain.NROW * terrain.NCOL + 17, dtype=np.float32
    )  # like model.hfield_data
    view = model_buffer[17:]

    def sample_and_copy() -> None:
        data, _ = sampler.sample(rng, s)
        view[:] = data

    results = {
        "fast_heights": _time_ms(lambda: terrain.fast_heights(rng, s), args.draws),
        "sampler": _time_ms(lambda: sampler.sample(rng, s), args.draws),
        "sampler_and_copy": _time_ms(sample_and_copy, args.draws),
        "sampler_out": _time_ms(lambda: sampler.sample(rng, s, out=view), args.draws),
        "reference": _time_ms(lambda: terrain.reference_heights(rng, s), args.reference_draws),
    }
    for name, (median, best) in results.items():
        print(f"{name:>18}: {median:9.3f} ms/draw median, {best:9.3f} min")
    ratio = results["reference"][0] / results["sampler"][0]
    print(f"reference / sampler: {ratio:.0f}x")
    summary: dict[str, object] = {
        "bench": "terrain",
        "smoothness": s,
        "draws": args.draws,
        "reference_draws": args.reference_draws,
        **{f"{name}_ms": round(median, 4) for name, (median, _) in results.items()},
        "ratio_reference_over_sampler": round(ratio, 1),
    }
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
