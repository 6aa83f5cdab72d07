"""Comparison of architectures per task, and the paper's reference values."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query

from backend.api.deps import CanRead, ServicesDep
from backend.errors import InvalidInputError
from backend.schemas import (
    MAX_ID,
    MAX_STEPS,
    MAX_STUDY_RUNS,
    CompareResponse,
    ConditionName,
    MetricName,
    ReproductionResponse,
)
from backend.services import compare as compare_service
from backend.services import reference
from backend.services import reproduction as reproduction_service

router = APIRouter(prefix="/api", tags=["compare"])
RUN_LIST = rf"^ *[0-9]{{1,18}} *(, *[0-9]{{1,18}} *){{0,{MAX_STUDY_RUNS - 1}}},?$"
"""1 to 500 comma-separated run ids (below ``MAX_ID``), as the schema states it."""


@router.get("/compare", dependencies=[CanRead])
def compare(
    services: ServicesDep,
    task: Annotated[int | None, Query(ge=1, le=3, description="1, 2 or 3")] = None,
    runs: Annotated[str | None, Query(max_length=10_000, pattern=RUN_LIST,
                                      description="comma-separated run ids (1 to 500)")] = None,
    curve_keys: Annotated[list[MetricName] | None, Query(max_length=20)] = None,
    grid_points: Annotated[int, Query(
        description="points per curve: " + ", ".join(map(str, compare_service.GRID_POINTS)),
        json_schema_extra={"enum": list(compare_service.GRID_POINTS)})] = 100,
    condition: Annotated[ConditionName, Query(
        description="robustness condition of the evaluations compared")] = "nominal",
    budget: Annotated[int | None, Query(
        ge=1, le=MAX_STEPS,
        description="compare at this many physics steps: each run's evaluation whose "
                    "checkpoint is nearest it (within budget_tolerance); absent: each run's "
                    "final evaluation")] = None,
    protocol: Annotated[str | None, Query(
        max_length=1000, description="the evaluation protocol the cells pool (a key from "
                                     "the response's protocols); absent: the paper's (100 "
                                     "sampled episodes on 1.0 / 0.8 / 0.6, nominal) where any "
                                     "run has it, else the one most runs have")] = None,
) -> CompareResponse:
    """The paper's table layout plus mean/std curves across seeds, for all runs of ``task``
    or for the selected ``runs`` of one task (``task`` if they have runs of it)."""
    keys = list(dict.fromkeys(curve_keys)) if curve_keys else list(
        compare_service.DEFAULT_CURVE_KEYS)
    run_ids = None
    if runs is not None:
        run_ids = sorted({int(x) for x in runs.replace(" ", "").split(",") if x})
        if not run_ids or len(run_ids) > MAX_STUDY_RUNS or run_ids[-1] > MAX_ID:
            raise InvalidInputError(f"runs: 1 to {MAX_STUDY_RUNS} run ids", field="runs")
    elif task is None:
        task = 1  # neither: the first task's runs (the schema cannot require one of two)
    return compare_service.compare(services.db, services.keys, services.compare_cache, task,
                                   keys, grid_points, run_ids=run_ids, condition=condition,
                                   budget=budget, protocol=protocol)


@router.get("/reproduction", dependencies=[CanRead])
def reproduction(
    services: ServicesDep,
    budget: Annotated[int | None, Query(
        ge=1, le=MAX_STEPS,
        description="judge the findings at this many physics steps: each run's evaluation "
                    "whose checkpoint is nearest it (within budget_tolerance; F1: training up "
                    "to it); absent: each run's final evaluation")] = None,
) -> ReproductionResponse:
    """The paper's findings F1-F5 per task, with our runs' evidence and a verdict."""
    return reproduction_service.reproduction(services.db, services.keys, budget)


@router.get("/reference", dependencies=[CanRead])
def paper_reference(task: Annotated[int | None, Query(ge=1, le=3)] = None) -> dict[str, Any]:
    """Tables 1-3 of the paper (spec section 10), rows keyed by arch code and variant."""
    data = reference.reference()
    if task is None:
        return data
    return {**{k: v for k, v in data.items() if k != "tasks"},
            "tasks": {str(task): reference.for_task(task)}}
