"""The engine's exceptions, each message a complete one-line explanation."""

from __future__ import annotations


class TrainingError(RuntimeError):
    """Training could not run; the message says why."""


class TrainingDiverged(TrainingError):  # noqa: N818  (public name of the contract)
    """A loss or a parameter became NaN or infinite; the last good checkpoint is kept."""


class CheckpointError(TrainingError):
    """A checkpoint is missing, unreadable, foreign or tampered with; it was not used."""


class ConfigError(ValueError):
    """A configuration value is invalid; the message names the field."""
