"""What every endpoint and CLI command does, independent of HTTP: build, evaluate, convert, check,
export, import, operate."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from surfbridge.converters.core import limits
from surfbridge.converters.core import operations as ops
from surfbridge.converters.core.bezier import BezierSurface, split_1d
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.errors import InvalidInput, SurfbridgeError, prefixed
from surfbridge.converters.core.model import Model
from surfbridge.converters.core.surface import Surface
from surfbridge.converters.crosscheck import CrosscheckReport, crosscheck, pole_deviation
from surfbridge.schema import build, build_lattice
from surfbridge.schema import build_model as schema_build_model

from .settings import Settings

__all__ = [
    "EXPORT_FORMATS",
    "Export",
    "build_surface",
    "evaluate",
    "convert",
    "check",
    "export",
    "import_file",
    "operation",
    "OPERATIONS",
]

#: format -> (media type, file extension, mesh format?)
EXPORT_FORMATS: dict[str, tuple[str, str, bool]] = {
    "step": ("model/step", "step", False),
    "iges": ("model/iges", "iges", False),
    "brep": ("application/octet-stream", "brep", False),
    "stl": ("model/stl", "stl", True),
    "obj": ("model/obj", "obj", True),
    "glb": ("model/gltf-binary", "glb", True),
    "ply": ("application/ply", "ply", True),
}


def _occt() -> Any:
    from surfbridge.converters import occt

    return occt


def build_surface(spec: Any, where: str = "surface") -> Surface:
    """Build a surface from its validated model (what the routes and the CLI hold) or its JSON object
    (validated here, through the same model); errors name ``surface.<field>``."""
    try:
        return build(spec)
    except SurfbridgeError as exc:
        raise prefixed(exc, where) from None


def kernel_ready(surface: Surface) -> Surface:
    """Refuse models too small for OCCT's absolute tolerances before any kernel work.

    Raises:
        InvalidInput: ``model_too_small`` naming ``surface``.
    """
    from surfbridge.converters.core import limits

    size = surface.size()
    if not size >= limits.MIN_MODEL_SIZE:
        raise InvalidInput(
            f"the model is {size:.3g} across (bounding-box diagonal of its control points); OCCT work needs at "
            f"least {limits.MIN_MODEL_SIZE:g} model units — scale the model up",
            code="model_too_small",
            field=("surface",),
        )
    return surface


def _grid_values(lo: float, hi: float, n: int) -> np.ndarray:
    return np.array([lo]) if n == 1 else np.linspace(lo, hi, n)


def evaluate(
    surface: Surface,
    settings: Settings,
    params: list[list[float]] | None = None,
    grid: Mapping[str, int] | None = None,
    derivatives: int = 0,
    normals: bool = False,
    clamp: bool = False,
    evaluator: str = "auto",
    curvature: bool = False,
    include_params: bool = True,
) -> dict[str, Any]:
    """Evaluation at params or on a grid, all points at once (``evaluator``: see ``Surface.evaluate_grid``);
    order 3 and ``curvature`` as ``converters.ops.curvature`` computes them. A tensor grid's answer carries
    ``us``/``vs`` always and its full ``params`` only with ``include_params`` (scattered points always)."""
    asked = derivatives
    derivatives = min(derivatives, 2)
    if (params is None) == (grid is None):
        raise InvalidInput("give exactly one of params or grid", code="params_or_grid", field=("params",))
    if params is not None:
        if len(params) > settings.max_eval_points:
            raise InvalidInput(
                f"at most {settings.max_eval_points} parameter pairs per request, got {len(params)}",
                code="too_many_points",
                field=("params",),
            )
        if len(params) == 0:
            raise InvalidInput("params must not be empty", code="empty_array", field=("params",))
        try:
            uv = np.asarray(params, dtype=np.float64)
        except ValueError as exc:
            raise InvalidInput(
                "params must all have the same length (2, or 3 for barycentric)",
                code="ragged_array",
                field=("params",),
            ) from exc
        if uv.shape[1] == 3:
            to_uv = getattr(surface, "from_barycentric", None)
            if to_uv is None:
                raise InvalidInput(
                    "three-component (barycentric) params are only accepted by triangular kinds",
                    code="bad_shape",
                    field=("params",),
                )
            uv = np.stack(to_uv(uv), axis=1)
        u, v = surface.check_params(uv[:, 0], uv[:, 1], clamp=clamp, field="params")
        res = surface.evaluate(u, v, derivatives, normals, evaluator)
        out: dict[str, Any] = {"params": np.stack([u, v], axis=1)}
    else:
        assert grid is not None
        nu, nv = int(grid["nu"]), int(grid["nv"])
        if nu * nv > settings.max_eval_points:
            raise InvalidInput(
                f"at most {settings.max_eval_points} grid points per request, got {nu} x {nv}",
                code="too_many_points",
                field=("grid",),
            )
        if surface.tensor_domain:
            (u0, u1), (v0, v1) = surface.domain()
            us, vs = _grid_values(u0, u1, nu), _grid_values(v0, v1, nv)
            grid_res = surface.evaluate_grid(us, vs, derivatives, normals, evaluator)
            res = {k: a.reshape(-1, 3) for k, a in grid_res.items()}
            uu, vv = np.meshgrid(us, vs, indexing="ij")
            gu, gv = uu.ravel(), vv.ravel()
        else:
            gu, gv = surface.grid(nu, nv)
            res = surface.evaluate(gu, gv, derivatives, normals, evaluator)
        out = {"grid": {"nu": nu, "nv": nv}}
        if surface.tensor_domain:
            out["us"], out["vs"] = us, vs
        if include_params or not surface.tensor_domain or asked >= 3 or curvature:  # the analysis reads them
            out["params"] = np.stack([gu, gv], axis=1)
    out.update(res)
    if asked >= 3 or curvature:
        _analysis_fields(surface, out, asked, curvature, evaluator)
    if not include_params and "us" in out:
        out.pop("params", None)
    return out


def _analysis_fields(surface: Surface, out: dict[str, Any], derivatives: int, curvature: bool, evaluator: str) -> None:
    """Add the third derivatives (``derivatives == 3``) and the ``curvature`` object at ``out["params"]``."""
    from surfbridge.converters.ops.curvature import THIRD_ORDER_NAMES, derivatives_order3
    from surfbridge.converters.ops.curvature import curvature as curvature_of

    u, v = out["params"][:, 0], out["params"][:, 1]
    if derivatives >= 3:
        d3 = derivatives_order3(surface, u, v)
        for (k, l), name in THIRD_ORDER_NAMES.items():
            out[name] = d3[:, k, l]
    if curvature:
        second = out if derivatives >= 2 else surface.evaluate(u, v, 2, False, evaluator)
        c = curvature_of(second["du"], second["dv"], second["duu"], second["duv"], second["dvv"], surface.size())
        out["curvature"] = c.to_dict()


def convert(surface: Surface) -> dict[str, Any]:
    conv = surface.to_bspline()
    return {
        "patches": [p.to_spec() for p in conv.patches],
        "exact": conv.exact,
        "max_error": conv.max_error,
        "method": conv.method,
    }


def check(
    surface: Surface,
    samples: int = 21,
    tolerance: float | None = None,
    step_roundtrip: bool = False,
    operations: bool = True,
    deviation_map: bool = False,
) -> CrosscheckReport:
    from surfbridge.converters.occt.analysis import curvatures  # GeomLProp_SLProps: the curvature comparison

    return crosscheck(
        kernel_ready(surface), _occt(), samples, tolerance, step_roundtrip, operations, deviation_map, curvatures
    )


def check_model(model: Model, samples: int = 21, tolerance: float | None = None) -> dict[str, Any]:
    """The model cross-check as ``/v1/crosscheck`` answers it for ``{model}``: every face native against
    OCCT inside its loops, with its area native and by OCCT; every body's free edges after sewing,
    BRepCheck, area and volume native against OCCT (``crosscheck_model`` with the built model).

    Raises:
        InvalidInput: ``solid_not_closed`` (naming ``model.bodies.<b>``) and the kernel door's rules.
    """
    from surfbridge.converters.crosscheck import crosscheck_model

    occt = _occt()
    try:
        built = occt.model_shape(model, model.tolerance)
    except SurfbridgeError as exc:
        raise prefixed(exc, "model") from None
    r = crosscheck_model(model, occt, samples, tolerance, built=built)
    faces = []
    for c, fig in zip(r.checks, r.face_figures, strict=True):
        faces.append(
            {
                "field": f"model.bodies.{fig.body}.faces.{fig.face}",
                "body": fig.body,
                "face": fig.face,
                "name": fig.name,
                "kind": fig.kind,
                "area": fig.area,
                "area_occt": fig.area_occt,
                "max_point_deviation": c.max_deviation,
                "tolerance": c.tolerance,
                "passed": c.passed,
                "samples": int(c.detail.split()[0]),
            }
        )
    return {
        "passed": r.passed,
        "max_point_deviation": r.max_point_deviation,
        "samples": r.samples,
        "occt_version": occt.occt_version(),
        "faces": faces,
        "bodies": [asdict(b) for b in r.bodies],
        "checks": [{**asdict(c), "name": f"model.{c.name}"} for c in r.body_checks],
        "area": {"native": r.area, "occt": r.area_occt},
        "volume": {"native": r.volume, "occt": r.volume_occt},
    }


@dataclass(frozen=True)
class Export:
    data: bytes
    media_type: str
    filename: str
    headers: dict[str, str]


def _mesh_params(size: float, mesh: Mapping[str, Any] | None, settings: Settings) -> tuple[float, float, bool]:
    mesh = mesh or {}
    relative = bool(mesh.get("relative", False))
    lin = mesh.get("linear_deflection")
    ang = mesh.get("angular_deflection")
    if lin is None:
        lin = settings.default_relative_deflection if relative else settings.default_relative_deflection * size
    lin = float(lin)
    floor = settings.min_relative_deflection * (1.0 if relative else size)
    if not np.isfinite(lin) or lin < floor:
        raise InvalidInput(
            f"linear_deflection must be >= {settings.min_relative_deflection:g} x the model size ({floor:.3g})"
            f" so that the mesh stays within the triangle budget; got {lin:g}",
            code="deflection_too_small",
            field=("mesh", "linear_deflection"),
        )
    if lin > (1.0 if relative else size):
        raise InvalidInput(
            f"linear_deflection must be <= the model size ({size:.3g}); got {lin:g}",
            code="deflection_too_large",
            field=("mesh", "linear_deflection"),
        )
    ang = settings.default_angular_deflection if ang is None else float(ang)
    if not (np.isfinite(ang) and settings.min_angular_deflection <= ang <= settings.max_angular_deflection):
        raise InvalidInput(
            f"angular_deflection must be between {settings.min_angular_deflection:g} and "
            f"{settings.max_angular_deflection:g} radians; got {ang:g}",
            code="angular_deflection_out_of_range",
            field=("mesh", "angular_deflection"),
        )
    return lin, ang, relative


def _mesher(mesh: Mapping[str, Any] | None, relative: bool) -> str:
    """The mesher a request gets: ``auto`` is native unless BRepMesh-only options are given."""
    mesh = mesh or {}
    chosen = str(mesh.get("mesher") or "auto")
    brep_only = [
        k
        for k, given in (("angular_deflection", mesh.get("angular_deflection") is not None), ("relative", relative))
        if given
    ]
    if chosen == "auto":
        return "brepmesh" if brep_only else "native"
    if chosen == "native" and brep_only:
        raise InvalidInput(
            f"{brep_only[0]} is a BRepMesh option; the native mesher is driven by linear_deflection alone"
            ' (use "mesher": "brepmesh")',
            code="unsupported_option",
            field=("mesh", brep_only[0]),
        )
    if chosen not in ("native", "brepmesh"):
        raise InvalidInput(
            f"mesher must be auto, native or brepmesh; got {chosen!r}", code="bad_value", field=("mesh", "mesher")
        )
    return chosen


def export_check(
    surface: Surface, conv: Any, occt: Any, samples: int, geoms: list[Any] | None = None
) -> tuple[float, bool]:
    """The export's cross-check: native points vs OCCT's on the patches written, on a uniform
    ``samples`` x ``samples`` grid of the construction's domain (boundaries included), and the surface's
    closed forms on both; the full report (derivatives, normals, knot lines, operations) is
    POST /v1/crosscheck.

    Args:
        geoms: the patches' OCCT surfaces (``occt.to_geom``) when already built.

    Returns:
        (max |native - OCCT|, passed): passed when the deviation and every closed-form residual are within
        the cross-check's default tolerance (``crosscheck.point_tolerance``).
    """
    from surfbridge.converters.crosscheck import point_tolerance

    u, v = surface.grid(samples, samples)
    native = surface.derivatives(u, v, 0)[:, 0, 0]
    idx, pu, pv = (np.asarray(a) for a in conv.param_map(u, v))
    theirs = np.empty_like(native)
    for k in np.unique(idx):
        sel = idx == k
        patch = conv.patches[int(k)] if geoms is None else geoms[int(k)]
        theirs[sel] = occt.evaluate(patch, pu[sel], pv[sel], 0)[:, 0, 0]
    deviation = float(np.linalg.norm(native - theirs, axis=-1).max())
    tol = point_tolerance(conv, surface.size())
    residuals = [r for pts in (native, theirs) for _, r in surface.closed_form(pts, u, v)]
    passed = deviation <= tol and all(float(np.abs(r).max()) <= tol for r in residuals)
    return deviation, passed


def export(
    surface: Surface,
    fmt: str,
    settings: Settings,
    mesh: Mapping[str, Any] | None = None,
    solid: bool = False,
    schema: str = "AP214",
    run_check: bool = True,
    name: str = "surface",
) -> Export:
    """The surface as file bytes in ``fmt``; headers carry the cross-check figures."""
    if fmt not in EXPORT_FORMATS:
        raise InvalidInput(
            f"unknown export format {fmt!r}; known: {', '.join(EXPORT_FORMATS)}",
            code="unknown_format",
            field=("format",),
        )
    kernel_ready(surface)
    occt = _occt()
    media, ext, is_mesh = EXPORT_FORMATS[fmt]
    conv = surface.to_bspline()
    headers: dict[str, str] = {"X-Surfbridge-Exact": str(conv.exact).lower()}
    native = False
    if is_mesh:  # the mesh parameters and the triangle budget are refused before any kernel work
        from .budget import check_mesh

        lin, ang, relative = _mesh_params(surface.size(), mesh, settings)
        native = _mesher(mesh, relative) == "native"
        if not native:
            check_mesh(surface, lin, ang, relative, settings)
    # built once: checked, then written (the native mesher writes no OCCT shape)
    geoms = [occt.to_geom(p) for p in conv.patches] if run_check or not native else None
    if run_check:
        deviation, passed = export_check(surface, conv, occt, settings.export_check_samples, geoms)
        headers["X-Surfbridge-Max-Deviation"] = repr(deviation)
        headers["X-Surfbridge-Check-Passed"] = str(passed).lower()
    if native:
        from surfbridge.converters.meshing.mesher import free_edges, mesh_patches

        nm = mesh_patches(conv.patches, lin, max_triangles=settings.max_triangles)
        boundary = free_edges(nm.faces)[0]
        if solid and boundary:
            raise InvalidInput(
                f"the mesh has {boundary} boundary edges: the surface is not closed, so it bounds no solid",
                code="not_closed",
                field=("solid",),
            )
        headers.update(
            {
                "X-Surfbridge-Mesher": "native",
                # against the patches; an approximate conversion adds its own measured error
                "X-Surfbridge-Mesh-Bound": repr(
                    float(nm.metadata["bound"]) + (0.0 if conv.exact else float(conv.max_error))
                ),
                "X-Surfbridge-Mesh-Free-Edges": str(boundary),
                "X-Surfbridge-Triangles": str(int(nm.faces.shape[0])),
                "X-Surfbridge-Linear-Deflection": repr(lin),
            }
        )
        return Export(occt.mesh_bytes(nm, fmt), media, f"{name}.{ext}", headers)
    shape = occt.make_shape(conv.patches, sew=solid or is_mesh, geoms=geoms)
    if solid:
        try:
            shape = occt.make_solid(shape)
        except InvalidInput as exc:
            raise prefixed(exc, "solid") from None
    if fmt == "step":
        data = occt.write_step(shape, schema=schema)
    elif fmt == "iges":
        data = occt.write_iges(shape)
    elif fmt == "brep":
        data = occt.write_brep(shape)
    else:
        assert is_mesh
        m = occt.mesh(shape, lin, ang, relative)
        if m.faces.shape[0] > settings.max_triangles:
            raise InvalidInput(
                f"the mesh has {m.faces.shape[0]} triangles, over the budget of {settings.max_triangles};"
                " use a larger linear_deflection",
                code="triangle_budget",
                field=("mesh", "linear_deflection"),
            )
        data = occt.mesh_bytes(m, fmt)
        headers["X-Surfbridge-Mesher"] = "brepmesh"
        headers["X-Surfbridge-Triangles"] = str(int(m.faces.shape[0]))
        headers["X-Surfbridge-Linear-Deflection"] = repr(lin)
    return Export(data, media, f"{name}.{ext}", headers)


def build_model(spec: Any, where: str = "model") -> Model:
    """A model from its validated schema (``surfbridge.schema.CadModel``) or JSON object; errors name
    ``model.bodies.<b>.faces.<f>...``.

    Raises:
        InvalidInput: a rule of the model, naming the field.
    """
    try:
        model = schema_build_model(spec)
    except SurfbridgeError as exc:
        raise prefixed(exc, where) from None
    size = model.size()
    if not size >= limits.MIN_MODEL_SIZE:
        raise InvalidInput(
            f"the model is {size:.3g} across (bounding-box diagonal of its control points); OCCT work needs at "
            f"least {limits.MIN_MODEL_SIZE:g} model units — scale the model up",
            code="model_too_small",
            field=(where,),
        )
    return model


def export_model(
    model: Model,
    fmt: str,
    settings: Settings,
    mesh: Mapping[str, Any] | None = None,
    schema: str = "AP214",
    name: str = "model",
    run_check: bool = True,
) -> Export:
    """A model as file bytes: faces built from their loops, bodies sewn into shells and solids, checked
    by BRepCheck; names and colors written to STEP. Meshes are the native certified mesher's within each
    face's loops (``meshing.trimmed``; ``"mesher": "brepmesh"`` or BRepMesh-only options give BRepMesh's),
    with each face the native mesher cannot certify meshed by BRepMesh alone (``-Mesh-Fallback`` lists them).

    Headers: ``X-Surfbridge-Bodies``, ``-Faces``, ``-Solids``, ``-Free-Edges`` (after sewing), ``-Valid``
    (BRepCheck_Analyzer on the whole shape); with ``run_check`` (the request's ``crosscheck``, default true)
    ``-Area``, ``-Volume`` (BRepGProp, seconds on a part of a few hundred faces), ``-Max-Deviation`` and
    ``-Check-Passed`` (``crosscheck_model``: every face, native vs OCCT inside its loops), and for meshes
    ``-Mesher``, ``-Triangles``, ``-Linear-Deflection``, and for the native mesher ``-Mesh-Bound`` (the
    certified deviation of the native faces) and ``-Mesh-Fallback`` (``bodies.<b>.faces.<f>: reason``,
    ``;``-separated, only when some face fell back). GLB holds a node per body and a mesh node per face.

    Raises:
        InvalidInput: ``unknown_format``, a mesh parameter out of range, ``triangle_budget``,
            ``solid_not_closed`` (naming ``model.bodies.<b>``) and the other rules of the kernel door.
    """
    if fmt not in EXPORT_FORMATS:
        raise InvalidInput(
            f"unknown export format {fmt!r}; known: {', '.join(EXPORT_FORMATS)}",
            code="unknown_format",
            field=("format",),
        )
    occt = _occt()
    media, ext, is_mesh = EXPORT_FORMATS[fmt]
    size = model.size()
    if is_mesh:
        from .budget import check_mesh_patches

        lin, ang, relative = _mesh_params(size, mesh, settings)
        native = _mesher(mesh, relative) == "native"
        if not native:
            patches = [p for _, _, face in model.faces() for p in face.surface.to_bspline().patches]
            check_mesh_patches(patches, size, lin, ang, relative, settings)
    try:
        built = occt.model_shape(model, model.tolerance)
    except SurfbridgeError as exc:
        raise prefixed(exc, "model") from None
    headers = {
        "X-Surfbridge-Bodies": str(len(model.bodies)),
        "X-Surfbridge-Faces": str(sum(len(b.faces) for b in built.bodies)),
        "X-Surfbridge-Solids": str(sum(b.kind == "solid" for b in built.bodies)),
        "X-Surfbridge-Free-Edges": str(sum(b.free_edges for b in built.bodies)),
        "X-Surfbridge-Valid": str(all(b.valid for b in built.bodies)).lower(),
    }
    if run_check:  # OCCT's area and volume; every face: native vs OCCT at samples inside its loops
        headers["X-Surfbridge-Area"] = repr(built.area)
        headers["X-Surfbridge-Volume"] = repr(built.volume)
        from surfbridge.converters.crosscheck import crosscheck_model

        report = crosscheck_model(model, occt, samples=settings.export_check_samples)
        headers["X-Surfbridge-Max-Deviation"] = repr(report.max_point_deviation)
        headers["X-Surfbridge-Check-Passed"] = str(report.passed).lower()
    if not is_mesh:
        return Export(occt.write_model(built, fmt, schema=schema), media, f"{name}.{ext}", headers)
    data, mesh_headers = _model_mesh(model, built, fmt, lin, ang, relative, native, settings)
    headers.update(mesh_headers)
    return Export(data, media, f"{name}.{ext}", headers)


def _header_text(text: str) -> str:
    """A header-safe (latin-1, one line) form of a message."""
    return " ".join(text.split()).encode("latin-1", "replace").decode("latin-1")


def _model_mesh(
    model: Model, built: Any, fmt: str, lin: float, ang: float, relative: bool, native: bool, settings: Settings
) -> tuple[bytes, dict[str, str]]:
    """A built model's mesh file and its headers: the native certified mesher's faces (with BRepMesh for
    each face it cannot certify, alone) or BRepMesh's throughout.

    Raises:
        InvalidInput: ``triangle_budget`` naming ``mesh.linear_deflection``.
    """
    from surfbridge.converters.occt import meshing as occt

    headers = {"X-Surfbridge-Linear-Deflection": repr(lin)}
    if not native:
        parts = occt.model_face_meshes(built, lin, ang, relative)
        merged = None
        headers["X-Surfbridge-Mesher"] = "brepmesh"
    else:
        from surfbridge.converters.meshing.trimmed import mesh_model

        nm = mesh_model(model, lin, max_triangles=settings.max_triangles)
        parts = list(nm.faces)
        merged = None
        if nm.fallback:
            parts = sorted(
                parts + occt.model_face_meshes(built, lin, ang, False, only={(b, f) for b, f, _ in nm.fallback}),
                key=lambda p: (int(p.metadata["body"]), int(p.metadata["face"])),
            )
            headers["X-Surfbridge-Mesh-Fallback"] = _header_text(
                "; ".join(f"bodies.{b}.faces.{f}: {why}" for b, f, why in nm.fallback)
            )
        else:
            merged = nm.merged()
        # against the patches; approximate conversions add their own measured error
        approx = max((float(face.surface.to_bspline().max_error) for _, _, face in model.faces()), default=0.0)
        headers["X-Surfbridge-Mesher"] = "native"
        if nm.faces:
            headers["X-Surfbridge-Mesh-Bound"] = repr(float(nm.bound) + approx)
    count = int(sum(p.faces.shape[0] for p in parts))
    if count > settings.max_triangles:
        raise InvalidInput(
            f"the mesh has {count} triangles, over the budget of {settings.max_triangles};"
            " use a larger linear_deflection",
            code="triangle_budget",
            field=("mesh", "linear_deflection"),
        )
    headers["X-Surfbridge-Triangles"] = str(count)
    return occt.model_mesh_bytes(model, parts, fmt, merged), headers


def import_file(data: bytes, fmt: str | None = None) -> dict[str, Any]:
    """A STEP, IGES or BREP file as a model and every face's surface as B-spline JSON (the bytes were
    checked by ``service.uploads``). A file OCCT transfers is never refused.

    Raises:
        InvalidInput: ``bad_file`` naming ``file`` when OCCT transfers nothing.
    """
    from .uploads import sniff_format

    try:
        if not data:
            raise InvalidInput("the upload is empty", code="bad_file")
        fmt = fmt or sniff_format(data)
        imported = _occt().read_model(data, fmt)
    except SurfbridgeError as exc:
        if exc.field[:1] != ("file",):
            prefixed(exc, "file")
        raise
    faces = [
        {"surface": face.surface.to_spec(), "converted": bool(info.converted), "source_type": str(info.source_type)}
        for info, (_, _, face) in zip(imported.faces, imported.model.faces(), strict=True)
    ]
    return {
        "format": fmt,
        "patches": [f["surface"] for f in faces],
        "faces": faces,
        "model": imported.model.to_spec() | ({"tolerance": imported.tolerance} if imported.tolerance > 0 else {}),
        "warnings": list(imported.warnings),
        "failed_faces": list(imported.failed_faces),
    }


MESH_FORMATS: dict[str, str] = {"stl": "model/stl", "obj": "model/obj", "ply": "application/ply"}


def ffd_mesh(
    data: bytes, fmt: str, lattice: Any, max_vertices: int, max_work: int | None = None
) -> Export:
    """Deform an uploaded mesh's vertices by a lattice; the answer is the mesh in the same format."""
    import trimesh

    from surfbridge.converters.constructions.ffd import deform_points
    from surfbridge.converters.meshing.mesh import read_mesh_arrays

    if fmt not in MESH_FORMATS:
        raise InvalidInput(
            f"mesh format must be one of {', '.join(MESH_FORMATS)}, got {fmt!r}",
            code="unknown_format",
            field=("format",),
        )
    if not data:
        raise InvalidInput("the upload is empty", code="bad_file", field=("file",))
    try:
        lat = build_lattice(lattice)
    except SurfbridgeError as exc:
        raise prefixed(exc, "lattice") from None
    vertices, faces = read_mesh_arrays(data, fmt)
    if vertices.shape[0] > max_vertices:
        raise InvalidInput(
            f"the mesh has {vertices.shape[0]} vertices, over the limit of {max_vertices}",
            code="too_many_points",
            field=("file",),
        )
    work = int(vertices.shape[0]) * int(np.prod([d + 1 for d in lat.degrees]))
    if max_work is not None and work > max_work:
        raise InvalidInput(
            f"deforming {vertices.shape[0]} vertices by a lattice of degrees {list(lat.degrees)} would cost "
            f"{work:.3g} basis products, over the budget of {max_work:.3g}; send fewer vertices or lower degrees",
            code="too_expensive",
            field=("file",),
        )
    moved = deform_points(lat, vertices)
    out = trimesh.Trimesh(vertices=moved, faces=faces, process=False).export(file_type=fmt)
    payload = out.encode() if isinstance(out, str) else bytes(out)
    headers = {
        "X-Surfbridge-Vertices": str(int(vertices.shape[0])),
        "X-Surfbridge-Max-Displacement": repr(float(np.linalg.norm(moved - vertices, axis=1).max())),
    }
    return Export(payload, MESH_FORMATS[fmt], f"deformed.{fmt}", headers)


