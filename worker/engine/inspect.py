"""``hddrl inspect``: what a run directory holds, with a hash per controller."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from worker.agents.architectures import architecture
from worker.engine.build import make_learners, params_sha256, restore_learners
from worker.run.rundir import RUN_FILE, load_checkpoint, load_run_config, milestones, read_json


def describe(run_dir: Path) -> dict[str, Any]:
    """Task, arch, steps, the milestone checkpoints' steps and every controller (level,
    trainable, parameter hash)."""
    cfg = load_run_config(run_dir)
    ckpt = load_checkpoint(run_dir)
    run = read_json(run_dir / RUN_FILE)
    arch = architecture(cfg.arch, cfg.task)
    learners = make_learners(cfg, arch, 1, 1)
    restore_learners(learners, ckpt, run_dir)
    controllers = []
    for spec in arch.levels:
        learner = learners[spec.level]
        for g, ctrl in enumerate(spec.controllers):
            controllers.append({
                "name": ctrl.name,
                "level": spec.level,
                "trainable": bool(learner.trainable[g]),
                "obs_dim": ctrl.obs_dim,
                "act_dim": ctrl.act_dim,
                "params_sha256": params_sha256(learner, g),
            })
    return {
        "task": cfg.task,
        "arch": cfg.arch,
        "label": arch.label,
        "steps": int(ckpt["physics_steps"]),
        "total_steps": cfg.total_steps,
        "finished": bool(run.get("finished")),
        "iteration": int(ckpt["iteration"]),
        "llc_source": ckpt.get("llc_source"),
        "milestones": milestones(run_dir),
        "controllers": controllers,
    }
