"""The OpenAPI document says what the API does: every error in the service's own envelope,
every status code a route answers, and which reads are open to loopback clients.

FastAPI documents each route's 422 as its own ``HTTPValidationError`` (``detail`` a list),
while ``backend.api.errors`` answers every error as :class:`ErrorBody`; and the statuses
that the gate, the dependencies and the services raise (400, 401, 404, 409, 413, 503, 507)
are not in any route's signature. They are added here, in one place, from what each route
is: its method and token (every write needs the token; a read that takes one is open to
loopback clients), its path parameters and its input.
"""

from __future__ import annotations

from typing import Any, Final

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic import BaseModel

from backend.schemas import FieldMeta
from backend.services import meta as meta_service
from worker.config.train import ROLLOUTS
from worker.sim.backends import BACKENDS


class FieldProblem(BaseModel):
    field: str
    """Where, as ``overrides.lr`` or ``smoothness.0``."""
    message: str


class ErrorBody(BaseModel):
    """Every error answer of the service (``backend.api.errors``)."""

    detail: str
    """What went wrong, in words; names the field where one is at fault."""
    field: str | None
    """The request field at fault (``overrides.n_envs``), if one is."""
    error: str
    """The kind (``InvalidInputError``, ``NotFoundError``, ``LeaseLostError``, ...)."""
    errors: list[FieldProblem] | None = None
    """A request that failed validation: each field's problem (at most 50)."""


WHY: Final = {
    400: "Unknown Host header (only the service's own names are answered), or a bad request",
    401: "A valid 'Authorization: Bearer <token>' is needed",
    404: "No such resource",
    409: "The resource is not in a state that allows this (or the file is unreadable)",
    413: "The request body is larger than the service accepts",
    422: "A value in the request is invalid (``field`` names it)",
    429: "A queue limit is reached (``field`` names what, the message the setting); retry "
         "once some jobs have ended",
    503: "The database is busy; retry after ``Retry-After`` seconds",
    507: "The service's disk is full",
}
OPEN_READ: Final = (
    "Open without a token to clients on the service's own machine (loopback) while "
    "HDDRL_OPEN_LOCAL_READS is true (the default); everyone else needs a token (either). "
    "By design: see docs/service.md, Security.")
CONFLICTS: Final = {
    ("GET", "/api/replays/{replay_id}"), ("GET", "/api/videos/{video_id}/video.mp4"),
    ("GET", "/api/videos/{video_id}/preview.gif"), ("GET", "/api/artifacts/{artifact_id}"),
    ("GET", "/api/runs/{run_id}/bundle"), ("GET", "/api/studies/{study_id}/bundle"),
    ("GET", "/api/bundle"),
}
"""Reads that answer 409 (a stored file unreadable, not rendered yet, or a bundle of a run
that still trains); every write may."""


def _access(method: str, path: str, op: dict[str, Any]) -> str:
    """``token``, ``read`` (open to loopback clients) or ``open``: the gate's rule (every
    write needs the token) and the routes' own (reads that take a bearer token are
    ``CanRead``, apart from ``/api/auth``, which is never open)."""
    if method != "GET" or path == "/api/auth":
        return "token"
    return "read" if op.get("security") else "open"


def _error(status: int) -> dict[str, Any]:
    out: dict[str, Any] = {"description": WHY[status], "content": {"application/json": {
        "schema": {"$ref": "#/components/schemas/ErrorBody"}}}}
    if status == 503:
        out["headers"] = {"Retry-After": {"description": "seconds", "schema": {
            "type": "integer"}}}
    return out


def _statuses(method: str, path: str, op: dict[str, Any], access: str) -> list[int]:
    write = method != "GET"
    has_input = bool(op.get("parameters")) or "requestBody" in op
    statuses = [400, 503]
    if access != "open":
        statuses.append(401)
    if "{" in path or write or path in ID_QUERIES:  # writes may name ids in the body
        statuses.append(404)
    if write or (method, path) in CONFLICTS:
        statuses.append(409)
    if write:  # 429: the writes that queue jobs (a cap per kind and run); every write may
        statuses += [413, 429, 507]
    if has_input:
        statuses.append(422)
    return sorted(statuses)


ID_QUERIES: Final = frozenset({"/api/compare", "/api/bundle"})
"""Reads whose query names runs that must exist (404 for one that does not)."""


BOUNDS: Final = {"gt": "exclusiveMinimum", "ge": "minimum", "lt": "exclusiveMaximum",
                 "le": "maximum"}
"""pydantic's names for the bounds it could not place on a number it validates through a
function first (``StrictInt``, optional or in a list); they mean JSON Schema's."""


