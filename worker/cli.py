"""The ``hddrl`` command line.

``train``, ``evaluate`` and ``inspect`` run the engine locally; ``worker`` runs a job loop
against a service, ``ray-workers`` runs N of them on a Ray cluster; ``up`` and ``serve`` start
the service (imported lazily, so a compute machine needs no web stack nor Ray). Bad input
exits with status 2 and one line.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

from worker.agents.architectures import ARCH_CODES
from worker.config import ConfigError, EvalConfig, TrainConfig

EXIT_USAGE = 2


class CliError(Exception):
    """A user error: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise CliError(f"{self.prog}: {message}")


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if v <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {v}")
    return v


def _nonneg_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer >= 0, got {text!r}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"expected an integer >= 0, got {v}")
    return v


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="hddrl", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    t = sub.add_parser("train", help="train one architecture on one task")
    t.add_argument("--task", type=int, required=True, choices=(1, 2, 3))
    t.add_argument("--arch", required=True, choices=ARCH_CODES)
    seeds = t.add_mutually_exclusive_group()
    seeds.add_argument("--seed", type=_nonneg_int, default=0)
    seeds.add_argument("--seeds", type=_nonneg_int, nargs="+", default=None,
                       help="train these seeds together as one pack: --out DIR holds "
                            "DIR/seed-<k>/, each a normal run directory")
    t.add_argument("--steps", type=_positive_int, default=None,
                   help="physics steps (default 40M flat, 40M x 5/6 hierarchical)")
    t.add_argument("--out", type=Path, required=True, help="run directory (resumes if present)")
    t.add_argument("--llc-from", type=Path, default=None,
                   help="finished Task-1 run of the same architecture to take the low level from")
    t.add_argument("--init-from", type=Path, default=None)
    t.add_argument("--batch-size", type=_positive_int, default=None)
    t.add_argument("--minibatch-size", type=_positive_int, default=None)
    t.add_argument("--epochs", type=_positive_int, default=None)
    t.add_argument("--n-envs", type=_positive_int, default=None)
    t.add_argument("--lr", type=_number, default=None)
    t.add_argument("--smoothness", type=_number, default=None)
    t.add_argument("--env-workers", type=_positive_int, default=None,
                   help="processes stepping the environments (default 1: in this process)")
    t.add_argument("--env-threads", type=_positive_int, default=None,
                   help="threads stepping the environments (default: one per CPU)")
    t.add_argument("--backend", choices=("mujoco", "warp"), default=None,
                   help="simulation: mujoco (C MuJoCo, default) or warp (MuJoCo Warp, the "
                        "warp extra; all envs of the pack in one batched simulation)")
    t.add_argument("--device", default=None,
                   help="warp backend: cpu (default), cuda or cuda:N")
    t.add_argument("--bootstrap-timeouts", action="store_true")
    t.add_argument("--no-progress", action="store_true")

    e = sub.add_parser("evaluate", help="evaluate a run on several terrains")
    e.add_argument("run_dir", type=Path)
    e.add_argument("--episodes", type=_positive_int, default=100)
    e.add_argument("--smoothness", type=_number, nargs="+", default=[1.0, 0.8, 0.6])
    e.add_argument("--deterministic", action="store_true")
    e.add_argument("--seed", type=_nonneg_int, default=None,
                   help="draws of terrains, starts and targets (default: derived from the run, "
                        "so every run faces its own draws; give one value to several runs to "
                        "evaluate them on the same draws)")
    e.add_argument("--n-envs", type=_positive_int, default=10)
    e.add_argument("--out", type=Path, required=True, help="result JSON file")
    e.add_argument("--replays", type=Path, default=None,
                   help="directory for episode replays (default: next to --out)")
    e.add_argument("--no-replays", action="store_true")
    e.add_argument("--no-progress", action="store_true")

    i = sub.add_parser("inspect", help="describe a run directory")
    i.add_argument("run_dir", type=Path)
    i.add_argument("--json", action="store_true")

    w = sub.add_parser("worker", help="run jobs from a service")
    w.add_argument("--server", required=True)
    w.add_argument("--token-file", required=True)
    w.add_argument("--name", default=None)
    w.add_argument("--max-jobs", type=_positive_int, default=None)

    r = sub.add_parser("ray-workers", help="worker loops as actors on a Ray cluster")
    r.add_argument("--server", required=True)
    r.add_argument("--token-file", required=True)
    r.add_argument("--address", required=True,
                   help="local (start Ray here), auto, ray://HOST:PORT or HOST:PORT")
    r.add_argument("--num-workers", type=_positive_int, required=True)
    r.add_argument("--cpus-per-worker", type=_positive_int, default=1)

    for name, helptext in (("up", "service, dashboard, viewer and local workers"),
                           ("serve", "the API only")):
        s = sub.add_parser(name, help=helptext)
        s.add_argument("--host", default="127.0.0.1")
        s.add_argument("--port", type=_nonneg_int, default=8000)
        s.add_argument("--data-dir", default=None)
        if name == "up":
            s.add_argument("--workers", type=_nonneg_int, default=1)
    return p


