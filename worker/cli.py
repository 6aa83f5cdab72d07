"""The engine's commands of the ``hddrl`` command line (assembled in ``hddrl.cli``).

``train``, ``evaluate`` and ``inspect`` run the engine locally; ``worker`` runs a job loop
against a service, ``ray-workers`` runs N of them on a Ray cluster. ``python -m worker.cli``
runs these alone (a compute machine needs no web stack nor Ray). ``hddrl train``'s config
flags are derived from :class:`TrainConfig` and :class:`PPOSettings`, their field docs the
help. Bad input exits with status 2 and one line.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import typing
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, Final, NoReturn

from worker.agents.architectures import ARCH_CODES
from worker.agents.ppo.settings import PPO_ALIASES, PPOSettings
from worker.config.catalog import field_docs
from worker.config.eval import EvalConfig
from worker.config.train import ROLLOUTS, TrainConfig
from worker.errors import ConfigError
from worker.sim.backends import BACKENDS

EXIT_USAGE: Final = 2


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


def nonneg_int(text: str) -> int:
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


TRAIN_FLAGS_FIXED: Final = frozenset(
    {"task", "arch", "seed", "total_steps", "llc_from", "init_from", "steps_rule", "ppo",
     "recurrent"})
"""Config fields without a derived flag: given by the flags written out below (``--steps``,
``--llc-from``, ...), chosen by the engine (``recurrent``) or recorded (``steps_rule``)."""
FLAG_NAMES: Final = {v: k for k, v in PPO_ALIASES.items()}
"""A field whose flag has another name: ``n_epochs`` is ``--epochs``."""
FLAG_CHOICES: Final[dict[str, tuple[str, ...]]] = {"backend": BACKENDS, "rollout": ROLLOUTS}
"""Fields whose value is one of a few words."""
_DEST: Final = "config__"


def _integer(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None


def config_flags() -> list[tuple[str, str, Any, Any, str]]:
    """``(flag, config key, annotation, default, help)`` of every derived ``train`` flag:
    the fields of TrainConfig and (flat) of PPOSettings, in declaration order."""
    out = []
    for cls, prefix in ((TrainConfig, ""), (PPOSettings, "ppo.")):
        hints = typing.get_type_hints(cls)
        docs = field_docs(cls)
        for f in dataclasses.fields(cls):
            if f.name in TRAIN_FLAGS_FIXED:
                continue
            key = FLAG_NAMES.get(f.name, f.name)
            default: Any = None
            if f.default is not dataclasses.MISSING:
                default = f.default
            elif f.default_factory is not dataclasses.MISSING:
                default = f.default_factory()
            shown = default if default is not None else "chosen by the engine"
            out.append((f"--{key.replace('_', '-')}", key, hints[f.name], default,
                        f"{docs.get(f.name, '')} ({prefix}{f.name}; default: {shown})"))
    return out


def _add_config_flag(parser: argparse.ArgumentParser, flag: str, key: str, hint: Any,
                     helptext: str) -> None:
    kinds = set(typing.get_args(hint)) - {type(None)} or {hint}
    common: dict[str, Any] = {"dest": _DEST + key, "default": None,
                              "help": helptext.replace("%", "%%")}
    if kinds == {bool}:
        parser.add_argument(flag, action=argparse.BooleanOptionalAction, **common)
    elif kinds == {int}:
        parser.add_argument(flag, type=_integer, metavar="N", **common)
    elif kinds <= {int, float}:
        parser.add_argument(flag, type=_number, metavar="X", **common)
    elif kinds == {str}:
        choices = FLAG_CHOICES.get(key)
        parser.add_argument(flag, choices=choices, metavar=None if choices else key.upper(),
                            **common)
    elif typing.get_origin(hint) is tuple:
        parser.add_argument(flag, type=_positive_int, nargs="+", metavar="N", **common)
    else:  # a new field of a type the command line cannot give: a clear message in the tests
        raise TypeError(f"{key}: no command-line form for {hint!r}")


def config_overrides(args: argparse.Namespace) -> dict[str, Any]:
    """The config keys given on the command line (flat form)."""
    return {k.removeprefix(_DEST): v for k, v in vars(args).items()
            if k.startswith(_DEST) and v is not None}


def build_parser() -> argparse.ArgumentParser:
    """The engine's commands alone (``python -m worker.cli``); ``hddrl.cli`` adds the
    service's."""
    p = new_parser(__doc__)
    add_commands(p.add_subparsers(dest="command", required=True, parser_class=_Parser))
    return p


def new_parser(description: str | None) -> argparse.ArgumentParser:
    """The top-level ``hddrl`` parser: its errors raise :class:`CliError` (one line, 2)."""
    return _Parser(prog="hddrl", description=description)


