"""The scene of a replay shared by the video and the 3D viewer: the terrain around the
episode, cropped from the height field its seed rebuilds."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from worker.render.spec import VideoError

if TYPE_CHECKING:
    pass


@dataclass(frozen=True)
class Patch:
    """The cropped height field: data in the field's units ([0, 1] x ELEVATION_Z) on a
    regular (rows, cols) grid with corners (x0, y0) .. (x1, y1)."""

    data: npt.NDArray[np.float32]
    x0: float
    x1: float
    y0: float
    y1: float
    z_offset: float

    def heights(self) -> npt.NDArray[np.float64]:
        from worker.sim import terrain as T

        out: npt.NDArray[np.float64] = self.data.astype(np.float64) * T.ELEVATION_Z \
            + self.z_offset
        return out

    def ground(self, x: npt.ArrayLike, y: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Surface height at (x, y), bilinear (clamped to the patch)."""
        from scipy import ndimage

        nr, nc = self.data.shape
        x, y = np.atleast_1d(x), np.atleast_1d(y)
        c = (np.asarray(x, dtype=np.float64) - self.x0) / max(self.x1 - self.x0, 1e-9) * (nc - 1)
        r = (np.asarray(y, dtype=np.float64) - self.y0) / max(self.y1 - self.y0, 1e-9) * (nr - 1)
        out: npt.NDArray[np.float64] = ndimage.map_coordinates(
            self.heights(), [np.clip(r, 0, nr - 1), np.clip(c, 0, nc - 1)], order=1)
        return out


def crop(grid: npt.NDArray[np.float32], z_offset: float, xy: npt.NDArray[np.float64],
         margin: float, max_side: int) -> Patch:
    """The height field (NROW x NCOL, the env's) over the bounding box of ``xy`` plus
    ``margin``; a regular subgrid (every ``stride``-th vertex) when larger than ``max_side``."""
    from worker.sim import terrain as T

    lo = xy.min(axis=0) - margin
    hi = xy.max(axis=0) + margin

    def index(v: float, half: float, n: int) -> int:
        return int(np.clip(math.floor((v + half) / (2 * half) * (n - 1)), 0, n - 1))

    c0, c1 = index(lo[0], T.SIZE_X, T.NCOL), index(hi[0], T.SIZE_X, T.NCOL) + 1
    r0, r1 = index(lo[1], T.SIZE_Y, T.NROW), index(hi[1], T.SIZE_Y, T.NROW) + 1
    c1, r1 = min(c1, T.NCOL - 1), min(r1, T.NROW - 1)
    stride = max(1, math.ceil(max(c1 - c0, r1 - r0) / (max_side - 1)))
    # A height field is regular: the last vertex is on the stride, not clamped to c1.
    cols = np.arange(c0, c1 + 1, stride)
    rows = np.arange(r0, r1 + 1, stride)
    if cols.size < 2 or rows.size < 2:
        raise VideoError("the episode's path leaves no terrain to draw")

    def world_x(c: int) -> float:
        return -T.SIZE_X + 2 * T.SIZE_X * c / (T.NCOL - 1)

    def world_y(r: int) -> float:
        return -T.SIZE_Y + 2 * T.SIZE_Y * r / (T.NROW - 1)

    data = np.ascontiguousarray(grid[np.ix_(rows, cols)], dtype=np.float32)
    return Patch(data=data, x0=world_x(int(cols[0])), x1=world_x(int(cols[-1])),
                 y0=world_y(int(rows[0])), y1=world_y(int(rows[-1])), z_offset=z_offset)
