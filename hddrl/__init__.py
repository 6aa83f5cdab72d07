"""The ``hddrl`` command line: the engine's commands (``worker.cli``) and the service's
(``backend.commands``) in one entry point."""
