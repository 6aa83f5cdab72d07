"""MuJoCo Warp backend: all envs of a pack are worlds of one batched simulation.

:class:`WarpVectorEnv` has the interface of :mod:`worker.sim.vector` (``reset``, ``qpos``,
``step`` -> :class:`~worker.sim.vector.StepBatch`, ``close``). The 5 substeps of every
world run as one batched ``mujoco_warp.step`` (captured as a CUDA graph on NVIDIA GPUs);
observations, reward terms, power, terminations, the high-level window and the Task-3
subgoals are computed for all worlds at once, as torch ops on the simulation's device over
the Warp arrays shared zero-copy (:mod:`worker.sim.task_batch`): :meth:`step_tensors` keeps
everything there, :meth:`step` brings the batch to the host in one copy. Episode starts
draw from per-world RNG streams with the C env's own functions, so a seed gives the same
terrain, start state and target as the C backend.

Known differences from C MuJoCo (docs/warp.md):

* float32 physics, solver tolerance floored at 1e-6 (C: 1e-8);
* at most 4 contacts per height-field pair (C: up to 50), so trajectories split from C
  after the first multi-prism contact; agreement is statistical, not per trajectory;
* mujoco-warp 4.0.0 places height-field contacts 1.5 x margin too deep. The Warp copy of
  the model therefore has margin 0 on the robot-floor contacts and the floor raised by
  that margin, which is equivalent (a contact's force depends on distance - margin). A
  check (:func:`hfield_margin_check`) measures the offset at start-up and stops with
  :class:`HfieldMarginFixed` once an upgraded mujoco-warp no longer has it.

Per-world terrain: a height field's data is one array shared by all worlds, so the Warp
model holds one height-field slot per world (6.4 MB each; one for flat ground) and each
world's floor geom points at its own slot (``geom_dataid`` batched per world). World-body
geom poses are only computed by ``make_data``, so the per-world floor offset is written
into ``geom_xpos`` directly.

Why one module: one class whose Warp arrays, RNG streams and captured graph are one
state; its task logic already lives in :mod:`worker.sim.task_batch`.
"""

from __future__ import annotations

import copy
import functools
import importlib
import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, ClassVar, Final

import mujoco
import numpy as np
import numpy.typing as npt
import torch as th
from gymnasium.utils import seeding

from worker.sim import constants as C
from worker.sim import model as M
from worker.sim import task_batch as TB
from worker.sim import terrain
from worker.sim.envs import AntTaskEnv, TaskConfig, initial_state
from worker.sim.vector import StepBatch

F64 = npt.NDArray[np.float64]
Tensor = th.Tensor

CACHE_ENV: Final = "HDDRL_WARP_CACHE"
"""Environment variable naming the Warp kernel cache folder."""
DEFAULT_CACHE: Final = Path.home() / ".cache" / "hddrl" / "warp"
TESTED_VERSIONS: Final = {"mujoco_warp": "4.0.0", "warp": "1.20.1"}
"""The versions this backend was tested with (the ``warp`` extra pins them)."""
MARGIN_BUG_FACTOR: Final = 1.5
"""mujoco-warp 4.0.0 reports height-field contact distances this many margins too deep."""

_OVERFLOW_NAMES: Final = {1: "NEFC (njmax)", 2: "NJMAX_NNZ (njmax)", 4: "BROADPHASE (nconmax)",
                          8: "NARROWPHASE (nconmax)", 16: "CCD (nconmax)", 128: "NVMAX"}
"""mujoco_warp.OverflowType bits that mean a buffer was too small (an error here)."""
_OVERFLOW_ERRORS: Final = sum(_OVERFLOW_NAMES)


class WarpError(RuntimeError):
    """The Warp backend cannot run as asked; the message says why."""


class WarpUnavailable(WarpError):  # noqa: N818  (public name of the contract)
    """mujoco-warp / warp-lang are not installed, or the device does not exist."""


class WarpOverflow(WarpError):  # noqa: N818
    """A contact or constraint buffer overflowed: results would be silently wrong."""


class HfieldMarginFixed(WarpError):  # noqa: N818
    """mujoco-warp no longer shows the height-field margin offset: remove the workaround."""


class CudaGraphError(WarpError):
    """Capturing (or checking) the CUDA graph of the substeps failed; the message says how
    to run without it (``WarpSettings(cuda_graph=False)``, ``--no-cuda-graph``)."""


