"""One browser's playback: the Playback controls and the clock they drive.

The clock counts frames, fractionally while playing, at the episode's real time times the
chosen speed; the person's Play, Step, Speed, Follow, Loop and Ghosts are read from here.
"""

from __future__ import annotations

import time
from enum import Enum
from typing import Final

import viser

SPEEDS: Final = {"0.25x": 0.25, "0.5x": 0.5, "1x": 1.0, "2x": 2.0, "4x": 4.0}


class AtEnd(Enum):
    """What the clock does when it reaches the last frame."""

    NEXT = "next"
    """Stop here; a newer live episode is waiting to be shown."""
    LOOP = "loop"
    STOP = "stop"


class Playback:
    """The Playback folder of one browser's GUI and its clock."""

    def __init__(self, gui: viser.GuiApi) -> None:
        with gui.add_folder("Playback"):
            self.play_btn = gui.add_button("Play", icon=viser.Icon.PLAYER_PLAY)
            self.slider = gui.add_slider("Step", min=0, max=1, step=1, initial_value=0)
            self.speed_dd = gui.add_dropdown("Speed", options=tuple(SPEEDS), initial_value="1x")
            self.follow_cb = gui.add_checkbox("Follow camera", initial_value=True)
            self.loop_cb = gui.add_checkbox("Loop", initial_value=False)
            self.ghost_cb = gui.add_checkbox("Ghosts", initial_value=False,
                                             hint="Side by side: draw the robots see-through")
        self.clock = 0.0
        """Playback position in frames (fractional while playing)."""
        self.playing = False
        self.last_tick = time.monotonic()

    def set_playing(self, playing: bool) -> None:
        self.playing = playing
        self.last_tick = time.monotonic()
        self.play_btn.label = "Pause" if playing else "Play"
        self.play_btn.icon = viser.Icon.PLAYER_PAUSE if playing else viser.Icon.PLAYER_PLAY

    def start(self, frame: int, frames: int, play: bool) -> None:
        """A new episode on the clock, at ``frame``; playing if asked and not at its end."""
        self.slider.max = max(1, frames - 1)
        self.clock = float(frame)
        self.set_playing(play and frame < frames - 1)

    def toggle(self, frame: int, frames: int) -> None:
        """Play or pause; Play on the last frame plays again from the start."""
        if not self.playing and frame >= frames - 1:
            self.clock = 0.0
        self.set_playing(not self.playing)

    def elapsed(self, now: float) -> float:
        """Seconds since the last tick (this one included)."""
        elapsed, self.last_tick = now - self.last_tick, now
        return elapsed

    def advance(self, elapsed: float, dt: float) -> None:
        """Move the clock by ``elapsed`` seconds of an episode of ``dt`` seconds a frame."""
        self.clock += elapsed * SPEEDS.get(self.speed_dd.value, 1.0) / dt

    def at_end(self, frames: int, next_waiting: bool, live: bool) -> AtEnd:
        """Past the last frame: stop for the next live episode, loop, or stop."""
        if live and next_waiting:
            self.clock = float(frames - 1)
            self.set_playing(False)
            return AtEnd.NEXT
        if self.loop_cb.value and not live:
            self.clock = 0.0
            return AtEnd.LOOP
        self.clock = float(frames - 1)
        self.set_playing(False)
        return AtEnd.STOP
