"""The replay file format and the names replays are stored under: written by evaluation
(``worker.engine.evaluate``) and live rollouts (``worker.service.live``), read by the service
(``backend.services.replays``) and the tests. numpy only, no learning code.

A replay is a compressed ``.npz``: ``qpos`` ((T+1) x nq, frame 0 the initial state),
``actions`` (T x 8), ``power`` (T), ``latent_t`` and ``latents`` (the high level's latent
commands and the steps they were issued at) and ``meta`` (UTF-8 JSON bytes: the episode's
record plus ``version``, ``task``, ``arch``, ``deterministic``, ``hl_period``).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final, NamedTuple

import numpy as np

from worker.run.safe_npz import check_npz
from worker.sim.constants import LATENT_DIM, NU

REPLAY_VERSION: Final = 1
META_KEY: Final = "meta"
LIVE_PREFIX: Final = "live/"
"""Live rollouts are stored as ``live/<slot>.npz``."""
EVALUATION_PREFIX: Final = "evaluations/"
_EVALUATION_NAME: Final = re.compile(
    r"^evaluations/(\d+)/(?:([a-z][a-z0-9_]*)_)?s(\d+(?:\.\d+)?)_ep(\d+)\.npz$")


class EpisodeName(NamedTuple):
    evaluation_id: int
    smoothness: float
    episode: int
    condition: str = "nominal"
    """The robustness condition the file name carries (no prefix: nominal)."""


def episode_file(smoothness: float, index: int, condition: str = "nominal") -> str:
    """An evaluation episode's file name, e.g. ``s0.60_ep0007.npz`` (nominal conditions) or
    ``<condition>_s0.60_ep0007.npz``."""
    prefix = "" if condition == "nominal" else f"{condition}_"
    return f"{prefix}s{smoothness:.2f}_ep{index:04d}.npz"


def evaluation_name(evaluation_id: int, file: str) -> str:
    """The name an evaluation episode is stored under in the service."""
    return f"{EVALUATION_PREFIX}{evaluation_id}/{file}"


def parse_evaluation_name(name: str) -> EpisodeName | None:
    """What a stored name says of its episode; None for a name of another form."""
    m = _EVALUATION_NAME.match(name)
    if m is None:
        return None
    return EpisodeName(int(m.group(1)), float(m.group(3)), int(m.group(4)), m.group(2) or "nominal")


def live_name(slot: int) -> str:
    return f"{LIVE_PREFIX}{slot:02d}.npz"


@dataclass
class Recording:
    """One episode's trajectory, stored as a compressed ``.npz`` replay."""

    qpos: list[np.ndarray] = field(default_factory=list)
    actions: list[np.ndarray] = field(default_factory=list)
    power: list[float] = field(default_factory=list)
    latent_t: list[int] = field(default_factory=list)
    latents: list[np.ndarray] = field(default_factory=list)

    def save(self, path: Path, meta: dict[str, Any]) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp.npz")
        arrays: dict[str, Any] = {
            "qpos": np.asarray(self.qpos, dtype=np.float32),
            "actions": np.asarray(self.actions, dtype=np.float32).reshape(-1, NU),
            "power": np.asarray(self.power, dtype=np.float32),
            "latent_t": np.asarray(self.latent_t, dtype=np.int32),
            "latents": np.asarray(self.latents, dtype=np.float32).reshape(-1, LATENT_DIM),
            META_KEY: np.frombuffer(json.dumps(meta).encode(), dtype=np.uint8),
        }
        np.savez_compressed(tmp, **arrays)
        tmp.replace(path)


def decode_meta(raw: Any) -> Any:
    """The ``meta`` array back to its JSON value."""
    return json.loads(bytes(raw).decode("utf-8"))


MAX_REPLAY_BYTES: Final = 64 << 20
"""Most bytes a replay may unpack to where no limit is given (the service's default,
``HDDRL_MAX_REPLAY_BYTES``): a Task-3 episode is well under 1 MiB."""


def load_replay(path: Path, max_bytes: int = MAX_REPLAY_BYTES) -> dict[str, Any]:
    """A replay file as arrays plus its ``meta`` dict. The file is checked first
    (:func:`worker.run.safe_npz.check_npz`): a replay that unpacks to more than
    ``max_bytes``, or whose ``.npy`` headers declare more than the file holds, raises
    :class:`~worker.run.safe_npz.UnsafeNpzError` (a ValueError) before anything is
    inflated or allocated."""
    check_npz(path, max_bytes)
    with np.load(path, allow_pickle=False) as z:
        out: dict[str, Any] = {k: z[k] for k in z.files if k != META_KEY}
        out[META_KEY] = decode_meta(z[META_KEY])
    return out


def record_random(path: Path, steps: int, *, task: int = 1, smoothness: float = 0.6,
                  seed: int = 3, action_seed: int = 0) -> dict[str, Any]:
    """An episode of exactly ``steps`` environment steps of the draw (task, smoothness, seed)
    under random actions (``action_seed``), saved with the engine's replay writer. Returns its
    meta: a replay to draw without a trained policy (the video benchmark and tests)."""
    from worker.sim.envs import AntTaskEnv

    env = AntTaskEnv(task=task, smoothness=smoothness)
    env.reset(seed=seed)
    rng = np.random.default_rng(action_seed)
    rec = Recording(qpos=[env.data.qpos.copy()])
    for _ in range(steps):
        action = rng.uniform(-1, 1, 8)
        *_, info = env.step(action)
        rec.qpos.append(env.data.qpos.copy())
        rec.actions.append(action)
        rec.power.append(info["power"])
    meta = {"version": REPLAY_VERSION, "task": task, "arch": "cen", "smoothness": smoothness,
            "seed": seed, "index": 0, "length": steps, "return": 0.0, "success": False,
            "fell": False, "target_xy": [float(v) for v in env.target_xy]}
    rec.save(path, meta)
    return meta