@dataclass(frozen=True)
class WarpSettings:
    """How the Warp backend runs."""

    device: str = "cpu"
    """Warp device: ``cpu``, ``cuda`` or ``cuda:N``."""
    nconmax: int = 64
    """Contacts per world (13 robot geoms x at most 4 per height-field pair, plus walls)."""
    njmax: int = 288
    """Constraint rows per world (4 per pyramidal contact, plus joint limits)."""
    cuda_graph: bool = True
    """Capture the 5 substeps as one CUDA graph and replay it (CUDA devices only; False:
    launch the kernels one by one). A failed capture is an error, never a silent fallback."""
    kernel_cache: str | None = None
    """Kernel cache folder; default ``$HDDRL_WARP_CACHE`` or ~/.cache/hddrl/warp."""

    def __post_init__(self) -> None:
        dev = self.device
        if not isinstance(dev, str) or not (
            dev in ("cpu", "cuda") or (dev.startswith("cuda:") and dev[5:].isdigit())
        ):
            raise ValueError(f"device must be 'cpu', 'cuda' or 'cuda:N', got {dev!r}")
        for name in ("nconmax", "njmax"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"{name} must be a positive integer, got {v!r}")
        if not isinstance(self.cuda_graph, bool):
            raise ValueError(f"cuda_graph must be true or false, got {self.cuda_graph!r}")

    def cache_dir(self) -> Path:
        return Path(self.kernel_cache or os.environ.get(CACHE_ENV) or DEFAULT_CACHE)


def available() -> str | None:
    """None when the Warp backend can be imported, else why not (for skips and errors)."""
    try:
        importlib.import_module("mujoco_warp")
        importlib.import_module("warp")
    except ImportError as exc:
        return f"the warp extra is not installed (pip install -e '.[warp]'): {exc}"
    return None


@functools.cache
def _modules(cache_dir: str) -> tuple[Any, Any]:
    """(warp, mujoco_warp), with the kernel cache set before Warp initialises."""
    why = available()
    if why is not None:
        raise WarpUnavailable(why)
    wp = importlib.import_module("warp")
    wp.config.kernel_cache_dir = cache_dir
    wp.config.quiet = True
    mjw = importlib.import_module("mujoco_warp")
    wp.init()
    return wp, mjw


def warp_modules(settings: WarpSettings) -> tuple[Any, Any]:
    """(warp, mujoco_warp) for ``settings``; WarpUnavailable if missing or no such device."""
    wp, mjw = _modules(str(settings.cache_dir()))
    if settings.device.startswith("cuda") and not wp.is_cuda_available():
        raise WarpUnavailable(f"device {settings.device!r}: Warp finds no CUDA device "
                              f"(devices: {[str(d) for d in wp.get_devices()]})")
    return wp, mjw


# ------------------------------------------------------------------- margin workaround


def floor_margin(model: mujoco.MjModel) -> float:
    """The margin of every robot-floor contact (explicit pair or geom margins summed)."""
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, C.FLOOR_GEOM)
    pairs = {}
    for p in range(model.npair):
        g1, g2 = int(model.pair_geom1[p]), int(model.pair_geom2[p])
        if floor in (g1, g2):
            pairs[g1 + g2 - floor] = float(model.pair_margin[p])
    margins = set()
    for name in M.ROBOT_GEOMS:
        g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
        margins.add(pairs.get(g, float(model.geom_margin[floor] + model.geom_margin[g])))
    if len(margins) != 1:
        raise WarpError(f"robot-floor contacts have different margins {sorted(margins)}; "
                        "the height-field workaround needs one")
    return margins.pop()


def without_floor_margin(model: mujoco.MjModel) -> tuple[mujoco.MjModel, float]:
    """A copy of ``model`` with margin 0 on the robot-floor contacts, and the height (m)
    the floor must be raised by to keep the contacts where C MuJoCo has them."""
    margin = floor_margin(model)
    out = copy.copy(model)
    if margin == 0.0:
        return out, 0.0
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, C.FLOOR_GEOM)
    for name in (C.FLOOR_GEOM, *M.ROBOT_GEOMS):
        out.geom_margin[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)] = 0.0
    for p in range(model.npair):
        if floor in (int(model.pair_geom1[p]), int(model.pair_geom2[p])):
            out.pair_margin[p] = 0.0
    return out, margin


