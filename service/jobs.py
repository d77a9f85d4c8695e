"""The one table of jobs a worker process runs: plain-data arguments in, plain-data results out."""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import replace
from functools import cache
from typing import Any

from fastapi.routing import APIRoute

from surfbridge.converters.core.errors import InvalidInput

from . import budget, engine
from .settings import Settings

__all__ = ["JOBS", "run", "warm_up"]


def _settings(kw: dict[str, Any]) -> Settings:
    got = kw.get("settings")
    return got if isinstance(got, Settings) else Settings()


def _surface(kw: dict[str, Any]) -> Any:
    """The request's surface, built after the construction-cost check."""
    budget.check_spec(kw["surface"], _settings(kw))
    return engine.build_surface(kw["surface"])


def _evaluate(kw: dict[str, Any]) -> dict[str, Any]:
    s = _surface(kw)
    params, grid = kw.get("params"), kw.get("grid")
    nder, normals, curvature = kw.get("derivatives", 0), kw.get("normals", False), kw.get("curvature", False)
    limits = _settings(kw)
    arrow = kw.get("arrow", False)
    if arrow:  # an Arrow answer's numbers cost 8 bytes each, no text (Settings)
        limits = replace(limits, max_response_values=limits.max_arrow_response_values)
    asked = kw.get("include_params")
    include = bool(asked) if asked is not None else not arrow  # the default: params in JSON, not in Arrow
    if params is not None and grid is None:  # scattered points always answer their params
        budget.check_evaluate(s, len(params), nder, normals, limits, "params", curvature, True)
    elif grid is not None and params is None:  # a grid without us/vs (triangular) always answers its params
        points = int(grid["nu"]) * int(grid["nv"])
        answered = include or not s.tensor_domain
        budget.check_evaluate(s, points, nder, normals, limits, "grid", curvature, answered)
    return engine.evaluate(
        s,
        kw["settings"],
        params=kw.get("params"),
        grid=kw.get("grid"),
        derivatives=kw.get("derivatives", 0),
        normals=kw.get("normals", False),
        clamp=kw.get("clamp", False),
        evaluator=kw.get("evaluator", "auto"),
        curvature=kw.get("curvature", False),
        include_params=include,
    )


def _convert(kw: dict[str, Any]) -> dict[str, Any]:
    s = _surface(kw)
    budget.check_poles(s, _settings(kw))
    return engine.convert(s)


def _crosscheck(kw: dict[str, Any]) -> dict[str, Any]:
    s = _surface(kw)
    budget.check_poles(s, _settings(kw))
    budget.check_samples(s, kw.get("samples", 21), _settings(kw))
    rep = engine.check(
        s,
        kw.get("samples", 21),
        kw.get("tolerance"),
        kw.get("step_roundtrip", False),
        kw.get("operations", True),
        kw.get("deviation_map", False),
    )
    return rep.to_dict()


def _native_mesh(fmt: Any, mesh: Any) -> bool:
    """True when an export of ``fmt`` with the ``mesh`` options runs the native mesher (``engine._mesher``)."""
    entry = engine.EXPORT_FORMATS.get(str(fmt))
    if entry is None or not entry[2]:
        return False
    options = mesh if isinstance(mesh, dict) else {}
    return engine._mesher(options, bool(options.get("relative", False))) == "native"


def _export(kw: dict[str, Any]) -> engine.Export:
    s = _surface(kw)
    settings = _settings(kw)
    budget.check_poles(s, settings)
    if _native_mesh(kw["format"], kw.get("mesh")):
        budget.check_native_mesh(s.to_bspline().patches, settings)
    return engine.export(
        s,
        kw["format"],
        settings,
        mesh=kw.get("mesh"),
        solid=kw.get("solid", False),
        schema=kw.get("schema", "AP214"),
        run_check=kw.get("run_check", True),
    )


def _export_model(kw: dict[str, Any]) -> engine.Export:
    settings = _settings(kw)
    model = engine.build_model(kw["model"])
    for b, f, face in model.faces():
        budget.check_poles(face.surface, settings, ("model", "bodies", b, "faces", f, "surface"))
    if _native_mesh(kw["format"], kw.get("mesh")):
        patches = [p for _, _, face in model.faces() for p in face.surface.to_bspline().patches]
        budget.check_native_mesh(patches, settings, ("model",))
    return engine.export_model(
        model,
        kw["format"],
        settings,
        mesh=kw.get("mesh"),
        schema=kw.get("schema", "AP214"),
        run_check=kw.get("run_check", True),
    )


def _crosscheck_model(kw: dict[str, Any]) -> dict[str, Any]:
    settings = _settings(kw)
    model = engine.build_model(kw["model"])
    for b, f, face in model.faces():
        budget.check_poles(face.surface, settings, ("model", "bodies", b, "faces", f, "surface"))
    return engine.check_model(model, kw.get("samples", 21), kw.get("tolerance"))


