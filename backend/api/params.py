"""Path and query parameters shared by the routes (ids, pages)."""

from __future__ import annotations

from typing import Annotated

from fastapi import Path, Query

from backend.schemas import MAX_ID

PathId = Annotated[int, Path(ge=1, le=MAX_ID)]
"""A resource id in the path."""
QueryId = Annotated[int | None, Query(ge=1, le=MAX_ID)]
"""An optional id filter in the query."""
Offset = Annotated[int, Query(ge=0, le=10**9)]
Limit = Annotated[int, Query(ge=1, le=500)]
"""Page size of the list endpoints."""
