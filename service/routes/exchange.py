"""Files in and out: ``/v1/export/{format}``, ``/v1/import`` (STEP, IGES) and ``/v1/ffd/mesh`` (a deformed mesh).

The uploads are read on the event loop; their layout checks and the jobs run in a worker.
"""

from __future__ import annotations

from enum import Enum
from typing import Annotated, Any

from fastapi import APIRouter, Path, Query, Request
from fastapi.responses import Response
from pydantic import ValidationError

import surfbridge.converters as converters
from surfbridge.converters.core.errors import prefixed
from surfbridge.schema import invalid_input

from .. import engine
from ..offload import JobRoute
from ..pool import Pool, WorkerCrashed
from ..schemas import ExportRequest, ImportResponse, LatticeModel
from ..settings import Settings
from ..uploads import UploadLimits, run_upload
from ._common import ERRORS, PoolDep, SettingsDep, job_surface

__all__ = ["router", "ExportFormat", "run_upload_job"]

router = APIRouter(route_class=JobRoute)  # JSON routes run in a worker (service.offload)

#: the export formats as a path-parameter enum, made from the one table in ``engine``.
ExportFormat = Enum("ExportFormat", {k: k for k in engine.EXPORT_FORMATS}, type=str)  # type: ignore[misc]


def _upload_limits(settings: Settings) -> UploadLimits:
    return UploadLimits.from_settings(settings)


def run_upload_job(pool: Pool, name: str, kwargs: dict[str, Any]) -> Any:
    """Run a job reading a user's file: a kernel fault of the worker while it reads the file answers 422
    ``unreadable_file`` naming ``file`` (the file is what crashed the reader); any other crash stays 500."""
    try:
        return pool.run(name, kwargs)
    except WorkerCrashed as exc:
        if not exc.kernel_fault:
            raise
        raise converters.InvalidInput(
            f"the file crashed the reader (worker exit code {exc.exitcode}); it passed the layout checks but "
            "cannot be read",
            code="unreadable_file",
            field=("file",),
        ) from exc


@router.post(
    "/v1/export/{format}",
    tags=["exchange"],
    responses={
        **ERRORS,
        200: {"content": {m: {} for m, _, _ in engine.EXPORT_FORMATS.values()}, "description": "the file"},
    },
    response_class=Response,
)
def export(
    req: ExportRequest,
    s: SettingsDep,
    pool: PoolDep,
    format: Annotated[ExportFormat, Path(description="step, iges, brep, stl, obj, glb or ply")],
) -> Response:
    """The surface or the model as a file. Headers: X-Surfbridge-Max-Deviation (cross-check), X-Surfbridge-Exact,
    X-Surfbridge-Triangles (meshes); for a model X-Surfbridge-Bodies, -Faces, -Solids, -Free-Edges, -Valid
    (BRepCheck), -Area, -Volume."""
    fmt = str(format.value)
    if (req.surface is None) == (req.model is None):
        raise converters.InvalidInput(
            "give exactly one of surface (one surface) or model (bodies of faces)",
            code="surface_or_model",
            field=("surface",),
        )
    if req.model is not None:
        out = pool.run(
            "export_model",
            {
                "model": req.model,
                "format": fmt,
                "settings": s,
                "mesh": req.mesh.model_dump() if req.mesh else None,
                "schema": req.schema_,
                "run_check": req.crosscheck,
            },
        )
        headers = {"Content-Disposition": f'attachment; filename="{out.filename}"', **out.headers}
        return Response(out.data, media_type=out.media_type, headers=headers)
    assert req.surface is not None  # exactly one of the two, checked above
    out = pool.run(
        "export",
        {
            "surface": job_surface(req.surface),
            "format": fmt,
            "settings": s,
            "mesh": req.mesh.model_dump() if req.mesh else None,
            "solid": req.solid,
            "schema": req.schema_,
            "run_check": req.crosscheck,
        },
    )
    headers = {"Content-Disposition": f'attachment; filename="{out.filename}"', **out.headers}
    return Response(out.data, media_type=out.media_type, headers=headers)