def _import(kw: dict[str, Any]) -> dict[str, Any]:
    """Read an uploaded file; with ``limits`` its layout is checked first (here, not in the server process)."""
    fmt = kw.get("format")
    if kw.get("limits") is not None:
        from .uploads import check_upload

        fmt = check_upload(kw["data"], fmt, kw["limits"])
    return engine.import_file(kw["data"], fmt)


@cache
def _route_table() -> dict[str, APIRoute]:
    """Every route of ``service.routes`` by its ``route_key`` (``"POST /v1/evaluate"``)."""
    from .offload import route_key
    from .routes import ROUTERS

    return {route_key(r): r for router in ROUTERS for r in router.routes if isinstance(r, APIRoute)}


def _route(kw: dict[str, Any]) -> Any:
    """A whole JSON geometry route: its body validated, its endpoint run (its jobs inline, here), its answer
    encoded (``service.offload.serve``).

    Raises:
        InvalidInput: ``unknown_route`` for a key no router serves.
    """
    from .offload import serve
    from .pool import InlinePool

    route = _route_table().get(str(kw["route"]))
    if route is None:
        raise InvalidInput(f"unknown route {kw['route']!r}", code="unknown_route", field=("route",))
    return serve(
        route,
        kw["body"],
        kw.get("path_params", {}),
        _settings(kw),
        InlinePool(run),
        accept=kw.get("accept"),
        content_type=kw.get("content_type"),
        files=bool(kw.get("files", False)),
    )


def _version(kw: dict[str, Any]) -> str:
    """OCCT's version, read where OCP is already loaded."""
    from surfbridge.converters import occt

    return str(occt.occt_version())


def _ffd_mesh(kw: dict[str, Any]) -> engine.Export:
    settings = _settings(kw)
    return engine.ffd_mesh(kw["data"], kw["format"], kw["lattice"], settings.max_eval_points, settings.max_eval_work)


def _isocurve_file(kw: dict[str, Any]) -> engine.Export:
    s = _surface(kw)
    budget.check_poles(s, _settings(kw))
    return engine.isocurve_file(s, kw["direction"], kw["at"], kw["format"])


def _operation(kw: dict[str, Any]) -> dict[str, Any]:
    s = _surface(kw)
    body = kw.get("body", {})
    budget.check_operation(kw["op"], s, body, _settings(kw))
    return engine.operation(kw["op"], s, body)


def _project(kw: dict[str, Any]) -> dict[str, Any]:
    """Global closest points (``converters.ops.project``), after the point-count limit."""
    from surfbridge.converters.ops.project import project

    s = _surface(kw)
    settings = _settings(kw)
    budget.check_poles(s, settings)
    points = kw["points"]
    if len(points) > settings.max_project_points:
        raise InvalidInput(
            f"at most {settings.max_project_points} points per projection, got {len(points)}",
            code="too_many_points",
            field=("points",),
        )
    return project(s, points).to_dict()


def _compare(kw: dict[str, Any]) -> dict[str, Any]:
    """A definition against an uploaded artifact (``service.routes.compare.compare_job``)."""
    from .routes.compare import compare_job

    return compare_job(kw)


def _selftest(kw: dict[str, Any]) -> dict[str, Any]:
    """Fault injection for the pool's own tests: crash, hang, or echo."""
    mode = kw.get("mode")
    if mode == "crash":
        os.abort()
    if mode == "hang":
        time.sleep(3600)
    if mode == "sleep":
        time.sleep(float(kw.get("seconds", 1.0)))
    if mode == "pid":
        return {"pid": os.getpid()}
    if mode == "invalid":
        raise InvalidInput("selftest invalid input", code="selftest", field=("mode",))
    return {"echo": kw.get("value")}


JOBS: dict[str, Callable[[dict[str, Any]], Any]] = {
    "evaluate": _evaluate,
    "convert": _convert,
    "crosscheck": _crosscheck,
    "export": _export,
    "export_model": _export_model,
    "crosscheck_model": _crosscheck_model,
    "import": _import,
    "ffd_mesh": _ffd_mesh,
    "isocurve_file": _isocurve_file,
    "operation": _operation,
    "project": _project,
    "compare": _compare,
    "route": _route,
    "version": _version,
    "_selftest": _selftest,
}


def run(name: str, kwargs: dict[str, Any]) -> Any:
    """Run one job by name (in a worker, or inline when the pool is off)."""
    fn = JOBS.get(name)
    if fn is None:
        raise InvalidInput(f"unknown job {name!r}", code="unknown_job", field=("job",))
    return fn(kwargs)


def warm_up() -> None:
    """Import OCCT and load the compiled evaluation kernels once at worker start, so that the first
    request pays for neither (the kernels come from the cache the server filled before spawning)."""
    from surfbridge import converters
    from surfbridge.converters import occt

    occt.occt_version()
    converters.warm()
