"""The viewer's address: what a browser asks to see."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any
from urllib.parse import parse_qs

if TYPE_CHECKING:
    pass


@dataclass(frozen=True)
class Query:
    """What the viewer URL asks for: ``?replay=`` or ``?run=&evaluation=&terrain=&episode=``,
    ``live=1`` to follow a training run, ``?watch=`` for runs side by side on one draw,
    ``frame=`` and ``play=0`` to start elsewhere."""

    replay: int | None = None
    watch: int | None = None
    run: int | None = None
    evaluation: int | None = None
    terrain: float | None = None
    episode: int | None = None
    live: bool = False
    frame: int = 0
    play: bool = True

    @classmethod
    def parse(cls, search: str) -> Query:
        raw = {k: v[-1] for k, v in parse_qs(search.lstrip("?")).items() if v}

        def num(key: str, kind: type[int] | type[float]) -> Any:
            try:
                return kind(raw[key]) if key in raw else None
            except ValueError:
                return None

        return cls(replay=num("replay", int), watch=num("watch", int), run=num("run", int),
                   evaluation=num("evaluation", int), terrain=num("terrain", float),
                   episode=num("episode", int), live=raw.get("live") in ("1", "true"),
                   frame=max(0, num("frame", int) or 0), play=raw.get("play") not in ("0", "false"))
