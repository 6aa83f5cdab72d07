"""Request and response types of the HTTP API (input, storage and output are separate types).

Why one module: every type of the HTTP API in one place, the one the OpenAPI schema and
the dashboard's generated client are read from.
"""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Final, Generic, Literal, TypeVar

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    StringConstraints,
)

from backend.models import Variant
from worker.agents.architectures import ARCH_CODES, HIERARCHICAL, TASKS, validate_arch
from worker.service.protocol import (
    MAX_EPISODES,
    MAX_ID,
    MAX_METRIC_RECORDS,
    MAX_METRIC_VALUES,
    MAX_STEPS,
    ArtifactKind,
    ArtifactPublic,
    ClaimedJob,
    ClaimedPack,
    ClaimedRun,
    ClaimPackRequest,
    ClaimRequest,
    EpisodeRecord,
    EvaluationResult,
    Finish,
    Finite,
    Heartbeat,
    HeartbeatReply,
    Input,
    JobKind,
    JobPublic,
    JobState,
    Lease,
    LongText,
    MetricAppendResult,
    MetricBatch,
    MetricName,
    MetricRecord,
    Outcome,
    Smoothness,
    Text,
    WorkerName,
)

__all__ = [
    "MAX_EPISODES", "MAX_ID", "MAX_METRIC_RECORDS", "MAX_METRIC_VALUES", "MAX_STEPS",
    "ArtifactKind", "ArtifactPublic", "ClaimPackRequest", "ClaimRequest", "ClaimedJob",
    "ClaimedPack", "ClaimedRun",
    "EpisodeRecord", "EvaluationResult", "Finish", "Finite", "Heartbeat", "HeartbeatReply",
    "Input", "JobKind", "JobPublic", "JobState", "Lease", "LongText", "MetricAppendResult",
    "MetricBatch", "MetricName", "MetricRecord", "Outcome", "Smoothness", "Text", "WorkerName",
]

MAX_SEED = 2**31 - 1
MAX_STUDY_RUNS = 500


def _arch(code: str) -> str:
    try:
        return validate_arch(code)
    except ValueError as exc:
        raise ValueError(str(exc).removeprefix("arch ")) from None


ArchCode = Annotated[str, AfterValidator(_arch),
                     Field(json_schema_extra={"enum": list(ARCH_CODES)})]
"""An architecture of the catalogue (``worker.agents.architectures.ARCHITECTURES``)."""
def _json_integer(value: Any) -> Any:
    # JSON Schema's integer: a number with no fraction, written 3 or 3.0 (booleans and
    # strings are still refused by the strict check after this).
    if isinstance(value, float) and value.is_integer():
        return int(value)
    return value


StrictInt = Annotated[int, BeforeValidator(_json_integer), Field(strict=True)]
"""An integer in JSON (JSON Schema's reading: ``4498`` or ``4498.0``); ``true``, ``"1"``
and ``1.5`` are not one."""


def _task(task: int) -> int:
    if task not in TASKS:
        known = ", ".join(map(str, TASKS[:-1])) + f" or {TASKS[-1]}"
        raise ValueError(f"must be {known}; got {task!r}")
    return task


TaskId = Annotated[StrictInt, AfterValidator(_task), Field(json_schema_extra={"enum": list(TASKS)})]


Id = Annotated[StrictInt, Field(ge=1, le=MAX_ID)]
FLAT: Final = frozenset(ARCH_CODES) - HIERARCHICAL

MAX_TAGS = 32
TAG_PATTERN = r"^[^,\s\x00-\x1f\x7f]([^,\x00-\x1f\x7f]{0,62}[^,\s\x00-\x1f\x7f])?$"
Tag = Annotated[str, StringConstraints(min_length=1, max_length=64, pattern=TAG_PATTERN)]
"""A label: 1-64 characters, no commas (``?tag=a,b`` lists several), no control characters,
no space at either end."""
Name = Annotated[str, StringConstraints(max_length=200, strip_whitespace=True)]
Notes = Annotated[str, StringConstraints(max_length=20_000)]


# ---------------------------------------------------------------------------- runs


