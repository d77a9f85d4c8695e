"""What every router shares: the error responses, the settings and pool dependencies, the surface as a job argument."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import Depends, Request
from pydantic import BaseModel

from ..pool import Pool
from ..schemas import Problem
from ..settings import Settings, get_settings

__all__ = ["ERRORS", "SettingsDep", "PoolDep", "app_settings", "get_pool", "job_surface"]

#: the problem+json answers every geometry route may give (its ``responses``).
ERRORS: dict[int | str, dict[str, Any]] = {
    422: {
        "model": Problem,
        "description": "invalid input, or geometry OCCT refuses (problem+json naming the field and the rule)",
    },
    413: {"model": Problem, "description": "request body over the size limit"},
    500: {"model": Problem, "description": "the geometry worker crashed (it was replaced)"},
    503: {"model": Problem, "description": "no worker available"},
    504: {"model": Problem, "description": "the job exceeded its deadline (the worker was replaced)"},
}


async def app_settings(request: Request) -> Settings:
    """The settings the app was made with (``create_app`` puts them on ``app.state`` and lets this answer
    for ``get_settings``)."""
    settings: Settings = request.app.state.settings
    return settings


async def get_pool(request: Request) -> Pool:
    """The app's job runner (started by the lifespan, on ``app.state``)."""
    pool: Pool = request.app.state.pool
    return pool


SettingsDep = Annotated[Settings, Depends(get_settings)]
PoolDep = Annotated[Pool, Depends(get_pool)]


def job_surface(model: BaseModel) -> BaseModel:
    """A request's validated surface model as the job's ``surface`` argument. Every route hands its
    surface to a job through here: the worker receives the model itself (pickled, not validated
    again) and builds the construction with ``model.build()``."""
    return model
