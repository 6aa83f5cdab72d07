"""Random height-field terrain (spec section 2), exact and fast.

The reference generator draws a 400x400 grid of uniform(s, 1) values, upsamples it x10
with a cubic spline (``scipy.ndimage.zoom``), subtracts the global minimum, keeps rows
0-399, box-blurs a 22x22 block at the centre and shifts the map so that the maximum of the
inner 8x8 patch is 0. It takes about 2 s. :func:`reference_heights` is that algorithm,
literally. :func:`fast_heights` and :class:`TerrainSampler` give the same heights (to
rounding) from the same RNG state in about 2 ms, because:

* the global-minimum subtraction is undone by the final shift, so it is skipped;
* output row ``r`` samples coarse row ``r * 399/3999 <= 39.9``, so only spline
  coefficients of coarse rows 0-41 are needed. The spline prefilter's influence decays as
  0.268**k, so prefiltering only the first :data:`COARSE_ROWS` coarse rows changes those
  coefficients by < 1e-14; only those rows are drawn (a numpy ``Generator`` yields the
  same values for the first K rows of a ``(400, 400)`` draw and for a ``(K, 400)`` draw);
* the spline is evaluated separably with the weights ``zoom`` itself uses: coordinate
  ``out * (399/3999)`` for the full 400 -> 4000 zoom (``grid_mode=False``), 4 cubic
  B-spline weights per output sample, coefficient indices mirrored at the edges (what
  ``mode="constant"`` does for in-range points; its prefilter is the mirror prefilter).

See docs/terrain.md.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from functools import lru_cache
from typing import Final

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage, signal, sparse

NROW: Final = 400
"""Height-field rows (along y)."""
NCOL: Final = 4000
"""Height-field columns (along x)."""
SIZE_X: Final = 400.0
"""Half-extent in x (m): the field spans 800 m."""
SIZE_Y: Final = 40.0
"""Half-extent in y (m): the field spans 80 m."""
BASE_Z: Final = 0.1
"""MuJoCo hfield base depth (m)."""
ELEVATION_Z: Final = 2.4
"""MuJoCo hfield elevation scale (m): the surface is ``data * ELEVATION_Z + z_offset``.

The spline interpolant of coarse values in [s, 1] spans at most ``(1 - s) * LAMBDA``
(LAMBDA ~ 2.399, the 2-D Lebesgue constant of the interpolation), and the blur and shift
cannot widen the span. 2.4 m therefore bounds the span for every smoothness in [0, 1]
(random draws at s = 0 span 1.51 +- 0.04 m, at most 1.65 m; docs/terrain.md), so the
data always stay in [0, 1]; float32 data still resolve ~1e-7 m.
"""

COARSE_RES: Final = 400
"""Side of the reference's coarse random grid (``bump_res``)."""
ZOOM: Final = 10
COARSE_ROWS: Final = 64
"""Coarse rows the fast path draws and prefilters (42 are read, 22 more for accuracy)."""
_USED_ROWS: Final = 42
"""Coarse rows whose spline coefficients the 400 output rows read (0-41)."""
_FULL_OUT: Final = COARSE_RES * ZOOM
"""Side of the reference's upsampled array (4000); its zoom factor is 399/3999."""

BLUR_ROWS: Final = slice(189, 211)
BLUR_COLS: Final = slice(1989, 2011)
"""The 22x22 centre block that is replaced by its 8x8 box blur."""
PEAK_ROWS: Final = slice(196, 204)
PEAK_COLS: Final = slice(1996, 2004)
"""The inner 8x8 patch whose maximum is shifted to exactly 0."""
_KERNEL: Final = np.full((8, 8), 1.0 / 64.0)


def validate_smoothness(smoothness: float) -> float:
    """Return ``smoothness`` as a float, or raise ValueError unless it is a number in [0, 1]."""
    if (
        isinstance(smoothness, bool)
        or not isinstance(smoothness, numbers.Real)
        or not math.isfinite(float(smoothness))
        or not 0.0 <= float(smoothness) <= 1.0
    ):
        raise ValueError(f"smoothness must be in [0, 1], got {smoothness!r}")
    return float(smoothness)