def classify_margin_offset(offset: float, margin: float, tol: float = 1e-3) -> None:
    """Raise unless ``offset`` (Warp minus C height-field contact distance, m) is the known
    mujoco-warp offset of -1.5 x margin that the workaround compensates."""
    if abs(offset - (-MARGIN_BUG_FACTOR * margin)) <= tol:
        return
    if abs(offset) <= tol:
        raise HfieldMarginFixed(
            f"mujoco-warp now places height-field contacts where C MuJoCo does (offset "
            f"{offset:+.4f} m at margin {margin} m): the margin workaround in "
            "worker/sim/warp_env.py would now make the robot float; remove it"
        )
    raise WarpError(f"unexpected height-field contact offset {offset:+.4f} m at margin "
                    f"{margin} m (expected {-MARGIN_BUG_FACTOR * margin:+.4f}); check the "
                    "mujoco-warp version against docs/warp.md")


@dataclass(frozen=True)
class MarginCheck:
    """What :func:`hfield_margin_check` measured (metres)."""

    margin: float
    offset: float
    """Warp minus C contact distance with the stock margins (bug: -1.5 x margin)."""
    workaround_error: float
    """Largest |Warp - (C - margin)| distance with the workaround (should be ~0)."""


def _floor_contacts_c(m: mujoco.MjModel, qpos: F64) -> dict[int, float]:
    d = mujoco.MjData(m)
    d.qpos[:] = qpos
    mujoco.mj_forward(m, d)
    out: dict[int, float] = {}
    for k in range(d.ncon):
        g = int(d.contact.geom[k][1])
        out[g] = min(out.get(g, math.inf), float(d.contact.dist[k]))
    return out


def _floor_contacts_warp(wp: Any, mjw: Any, m: mujoco.MjModel, qpos: F64, raise_z: float,
                         device: str) -> dict[int, float]:
    with wp.ScopedDevice(device):
        mw = mjw.put_model(m)
        dw = mjw.make_data(m, nworld=1, nconmax=64, njmax=288)
        if raise_z:
            gx = dw.geom_xpos.numpy()
            gx[0, 0, 2] += raise_z
            dw.geom_xpos.assign(gx)
        dw.qpos.assign(qpos[None].astype(np.float32))
        mjw.forward(mw, dw)
        n = int(dw.nacon.numpy()[0])
        geoms, dist = dw.contact.geom.numpy()[:n], dw.contact.dist.numpy()[:n]
    out: dict[int, float] = {}
    for (_, g), x in zip(geoms.tolist(), dist.tolist(), strict=True):
        out[int(g)] = min(out.get(int(g), math.inf), float(x))
    return out


@functools.cache
def hfield_margin_check(device: str = "cpu", cache_dir: str | None = None) -> MarginCheck:
    """Measure the height-field contact offset of the installed mujoco-warp (once per
    process): the Ant over flat ground with its ankles inside the contact margin.

    Raises :class:`HfieldMarginFixed` if the offset is gone (the workaround must go too)
    and :class:`WarpError` if it is neither the known offset nor zero, or if the
    workaround does not reproduce C MuJoCo's contact distances.
    """
    wp, mjw = warp_modules(WarpSettings(device=device, kernel_cache=cache_dir))
    m = M.build_model()
    # Standing pose with the ankles ~9 mm above flat ground: inside the 20 mm margin.
    qpos = np.array([0, 0, 0.565, 1, 0, 0, 0, 0, 1, 0, -1, 0, -1, 0, 1], dtype=np.float64)
    c = _floor_contacts_c(m, qpos)
    margin = floor_margin(m)
    w = _floor_contacts_warp(wp, mjw, m, qpos, 0.0, device)
    common = sorted(set(c) & set(w))
    if not common or margin <= 0.0:
        raise WarpError(f"height-field margin check found no common contacts (C {c}, Warp {w})")
    offset = float(np.mean([w[g] - c[g] for g in common]))
    classify_margin_offset(offset, margin)
    fixed, raise_z = without_floor_margin(m)
    w2 = _floor_contacts_warp(wp, mjw, fixed, qpos, raise_z, device)
    if set(w2) != set(c):
        raise WarpError(f"margin workaround: contacts on geoms {sorted(w2)}, C has {sorted(c)}")
    err = max(abs(w2[g] - (c[g] - margin)) for g in c)
    if err > 1e-3:
        raise WarpError(f"margin workaround: contact distances off by {err:.4f} m")
    return MarginCheck(margin=margin, offset=offset, workaround_error=err)