def isocurve_file(surface: Surface, direction: str, at: float, fmt: str) -> Export:
    """The iso-parametric curve(s) as a STEP or IGES file of edges."""
    from surfbridge.converters.ops.isocurve import isocurve

    curves, _ = isocurve(kernel_ready(surface), direction, at)
    occt = _occt()
    if fmt == "step":
        return Export(occt.write_curves_step(curves), EXPORT_FORMATS["step"][0], "isocurve.step", {})
    if fmt == "iges":
        return Export(occt.write_curves_iges(curves), EXPORT_FORMATS["iges"][0], "isocurve.iges", {})
    raise InvalidInput(f"curve files are step or iges, not {fmt!r}", code="unknown_format", field=("format",))


# --------------------------------------------------------------------------- operations


def _deviation(a: Surface, parts: list[tuple[Surface, tuple[tuple[float, float], tuple[float, float]]]]) -> float:
    """max |part(u', v') - a(u, v)| over a 9x9 grid of each part, where (u, v) maps into the part's range."""
    worst = 0.0
    for part, ((a0, a1), (b0, b1)) in parts:
        (p0, p1), (q0, q1) = part.domain()
        s = np.linspace(0.0, 1.0, 9)
        uu, vv = np.meshgrid(s, s, indexing="ij")
        mine = part.derivatives(p0 + uu.ravel() * (p1 - p0), q0 + vv.ravel() * (q1 - q0), 0)[:, 0, 0]
        ref = a.derivatives(a0 + uu.ravel() * (a1 - a0), b0 + vv.ravel() * (b1 - b0), 0)[:, 0, 0]
        worst = max(worst, float(np.linalg.norm(mine - ref, axis=-1).max()))
    return worst


