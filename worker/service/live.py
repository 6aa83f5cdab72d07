"""Live rollouts: every N training iterations, one episode with the current checkpoint.

The worker's job loop calls :meth:`LiveRecorder.record` between iterations (the engine
has just saved ``checkpoints/latest.pt``) and uploads the replay; the viewer's live mode
shows the newest. Episodes are evaluation episodes (one :func:`worker.engine.evaluate.evaluate`
episode, played by the shared rollout loop: fresh terrain of the run's smoothness,
stochastic actions), seeded by the iteration so each shows a new terrain.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Final

from worker.run.replay import live_name

LIVE_DIR: Final = ".live"
"""Scratch directory inside the run directory."""
LIVE_SLOTS: Final = 8
"""Live replays kept per run: uploads cycle through ``live/00.npz`` .. ``live/07.npz``."""


@dataclass(frozen=True)
class LiveReplay:
    path: Path
    name: str
    """Artifact name, e.g. ``live/03.npz``."""
    step: int
    """Training physics steps of the policy that played it."""


class LiveRecorder:
    """Records one episode of ``run_dir``'s latest checkpoint every ``every`` iterations."""

    def __init__(self, run_dir: Path, every: int, smoothness: float) -> None:
        self.run_dir = run_dir
        self.every = every
        self.smoothness = smoothness
        self.scratch = run_dir / LIVE_DIR
        shutil.rmtree(self.scratch, ignore_errors=True)

    def due(self, iteration: int) -> bool:
        return self.every > 0 and iteration > 0 and iteration % self.every == 0

    def record(self, iteration: int, step: int) -> LiveReplay:
        import torch as th

        from worker.config.eval import EvalConfig
        from worker.engine.evaluate import evaluate

        out = self.scratch / f"it{iteration}"
        shutil.rmtree(out, ignore_errors=True)
        # Loading the policy draws network initialisations from torch's global generator;
        # training must not notice the rollout.
        rng = th.random.get_rng_state()
        try:
            evaluate(self.run_dir, EvalConfig(episodes=1, smoothness=(self.smoothness,),
                                              n_envs=1, seed=iteration), replay_dir=out)
        finally:
            th.random.set_rng_state(rng)
        (path,) = out.glob("*.npz")
        slot = (iteration // self.every) % LIVE_SLOTS
        return LiveReplay(path=path, name=live_name(slot), step=step)

    @staticmethod
    def discard(replay: LiveReplay) -> None:
        shutil.rmtree(replay.path.parent, ignore_errors=True)
