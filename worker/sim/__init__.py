"""Simulation: the heavy Ant model, random terrain and the three tasks.

Importing this package registers ``hddrl/Navigate-v0``, ``hddrl/Seek-v0`` and
``hddrl/Maze-v0`` with Gymnasium, by entry-point strings: MuJoCo and the environments load
with the first ``gymnasium.make`` (or the first use of ``AntTaskEnv``), so a process that
only needs constants (the service) never loads them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from worker.sim.constants import MAZE_ID, NAVIGATE_ID, SEEK_ID, TASK_IDS

if TYPE_CHECKING:
    from worker.sim.envs import AntTaskEnv

ENTRY_POINT = "worker.sim.envs:AntTaskEnv"


def register_envs() -> None:
    """Register the three task ids with Gymnasium (idempotent)."""
    import gymnasium

    for task, env_id in TASK_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=ENTRY_POINT, kwargs={"task": task},
                               disable_env_checker=True)


def __getattr__(name: str) -> Any:
    if name == "AntTaskEnv":
        from worker.sim.envs import AntTaskEnv

        return AntTaskEnv
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


register_envs()

__all__ = ["MAZE_ID", "NAVIGATE_ID", "SEEK_ID", "TASK_IDS", "AntTaskEnv", "register_envs"]