def _blur_and_peak(grid: NDArray[np.floating]) -> float:
    """Box-blur the centre block in place; return the maximum of the inner patch."""
    block = grid[BLUR_ROWS, BLUR_COLS]
    kernel = _KERNEL.astype(grid.dtype, copy=False)
    grid[BLUR_ROWS, BLUR_COLS] = signal.convolve2d(block, kernel, mode="same", boundary="symm")
    return float(grid[PEAK_ROWS, PEAK_COLS].max())


def reference_heights(rng: np.random.Generator, smoothness: float) -> NDArray[np.float64]:
    """The literal, slow (~2 s) reference algorithm: heights (m), float64, shape (400, 4000).

    It always draws the full 400x400 grid, also for s = 1 (which then gives zeros up to
    ~1e-15 of spline rounding).
    """
    s = validate_smoothness(smoothness)
    coarse = rng.uniform(s, 1.0, size=(COARSE_RES, COARSE_RES))
    upsampled = ndimage.zoom(coarse, ZOOM, order=3, mode="constant", prefilter=True)
    upsampled -= upsampled.min()
    heights: NDArray[np.float64] = upsampled[:NROW].copy()
    heights -= _blur_and_peak(heights)
    return heights


def coarse_grid(rng: np.random.Generator, smoothness: float) -> NDArray[np.float64]:
    """The draws of the fast path: the first :data:`COARSE_ROWS` rows of the reference grid.

    Shape (COARSE_ROWS, 400), the same values as ``rng.uniform(s, 1, size=(400, 400))[:K]``
    would give. It always draws (the s = 1 shortcut lives in the callers).
    """
    s = validate_smoothness(smoothness)
    return rng.uniform(s, 1.0, size=(COARSE_ROWS, COARSE_RES))


def _spline_weights(n_out: int) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """Coefficient indices and cubic B-spline weights, each (n_out, 4), of the first
    ``n_out`` samples of the 400 -> 4000 zoom, exactly as ``scipy.ndimage.zoom`` computes
    them (``grid_mode=False``, mirrored coefficient indices)."""
    step = np.divide(float(COARSE_RES - 1), float(_FULL_OUT - 1))
    cc = np.arange(n_out, dtype=np.float64) * step
    floor = np.floor(cc)
    t = cc - floor
    u = 1.0 - t
    weights = np.stack(
        [u**3 / 6.0, 2.0 / 3.0 - t**2 + t**3 / 2.0, 2.0 / 3.0 - u**2 + u**3 / 2.0, t**3 / 6.0],
        axis=1,
    )
    idx = floor.astype(np.intp)[:, None] - 1 + np.arange(4)
    idx = np.abs(idx)  # mirror at 0
    last = COARSE_RES - 1
    idx = np.where(idx > last, 2 * last - idx, idx)  # mirror at the far end
    return idx, weights


def _weight_matrix(n_out: int, n_in: int) -> sparse.csr_matrix:
    idx, weights = _spline_weights(n_out)
    rows = np.repeat(np.arange(n_out), 4)
    mat = sparse.coo_matrix((weights.ravel(), (rows, idx.ravel())), shape=(n_out, n_in))
    return mat.tocsr()  # duplicates (mirrored indices) are summed


@dataclass(frozen=True)
class _Weights:
    """Precomputed interpolation operators (built once per process)."""

    x: sparse.csr_matrix
    """(NCOL, 400): coefficients along x -> output columns."""
    y: NDArray[np.float64]
    """(NROW, 42) dense: coefficient rows 0-41 -> output rows."""


@lru_cache(maxsize=1)
def _weights() -> _Weights:
    y = _weight_matrix(NROW, COARSE_RES).toarray()
    assert not y[:, _USED_ROWS:].any()
    y = np.ascontiguousarray(y[:, :_USED_ROWS])
    return _Weights(x=_weight_matrix(NCOL, COARSE_RES), y=y)


