"""``POST /v1/compare``: a definition (surface or model) against an uploaded artifact, the deviation both ways.

Multipart: a ``request`` part (``CompareRequest`` as JSON: ``surface`` or ``model``, ``tolerance``,
``samples``, ``format``) and a ``file`` part (STEP, IGES, BREP, STL, OBJ or PLY). The upload is read on the
event loop; its checks, OCCT's reading and the distances run in a worker (the ``compare`` job,
``compare_job``), a reader crash answering 422 ``unreadable_file`` as the other upload routes do.
"""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, Request
from pydantic import ValidationError

import surfbridge.converters as converters
from surfbridge.converters.core.errors import InvalidInput, KernelError
from surfbridge.converters.meshing.mesh import READ_FORMATS
from surfbridge.schema import invalid_input

from ..offload import JobRoute
from ..schemas import CompareRequest, CompareResponse
from ..settings import Settings
from ..uploads import UploadLimits, run_upload
from ._common import ERRORS, PoolDep, SettingsDep, job_surface

__all__ = ["router", "compare_job", "artifact_format", "sniff_artifact", "ARTIFACT_FORMATS"]

router = APIRouter(route_class=JobRoute)

#: the artifact formats, with the file extensions that name them.
ARTIFACT_FORMATS: dict[str, str] = {
    "step": "step",
    "stp": "step",
    "iges": "iges",
    "igs": "iges",
    "brep": "brep",
    "brp": "brep",
    "stl": "stl",
    "obj": "obj",
    "ply": "ply",
}


def sniff_artifact(data: bytes) -> str:
    """The artifact's format from its bytes: PLY (``ply``), ASCII STL (``solid`` ... ``facet``), binary STL (its
    size is 84 + 50 x its triangle count), OBJ (``v`` lines), else STEP, IGES or BREP (``uploads.sniff_format``).

    Raises:
        InvalidInput: ``bad_file`` naming ``file`` when the bytes are none of these.
    """
    from ..uploads import sniff_format

    head = data[:1024].lstrip()
    if head.startswith(b"ply"):
        return "ply"
    if head.startswith(b"solid") and b"facet" in data[:4096]:
        return "stl"
    if len(data) >= 84 and len(data) == 84 + 50 * int.from_bytes(data[80:84], "little"):
        return "stl"
    if any(line.lstrip().startswith((b"v ", b"f ")) for line in data[:4096].splitlines()[:64]) and not head.startswith(
        b"ISO-10303-21"
    ):
        return "obj"
    return sniff_format(data)


def artifact_format(given: str | None, filename: str, data: bytes) -> str:
    """``given`` (the request's ``format``), else the file name's extension, else detected from the bytes.

    Raises:
        InvalidInput: ``bad_file`` (undetectable bytes, an empty file) naming ``file``.
    """
    if given:
        return given
    ext = filename.rsplit(".", 1)[-1].lower() if "." in filename else ""
    if ext in ARTIFACT_FORMATS:
        return ARTIFACT_FORMATS[ext]
    if not data or not data.strip():
        raise InvalidInput("the upload is empty", code="bad_file", field=("file",))
    return sniff_artifact(data)


def _request_schema() -> dict[str, Any]:
    """The ``request`` part's schema: ``CompareRequest``, its surface and model types referring to the
    document's components (every one of them is there already: the other routes' requests use them)."""
    schema = CompareRequest.model_json_schema(ref_template="#/components/schemas/{model}")
    schema.pop("$defs", None)
    schema["description"] = (
        "the CompareRequest object, sent as a JSON part (a string field or a file of type application/json): "
        "surface or model, tolerance?, samples?, format?"
    )
    return schema


def _too_many(count: int, limit: int, what: str, where: str) -> InvalidInput:
    return InvalidInput(
        f"{what}: {count} points to measure, over the limit of {limit} (max_compare_points); "
        + ("lower samples" if where == "samples" else "send a smaller file or lower samples"),
        code="too_many_points",
        field=(where,),
    )


