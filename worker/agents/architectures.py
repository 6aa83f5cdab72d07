"""The architectures as small declarative descriptions (spec sections 5.3 and 6.1): the
paper's six, and the per-joint decentralisation it mentions but never ran (``joint``: one
flat controller per joint; ``cj``: a central high level over per-joint low levels).

An architecture is one or two levels; a level is G controllers of identical shape
(so one grouped learner trains them all). Each controller says which entries of the
environment observation (and of the latent, for a low level) it reads, which slice of
the action (or of the latent, for a high level) it writes; the motors it writes are the
ones whose control-cost terms it pays. Nothing here is a class per variant.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

from worker.sim import constants as C
from worker.sim import rewards as R


@dataclass(frozen=True)
class ControllerSpec:
    """One controller (one independent learner).

    Attributes:
        name: the reference's policy id, e.g. ``low_level_FL_policy``.
        obs: indices into the environment observation, in input order.
        latent: indices into the latent vector appended after ``obs`` (low levels only).
        out: slice of the 8-d action (flat / low) or of the latent (high) it writes.

    A controller pays the control cost of exactly the motors in ``out`` (flat and low
    levels; :func:`worker.sim.rewards.pays`), so nothing about costs is spelled here.
    """

    name: str
    obs: tuple[int, ...]
    latent: tuple[int, ...]
    out: slice

    @property
    def obs_dim(self) -> int:
        return len(self.obs) + len(self.latent)

    @property
    def act_dim(self) -> int:
        return int(self.out.stop - self.out.start)


@dataclass(frozen=True)
class LevelSpec:
    """G controllers of identical shape at one level (``flat``, ``high`` or ``low``)."""

    level: str
    controllers: tuple[ControllerSpec, ...]

    def __post_init__(self) -> None:
        shapes = {(c.obs_dim, c.act_dim) for c in self.controllers}
        if len(shapes) != 1:
            raise ValueError(f"controllers of level {self.level} differ in shape: {shapes}")

    @property
    def n_groups(self) -> int:
        return len(self.controllers)

    @property
    def obs_dim(self) -> int:
        return self.controllers[0].obs_dim

    @property
    def act_dim(self) -> int:
        return self.controllers[0].act_dim


@dataclass(frozen=True)
class Architecture:
    """An architecture instantiated for one task."""

    code: str
    label: str
    task: int
    levels: tuple[LevelSpec, ...]

    @property
    def hierarchical(self) -> bool:
        return len(self.levels) == 2

    def level(self, name: str) -> LevelSpec:
        for lv in self.levels:
            if lv.level == name:
                return lv
        raise KeyError(f"architecture {self.label} has no {name} level")


@dataclass(frozen=True)
class ArchInfo:
    """One architecture of the catalogue: what the service and the dashboard show of it."""

    code: str
    """Short id used in configs, URLs and the API (``cd``)."""
    label: str
    """The paper's name (``C_D``: central high level, decentralized low level)."""
    description: str
    """One line for people."""
    colour: str
    """The one colour of this architecture in every table and plot (Okabe-Ito based,
    distinguishable with the common colour-vision deficiencies)."""
    high: str | None
    """``central`` or ``leg`` (one controller per leg) high level; None: a flat architecture."""
    low: str
    """``central``, ``leg`` or ``joint`` (one per joint) controllers of the flat or low
    level."""

    @property
    def hierarchical(self) -> bool:
        return self.high is not None


ARCHITECTURES: Final[tuple[ArchInfo, ...]] = (
    ArchInfo("cen", "Cen", "one central policy", "#0072B2", None, "central"),
    ArchInfo("dec", "Dec", "one policy per leg", "#E69F00", None, "leg"),
    ArchInfo("cc", "C_C", "central high level, central low level", "#009E73", "central", "central"),
    ArchInfo("cd", "C_D", "central high level, per-leg low level", "#CC79A7", "central", "leg"),
    ArchInfo("dd", "D_D", "per-leg high and low levels", "#D55E00", "leg", "leg"),
    ArchInfo("dc", "D_C", "per-leg high level, central low level", "#6A51A3", "leg", "central"),
    ArchInfo("joint", "Joint", "one policy per joint (8), each seeing its neighbours",
             "#56B4E9", None, "joint"),
    ArchInfo("cj", "C_J", "central high level, per-joint low level", "#882255", "central",
             "joint"),
)
"""Every architecture, in the paper's row order: adding one is one entry here."""
ARCH_BY_CODE: Final[dict[str, ArchInfo]] = {a.code: a for a in ARCHITECTURES}
ARCH_CODES: Final[tuple[str, ...]] = tuple(a.code for a in ARCHITECTURES)
ARCH_LABELS: Final[dict[str, str]] = {a.code: a.label for a in ARCHITECTURES}
HIERARCHICAL: Final[frozenset[str]] = frozenset(a.code for a in ARCHITECTURES if a.hierarchical)


@dataclass(frozen=True)
class TaskInfo:
    """One task of the catalogue (spec section 4)."""

    id: int
    name: str
    description: str


TASK_INFO: Final[tuple[TaskInfo, ...]] = (
    TaskInfo(1, "Navigate", "walk to a random target, dense reward"),
    TaskInfo(2, "Seek", "reach a farther target, sparse reward"),
    TaskInfo(3, "Maze", "15 x 15 m maze with two subgoals"),
)
TASKS: Final[tuple[int, ...]] = tuple(t.id for t in TASK_INFO)

