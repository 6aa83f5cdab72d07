"""Real episodes for the video tests: random actions in the real env, saved with the
engine's replay writer (the recorder of bench/render.py, one implementation)."""

from bench.render import record

__all__ = ["record"]