def _columns(coarse: NDArray[np.float64]) -> NDArray[np.float64]:
    """Spline coefficients of the coarse rows, interpolated along x: (42, NCOL)."""
    coef = ndimage.spline_filter(coarse, order=3, output=np.float64, mode="mirror")
    # (NCOL, 400) @ (400, 42) -> transpose: spline evaluated along x for rows 0-41.
    cols: NDArray[np.float64] = (_weights().x @ coef[:_USED_ROWS].T).T
    return cols


def fast_heights(rng: np.random.Generator, smoothness: float) -> NDArray[np.float64]:
    """Same heights as :func:`reference_heights` on the same RNG state, in ~2 ms.

    float64, shape (400, 4000), metres. s = 1 returns exact zeros without drawing.
    """
    s = validate_smoothness(smoothness)
    if s == 1.0:
        return np.zeros((NROW, NCOL))
    grid: NDArray[np.float64] = _weights().y @ _columns(coarse_grid(rng, s))
    grid -= _blur_and_peak(grid)
    return grid


def heights_to_hfield(heights: NDArray[np.floating]) -> tuple[NDArray[np.float32], float]:
    """Convert heights (m) to MuJoCo hfield data.

    Returns ``(data, z_offset)`` with ``z_offset = heights.min()`` and
    ``data = (heights - z_offset) / ELEVATION_Z`` flattened row-major as float32 in [0, 1],
    so that the surface is ``data * ELEVATION_Z + z_offset`` (the floor geom's z is
    ``z_offset``). Raises ValueError if the heights are not finite or span more than
    ELEVATION_Z.
    """
    h = np.asarray(heights, dtype=np.float64)
    if h.size == 0 or not np.isfinite(h).all():
        raise ValueError("heights must be a non-empty array of finite values")
    z_offset = float(h.min())
    span = float(h.max()) - z_offset
    if span > ELEVATION_Z:
        raise ValueError(f"heights span {span:.4f} m, more than ELEVATION_Z = {ELEVATION_Z} m")
    data = ((h - z_offset) / ELEVATION_Z).astype(np.float32).reshape(-1)
    return data, z_offset


class TerrainSampler:
    """Draws terrains straight into reusable float32 hfield buffers (~2 ms per draw).

    Equivalent to ``heights_to_hfield(fast_heights(rng, s))`` up to float32 rounding
    (~1e-7 m). The returned array is the sampler's own buffer (unless ``out`` is given):
    it is overwritten by the next call.
    """

    def __init__(self) -> None:
        w = _weights()
        self._wy = (w.y / ELEVATION_Z).astype(np.float32)  # output already in data units
        self._cols = np.empty((_USED_ROWS, NCOL), dtype=np.float32)
        self._data = np.empty(NROW * NCOL, dtype=np.float32)

    def sample(
        self,
        rng: np.random.Generator,
        smoothness: float,
        out: NDArray[np.float32] | None = None,
    ) -> tuple[NDArray[np.float32], float]:
        """Draw a terrain: ``(data, z_offset)`` as :func:`heights_to_hfield` defines them.

        ``data`` is float32, flat, length 400*4000, row-major, in [0, 1]. ``out`` (optional,
        e.g. the model's ``hfield_data`` slice: contiguous float32 of that length) receives
        the data instead of the internal buffer. s = 1 gives zeros and offset 0 without
        drawing from ``rng``.
        """
        s = validate_smoothness(smoothness)
        data = self._data if out is None else out
        if (
            data.dtype != np.float32
            or data.shape != (NROW * NCOL,)
            or not data.flags.c_contiguous
            or not data.flags.writeable
        ):
            raise ValueError(f"out must be a writeable contiguous float32 array of {NROW * NCOL}")
        if s == 1.0:
            data.fill(0.0)
            return data, 0.0
        grid = data.reshape(NROW, NCOL)  # a view: `data` is contiguous
        self._cols[...] = _columns(coarse_grid(rng, s))
        np.matmul(self._wy, self._cols, out=grid)
        peak = _blur_and_peak(grid)
        low = float(grid.min())
        high = float(grid.max())
        if (high - low) > 1.0:
            raise ValueError(
                f"terrain spans {(high - low) * ELEVATION_Z:.4f} m, more than ELEVATION_Z"
            )
        np.subtract(grid, np.float32(low), out=grid)
        return data, (low - peak) * ELEVATION_Z
