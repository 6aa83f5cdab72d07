"""Simulation: the heavy Ant model, random terrain and the three tasks.

Importing this package registers ``hddrl/Navigate-v0``, ``hddrl/Seek-v0`` and
``hddrl/Maze-v0`` with Gymnasium.
"""

from worker.sim.envs import MAZE_ID, NAVIGATE_ID, SEEK_ID, TASK_IDS, AntTaskEnv, register_envs

register_envs()

__all__ = ["MAZE_ID", "NAVIGATE_ID", "SEEK_ID", "TASK_IDS", "AntTaskEnv", "register_envs"]
