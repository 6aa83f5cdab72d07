"""Terrain colours by height, shared by the 3D viewer (``backend.viewer``) and the video
renderer (``worker.render``), so both read bumps of 0.1 m the same way (issue 15.4)."""

from __future__ import annotations

from typing import Final

import numpy as np
import numpy.typing as npt

SHADE_MIN_SPAN_M: Final = 0.05
"""Height span that uses the whole colour ramp at least: flatter patches stay one colour,
bumps of 0.1 m on a rougher patch still cover a good part of it."""
SHADE_STOPS: Final = np.array([[58, 92, 64], [122, 156, 92], [206, 196, 132], [246, 238, 214]],
                              dtype=np.float64)
"""Colour ramp from the lowest to the highest point of the drawn terrain (green to sand)."""


def height_colors(z: npt.ArrayLike) -> npt.NDArray[np.uint8]:
    """RGB per height on :data:`SHADE_STOPS`, stretched over the heights' own span."""
    h = np.asarray(z, dtype=np.float64)
    if h.size == 0:
        return np.zeros((0, 3), dtype=np.uint8)
    mid = 0.5 * (h.min() + h.max())
    span = max(float(np.ptp(h)), SHADE_MIN_SPAN_M)
    t = np.clip(0.5 + (h - mid) / span, 0.0, 1.0) * (len(SHADE_STOPS) - 1)
    k = np.minimum(t.astype(np.int64), len(SHADE_STOPS) - 2)
    w = (t - k)[..., None]
    rgb = SHADE_STOPS[k] * (1 - w) + SHADE_STOPS[k + 1] * w
    out: npt.NDArray[np.uint8] = np.round(rgb).astype(np.uint8).reshape(*h.shape, 3)
    return out