def _single_bspline(surface: Surface) -> BSplineSurface:
    conv = surface.to_bspline()
    if len(conv.patches) != 1:
        raise InvalidInput(
            f"this operation needs a single-patch surface; this one converts to {len(conv.patches)} patches",
            code="multi_patch",
            field=("surface",),
        )
    return conv.patches[0]


def operation(op: str, surface: Surface, body: Mapping[str, Any]) -> dict[str, Any]:
    """Run ``op`` (split, elevate, insert-knots, extract-bezier) and check the result."""
    if op not in OPERATIONS:
        from .errors import NotFound

        raise NotFound(f"unknown operation {op!r}; available: {', '.join(sorted(OPERATIONS))}", field=("op",))
    return OPERATIONS[op](kernel_ready(surface), body)


def _op_split(surface: Surface, body: Mapping[str, Any]) -> dict[str, Any]:
    u, v = body.get("u"), body.get("v")
    if u is None and v is None:
        raise InvalidInput("give u, v or both", code="missing_field", field=("u",))
    occt = _occt()
    (u0, u1), (v0, v1) = surface.domain()
    if isinstance(surface, BezierSurface):
        g = 0.5 if u is None else float(u)
        k = 0.5 if v is None else float(v)
        if u is not None and v is not None:
            parts: tuple[BezierSurface, ...] = surface.split(g, k)
            ranges = [((0, g), (0, k)), ((0, g), (k, 1)), ((g, 1), (0, k)), ((g, 1), (k, 1))]
            layout = "G (u<=u*, v<=v*), Q (u<=u*, v>=v*), R (u>=u*, v<=v*), W (u>=u*, v>=v*)"
        elif u is not None:
            parts = _split_one(surface, g, 0)
            ranges = [((0, g), (0, 1)), ((g, 1), (0, 1))]
            layout = "u <= u*, u >= u*"
        else:
            parts = _split_one(surface, k, 1)
            ranges = [((0, 1), (0, k)), ((0, 1), (k, 1))]
            layout = "v <= v*, v >= v*"
        dev = _deviation(surface, list(zip(parts, ranges, strict=True)))
        # OCCT's Segment of the same sub-rectangles, pole for pole
        b = surface.as_bspline()
        occt_dev = 0.0
        for part, ((a0, a1), (c0, c1)) in zip(parts, ranges, strict=True):
            theirs = occt.segment(b, a0, a1, c0, c1)
            mine = part.as_bspline()
            rescaled = BSplineSurface(
                mine.u_degree,
                mine.v_degree,
                np.array([a0, a1]),
                mine.u_mults,
                np.array([c0, c1]),
                mine.v_mults,
                mine.poles,
                mine.weights,
            )
            occt_dev = max(occt_dev, pole_deviation(rescaled, theirs))
        specs = [p.to_spec() for p in parts]
    else:
        bs = _single_bspline(surface)
        pieces: list[BSplineSurface] = [bs]
        layout_parts = []
        if u is not None:
            pieces = [x for pc in pieces for x in ops.split(pc, "u", float(u))]
            layout_parts.append("u <= u*, u >= u*")
        if v is not None:
            pieces = [x for pc in pieces for x in ops.split(pc, "v", float(v))]
            layout_parts.append("v <= v*, v >= v*")
        layout = " then ".join(layout_parts) + " (u outer)"
        dev = _deviation(bs, [(p, p.domain()) for p in pieces])
        occt_dev = max(pole_deviation(p, occt.segment(bs, *p.domain()[0], *p.domain()[1])) for p in pieces)
        specs = [p.to_spec() for p in pieces]
    return _op_result("split", specs, layout, dev, occt_dev, "Geom_BSplineSurface::Segment", surface)