def _check_work(definition: Any, artifact: Any, def_points: int, art_points: int, settings: Settings) -> None:
    """The work limits of the distances, before any: the faces whose search structure is built
    (``max_compare_faces``), the (point, face) pairs of the projections before pruning (``max_compare_work``)
    and the points weighted by the cost of the faces they are projected onto (``max_compare_points``).

    Raises:
        InvalidInput: ``too_many_faces``, ``too_expensive`` or ``too_many_points`` naming ``file`` (the
            artifact's side) or ``samples`` (the definition's samples against a B-rep artifact's faces).
    """
    from surfbridge.converters.ops import compare as cmp

    nd = len(definition.faces)
    brep = isinstance(artifact, cmp.TrimmedFaces)
    na = len(artifact.faces) if brep else 0
    if nd + na > settings.max_compare_faces:
        raise InvalidInput(
            f"the definition's {nd} faces and the file's {na}: {nd + na} faces to project onto, over the limit of "
            f"{settings.max_compare_faces} (max_compare_faces)",
            code="too_many_faces",
            field=("file",),
        )
    pairs_file, pairs_def = art_points * nd, (def_points * na if brep else 0)
    if pairs_file + pairs_def > settings.max_compare_work:
        raise InvalidInput(
            f"{art_points} points of the file x {nd} faces of the definition"
            + (f" + {def_points} samples x {na} faces of the file" if brep else "")
            + f": {pairs_file + pairs_def} (point, face) pairs, over the limit of {settings.max_compare_work} "
            "(max_compare_work); send a smaller file or lower samples",
            code="too_expensive",
            field=("file",) if pairs_file >= pairs_def else ("samples",),
        )
    cost = cmp.projection_cost(definition)
    if art_points * cost > settings.max_compare_points:
        raise InvalidInput(
            f"{art_points} points of the file projected onto faces costing {cost} x an exact B-spline face's "
            f"projection: {art_points * cost} weighted points, over the limit of {settings.max_compare_points} "
            "(max_compare_points); send a smaller file or lower samples",
            code="too_many_points",
            field=("file",),
        )
    if brep:
        cost = cmp.projection_cost(artifact)
        if def_points * cost > settings.max_compare_points:
            raise _too_many(
                def_points * cost,
                settings.max_compare_points,
                f"the definition's samples weighted by the file's faces' cost {cost}",
                "samples",
            )


def compare_job(kw: dict[str, Any]) -> dict[str, Any]:
    """The ``compare`` job (in a worker): the limits first (samples, points, the upload's layout), then the
    artifact read and the distances both ways (``converters.ops.compare.compare``)."""
    from surfbridge.converters.ops import compare as cmp

    from .. import budget, engine
    from ..uploads import check_upload

    settings = kw.get("settings")
    if not isinstance(settings, Settings):
        settings = Settings()
    samples = int(kw.get("samples", 33))
    if samples > settings.max_compare_samples:
        raise InvalidInput(
            f"samples must be <= {settings.max_compare_samples} (max_compare_samples), got {samples}",
            code="too_many_samples",
            field=("samples",),
        )
    if kw.get("surface") is not None:
        budget.check_spec(kw["surface"], settings)
        surface = engine.build_surface(kw["surface"])
        budget.check_poles(surface, settings)
        definition, size = cmp.faces_of_surface(surface), surface.size()
    else:
        model = engine.build_model(kw["model"])
        for b, f, face in model.faces():
            budget.check_poles(face.surface, settings, ("model", "bodies", b, "faces", f, "surface"))
        definition, size = cmp.faces_of_model(model), model.size()
    wanted = cmp.sample_count(definition, samples)
    if wanted > settings.max_compare_points:
        raise _too_many(wanted, settings.max_compare_points, "the definition's samples", "samples")
    data: bytes = kw["data"]
    if not data or not data.strip():
        raise InvalidInput("the upload is empty", code="bad_file", field=("file",))
    fmt = str(kw["format"])
    artifact: Any
    asamples = None
    if fmt in READ_FORMATS:
        artifact = cmp.read_mesh(data, fmt, settings.max_compare_points)
        info: dict[str, Any] = {
            "format": fmt,
            "kind": "mesh",
            "vertices": int(artifact.vertices.shape[0]),
            "triangles": int(artifact.triangles.shape[0]),
        }
        method = {
            "artifact_to_definition": "every vertex and triangle centroid of the mesh projected globally onto the "
            "definition (branch and bound on its exact Bezier pieces, then Newton; a model's faces inside their loops, "
            "else their boundary)",
            "definition_to_artifact": "the definition sampled on each face's grid inside its loops and along them; "
            "each sample's exact distance to the mesh's triangles",
        }
    else:
        fmt = check_upload(data, fmt, UploadLimits.from_settings(settings))
        try:
            brep = cmp.read_artifact(data, fmt)
        except KernelError as exc:  # OCCT failing on the artifact is the upload's fault: 422 naming the file
            raise InvalidInput(
                f"the {fmt.upper()} file could not be read as trimmed faces: {exc}", code="bad_file", field=("file",)
            ) from exc
        artifact, info = brep.faces, brep.info
        count = cmp.sample_count(artifact, samples)
        if count > settings.max_compare_points:
            raise _too_many(count, settings.max_compare_points, f"the file's {info['faces']} faces sampled", "file")
        asamples = cmp.sample_faces(artifact, samples)
        method = {
            "artifact_to_definition": "the file read by OCCT (exact B-spline faces with their loops), each face "
            "sampled on a grid of its own parameters inside its loops and along its loops; each point projected "
            "globally onto the definition (a model's faces inside their loops, else their boundary)",
            "definition_to_artifact": "the definition sampled the same way; each sample projected globally onto the "
            "file's faces (the foot inside the face's loops, else the closest point of the face's boundary)",
        }
    if isinstance(artifact, cmp.TriangleMesh):
        art_points = int(artifact.vertices.shape[0] + artifact.triangles.shape[0])
    else:
        art_points = int(asamples.points.shape[0]) if asamples is not None else 0
    _check_work(definition, artifact, wanted, art_points, settings)
    out = cmp.compare(
        definition, artifact, samples, kw.get("tolerance"), size, settings.max_compare_map_points, asamples
    )
    out["artifact"] = info
    out["method"] = method
    out["units"] = "the definition's model units (a STEP or IGES file's lengths as OCCT reads them)"
    return out


