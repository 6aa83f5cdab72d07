"""Example studies shipped with the service: list them, load one when asked."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Response
from starlette.concurrency import run_in_threadpool

from backend.api.deps import Authorized, CanRead, ServicesDep
from backend.schemas import ExamplePublic, ImportResult
from backend.services import examples

router = APIRouter(prefix="/api/examples", tags=["examples"])

ExampleName = Annotated[str, Path(pattern=examples.NAME.pattern, max_length=64)]


@router.get("", dependencies=[CanRead])
def list_examples(services: ServicesDep) -> list[ExamplePublic]:
    """The example studies this service can load, and whether each is loaded."""
    return examples.list_examples(services.db, services.settings)


@router.post("/{name}/load", dependencies=[Authorized], status_code=201,
             responses={200: {"model": ImportResult,
                              "description": "Loaded before: nothing was stored again."}})
async def load_example(name: ExampleName, services: ServicesDep,
                       response: Response) -> ImportResult:
    """Import the example (201); if all its runs are here already, 200 and nothing new."""
    result = await run_in_threadpool(examples.load_example, services.db, services.store,
                                     services.keys, services.settings, name)
    if not any(r.created for r in result.runs):
        response.status_code = 200
    return result