def _split_one(s: BezierSurface, t: float, axis: int) -> tuple[BezierSurface, ...]:
    if not 0.0 < t < 1.0:
        raise InvalidInput(
            f"split parameter must lie strictly inside (0, 1), got {t!r}",
            code="split_outside_domain",
            field=("uv"[axis],),
        )
    return tuple(BezierSurface.from_homogeneous(x, s.rational) for x in split_1d(s.homogeneous(), t, axis))


def _op_elevate(surface: Surface, body: Mapping[str, Any]) -> dict[str, Any]:
    du, dv = int(body.get("u_increase", 1)), int(body.get("v_increase", 1))
    occt = _occt()
    if isinstance(surface, BezierSurface):
        out: Surface = surface.elevate(du, dv)
        mine = out.as_bspline()  # type: ignore[attr-defined]
        base = surface.as_bspline()
    else:
        base = _single_bspline(surface)
        out = mine = ops.elevate(base, du, dv)
    theirs = occt.increase_degree(ops.clamp(base), base.u_degree + du, base.v_degree + dv)
    dev = _deviation(surface, [(out, surface.domain())])
    return _op_result(
        "elevate",
        [out.to_spec()],
        "one patch",
        dev,
        pole_deviation(mine, theirs),
        "Geom_BSplineSurface::IncreaseDegree",
        surface,
    )