_ALL = slice(0, C.NU)
_LATENT_ALL = tuple(range(C.LATENT_DIM))


def _global(task: int) -> tuple[int, ...]:
    """What a flat or high-level controller sees of the global state."""
    return C.ANGLE_OBS if task == 1 else C.GLOBAL_OBS


def _leg_latent(leg: str) -> tuple[int, ...]:
    sl = C.LEG_LATENT_SLICE[leg]
    return tuple(range(sl.start, sl.stop))


def _central_flat(task: int) -> LevelSpec:
    return LevelSpec(
        R.FLAT,
        (ControllerSpec("central_policy", _global(task) + C.ALL_LEGS_OBS, (), _ALL),),
    )


def _leg_flat(task: int) -> LevelSpec:
    return LevelSpec(
        R.FLAT,
        tuple(
            ControllerSpec(
                f"policy_{leg}", _global(task) + C.LEG_OBS[leg], (), C.LEG_ACTION_SLICE[leg]
            )
            for leg in C.LEGS
        ),
    )


def _central_high(task: int) -> LevelSpec:
    return LevelSpec(
        R.HIGH,
        (ControllerSpec("high_level_policy", _global(task), (), slice(0, C.LATENT_DIM)),),
    )


def _leg_high(task: int) -> LevelSpec:
    return LevelSpec(
        R.HIGH,
        tuple(
            ControllerSpec(
                f"high_level_{leg}_policy", _global(task), (), C.LEG_LATENT_SLICE[leg]
            )
            for leg in C.LEGS
        ),
    )


def _central_low() -> LevelSpec:
    return LevelSpec(
        R.LOW, (ControllerSpec("low_level_policy", C.CENTRAL_LLC_OBS, _LATENT_ALL, _ALL),)
    )


def _leg_low() -> LevelSpec:
    return LevelSpec(
        R.LOW,
        tuple(
            ControllerSpec(
                f"low_level_{leg}_policy",
                C.LEG_OBS[leg],
                _leg_latent(leg),
                C.LEG_ACTION_SLICE[leg],
            )
            for leg in C.LEGS
        ),
    )


JOINT_KINDS: Final = C.JOINT_KINDS


def _joint_block(leg: str, k: int) -> tuple[int, ...]:
    """Angle, velocity, force and last control of joint ``k`` (0 hip, 1 ankle) of ``leg``."""
    j = C.LEGS.index(leg)  # joint order
    a = C.ACTUATOR_LEG_ORDER.index(leg)  # actuator order
    return (C.OBS_JOINT_POS.start + 2 * j + k, C.OBS_JOINT_VEL.start + 2 * j + k,
            C.OBS_JOINT_FORCE.start + 2 * j + k, C.OBS_LAST_CTRL.start + 2 * a + k)


def _joint_inputs(leg: str, k: int) -> tuple[int, ...]:
    """A joint's own block, then its leg partner's, then the same joint on the two
    neighbouring legs around the body (FL-HL-HR-FR ring): 16 values."""
    i = C.LEGS.index(leg)
    before, after = C.LEGS[(i - 1) % 4], C.LEGS[(i + 1) % 4]
    return (_joint_block(leg, k) + _joint_block(leg, 1 - k) + _joint_block(before, k)
            + _joint_block(after, k))


def _joint_out(leg: str, k: int) -> slice:
    start = C.LEG_ACTION_SLICE[leg].start + k
    return slice(start, start + 1)


def _joint_flat(task: int) -> LevelSpec:
    # Each joint's controller pays its own motor's control cost (issue 20.8).
    return LevelSpec(R.FLAT, tuple(
        ControllerSpec(f"policy_{leg}_{kind}", _global(task) + _joint_inputs(leg, k), (),
                       _joint_out(leg, k))
        for leg in C.LEGS for k, kind in enumerate(JOINT_KINDS)))


def _joint_low() -> LevelSpec:
    return LevelSpec(R.LOW, tuple(
        ControllerSpec(f"low_level_{leg}_{kind}_policy", _joint_inputs(leg, k),
                       _leg_latent(leg), _joint_out(leg, k))
        for leg in C.LEGS for k, kind in enumerate(JOINT_KINDS)))


def validate_arch(code: object) -> str:
    if code not in ARCH_CODES:
        raise ValueError(f"arch must be one of {', '.join(ARCH_CODES)}; got {code!r}")
    return str(code)


def validate_task(task: object) -> int:
    if isinstance(task, bool) or task not in TASKS:
        raise ValueError(f"task must be one of 1, 2, 3; got {task!r}")
    return int(task)  # type: ignore[call-overload,unused-ignore]


def architecture(code: str, task: int) -> Architecture:
    """The architecture ``code`` (one of ``ARCH_CODES``) instantiated for ``task``."""
    code, task = validate_arch(code), validate_task(task)
    info = ARCH_BY_CODE[code]
    levels: tuple[LevelSpec, ...]
    flat = {"central": _central_flat, "leg": _leg_flat, "joint": _joint_flat}
    low = {"central": _central_low, "leg": _leg_low, "joint": _joint_low}
    if info.high is None:
        levels = (flat[info.low](task),)
    else:
        levels = (_central_high(task) if info.high == "central" else _leg_high(task),
                  low[info.low]())
    return Architecture(code, info.label, task, levels)