def _json_bounds(node: Any) -> None:
    """Say in JSON Schema what pydantic checks: the bounds above, and for a mapping with
    constrained keys (``dict[MetricName, float]``: ``patternProperties``) that a key of
    another form is refused."""
    if isinstance(node, dict):
        if node.get("type") in ("integer", "number"):
            for ours, theirs in BOUNDS.items():
                if ours in node:
                    node[theirs] = node.pop(ours)
        patterns = node.get("patternProperties")
        if isinstance(patterns, dict) and len(patterns) == 1 and "properties" not in node:
            node.setdefault("additionalProperties", False)
            node.setdefault("propertyNames", {})["pattern"] = next(iter(patterns))
        for value in node.values():
            _json_bounds(value)
    elif isinstance(node, list):
        for value in node:
            _json_bounds(value)


def _service_limits(schema: dict[str, Any], app: FastAPI) -> None:
    """This service's cap on a run's budget (``HDDRL_MAX_TOTAL_STEPS``), below the
    engine's bound that the models state."""
    cap = app.state.services.settings.max_total_steps
    for name in ("RunCreate", "StudyCreate"):
        field = schema["components"]["schemas"].get(name, {}).get("properties", {}).get(
            "total_steps", {})
        for branch in field.get("anyOf", [field]):
            if branch.get("type") == "integer":
                branch["maximum"] = min(branch.get("maximum", cap), cap)


ITEM_TYPES: Final = {"integer": "integer", "number": "number", "boolean": "boolean",
                     "string": "string"}
STRING_VALUES: Final[dict[str, dict[str, Any]]] = {"backend": {"enum": list(BACKENDS)},
                        "rollout": {"enum": list(ROLLOUTS)},
                        "device": {"pattern": r"^(cpu|cuda|cuda:[0-9]+)$"}}
"""What the engine takes for its string fields (``worker.sim.backends``, the rollouts)."""
OVERRIDES_RULES: Final = (
    "Each key's type and bounds are stated; the engine also checks the combinations "
    "(``batch_size`` at least ``n_envs``, the ``mujoco`` backend on the cpu only, "
    "``total_steps / checkpoint_every`` within HDDRL_MAX_MILESTONES, ...): a combination "
    "it refuses is a 422 naming the field.")


def _value_schema(f: FieldMeta) -> dict[str, Any]:
    base = f.type.removesuffix("[]")
    item: dict[str, Any] = {"type": ITEM_TYPES[base], **STRING_VALUES.get(f.key, {})}
    if base in ("integer", "number"):
        if f.minimum is not None:
            item["exclusiveMinimum" if f.exclusive_minimum else "minimum"] = f.minimum
        if f.maximum is not None:
            item["maximum"] = f.maximum
    out = item
    if f.type.endswith("[]"):
        out = {"type": "array", "items": item}
        if f.max_items is not None:
            out["maxItems"] = f.max_items
    if f.nullable:
        out = {"anyOf": [out, {"type": "null"}]}
    return {**out, "description": f.help}


def _overrides(schema: dict[str, Any], app: FastAPI) -> None:
    """The keys ``overrides`` takes (the catalogue's fields, ``GET /api/meta``) with their
    types and this service's bounds; any other key is refused."""
    fields = meta_service.meta(app.state.services.settings).fields
    props = {f.key: _value_schema(f) for f in fields}
    if "epochs" in props:
        props["n_epochs"] = {**props["epochs"], "description": "Another name of epochs."}
    props["ppo"] = {"type": "object", "description": "The PPO settings as the engine's "
                    "nested mapping (each key at most once, flat or here)."}
    for name in ("RunCreate", "StudyCreate"):
        field = schema["components"]["schemas"].get(name, {}).get("properties", {}).get(
            "overrides")
        if field is not None:
            field.update(properties=props, additionalProperties=False,
                         description=f"{field.get('description', '')}\n\n{OVERRIDES_RULES}"
                         .strip())
            field.pop("patternProperties", None)


def document(app: FastAPI) -> dict[str, Any]:
    """The app's OpenAPI document with the service's errors and access rules."""
    schema = get_openapi(title=app.title, version=app.version, description=app.description,
                         routes=app.routes)
    components = schema.setdefault("components", {}).setdefault("schemas", {})
    for name in ("HTTPValidationError", "ValidationError"):
        components.pop(name, None)
    _json_bounds(schema)
    _service_limits(schema, app)
    _overrides(schema, app)
    for model in (FieldProblem, ErrorBody):
        components[model.__name__] = model.model_json_schema(
            ref_template="#/components/schemas/{model}")
    for path, item in schema.get("paths", {}).items():
        for method, op in item.items():
            access = _access(method.upper(), path, op)
            responses = op.setdefault("responses", {})
            responses.pop("422", None)
            for status in _statuses(method.upper(), path, op, access):
                responses.setdefault(str(status), _error(status))
            if access == "read":
                op["security"] = [{"HTTPBearer": []}, {}]  # {}: no token, from loopback
                op["description"] = f"{op.get('description', '')}\n\n{OPEN_READ}".strip()
            elif access == "token":
                op["security"] = [{"HTTPBearer": []}]
            else:
                op.pop("security", None)
    return schema


def install(app: FastAPI) -> None:
    """Serve :func:`document` (computed once) as the app's ``/openapi.json``."""
    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            app.openapi_schema = document(app)
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