def _op_insert(surface: Surface, body: Mapping[str, Any]) -> dict[str, Any]:
    base = _single_bspline(surface)
    direction = str(body.get("direction"))
    knots = [float(x) for x in body.get("knots", [])]
    times = body.get("times")
    times = [1] * len(knots) if times is None else [int(t) for t in times]
    out = ops.insert_knots(base, direction, knots, times)
    theirs = _occt().insert_knots(base.unrolled(), direction, knots, times)
    dev = _deviation(surface, [(out, surface.domain())])
    algo = "Geom_BSplineSurface::InsertUKnot" if direction == "u" else "Geom_BSplineSurface::InsertVKnot"
    return _op_result("insert-knots", [out.to_spec()], "one patch", dev, pole_deviation(out, theirs), algo, surface)


def _op_extract(surface: Surface, body: Mapping[str, Any]) -> dict[str, Any]:
    base = _single_bspline(surface)
    grid = ops.extract_bezier(base)
    flat = [p for row in grid for p in row]
    dev = _deviation(base, [(p, p.domain()) for p in flat])
    occt = _occt()
    occt_dev = max(pole_deviation(p, occt.segment(base, *p.domain()[0], *p.domain()[1])) for p in flat)
    layout = f"{len(grid)} u spans x {len(grid[0])} v spans, u outer; each patch keeps its own parameter range"
    return _op_result(
        "extract-bezier", [p.to_spec() for p in flat], layout, dev, occt_dev, "Geom_BSplineSurface::Segment", surface
    )