def _transfer_rules(schema: dict[str, Any]) -> None:
    # What check_transfer refuses from the request alone, said in the schema: only a
    # Task-2/3 run of a hierarchical architecture takes a low level (llc_from).
    no_source = {"properties": {"llc_from": {"type": "null"}}}
    schema["allOf"] = [
        {"if": {"properties": {"task": {"const": 1}}, "required": ["task"]},
         "then": no_source},
        {"if": {"properties": {"arch": {"enum": sorted(FLAT)}}, "required": ["arch"]},
         "then": no_source},
    ]


class RunCreate(Input):
    model_config = ConfigDict(json_schema_extra=_transfer_rules)

    task: TaskId
    arch: ArchCode
    seed: StrictInt = Field(default=0, ge=0, le=MAX_SEED)
    total_steps: StrictInt | None = Field(default=None, gt=0, le=MAX_STEPS)
    """Physics steps; omitted: the engine's default (the paper's compute)."""
    overrides: dict[Text, Any] = Field(default_factory=dict, max_length=64)
    """Any other TrainConfig field, e.g. batch_size, minibatch_size, epochs, n_envs, lr."""
    llc_from: Id | None = None
    """A succeeded Task-1 run of the same hierarchical architecture whose low level is reused."""


class ResumeInfo(BaseModel):
    from_step: int | None
    """The physics steps of the checkpoint it would resume from (None: none stored, it
    starts over)."""
    detail: str
    """What a resume (retry) does, in words."""


class RunPublic(BaseModel):
    id: int
    study_id: int | None
    task: int
    arch: str
    label: str
    seed: int
    total_steps: int
    variant: Variant
    config: dict[str, Any]
    llc_from: int | None
    status: JobState
    attempts: int
    worker: str | None
    steps_done: int
    progress: float
    error: str | None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    latest: dict[str, float] = Field(default_factory=dict)
    """The last value of each metric the runs table shows (``LATEST_KEYS``), if logged."""
    stalled: str | None = None
    """Set while the run is running but its worker cannot report (or has not for a while):
    why, e.g. the service's disk is full."""
    pack: list[int] = Field(default_factory=list)
    """While it trains in a pack (one process, runs differing only in their seeds): the
    runs of the pack, itself included."""
    provenance: dict[str, Any] | None = None
    """What made the run (``worker.run.provenance``): versions, git commit, Python, CPU, OS,
    backend, device. None: not recorded (a run from before, or one not started yet)."""
    origin: dict[str, Any] | None = None
    """An imported run: where it came from (service and run id, or host and directory),
    when it was imported. None: trained through this service."""
    name: str | None = None
    """The name given to it (None: none; the dashboard shows architecture and seed)."""
    tags: list[str] = Field(default_factory=list)
    notes: str | None = None
    archived: bool = False
    """Archived runs are left out of the lists unless asked for (``archived=include``)."""
    archived_at: datetime | None = None
    resume: ResumeInfo | None = None
    """On a failed, cancelled or succeeded run: what ``POST /api/runs/{id}/resume`` would
    do (None while queued or running)."""


class ImportedRun(BaseModel):
    run_id: int
    key: str
    """What was trained (``worker.run.bundle.run_key``)."""
    source: str
    """The directory or the origin's run id it came from."""
    created: bool
    """False: the same run was here already (imported before, or this service's own)."""
    message: str


class ImportResult(BaseModel):
    runs: list[ImportedRun]
    study_id: int | None


class ExamplePublic(BaseModel):
    """An example study shipped with the service (``examples/<name>.tar``)."""

    name: str
    title: str
    runs: int
    """Runs in the bundle."""
    size_bytes: int
    loaded_runs: int
    """How many of its runs this service holds already (loading again stores nothing)."""
    study_id: int | None
    """The study its loaded runs belong to, once loaded."""


class RunPatch(Input):
    """Fields to change; those left out stay as they are."""

    name: Name | None = None
    """"" clears the name."""
    tags: list[Tag] | None = Field(default=None, max_length=MAX_TAGS)
    """The whole list (replaces the old one); duplicates are dropped."""
    notes: Notes | None = None


class TagChange(Input):
    """Tag or untag several runs at once (the Runs table's multi-select)."""

    run_ids: list[Id] = Field(min_length=1, max_length=500)
    add: list[Tag] = Field(default_factory=list, max_length=MAX_TAGS)
    remove: list[Tag] = Field(default_factory=list, max_length=MAX_TAGS)


