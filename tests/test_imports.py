"""The shape of the imports: the service does not load the simulator or the learner, the
engine does not load the web stack (each checked in a fresh interpreter)."""

from __future__ import annotations

import subprocess
import sys


def _loaded(imports: str, candidates: tuple[str, ...]) -> list[str]:
    code = (f"import sys\nimport {imports}\n"
            f"print(' '.join(m for m in {candidates!r} if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                         text=True, timeout=120)
    return out.stdout.split()


def test_the_service_app_loads_neither_mujoco_nor_torch() -> None:
    assert _loaded("backend.app", ("mujoco", "torch", "stable_baselines3", "warp")) == []


def test_importing_worker_sim_registers_the_tasks_without_loading_mujoco() -> None:
    code = ("import sys, gymnasium, worker.sim\n"
            "assert 'mujoco' not in sys.modules\n"
            "ids = {'hddrl/Navigate-v0', 'hddrl/Seek-v0', 'hddrl/Maze-v0'}\n"
            "assert ids <= set(gymnasium.registry)\n"
            "env = gymnasium.make('hddrl/Seek-v0').unwrapped\n"
            "assert isinstance(env, worker.sim.AntTaskEnv) and env.cfg.task == 2\n")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)


def test_the_engine_loads_no_web_stack() -> None:
    assert _loaded("worker.train, worker.evaluate, worker.jobs, worker.cli",
                   ("fastapi", "sqlalchemy", "viser", "uvicorn", "backend")) == []