def _op_result(
    name: str, specs: list[dict[str, Any]], layout: str, dev: float, occt_dev: float | None, algo: str, s: Surface
) -> dict[str, Any]:
    tol = 1e-12 * s.size() * 10
    passed = dev <= tol and (occt_dev is None or occt_dev <= tol)
    return {
        "operation": name,
        "patches": specs,
        "layout": layout,
        "check": {
            "max_deviation_from_input": dev,
            "occt_pole_deviation": occt_dev,
            "occt_algorithm": algo,
            "tolerance": tol,
            "passed": passed,
        },
    }


def _op_analyze(surface: Surface, body: Mapping[str, Any]) -> dict[str, Any]:
    from surfbridge.converters.constructions.triangular import TriangularBezierSurface
    from surfbridge.converters.ops.analysis import analyze
    from surfbridge.converters.ops.triangular_analysis import analyze_triangular

    if isinstance(surface, TriangularBezierSurface):
        return {
            "kind": surface.kind,
            "source": "the triangular Bernstein coefficients (Ch.7 §7.3.2)",
            "triangular": analyze_triangular(surface, samples=int(body.get("grid", 24))),
        }
    report = analyze(surface, int(body.get("grid", 11)), int(body.get("directions", 256)))
    if surface.kind == "tspline_skinning":
        from surfbridge.converters.constructions.tspline_skinning import skinning_report

        report["skinning"] = skinning_report(surface, _occt())  # type: ignore[arg-type]
    return report


def _op_isocurve(surface: Surface, body: Mapping[str, Any]) -> dict[str, Any]:
    from surfbridge.converters.ops.isocurve import isocurve_report

    return isocurve_report(
        surface, str(body.get("direction")), float(body["at"]), _occt(), int(body.get("samples", 65))
    )


def _op_tspline_refine(surface: Surface, body: Mapping[str, Any]) -> dict[str, Any]:
    from surfbridge.converters.constructions.tspline import TSplineSurface, refine, refine_report

    if not isinstance(surface, TSplineSurface):
        raise InvalidInput(
            "tspline-refine needs a surface of kind tspline", code="wrong_kind", field=("surface", "kind")
        )
    new = refine(surface, [tuple(x) for x in body.get("insert", [])])
    return {
        "operation": "tspline-refine",
        "surface": new.to_spec(),
        "report": refine_report(surface, new, int(body.get("samples", 41))),
    }


OPERATIONS = {
    "isocurve": _op_isocurve,
    "tspline-refine": _op_tspline_refine,
    "analyze": _op_analyze,
    "split": _op_split,
    "elevate": _op_elevate,
    "insert-knots": _op_insert,
    "extract-bezier": _op_extract,
}