def _train(args: argparse.Namespace) -> int:
    from worker.train import train

    overrides: dict[str, Any] = {
        k: v for k, v in {
            "batch_size": args.batch_size, "minibatch_size": args.minibatch_size,
            "epochs": args.epochs, "n_envs": args.n_envs, "lr": args.lr,
            "smoothness": args.smoothness, "env_workers": args.env_workers,
            "env_threads": args.env_threads, "backend": args.backend, "device": args.device,
        }.items() if v is not None
    }
    if args.bootstrap_timeouts:
        overrides["bootstrap_timeouts"] = True
    cfg = TrainConfig.from_dict({
        "task": args.task, "arch": args.arch, "seed": args.seed, "total_steps": args.steps,
        "llc_from": str(args.llc_from) if args.llc_from else None,
        "init_from": str(args.init_from) if args.init_from else None, **overrides,
    }).resolve()
    if args.seeds is not None:
        return _train_pack(cfg, args.seeds, args.out, not args.no_progress)
    if (args.out / "pack.json").exists():
        raise CliError(f"--out: {args.out} holds a pack; give its --seeds, or use another --out")
    result = train(cfg, args.out, progress=not args.no_progress)
    sys.stdout.write(json.dumps({"status": result.status, "steps": result.steps,
                                 "out": str(result.out_dir)}) + "\n")
    return 0


def _train_pack(cfg: TrainConfig, seeds: list[int], out: Path, progress: bool) -> int:
    """``--seeds``: one pack in ``out``, a run directory per seed; one JSON line per run."""
    import dataclasses

    from worker.config import pack_key
    from worker.rundir import PackInfo, read_pack, seed_dir, write_pack
    from worker.train import check_pack, train_pack

    if len(set(seeds)) != len(seeds):
        dups = sorted({s for s in seeds if seeds.count(s) > 1})
        raise CliError(f"--seeds: seed {', '.join(map(str, dups))} is given twice")
    if (out / "config.json").exists():
        raise CliError(f"--out: {out} holds a single run, not a pack; use another --out")
    configs = [dataclasses.replace(cfg, seed=s) for s in seeds]
    info = PackInfo(pack_key(cfg), tuple(seeds))
    stored = read_pack(out)
    if stored is not None:
        _check_same_pack(out, stored, info)
    dirs = [seed_dir(out, s) for s in seeds]
    check_pack(configs, dirs)  # refuses before anything is written
    write_pack(out, info)
    results = train_pack(configs, dirs, progress=progress)
    failed = 0
    for s, r in zip(seeds, results, strict=True):
        rec = {"seed": s, "status": r.status, "steps": r.steps, "out": str(r.out_dir)}
        if r.error is not None:
            rec["error"] = r.error
            failed += 1
        sys.stdout.write(json.dumps(rec) + "\n")
    return 1 if failed else 0