# ------------------------------------------------------------------------ the env


def build_slots_model(model_config: M.ModelConfig, slots: int) -> mujoco.MjModel:
    """The robot model with ``slots`` height-field assets (slot 0 is the floor's own)."""
    spec = M.build_spec(model_config)
    zeros = np.zeros(terrain.NROW * terrain.NCOL, dtype=np.float32)
    for k in range(1, slots):
        h = spec.add_hfield(name=f"{C.HFIELD_NAME}_{k}", nrow=terrain.NROW, ncol=terrain.NCOL,
                            size=[terrain.SIZE_X, terrain.SIZE_Y, terrain.ELEVATION_Z,
                                  terrain.BASE_Z])
        h.userdata = zeros
    return M.compile_model(spec, model_config)


class WarpVectorEnv:
    """``n`` task envs as the worlds of one MuJoCo Warp simulation.

    Args:
        n: number of worlds (envs).
        task, smoothness, resample_terrain, bootstrap_timeouts, hl_period, model_config:
            as :class:`~worker.sim.envs.AntTaskEnv`.
        settings: device, buffer sizes, kernel cache.
        task_config: override the task's defaults (advanced).
    """

    def __init__(
        self,
        n: int,
        task: int = 1,
        smoothness: float = 1.0,
        resample_terrain: bool = False,
        bootstrap_timeouts: bool = False,
        hl_period: int = 5,
        model_config: M.ModelConfig | None = None,
        settings: WarpSettings | None = None,
        task_config: TaskConfig | None = None,
    ) -> None:
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ValueError(f"n must be a positive integer, got {n!r}")
        # A throw-away C env validates the arguments exactly as the C backend does.
        probe = AntTaskEnv(task=task, smoothness=smoothness, resample_terrain=resample_terrain,
                           bootstrap_timeouts=bootstrap_timeouts, hl_period=hl_period,
                           model_config=model_config, task_config=task_config)
        self.settings = settings or WarpSettings()
        self.device = self.settings.device
        self.cfg = probe.cfg
        self.smoothness = probe.smoothness
        self.resample_terrain = probe.resample_terrain
        self.n = n
        self.obs_dim = int(probe.observation_space.shape[0])  # type: ignore[index]
        self.wp, self.mjw = warp_modules(self.settings)
        self.margin_check = hfield_margin_check(self.device, str(self.settings.cache_dir()))
        del probe

        self.slots = n if self.smoothness != 1.0 else 1
        mc = build_slots_model(replace(model_config or M.ModelConfig(), maze=self.cfg.maze),
                              self.slots)
        model, self.floor_raise = without_floor_margin(mc)
        self._floor = mujoco.mj_name2id(mc, mujoco.mjtObj.mjOBJ_GEOM, C.FLOOR_GEOM)
        self._qpos0 = mc.qpos0.copy()
        self._timestep = float(mc.opt.timestep)
        self._hfield_adr = [int(a) for a in mc.hfield_adr]
        wp, mjw = self.wp, self.mjw
        with wp.ScopedDevice(self.device):
            batch = {"geom_dataid": n} if self.slots > 1 else None
            self.m = mjw.put_model(model, batch_sizes=batch)
            self.m.opt.warn_overflow = 0  # overflow is checked (and raised) after each step
            if self.slots > 1:
                gd = self.m.geom_dataid.numpy()
                gd[:, self._floor] = np.arange(n)
                self.m.geom_dataid.assign(gd)
            s = self.settings
            self.d = mjw.make_data(model, nworld=n, nconmax=s.nconmax, njmax=s.njmax,
                                   naconmax=n * s.nconmax)
        del mc, model  # the host copies of the terrain slots (6.4 MB each) are not needed
        self._t: dict[str, Tensor] = {name: wp.to_torch(getattr(self.d, name)) for name in (
            "qpos", "qvel", "qacc_warmstart", "ctrl", "act", "time", "qfrc_smooth",
            "qfrc_constraint", "geom_xpos", "overflow")}
        self._hfield = wp.to_torch(self.m.hfield_data)
        self._tdev = self._t["qpos"].device
        self._graph: Any = None
        self._graph_checked = False
        self._all = th.arange(n, device=self._tdev)
        self._rng: list[np.random.Generator | None] = [None] * n
        self._drawn = np.zeros(n, dtype=bool)
        self.terrain_offset = np.zeros(n)
        self._sampler = terrain.TerrainSampler()
        self.task = TB.TaskState(self.cfg, n, hl_period, bool(bootstrap_timeouts), self._tdev)
        self._set_floor(np.arange(n), np.zeros(n))

    @classmethod
    def from_factories(cls, factories: Sequence[Callable[[], AntTaskEnv]],
                       settings: WarpSettings | None = None) -> WarpVectorEnv:
        """As many worlds as ``factories``, configured like the env the first one builds."""
        env = factories[0]()
        return cls(len(factories), task=env.cfg.task, smoothness=env.smoothness,
                   resample_terrain=env.resample_terrain,
                   bootstrap_timeouts=env.bootstrap_timeouts, hl_period=env.hl_period,
                   model_config=env.model_config, settings=settings, task_config=env.cfg)

    # ------------------------------------------------------------------ device I/O
    def _sync_torch(self) -> None:
        if self._tdev.type == "cuda":
            th.cuda.synchronize(self._tdev)

    def _sync_warp(self) -> None:
        if self._tdev.type == "cuda":
            self.wp.synchronize_device(self.device)

    def _ids(self, ids: Sequence[int] | npt.NDArray[np.int64] | Tensor | None) -> Tensor:
        """World indices as an int64 tensor on the simulation's device (None: all)."""
        if ids is None:
            return self._all
        if isinstance(ids, Tensor):
            return ids.to(device=self._tdev, dtype=th.int64)
        return th.as_tensor(np.asarray(list(ids), dtype=np.int64), device=self._tdev)

    def _trows(self, name: str, idx: Tensor) -> Tensor:
        """Rows ``idx`` of a Warp array as float64 on the device."""
        return self._t[name][idx].to(th.float64)

    def _put(self, name: str, idx: Tensor, values: Tensor | F64 | float) -> None:
        t = self._t[name]
        t[idx] = th.as_tensor(values, dtype=t.dtype, device=self._tdev)

    def _set_floor(self, ids: npt.NDArray[np.int64], offsets: F64) -> None:
        gx = self._t["geom_xpos"]
        idx = th.as_tensor(ids, device=self._tdev)
        z = th.as_tensor(offsets + self.floor_raise, dtype=gx.dtype, device=self._tdev)
        gx[idx, self._floor, 2] = z

    def _substeps(self) -> None:
        wp, mjw = self.wp, self.mjw
        self._sync_torch()
        with wp.ScopedDevice(self.device):
            if self._tdev.type == "cuda" and self.settings.cuda_graph:
                if self._graph is None:
                    self._graph = self._capture()
                t0 = None if self._graph_checked else self._t["time"].clone()
                wp.capture_launch(self._graph)
                if t0 is not None:
                    self._check_graph(t0)
            else:
                for _ in range(C.FRAME_SKIP):
                    mjw.step(self.m, self.d)
        self._sync_warp()

    def _capture(self) -> Any:
        """A CUDA graph of the 5 substeps; :class:`CudaGraphError` if it cannot be made.

        Kernels must be loaded before a capture, so one eager step runs first on a saved
        state, which is then put back (everything a step reads that is not recomputed)."""
        wp, mjw = self.wp, self.mjw
        names = ("qpos", "qvel", "qacc_warmstart", "time", "act")
        saved = {k: self._t[k].clone() for k in names}
        th.cuda.synchronize(self._tdev)
        try:
            mjw.step(self.m, self.d)
            wp.synchronize_device(self.device)
            for k in names:
                self._t[k].copy_(saved[k])
            th.cuda.synchronize(self._tdev)
            with wp.ScopedCapture(device=self.device) as cap:
                for _ in range(C.FRAME_SKIP):
                    mjw.step(self.m, self.d)
            wp.synchronize_device(self.device)
        except Exception as exc:
            raise CudaGraphError(
                f"CUDA graph capture of the substeps failed on {self.device} ({exc}); run "
                "without it: WarpSettings(cuda_graph=False) / hddrl train --no-cuda-graph"
            ) from exc
        if cap.graph is None:
            raise CudaGraphError(f"CUDA graph capture on {self.device} gave no graph; run "
                                 "with --no-cuda-graph")
        return cap.graph

    def _check_graph(self, t0: Tensor) -> None:
        """The first replay must advance every world's clock by 5 substeps (a graph that
        captured nothing, or the wrong arrays, would leave the state where it was)."""
        wp = self.wp
        wp.synchronize_device(self.device)
        dt = (self._t["time"] - t0).double()
        want = C.FRAME_SKIP * self._timestep
        if not bool(th.allclose(dt, th.full_like(dt, want), rtol=1e-3, atol=1e-6)):
            raise CudaGraphError(
                f"the CUDA graph replay advanced time by {dt.min().item():.4g}.."
                f"{dt.max().item():.4g} s, not {want:.4g} s; run with --no-cuda-graph")
        self._graph_checked = True

    def _check_overflow(self) -> None:
        ov = self._t["overflow"].cpu().numpy()
        bad = ov & _OVERFLOW_ERRORS
        if bad.any():
            bits = int(np.bitwise_or.reduce(bad))
            names = [v for k, v in _OVERFLOW_NAMES.items() if bits & k]
            worlds = np.flatnonzero(bad).tolist()[:8]
            s = self.settings
            raise WarpOverflow(
                f"MuJoCo Warp buffer overflow {names} in worlds {worlds}: raise "
                f"WarpSettings.nconmax (now {s.nconmax} per world) or njmax (now {s.njmax})"
            )

    # ------------------------------------------------------------------ the interface
    def reset(self, seeds: Sequence[int | None], ids: Sequence[int] | None = None) -> F64:
        """Reset worlds ``ids`` (all by default) with ``seeds``; their first observations."""
        out: F64 = self.reset_tensors(seeds, ids).cpu().numpy()
        return out

    def reset_tensors(self, seeds: Sequence[int | None],
                      ids: Sequence[int] | Tensor | None = None) -> Tensor:
        """As :meth:`reset`, the observations (k, D) float64 on the simulation's device.

        Episode starts are drawn on the host (the C env's functions and per-world RNG
        streams, so seeds give the C backend's episodes) and written in one batch."""
        idx_t = self._ids(ids)
        idx = idx_t.cpu().numpy()
        if len(seeds) != len(idx):
            raise ValueError(f"{len(seeds)} seeds for {len(idx)} envs")
        qpos = np.empty((len(idx), C.NQ))
        qvel = np.empty((len(idx), C.NV))
        target = np.empty((len(idx), 2))
        redrawn: list[int] = []
        for k, (i, seed) in enumerate(zip(idx.tolist(), seeds, strict=True)):
            if seed is not None:
                self._rng[i] = seeding.np_random(seed)[0]
            elif self._rng[i] is None:
                self._rng[i] = seeding.np_random()[0]
            rng = self._rng[i]
            assert rng is not None
            if self.smoothness != 1.0 and (
                self.resample_terrain or seed is not None or not self._drawn[i]
            ):
                self._draw_terrain(i, rng)
                redrawn.append(i)
            qpos[k], qvel[k], target[k] = initial_state(rng, self.cfg, self._qpos0)
        if redrawn:
            r = np.asarray(redrawn, dtype=np.int64)
            self._set_floor(r, self.terrain_offset[r])
        self._put("qpos", idx_t, qpos)
        self._put("qvel", idx_t, qvel)
        self._put("qacc_warmstart", idx_t, 0.0)
        self._put("ctrl", idx_t, 0.0)
        self._put("time", idx_t, 0.0)
        self._sync_torch()
        with self.wp.ScopedDevice(self.device):
            self.mjw.forward(self.m, self.d)  # the other worlds' state is left untouched
        self._sync_warp()
        q = self._trows("qpos", idx_t)
        self.task.start(idx_t, q[:, :2], th.as_tensor(target, device=self._tdev))
        zero = th.zeros((len(idx), C.NU), dtype=th.float64, device=self._tdev)
        return self._observe(idx_t, q, zero)

    def _draw_terrain(self, i: int, rng: np.random.Generator) -> None:
        data, offset = self._sampler.sample(rng, self.smoothness)
        adr, size = self._hfield_adr[i], terrain.NROW * terrain.NCOL
        self._hfield[adr : adr + size] = th.from_numpy(data).to(self._tdev)
        self.terrain_offset[i] = offset
        self._drawn[i] = True

    def _observe(self, idx: Tensor, qpos: Tensor, ctrl: Tensor) -> Tensor:
        qvel = self._trows("qvel", idx)
        force = (self._trows("qfrc_smooth", idx)[:, 6:14]
                 + self._trows("qfrc_constraint", idx)[:, 6:14])
        return TB.observe(self.cfg, qpos, qvel, force, ctrl, self.task.target[idx])

    def qpos(self, ids: Sequence[int]) -> F64:
        out: F64 = self._trows("qpos", self._ids(ids)).cpu().numpy()
        return out

    def step(self, actions: F64, ids: Sequence[int] | None = None) -> StepBatch:
        """Step worlds ``ids`` (all by default) with ``actions`` (len(ids), 8).

        All worlds share one simulation step; worlds not in ``ids`` get their state put
        back afterwards, so they do not move. The batch comes to the host in one copy.
        """
        return self.step_tensors(actions, ids).to_host()

    def step_tensors(self, actions: F64 | Tensor,
                     ids: Sequence[int] | Tensor | None = None) -> DeviceStepBatch:
        """As :meth:`step`, everything left on the simulation's device (actions may be a
        tensor there too). The host reads one flag vector per step (overflow, ended)."""
        idx = self._ids(ids)
        a = TB.check_actions(actions, len(idx), self._tdev)
        frozen: Tensor | None = None
        saved: dict[str, Tensor] = {}
        if len(idx) < self.n:
            keep = th.ones(self.n, dtype=th.bool, device=self._tdev)
            keep[idx] = False
            frozen = th.nonzero(keep).flatten()
            saved = {name: self._t[name][frozen].clone()
                     for name in ("qpos", "qvel", "qacc_warmstart", "time", "act")}
        self._put("ctrl", idx, a)
        self._substeps()
        if frozen is not None:
            for name, value in saved.items():
                self._t[name][frozen] = value
        self._check_overflow()
        qpos = self._trows("qpos", idx)
        qvel = self._trows("qvel", idx)
        out = self.task.advance(idx, a, qpos, qvel)
        obs = self._observe(idx, qpos, a)
        final = obs.clone()
        ended = th.nonzero(out.terminated | out.truncated).flatten()
        if len(ended):
            obs[ended] = self.reset_tensors([None] * len(ended), idx[ended])
        return DeviceStepBatch(obs=obs, terms=out.terms, power=out.power,
                               terminated=out.terminated, truncated=out.truncated,
                               success=out.success, fell=out.fell,
                               hl_decision=out.hl_decision, length=out.length,
                               final_obs=final, qpos=qpos)

    def close(self) -> None:
        self._graph = None
        self._t = {}


