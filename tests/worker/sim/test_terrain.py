"""Terrain generator: the fast path against the literal reference (spec section 2)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from worker.sim import terrain

X = np.linspace(-terrain.SIZE_X, terrain.SIZE_X, terrain.NCOL)
Y = np.linspace(-terrain.SIZE_Y, terrain.SIZE_Y, terrain.NROW)


def region(half_x: float, half_y: float) -> tuple[np.ndarray, np.ndarray]:
    """Row and column masks of the grid points with |x| <= half_x and |y| <= half_y."""
    return np.abs(Y) <= half_y, np.abs(X) <= half_x


def rng(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


@pytest.fixture(scope="module", params=[(0.8, 11), (0.6, 3)], ids=["s0.8", "s0.6"])
def reference_case(request: pytest.FixtureRequest) -> tuple[float, int, np.ndarray]:
    """(smoothness, seed, reference heights): the slow algorithm, run once per case."""
    s, seed = request.param
    return s, seed, terrain.reference_heights(rng(seed), s)


# ------------------------------------------------------------------ fast vs reference
def test_fast_matches_reference(reference_case: tuple[float, int, np.ndarray]) -> None:
    s, seed, ref = reference_case
    assert ref.shape == (terrain.NROW, terrain.NCOL)
    fast = terrain.fast_heights(rng(seed), s)
    assert fast.shape == ref.shape
    rows, cols = region(100.0, 30.0)
    assert np.abs(fast - ref)[np.ix_(rows, cols)].max() < 1e-6
    # In fact it matches on the whole map, edges included.
    assert np.abs(fast - ref).max() < 1e-9


def test_sampler_matches_reference(reference_case: tuple[float, int, np.ndarray]) -> None:
    s, seed, ref = reference_case
    data, offset = terrain.TerrainSampler().sample(rng(seed), s)
    assert data.dtype == np.float32 and data.shape == (terrain.NROW * terrain.NCOL,)
    surface = (
        data.reshape(terrain.NROW, terrain.NCOL).astype(np.float64) * terrain.ELEVATION_Z + offset
    )
    assert np.abs(surface - ref).max() < 1e-6


def test_reference_properties(reference_case: tuple[float, int, np.ndarray]) -> None:
    s, _, ref = reference_case
    assert ref[terrain.PEAK_ROWS, terrain.PEAK_COLS].max() == 0.0
    assert ref.max() - ref.min() <= (1.0 - s) * 2.4


# ------------------------------------------------------------------ draws
def test_coarse_grid_is_prefix_of_full_draw() -> None:
    full = rng(7).uniform(0.3, 1.0, size=(terrain.COARSE_RES, terrain.COARSE_RES))
    part = terrain.coarse_grid(rng(7), 0.3)
    assert part.shape == (terrain.COARSE_ROWS, terrain.COARSE_RES)
    np.testing.assert_array_equal(part, full[: terrain.COARSE_ROWS])


def test_same_seed_same_terrain_and_rng_advances() -> None:
    g = rng(1)
    a = terrain.fast_heights(g, 0.7)
    b = terrain.fast_heights(g, 0.7)
    np.testing.assert_array_equal(a, terrain.fast_heights(rng(1), 0.7))
    assert not np.array_equal(a, b)


# ------------------------------------------------------------------ statistics
@pytest.mark.parametrize(
    ("s", "std_range", "min_range", "max_range"),
    [
        (0.8, (0.04, 0.06), (-0.22, -0.10), (0.03, 0.16)),
        (0.6, (0.08, 0.12), (-0.43, -0.20), (0.05, 0.30)),
    ],
)
def test_statistics_near_origin(
    s: float,
    std_range: tuple[float, float],
    min_range: tuple[float, float],
    max_range: tuple[float, float],
) -> None:
    """Spec validation figures, |x|, |y| <= 10 m, mean over draws."""
    rows, cols = region(10.0, 10.0)
    stats = []
    for seed in range(8):
        h = terrain.fast_heights(rng(100 + seed), s)
        assert h[terrain.PEAK_ROWS, terrain.PEAK_COLS].max() == 0.0
        near = h[np.ix_(rows, cols)]
        stats.append((near.min(), near.max(), near.std()))
    lo, hi, std = np.mean(stats, axis=0)
    assert std_range[0] <= std <= std_range[1]
    assert min_range[0] <= lo <= min_range[1]
    assert max_range[0] <= hi <= max_range[1]


def test_centre_patch_is_smoothed() -> None:
    """The blurred block is smoother than raw terrain; its inner patch peaks at exactly 0."""
    h = terrain.fast_heights(rng(5), 0.6)
    assert h[terrain.PEAK_ROWS, terrain.PEAK_COLS].max() == 0.0
    blurred = h[terrain.BLUR_ROWS, terrain.BLUR_COLS]
    raw = h[189:211, 1489:1511]
    assert np.abs(np.diff(blurred, axis=1)).max() < np.abs(np.diff(raw, axis=1)).max()


def test_flat_is_exact_and_draws_nothing() -> None:
    g = rng(2)
    state = g.bit_generator.state
    np.testing.assert_array_equal(
        terrain.fast_heights(g, 1.0), np.zeros((terrain.NROW, terrain.NCOL))
    )
    data, offset = terrain.TerrainSampler().sample(g, 1.0)
    assert offset == 0.0 and not data.any()
    assert g.bit_generator.state == state


# ------------------------------------------------------------------ hfield conversion
@pytest.mark.parametrize("s", [0.0, 0.6, 0.95])
def test_heights_to_hfield_round_trip(s: float) -> None:
    h = terrain.fast_heights(rng(9), s)
    data, offset = terrain.heights_to_hfield(h)
    assert data.dtype == np.float32 and data.shape == (terrain.NROW * terrain.NCOL,)
    assert data.min() == 0.0 and data.max() <= 1.0
    assert offset == h.min()
    surface = (
        data.reshape(terrain.NROW, terrain.NCOL).astype(np.float64) * terrain.ELEVATION_Z + offset
    )
    assert np.abs(surface - h).max() < 1e-6
    # Row-major: row index along y, column index along x.
    assert data[terrain.NCOL * 200 + 1500] == np.float32(
        (h[200, 1500] - offset) / terrain.ELEVATION_Z
    )


def test_heights_to_hfield_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match="span"):
        terrain.heights_to_hfield(np.array([[0.0, terrain.ELEVATION_Z + 0.01]]))
    with pytest.raises(ValueError, match="finite"):
        terrain.heights_to_hfield(np.array([[0.0, math.nan]]))


def test_sampler_matches_heights_to_hfield_and_reuses_buffer() -> None:
    sampler = terrain.TerrainSampler()
    for s in (0.0, 0.6):
        data, offset = sampler.sample(rng(4), s)
        ref_data, ref_offset = terrain.heights_to_hfield(terrain.fast_heights(rng(4), s))
        assert data.min() == 0.0 and data.max() <= 1.0
        assert abs(offset - ref_offset) < 1e-6
        assert np.abs(data - ref_data).max() < 1e-6
    again, _ = sampler.sample(rng(5), 0.6)
    assert again is data


def test_sampler_out_argument() -> None:
    out = np.full(terrain.NROW * terrain.NCOL, -1.0, dtype=np.float32)
    data, offset = terrain.TerrainSampler().sample(rng(6), 0.7, out=out)
    assert data is out
    ref, ref_offset = terrain.TerrainSampler().sample(rng(6), 0.7)
    np.testing.assert_array_equal(out, ref)
    assert offset == ref_offset
    with pytest.raises(ValueError, match="out"):
        wrong_dtype = np.zeros(terrain.NROW * terrain.NCOL)
        terrain.TerrainSampler().sample(rng(6), 0.7, out=wrong_dtype)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="out"):
        terrain.TerrainSampler().sample(
            rng(6), 0.7, out=np.zeros(2 * terrain.NROW * terrain.NCOL, np.float32)[::2]
        )


# ------------------------------------------------------------------ validation
@pytest.mark.parametrize("good", [0, 0.0, 0.5, 1, 1.0, np.float32(0.25), np.int64(1)])
def test_validate_smoothness_accepts(good: float) -> None:
    assert terrain.validate_smoothness(good) == float(good)
    assert type(terrain.validate_smoothness(good)) is float


@pytest.mark.parametrize(
    "bad", [-0.01, 1.0001, math.nan, math.inf, -math.inf, "0.5", None, True, [0.5], 1j]
)
def test_validate_smoothness_rejects(bad: object) -> None:
    with pytest.raises(ValueError, match=r"smoothness must be in \[0, 1\], got"):
        terrain.validate_smoothness(bad)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="smoothness"):
        terrain.fast_heights(rng(0), bad)  # type: ignore[arg-type]