def _check_same_pack(out: Path, stored: Any, given: Any) -> None:
    """Resuming needs the same pack: same config (the budget may grow) and the same seeds."""
    def core(key: str) -> dict[str, Any]:
        data: dict[str, Any] = json.loads(key)
        data.pop("total_steps", None)
        data.pop("steps_rule", None)
        data.update({f"ppo.{k}": v for k, v in data.pop("ppo", {}).items()})
        return data

    if core(stored.key) != core(given.key):
        a, b = core(stored.key), core(given.key)
        diff = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
        raise CliError(f"--out: {out} holds a different pack (differs in {', '.join(diff)}); "
                       "use another --out")
    if sorted(stored.seeds) != sorted(given.seeds):
        raise CliError(
            f"--out: {out} holds the pack of seeds {' '.join(map(str, stored.seeds))}; give "
            "the same --seeds to resume it, or use another --out"
        )


def _evaluate(args: argparse.Namespace) -> int:
    from worker.evaluate import evaluate

    cfg = EvalConfig(episodes=args.episodes, smoothness=tuple(args.smoothness),
                     deterministic=args.deterministic, seed=args.seed, n_envs=args.n_envs,
                     record=not args.no_replays).resolve()
    out: Path = args.out
    if out.parent and not out.parent.exists():
        raise CliError(f"--out: directory {out.parent} does not exist")
    replays = args.replays or out.with_name(out.stem + "_replays")
    result = evaluate(args.run_dir, cfg, progress=not args.no_progress,
                      replay_dir=None if args.no_replays else replays)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(json.dumps(result, indent=2), encoding="utf-8")
    tmp.replace(out)
    summary = {s: {k: c[k] for k in ("episodes", "return_mean", "success_ratio")}
               for s, c in result["terrains"].items()}
    sys.stdout.write(json.dumps(summary) + "\n")
    return 0


def _inspect(args: argparse.Namespace) -> int:
    from worker.inspect_run import describe

    info = describe(args.run_dir)
    if args.json:
        sys.stdout.write(json.dumps(info, indent=2) + "\n")
    else:
        sys.stdout.write(f"task {info['task']}  arch {info['arch']}  steps {info['steps']}"
                         f"  finished {info['finished']}\n")
        for c in info["controllers"]:
            flag = "trainable" if c["trainable"] else "frozen"
            sys.stdout.write(f"  {c['name']:<24} {c['level']:<5} {flag:<9} "
                             f"{c['params_sha256'][:16]}\n")
    return 0


def _worker(args: argparse.Namespace) -> int:
    from worker.jobs import run_worker

    code: int = run_worker(args.server, args.token_file, name=args.name, max_jobs=args.max_jobs)
    return code


def _ray_workers(args: argparse.Namespace) -> int:
    try:
        from worker.ray_workers import run_ray_workers
    except ModuleNotFoundError as exc:
        if exc.name != "ray":
            raise
        raise CliError("ray-workers needs Ray: pip install 'hddrl[ray]'") from None
    return run_ray_workers(args.server, args.token_file, args.address, args.num_workers,
                           args.cpus_per_worker)


def _up(args: argparse.Namespace) -> int:
    from backend.cli import up

    return up(args.host, args.port, args.data_dir, args.workers)


def _serve(args: argparse.Namespace) -> int:
    from backend.cli import serve

    return serve(args.host, args.port, args.data_dir)


COMMANDS = {"train": _train, "evaluate": _evaluate, "inspect": _inspect, "worker": _worker,
            "ray-workers": _ray_workers, "up": _up, "serve": _serve}


def main(argv: Sequence[str] | None = None) -> int:
    from worker.errors import TrainingError

    try:
        args = build_parser().parse_args(argv)
        return int(COMMANDS[args.command](args))
    except (CliError, ConfigError, TrainingError) as exc:
        sys.stderr.write(f"error: {exc}\n")
        return EXIT_USAGE
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        return 130


if __name__ == "__main__":
    sys.exit(main())
