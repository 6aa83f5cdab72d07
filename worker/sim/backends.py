"""Simulation backends: which engine steps a batch of task environments.

``mujoco`` is C MuJoCo (exact; in-process or in worker processes, ``worker.sim.vector``);
``warp`` is MuJoCo Warp (all envs as the worlds of one batched simulation on Warp's CPU
device or an NVIDIA GPU, ``worker.sim.warp_env``; needs the ``warp`` extra).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Final, Protocol

if TYPE_CHECKING:  # kept light: worker.config.train imports validate_backend
    from worker.sim.vector import F64, EnvFactory, StepBatch

BACKENDS: Final = ("mujoco", "warp")
DEVICES: Final = ("cpu", "cuda")


class EnvBatch(Protocol):
    """What every backend offers (``worker.sim.vector``'s interface)."""

    n: int
    obs_dim: int

    def reset(self, seeds: Sequence[int | None], ids: Sequence[int] | None = None) -> F64: ...

    def qpos(self, ids: Sequence[int]) -> F64: ...

    def step(self, actions: F64, ids: Sequence[int] | None = None) -> StepBatch: ...

    def close(self) -> None: ...


def validate_backend(backend: object, device: object) -> tuple[str, str]:
    """(backend, device) or ValueError naming the problem."""
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    if not isinstance(device, str) or not (
        device in DEVICES or (device.startswith("cuda:") and device[5:].isdigit())
    ):
        raise ValueError(f"device must be cpu, cuda or cuda:N, got {device!r}")
    if backend == "mujoco" and device != "cpu":
        raise ValueError(f"the mujoco backend runs on the cpu only, got device {device!r}; "
                         "use --backend warp for a GPU")
    return str(backend), device


def make_env_batch(factories: Sequence[EnvFactory], backend: str = "mujoco",
                   device: str = "cpu", workers: int = 1, threads: int | None = 1,
                   cuda_graph: bool = True) -> EnvBatch:
    """A vector env over ``factories`` on ``backend``; ``workers`` and ``threads`` are the
    C MuJoCo backend's processes and threads (:func:`worker.sim.vector.make_vector_env`),
    ``cuda_graph`` the Warp backend's switch (:class:`~worker.sim.warp_env.WarpSettings`)."""
    backend, device = validate_backend(backend, device)
    if backend == "mujoco":
        from worker.sim.vector import make_vector_env

        return make_vector_env(factories, workers, threads)
    from worker.sim.warp_env import WarpSettings, WarpVectorEnv  # the optional extra

    return WarpVectorEnv.from_factories(factories, WarpSettings(device=device,
                                                                cuda_graph=cuda_graph))
