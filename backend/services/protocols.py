"""Evaluation protocols: what a comparison cell pools is evaluations of one protocol.

A protocol is everything about an evaluation that changes its numbers except the policy:
episodes per terrain, the terrains, sampled or deterministic actions, the condition with all
its parameters, and own or paired draws. (The checkpoint is chosen apart: the final one or
the one nearest a common budget.) The paper's protocol is 100 sampled episodes on each of
1.0 / 0.8 / 0.6, nominal, each run its own draws.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Final


@dataclass(frozen=True)
class Protocol:
    episodes: int
    terrains: tuple[str, ...]
    """Smoothness keys, highest first ("1.0", "0.8", "0.6")."""
    deterministic: bool
    condition: tuple[tuple[str, Any], ...]
    """("name", ...) first, then the condition's parameters by name."""
    draws: str
    """``run`` (each run its own) or ``paired`` (one seed for all)."""

    @property
    def condition_name(self) -> str:
        return str(self.condition[0][1])

    @property
    def key(self) -> str:
        """A stable name for the API (``protocol=``)."""
        return json.dumps([self.episodes, list(self.terrains), self.deterministic,
                           [list(c) for c in self.condition], self.draws],
                          separators=(",", ":"))

    @property
    def label(self) -> str:
        """ "100 sampled episodes on 1.0 / 0.8 / 0.6, nominal, own draws"."""
        params = ", ".join(f"{k} {v}" for k, v in self.condition[1:])
        cond = self.condition_name + (f" ({params})" if params else "")
        how = "deterministic" if self.deterministic else "sampled"
        draws = "paired draws" if self.draws == "paired" else "own draws"
        return (f"{self.episodes} {how} episodes on {' / '.join(self.terrains)}, {cond}, "
                f"{draws}")

    @property
    def paper(self) -> bool:
        return self == PAPER


def _terrain(value: Any) -> str:
    return str(float(value))


def protocol_of(config: Mapping[str, Any] | None) -> Protocol:
    """The protocol an evaluation's stored config ran (older ones: nominal, own draws)."""
    cfg = config or {}
    cond = cfg.get("condition")
    if isinstance(cond, dict):
        name = str(cond.get("name", "nominal"))
        params = tuple(sorted((str(k), v) for k, v in cond.items() if k != "name"))
    else:
        name, params = "nominal", ()
    terrains = tuple(sorted({_terrain(x) for x in cfg.get("smoothness") or []}, key=float,
                            reverse=True))
    return Protocol(episodes=int(cfg.get("episodes") or 0), terrains=terrains,
                    deterministic=bool(cfg.get("deterministic", False)),
                    condition=(("name", name), *params),
                    draws="paired" if cfg.get("draws") == "paired" else "run")


PAPER: Final = Protocol(100, ("1.0", "0.8", "0.6"), False, (("name", "nominal"),), "run")


def parse_key(key: str) -> Protocol:
    """The protocol a ``key`` names (ValueError if it names none)."""
    try:
        episodes, terrains, det, cond, draws = json.loads(key)
        return Protocol(int(episodes), tuple(str(t) for t in terrains), bool(det),
                        tuple((str(k), v) for k, v in cond), str(draws))
    except (ValueError, TypeError) as exc:
        raise ValueError(f"not a protocol key: {key[:80]!r}") from exc