@dataclass
class DeviceStepBatch:
    """:class:`~worker.sim.vector.StepBatch` as tensors on the simulation's device."""

    obs: Tensor
    terms: Tensor
    power: Tensor
    terminated: Tensor
    truncated: Tensor
    success: Tensor
    fell: Tensor
    hl_decision: Tensor
    length: Tensor
    final_obs: Tensor
    qpos: Tensor

    _FLOATS: ClassVar[tuple[str, ...]] = ("obs", "final_obs", "terms", "qpos")
    _COLUMNS: ClassVar[tuple[str, ...]] = ("power", "terminated", "truncated", "success", "fell",
                                           "hl_decision", "length")

    def to_host(self) -> StepBatch:
        """The numpy batch, in one device-to-host copy (flags and step counters travel as
        float64 columns: exact for counters below 2**53)."""
        parts = [getattr(self, k) for k in self._FLOATS]
        cols = th.stack([getattr(self, k).to(th.float64) for k in self._COLUMNS], dim=1)
        host = th.cat([*parts, cols], dim=1).cpu().numpy()
        widths = [p.shape[1] for p in parts]
        out: dict[str, Any] = {}
        start = 0
        for k, w in zip(self._FLOATS, widths, strict=True):
            out[k] = host[:, start:start + w]
            start += w
        for j, k in enumerate(self._COLUMNS):
            col = host[:, start + j]
            out[k] = (col if k == "power" else col.astype(np.int64) if k == "length"
                      else col.astype(bool))
        return StepBatch(**out)