class ResumeRequest(Input):
    total_steps: StrictInt | None = Field(default=None, gt=0, le=MAX_STEPS)
    """Extend to this many physics steps (more than it has trained); omitted: its own."""


class DeleteReport(BaseModel):
    """What a delete removes (or, with ``dry_run``, would remove)."""

    deleted: bool
    """False for a dry run."""
    runs: list[int]
    studies: list[int]
    evaluations: int
    videos: int
    artifacts: int
    metric_points: int
    bytes_freed: int
    """Bytes of stored files no other record refers to (shared content is kept)."""
    bytes_kept: int
    """Bytes of the deleted records' files that other runs still refer to (kept)."""


T = TypeVar("T")
_Item = TypeVar("_Item")


class Page(BaseModel, Generic[T]):
    items: list[T]
    total: int
    offset: int
    limit: int


def _distinct(items: list[_Item]) -> list[_Item]:
    seen = set()
    for item in items:
        if item in seen:
            raise ValueError(f"each at most once; {item!r} is given twice")
        seen.add(item)
    return items


def _hierarchical(code: str) -> str:
    if code not in HIERARCHICAL:
        raise ValueError(f"{code} is a flat architecture and has no low level to load")
    return code


Unique = Field(json_schema_extra={"uniqueItems": True})
HierarchicalArch = Annotated[ArchCode, AfterValidator(_hierarchical),
                             Field(json_schema_extra={"enum": sorted(HIERARCHICAL)})]


