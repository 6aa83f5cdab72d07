"""Why a worker cannot go on with a job: one root, :class:`WorkerError`."""

from __future__ import annotations


class WorkerError(Exception):
    """The worker cannot go on with this job."""


class LeaseLostError(WorkerError):
    """The service gave this job to another attempt (or ended it)."""


class RefusedError(WorkerError):
    """The service refused a request (4xx): sending it again would not help."""


class TransientError(WorkerError):
    """Something that may work on another attempt (e.g. an artifact replaced mid-download)."""


class StoppedError(WorkerError):
    """The worker is shutting down."""
