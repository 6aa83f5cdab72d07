"""The shape of the imports: the service does not load the simulator or the learner, the
engine does not load the web stack (each checked in a fresh interpreter), and no module or
package imports itself back through others (read from the source)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from tests.import_graph import cycles, edges, packages, ts_edges

ROOT = Path(__file__).resolve().parents[1]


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
    assert _loaded("worker.engine.pack, worker.engine.evaluate, worker.engine.inspect, "
                   "worker.service.loop, worker.service.ray, worker.render.child, worker.cli",
                   ("fastapi", "sqlalchemy", "viser", "uvicorn", "backend")) == []


def test_a_worker_loads_neither_torch_nor_mujoco_before_its_first_job() -> None:
    # The claim loop stays light: the engine loads with the first job that needs it.
    assert _loaded("worker.service.loop", ("torch", "mujoco", "stable_baselines3")) == []


def test_no_module_imports_itself_back() -> None:
    # Lazy imports inside functions count: they still tie the two modules together.
    assert cycles(edges(ROOT)) == []


def test_no_package_imports_itself_back() -> None:
    # worker.config may use worker.agents, never the reverse; the same for every pair.
    graph = edges(ROOT)
    assert cycles(packages(graph, 2)) == []
    assert cycles(packages(graph, 3)) == []


def test_no_dashboard_module_imports_itself_back() -> None:
    graph = ts_edges(ROOT / "frontend" / "src")
    assert {"auth", "components/ui", "App"} <= set(graph)  # the scan sees the modules
    assert cycles(graph) == []