def _study_size(schema: dict[str, Any]) -> None:
    # At most MAX_STUDY_RUNS runs (tasks x archs x seeds), said in the schema: one branch
    # per count of tasks and architectures.
    schema["anyOf"] = [{"properties": {
        "tasks": {"maxItems": t}, "archs": {"maxItems": a},
        "seeds": {"maxItems": min(100, MAX_STUDY_RUNS // (t * a))}}}
        for t in range(1, len(TASKS) + 1) for a in range(1, len(ARCH_CODES) + 1)]


class StudyCreate(Input):
    model_config = ConfigDict(json_schema_extra=_study_size)

    name: Text = ""
    tasks: Annotated[list[TaskId], AfterValidator(_distinct), Unique] = Field(
        min_length=1, max_length=3)
    archs: Annotated[list[ArchCode], AfterValidator(_distinct), Unique] = Field(
        min_length=1, max_length=len(ARCH_CODES))
    seeds: Annotated[list[Annotated[StrictInt, Field(ge=0, le=MAX_SEED)]],
                     AfterValidator(_distinct), Unique] = Field(min_length=1, max_length=100)
    total_steps: StrictInt | None = Field(default=None, gt=0, le=MAX_STEPS)
    overrides: dict[Text, Any] = Field(default_factory=dict, max_length=64)
    llc_from: dict[HierarchicalArch, Id] = Field(default_factory=dict)
    """Per hierarchical architecture, the Task-1 run its Task-2/3 runs take the low level
    from (entries for architectures the study leaves out are kept in its spec, unused)."""


class StudyPublic(BaseModel):
    id: int
    name: str
    spec: dict[str, Any]
    created_at: datetime
    run_ids: list[int]
    status_counts: dict[str, int]
    tags: list[str] = Field(default_factory=list)
    notes: str | None = None
    archived: bool = False


class StudyPatch(Input):
    name: Annotated[str, StringConstraints(min_length=1, max_length=200,
                                           strip_whitespace=True)] | None = None
    tags: list[Tag] | None = Field(default=None, max_length=MAX_TAGS)
    notes: Notes | None = None


class QueueJob(BaseModel):
    """One job as the Queue page shows it."""

    id: int
    kind: JobKind
    purpose: Literal["train", "evaluate", "watch", "video"]
    """``watch``: an evaluation a watch queued (one short episode)."""
    run_id: int
    run_name: str | None
    label: str
    """The run's architecture label and seed, e.g. "Dec s0"."""
    evaluation_id: int | None
    video_id: int | None
    state: JobState
    priority: int
    position: int | None
    """Queued: its place in the order workers will claim the queued jobs (1: next)."""
    waiting: str | None
    """Queued but not claimable yet: why (its run trains, a cap is reached)."""
    worker: str | None
    attempts: int
    max_attempts: int
    cancel_requested: bool
    progress: float | None
    """Training: steps done of the total; a video: frames rendered; else None."""
    error: str | None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    heartbeat_at: datetime | None


class JobPatch(Input):
    priority: StrictInt = Field(ge=-100, le=100)
    """Higher first; 0 is every job's default."""


# ---------------------------------------------------------------------------- metrics


class Series(BaseModel):
    steps: list[int]
    values: list[float]
    wall_times: list[float]
    """Seconds of training (collection and updates) when each point was logged."""


# ---------------------------------------------------------------------------- evaluations


ConditionName = Literal["nominal", "leg_disabled", "leg_weak", "payload", "obs_noise"]
"""``worker.config.eval.CONDITIONS`` (a test keeps the two equal)."""


def _nominal() -> list[ConditionName]:
    return ["nominal"]


MAX_TERRAINS: Final = 10
MAX_CONDITIONS: Final = 5
MAX_EPISODES_EACH: Final = MAX_EPISODES // (MAX_TERRAINS * MAX_CONDITIONS)
"""Episodes per terrain and condition: so that no request asks for more than MAX_EPISODES
in all, a bound the schema can state (the paper plays 100)."""


class EvaluationCreate(Input):
    episodes: StrictInt = Field(ge=1, le=MAX_EPISODES_EACH)
    """Per terrain and condition."""
    smoothness: list[Annotated[Smoothness, Field(strict=True)]] = Field(
        min_length=1, max_length=MAX_TERRAINS, json_schema_extra={"uniqueItems": True})
    deterministic: bool = Field(default=False, strict=True)
    seed: StrictInt | None = Field(default=None, ge=0, le=MAX_SEED)
    """None (the default): derived from the run, so every run faces its own draws
    (independent episodes). A value: those draws, the same for every run given it (paired,
    for head-to-head comparisons)."""
    conditions: list[ConditionName] = Field(default_factory=_nominal, min_length=1,
                                            max_length=MAX_CONDITIONS,
                                            json_schema_extra={"uniqueItems": True})
    """Robustness conditions (``worker.config.eval.EvalConfig.condition``); one evaluation each,
    on the same draws."""
    leg: Literal["FL", "HL", "HR", "FR"] = "FL"
    weak_factor: float = Field(default=0.5, ge=0.0, le=1.0, allow_inf_nan=False, strict=True)
    payload_factor: float = Field(default=1.5, gt=0.0, le=10.0, allow_inf_nan=False,
                                  strict=True)
    obs_noise_std: float = Field(default=0.1, ge=0.0, le=10.0, allow_inf_nan=False,
                                 strict=True)
    step: StrictInt | None = Field(default=None, ge=1, le=MAX_STEPS)
    """Evaluate the run's checkpoint nearest this many physics steps (its milestones
    ``checkpoints/step-<N>.pt``, and the final checkpoint of a finished run); it must lie
    within 10% of it. It runs as soon as the service holds that checkpoint, while the run
    trains too; a step the run has not reached yet (at most 10% past its total steps)
    waits for it, and fails if the run ends without a checkpoint that near. None (the
    default): the run's final checkpoint, once the run has succeeded."""


class EvaluationPublic(BaseModel):
    id: int
    run_id: int
    status: JobState
    config: dict[str, Any]
    checkpoint: Literal["final", "step"]
    """What it evaluates: the run's final (latest) checkpoint, or the checkpoint of
    ``config.step`` (a milestone, asked for with ``step``)."""
    step: int | None
    """Physics steps of the checkpoint evaluated: the milestone's, or (final) what the
    result reports; None until then."""
    requested_step: int | None
    """The ``step`` it was asked for (None: the final checkpoint)."""
    waiting_for: int | None
    """While queued for a step its run has not reached: that step (it starts once the
    run's checkpoint nearest it is uploaded; it fails if the run ends without one)."""
    waiting: str | None
    """What it waits for, in words (set with ``waiting_for``)."""
    terrains: dict[str, dict[str, Any]]
    error: str | None
    created_at: datetime
    finished_at: datetime | None
    batch: list[int] | None = None
    """On creation: the evaluations this request queued (one per condition), this one
    first."""


class EpisodePublic(BaseModel):
    smoothness: str
    index: int
    return_: float = Field(serialization_alias="return")
    success: bool
    power: float | None
    length: int
    extra: dict[str, Any]


# ---------------------------------------------------------------------------- comparison


class Interval(BaseModel):
    low: float | None
    high: float | None


class SeedSpread(BaseModel):
    mean: float | None
    std: float | None
    n: int


class TerrainStats(BaseModel):
    """One cell of the paper's table, pooled over all episodes of all seeds (spec section 9)."""

    episodes: int
    return_mean: float | None
    return_std: float | None
    success_ratio: float | None
    power_success_mean: float | None
    power_success_std: float | None
    length_mean: float | None
    per_seed: dict[str, SeedSpread]
    """Mean and std across seeds of each seed's own value."""
    ci95: dict[str, Interval]
    """95% percentile bootstrap intervals of the pooled values: over seeds (whole seeds
    resampled) or, for a row of one seed, over its episodes (``ci_over``)."""
    ci_over: Literal["seeds", "episodes"]
    """What ``ci95`` resampled: seeds, or (one seed) that seed's episodes, which says
    nothing about how another seed would do."""


class CompareRow(BaseModel):
    """One row of like runs: an architecture, variant, transfer source and the training
    settings that differ from the spec's (``backend.services.rows``)."""

    arch: str
    variant: Variant
    label: str
    """The architecture's name and the row's differences ("Dec · lr 0.0001")."""
    key: str
    """A stable id of the row (the same runs' row in every response)."""
    spec: bool
    """Trained with the spec's settings (shown first)."""
    settings: list[str]
    """The training settings that differ from the spec's defaults."""
    source: str | None
    """A transfer row's source row."""
    seeds: list[int]
    runs: list[int]
    """The evaluated runs the row pools (one per seed)."""
    members: list[int] = Field(default_factory=list)
    """Every compared run of the row, evaluated or not."""
    duplicates: list[int]
    """Evaluated runs left out because another run of the row has their seed (the latest
    run of a seed counts, once)."""
    steps: list[int]
    """Physics steps each evaluated run had trained (its evaluated checkpoint), in ``runs``
    order."""
    missing_at_budget: list[int]
    """With a ``budget``: this row's runs without a succeeded evaluation at it (none within
    ``budget_tolerance``); they are left out of the row and the aggregates."""
    unevaluated: list[int]
    """This row's runs without an evaluation of the response's ``protocol`` (offer it)."""
    terrains: dict[str, TerrainStats]
    paper: dict[str, dict[str, float | None]] | None
    """The paper's values for this row (Tables 1-3), when it reports one."""
    paper_label: str | None
    paper_steps: int | None
    """The paper's budget for this row in physics steps (40M RLlib timesteps; x 5/6 for
    hierarchical architectures)."""
    paper_seeds: int | None
    """Trials the paper pooled (10)."""
    physics: list[str] = Field(default_factory=list)
    """The MuJoCo versions and backends the row's evaluated runs trained on
    (``worker.run.provenance.physics_key``; "not recorded" for runs from before): more than one
    means the row mixes physics that differ."""


class Estimate(BaseModel):
    value: float | None
    low: float | None
    high: float | None
    """The 95% bootstrap interval over whole runs (``aggregate_method``); None for one run."""
    runs: int
    """Runs the estimate is over (each with all its terrains for ``all``)."""
    reliable: bool
    """False below ``RELIABLE_FROM`` runs, where the interval's coverage falls short."""


class IqmCell(BaseModel):
    success_ratio: Estimate
    return_mean: Estimate


class Improvement(BaseModel):
    """P(A > B): the chance a run of A scores above a run of B (ties count half)."""

    a: str
    b: str
    terrain: str
    """A terrain, or ``all`` (the mean over the terrains both rows have)."""
    metric: Literal["success_ratio", "return_mean"]
    value: float | None
    low: float | None
    high: float | None
    """Newcombe's 95% interval (``aggregate_method``)."""
    p_value: float | None
    """Exact one-sided Mann-Whitney p-value for "A above B", uncorrected for the other
    pairs of the matrix."""
    runs_a: int
    runs_b: int
    reliable: bool
    """False below 6 runs a side (the interval's coverage falls short there)."""


class ProfileCurve(BaseModel):
    fraction: list[float]
    low: list[float] | None
    high: list[float] | None
    """None for one run."""
    runs: int
    reliable: bool


class PerformanceProfile(BaseModel):
    taus: list[float]
    """Success-ratio thresholds."""
    rows: dict[str, dict[str, ProfileCurve]]
    """Row label -> terrain (or ``all``) -> fraction of runs above each tau."""


class Curve(BaseModel):
    arch: str
    variant: Variant
    label: str
    key: str
    """The row's id (``CompareRow.key``)."""
    runs: list[int]
    steps: list[int]
    mean: list[float | None]
    std: list[float | None]
    n: list[int]


class ProtocolInfo(BaseModel):
    """An evaluation protocol (``backend.services.protocols``)."""

    key: str
    label: str
    """ "100 sampled episodes on 1.0 / 0.8 / 0.6, nominal, own draws"."""
    paper: bool
    """The paper's protocol."""
    runs: int
    """Runs with an evaluation of it (the response's protocol: the runs it pools)."""


class RunLabel(BaseModel):
    """What a user called a compared run: its name and tags (Compare's legends show them)."""

    name: str | None
    tags: list[str]


class CompareResponse(BaseModel):
    task: int
    source: Literal["task", "selection"]
    """All runs of the task, or the selected runs of it."""
    tasks: list[int]
    """Tasks of the selected runs (the task alone for a whole task)."""
    run_ids: list[int]
    """The runs compared (evaluated or not)."""
    rows: list[CompareRow]
    curves: dict[str, list[Curve]]
    ci_method: str
    reference_source: str
    iqm: dict[str, dict[str, IqmCell]]
    """Row label -> terrain (or ``all``, stratified over terrains) -> interquartile means."""
    probability_of_improvement: list[Improvement]
    """Every ordered pair of rows with runs, per terrain and ``all``."""
    performance_profile: PerformanceProfile
    aggregate_method: str
    condition: ConditionName
    """The robustness condition of the evaluations in the table (``nominal`` by default)."""
    conditions: list[str]
    """Conditions these runs have succeeded evaluations of."""
    budget: int | None
    """The common budget asked for (physics steps): each run's evaluation nearest it, within
    ``budget_tolerance``. None: each run's final evaluation (its most trained checkpoint)."""
    budget_tolerance: float
    """How far from ``budget`` (a fraction of it) an evaluated checkpoint may lie."""
    missing_at_budget: list[int]
    """With a ``budget``: the compared runs without an evaluation at it (every row's
    ``missing_at_budget``)."""
    protocol: ProtocolInfo | None
    """The evaluation protocol every cell pools (None: no evaluation under ``condition``)."""
    protocols: list[ProtocolInfo]
    """The protocols these runs have evaluations of under ``condition`` (most runs first);
    ``protocol=<key>`` picks one."""
    unevaluated: list[int]
    """Runs without an evaluation of ``protocol`` (each row's ``unevaluated``)."""
    run_labels: dict[int, RunLabel] = Field(default_factory=dict)
    """The compared runs that have a name or tags, by id."""


class FindingGroup(BaseModel):
    label: str
    runs: list[int]
    """The runs on this side of the statistic (one per seed)."""
    steps_min: int | None
    steps_max: int | None
    """The budget: physics steps of the evaluated checkpoints (F1: of training)."""
    missing_at_budget: list[int]
    """With a ``budget``: this side's runs without an evaluation at it (F1: not trained
    that far), left out of the statistic."""
    without_score: list[int]
    """Evaluated runs (in ``runs``) without a score, left out of the statistic (F2: no
    successful episode, so no power, on some terrain)."""


class FindingPart(BaseModel):
    """One comparison of a finding (F2: a decentralised low level against its central
    counterpart; F3: an architecture's transfer row against its scratch row; F4: C_D_TL
    against one other row)."""

    a: str
    b: str
    runs_a: list[int]
    runs_b: list[int]
    value: float | None
    """P(a run of A is better than a run of B) + P(tie)/2."""
    low: float | None
    high: float | None
    """Newcombe's 95% interval (``reliable`` false below 6 runs a side)."""
    reliable: bool
    p_value: float | None
    """Exact one-sided p-value for "A better"."""
    tested: bool
    """False: too few runs to reach the level (left out of the finding's test)."""


class Finding(BaseModel):
    """One of the paper's findings (F1-F5) and what our runs say about it."""

    id: Literal["F1", "F2", "F3", "F4", "F5"]
    task: int
    claim: str
    statistic: str
    value: float | None
    """P(a run of the claimed-better side is better) + P(tie)/2 (F5: P(a run's success
    falls from 1.0 to 0.6)); None for a finding of several parts (see ``parts``)."""
    low: float | None
    high: float | None
    """95% interval (Newcombe's; F5: Wilson's); ``reliable`` false below 6 runs a side."""
    reliable: bool
    null: float
    """The value of "no difference" (0.5)."""
    p_value: float | None
    """Exact one-sided p-value for the claim (parts: the largest part's)."""
    p_adjusted: float | None
    """Holm-adjusted two-sided p across the findings with enough runs (None: too few)."""
    verdict: Literal["supported", "contradicted", "inconclusive"]
    runs_needed: int | None
    """Inconclusive: runs per side that would detect the observed effect (power 0.8)."""
    groups: list[FindingGroup]
    parts: list[FindingPart]
    rows: str
    """Which rows were compared: the training settings they share ('the spec's settings',
    or their differences)."""
    budget: int | None
    """The common budget it was judged at (physics steps); None: each run's final
    evaluation (F1: the training every compared run reached)."""


class ReproductionResponse(BaseModel):
    findings: list[Finding]
    level: float
    """The chance of any verdict among the findings when nothing differs."""
    method: str
    protocol: dict[int, ProtocolInfo | None]
    """Per task, the evaluation protocol the findings pooled."""
    budget: int | None
    """The common budget asked for (as Compare's): each run's evaluation nearest it, within
    ``budget_tolerance``. None: each run's final evaluation."""
    budget_tolerance: float
    missing_at_budget: list[int]
    """With a ``budget``: runs without an evaluation at it (left out of every finding)."""


class Health(BaseModel):
    status: Literal["ok"]
    database: str
    schema_revision: str | None
    queued_jobs: int
    running_jobs: int


# ---------------------------------------------------------------------------- catalogue


class FieldMeta(BaseModel):
    """One config field: what a form needs to offer it and check it."""

    key: str
    """The key in ``overrides`` (or the top-level request field)."""
    path: str
    """Where it lives in the engine's config (``ppo.n_epochs``)."""
    type: Literal["integer", "number", "boolean", "string", "integer[]", "number[]",
                  "string[]", "boolean[]"]
    nullable: bool
    default: Any
    defaults_by_task: dict[str, Any] | None = None
    """The resolved default per task, where the default depends on it (e.g. ``lr``)."""
    help: str
    """The field's documentation in the engine."""
    minimum: float | None
    maximum: float | None
    """The engine's bound, or this service's limit where that is lower."""
    exclusive_minimum: bool
    max_items: int | None = None
    """For a list (``hidden``): the most entries this service accepts; ``minimum`` and
    ``maximum`` then bound each entry."""


class TaskMeta(BaseModel):
    id: int
    name: str
    description: str
    max_steps: int
    """Time limit in environment steps."""
    time_limit_s: float


class ArchMeta(BaseModel):
    code: str
    label: str
    description: str
    colour: str
    hierarchical: bool
    controllers: dict[str, int]
    """Controllers per level (``flat``, or ``high`` and ``low``)."""
    default_steps: int
    """Physics-step budget when a run gives none (the reference's compute)."""
    reward_terms: dict[str, list[str]] = Field(default_factory=dict)
    """Task -> the reward terms (``reward/<term>`` metrics) some level of this architecture
    is trained on there; the dashboard hides the others by default."""


class TerrainMeta(BaseModel):
    smoothness: str
    name: str


class CurveMeta(BaseModel):
    key: str
    label: str


class Meta(BaseModel):
    """The catalogue: everything the dashboard offers, as the engine and service define it."""

    tasks: list[TaskMeta]
    architectures: list[ArchMeta]
    """In the paper's row order."""
    run_fields: list[FieldMeta]
    """Top-level fields of a run request (seed, total_steps)."""
    fields: list[FieldMeta]
    """What ``overrides`` may set."""
    evaluation: list[FieldMeta]
    """Fields of an evaluation, with the paper's protocol as defaults."""
    terrains: list[TerrainMeta]
    """The paper's evaluation terrains."""
    compare_curves: list[CurveMeta]
    grid_points: list[int]
    """Points per comparison curve that /api/compare accepts."""
    latest_keys: list[str]
    """Metrics whose last value each run of the runs list carries (``latest``)."""
