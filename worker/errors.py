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


class EvaluationStopped(RuntimeError):  # noqa: N818  (a request, not a fault)
    """The evaluation was asked to stop (cancelled, or its worker shuts down) before its last
    episode; nothing of it is kept."""

    def __init__(self, done: int, total: int) -> None:
        super().__init__(f"evaluation stopped after {done} of {total} episodes")
        self.done, self.total = done, total