@router.post(
    "/v1/import",
    tags=["exchange"],
    responses=ERRORS,
    openapi_extra={
        "requestBody": {
            "required": True,
            "content": {
                "application/octet-stream": {"schema": {"type": "string", "format": "binary"}},
                "model/step": {"schema": {"type": "string", "format": "binary"}},
                "model/iges": {"schema": {"type": "string", "format": "binary"}},
                "model/x-brep": {"schema": {"type": "string", "format": "binary"}},
                "multipart/form-data": {
                    "schema": {
                        "type": "object",
                        "properties": {"file": {"type": "string", "format": "binary"}},
                        "required": ["file"],
                    }
                },
            },
        }
    },
)
async def import_(
    request: Request,
    s: SettingsDep,
    pool: PoolDep,
    format: Annotated[str | None, Query(pattern="^(step|iges|brep)$", description="default: detected")] = None,
) -> ImportResponse:
    """A STEP, IGES or BREP file (raw body or multipart field ``file``) -> the file as a model (bodies of
    trimmed faces with names, colors and placements) and every face's surface as B-spline JSON. A file
    OCCT transfers is never refused: what OCCT records while loading is in ``warnings``, and a face that
    cannot be converted is in ``failed_faces``."""
    ctype = request.headers.get("content-type", "")
    if ctype.startswith("multipart/form-data"):
        async with request.form(max_files=1, max_fields=10) as form:
            upload = form.get("file")
            if upload is None or isinstance(upload, str):
                raise converters.InvalidInput(
                    "multipart body needs a file field 'file'", code="missing_field", field=("file",)
                )
            data = await upload.read()
    else:
        data = await request.body()
    # the layout checks run in the worker, before its reader (never on the event loop)
    kwargs = {"data": data, "format": format, "limits": _upload_limits(s)}
    result = await run_upload(pool, request.app.state.crashed_files, "import", kwargs)
    return ImportResponse.model_validate(result)


@router.post(
    "/v1/ffd/mesh",
    tags=["exchange"],
    responses={
        **ERRORS,
        200: {"content": {m: {} for m in engine.MESH_FORMATS.values()}, "description": "the mesh"},
    },
    response_class=Response,
    openapi_extra={
        "requestBody": {
            "required": True,
            "content": {
                "multipart/form-data": {
                    "schema": {
                        "type": "object",
                        "properties": {
                            "file": {"type": "string", "format": "binary", "description": "STL, OBJ or PLY"},
                            "lattice": {
                                "type": "string",
                                "description": "the lattice object (LatticeModel) as JSON",
                            },
                        },
                        "required": ["file", "lattice"],
                    }
                }
            },
        }
    },
)
async def ffd_mesh(
    request: Request,
    s: SettingsDep,
    pool: PoolDep,
    format: Annotated[
        str | None, Query(pattern="^(stl|obj|ply)$", description="default: the file name's extension")
    ] = None,
) -> Response:
    """Free-form deformation of an uploaded mesh (multipart: ``file`` + ``lattice`` JSON): the same mesh
    format back, every vertex moved by the trivariate (or planar) Bézier lattice."""
    ctype = request.headers.get("content-type", "")
    if not ctype.startswith("multipart/form-data"):
        raise converters.InvalidInput(
            "send multipart/form-data with 'file' and 'lattice'", code="bad_request", field=("file",)
        )
    async with request.form(max_files=1, max_fields=10) as form:
        upload, lattice_text = form.get("file"), form.get("lattice")
        if upload is None or isinstance(upload, str):
            raise converters.InvalidInput("multipart field 'file' is required", code="missing_field", field=("file",))
        if not isinstance(lattice_text, str):
            raise converters.InvalidInput(
                "multipart field 'lattice' (JSON) is required", code="missing_field", field=("lattice",)
            )
        data = await upload.read()
        name = upload.filename or ""
    fmt = format or (name.rsplit(".", 1)[-1].lower() if "." in name else "")
    try:
        lattice = LatticeModel.model_validate_json(lattice_text)
    except ValidationError as exc:
        raise prefixed(invalid_input(exc), "lattice") from None
    kwargs = {"data": data, "format": fmt, "lattice": lattice, "settings": s}
    out = await run_upload(pool, request.app.state.crashed_files, "ffd_mesh", kwargs)
    headers = {"Content-Disposition": f'attachment; filename="{out.filename}"', **out.headers}
    return Response(out.data, media_type=out.media_type, headers=headers)