@router.post(
    "/v1/compare",
    tags=["analysis"],
    responses=ERRORS,
    openapi_extra={
        "requestBody": {
            "required": True,
            "content": {
                "multipart/form-data": {
                    "schema": {
                        "type": "object",
                        "properties": {
                            "request": _request_schema(),
                            "file": {
                                "type": "string",
                                "format": "binary",
                                "description": "the artifact: STEP, IGES, BREP, STL, OBJ or PLY",
                            },
                        },
                        "required": ["request", "file"],
                    },
                    "encoding": {"request": {"contentType": "application/json"}},
                }
            },
        }
    },
)
async def compare(request: Request, s: SettingsDep, pool: PoolDep) -> CompareResponse:
    """A surface or a model against an artifact another system wrote: the file's points projected onto the
    definition, the definition's samples measured against the file; max, RMS and count both ways, per face, a
    deviation map, where the largest deviation lies, and pass/fail at the tolerance (default 1e-6 x the
    definition's size). Limits: max_compare_samples, max_compare_points (docs/limits.md)."""
    ctype = request.headers.get("content-type", "")
    if not ctype.startswith("multipart/form-data"):
        raise InvalidInput(
            "send multipart/form-data with 'request' (JSON) and 'file'", code="bad_request", field=("file",)
        )
    async with request.form(max_files=2, max_fields=10, max_part_size=s.max_body_bytes) as form:
        upload, part = form.get("file"), form.get("request")
        if part is None:
            raise InvalidInput(
                "multipart field 'request' (JSON: surface or model, tolerance, samples) is required",
                code="missing_field",
                field=("request",),
            )
        text = part if isinstance(part, str) else (await part.read()).decode("utf-8", errors="replace")
        if upload is None or isinstance(upload, str):
            raise InvalidInput(
                "multipart field 'file' (the artifact) is required", code="missing_field", field=("file",)
            )
        data = await upload.read()
        name = upload.filename or ""
    try:
        req = CompareRequest.model_validate_json(text)
    except ValidationError as exc:
        err = invalid_input(exc)  # the part's own locations, under the part's name
        raise InvalidInput(err.message, code=err.code, field=("request", *err.field)) from None
    if (req.surface is None) == (req.model is None):
        raise converters.InvalidInput(
            "give exactly one of surface (one surface) or model (bodies of faces)",
            code="surface_or_model",
            field=("surface",),
        )
    fmt = artifact_format(req.format, name, data)
    kwargs: dict[str, Any] = {
        "surface": job_surface(req.surface) if req.surface is not None else None,
        "model": req.model,
        "tolerance": req.tolerance,
        "samples": req.samples,
        "format": fmt,
        "data": data,
        "settings": s,
    }
    result = await run_upload(pool, request.app.state.crashed_files, "compare", kwargs)
    return CompareResponse.model_validate(result)
