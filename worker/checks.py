"""Field checks of the engine's frozen configs: each raises :class:`ConfigError` naming the
field (the one place their wording lives)."""

from __future__ import annotations

import math

from worker.errors import ConfigError


def check_int(cfg: object, attr: str, lo: int, hi: int, name: str | None = None) -> None:
    v = getattr(cfg, attr)
    name = name or attr
    if isinstance(v, bool) or not isinstance(v, int):
        raise ConfigError(f"{name} must be an integer, got {v!r}")
    if not lo <= v <= hi:
        raise ConfigError(f"{name} must be in [{lo}, {hi}], got {v}")


def check_float(cfg: object, name: str, lo: float, hi: float, open_low: bool = False) -> None:
    v = getattr(cfg, name)
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
        raise ConfigError(f"{name} must be a finite number, got {v!r}")
    if v < lo or v > hi or (open_low and v == lo):
        bound = f"({lo}, {hi}]" if open_low else f"[{lo}, {hi}]"
        raise ConfigError(f"{name} must be in {bound}, got {v}")


def check_bools(cfg: object, names: tuple[str, ...]) -> None:
    for name in names:
        if not isinstance(getattr(cfg, name), bool):
            raise ConfigError(f"{name} must be true or false, got {getattr(cfg, name)!r}")
