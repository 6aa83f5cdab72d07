"""Host names the service and the viewer answer to (DNS-rebinding defence), in one place."""

from __future__ import annotations

from typing import Final

LOOPBACK_NAMES: Final = frozenset({"localhost", "127.0.0.1", "::1"})


def host_name(value: str) -> str:
    """The name part of a Host header: ``[::1]:8000`` -> ``::1``, ``Example:80`` -> ``example``."""
    value = value.strip().lower()
    if value.startswith("["):
        return value[1:value.find("]")] if "]" in value else value
    return value.rsplit(":", 1)[0] if value.count(":") == 1 else value