def add_commands(sub: Any) -> None:
    """Add the engine's commands to ``sub`` (an ``add_subparsers()`` result)."""
    t = sub.add_parser("train", help="train one architecture on one task")
    t.add_argument("--task", type=int, required=True, choices=(1, 2, 3))
    t.add_argument("--arch", required=True, choices=ARCH_CODES)
    seeds = t.add_mutually_exclusive_group()
    seeds.add_argument("--seed", type=nonneg_int, default=0)
    seeds.add_argument("--seeds", type=nonneg_int, nargs="+", default=None,
                       help="train these seeds together as one pack: --out DIR holds "
                            "DIR/seed-<k>/, each a normal run directory")
    t.add_argument("--steps", type=_positive_int, default=None,
                   help="physics steps (default 40M flat, 40M x 5/6 hierarchical)")
    t.add_argument("--out", type=Path, required=True, help="run directory (resumes if present)")
    t.add_argument("--llc-from", type=Path, default=None,
                   help="finished Task-1 run of the same architecture to take the low level from")
    t.add_argument("--init-from", type=Path, default=None,
                   help="finished Task-1 run of the same flat architecture whose networks "
                        "start a flat Task-3 run")
    t.add_argument("--no-progress", action="store_true")
    for flag, key, hint, _default, helptext in config_flags():
        _add_config_flag(t, flag, key, hint, helptext)

    e = sub.add_parser("evaluate", help="evaluate a run on several terrains")
    e.add_argument("run_dir", type=Path)
    e.add_argument("--episodes", type=_positive_int, default=100)
    e.add_argument("--smoothness", type=_number, nargs="+", default=[1.0, 0.8, 0.6])
    e.add_argument("--deterministic", action="store_true")
    e.add_argument("--seed", type=nonneg_int, default=None,
                   help="draws of terrains, starts and targets (default: derived from the run, "
                        "so every run faces its own draws; give one value to several runs to "
                        "evaluate them on the same draws)")
    e.add_argument("--n-envs", type=_positive_int, default=10)
    e.add_argument("--step", type=nonneg_int, default=None, metavar="N",
                   help="evaluate the checkpoint nearest N physics steps (the milestones "
                        "checkpoints/step-<N>.pt and the latest checkpoint; the one taken is "
                        "printed and recorded as 'step'); default: the latest checkpoint")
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



def _train(args: argparse.Namespace) -> int:
    from worker.engine.pack import train

    overrides = config_overrides(args)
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

    from worker.config.train import pack_key
    from worker.engine.pack import check_pack, train_pack
    from worker.run.rundir import CONFIG_FILE, PackInfo, read_pack, seed_dir, write_pack

    if len(set(seeds)) != len(seeds):
        dups = sorted({s for s in seeds if seeds.count(s) > 1})
        raise CliError(f"--seeds: seed {', '.join(map(str, dups))} is given twice")
    if (out / CONFIG_FILE).exists():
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
    from worker.engine.evaluate import evaluate
    from worker.run.rundir import checkpoint_at, milestones

    cfg = EvalConfig(episodes=args.episodes, smoothness=tuple(args.smoothness),
                     deterministic=args.deterministic, seed=args.seed, n_envs=args.n_envs,
                     record=not args.no_replays, step=args.step).resolve()
    out: Path = args.out
    if out.parent and not out.parent.exists():
        raise CliError(f"--out: directory {out.parent} does not exist")
    if args.step is not None:
        path, taken = checkpoint_at(args.run_dir, args.step)
        kept = milestones(args.run_dir)
        sys.stderr.write(
            f"--step {args.step}: evaluating {path.relative_to(args.run_dir).as_posix()} "
            f"({taken:,} physics steps); milestones here: "
            f"{', '.join(f'{m:,}' for m in kept) if kept else 'none (an older run directory)'}"
            "\n")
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
    from worker.engine.inspect import describe

    info = describe(args.run_dir)
    if args.json:
        sys.stdout.write(json.dumps(info, indent=2) + "\n")
    else:
        sys.stdout.write(f"task {info['task']}  arch {info['arch']}  steps {info['steps']}"
                         f"  finished {info['finished']}\n")
        kept = info["milestones"]
        sys.stdout.write(f"  milestones: {' '.join(map(str, kept)) if kept else 'none'}\n")
        for c in info["controllers"]:
            flag = "trainable" if c["trainable"] else "frozen"
            sys.stdout.write(f"  {c['name']:<24} {c['level']:<5} {flag:<9} "
                             f"{c['params_sha256'][:16]}\n")
    return 0


def _worker(args: argparse.Namespace) -> int:
    from worker.service.loop import run_worker

    code: int = run_worker(args.server, args.token_file, name=args.name, max_jobs=args.max_jobs)
    return code


def _ray_workers(args: argparse.Namespace) -> int:
    try:
        from worker.service.ray import run_ray_workers
    except ModuleNotFoundError as exc:
        if exc.name != "ray":
            raise
        raise CliError("ray-workers needs Ray: pip install 'hddrl[ray]'") from None
    return run_ray_workers(args.server, args.token_file, args.address, args.num_workers,
                           args.cpus_per_worker)


COMMANDS: Final[dict[str, Callable[[argparse.Namespace], int]]] = {
    "train": _train, "evaluate": _evaluate, "inspect": _inspect, "worker": _worker,
    "ray-workers": _ray_workers}


def main(argv: Sequence[str] | None = None,
         parser: Callable[[], argparse.ArgumentParser] = build_parser,
         commands: Mapping[str, Callable[[argparse.Namespace], int]] = COMMANDS) -> int:
    """Parse, run the command; user errors as one line and status 2."""
    from worker.errors import TrainingError

    try:
        args = parser().parse_args(argv)
        return int(commands[args.command](args))
    except (CliError, ConfigError, TrainingError) as exc:
        sys.stderr.write(f"error: {exc}\n")
        return EXIT_USAGE
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        return 130


if __name__ == "__main__":
    sys.exit(main())
